#include "sixdof/math/rotation.h"

#include <cmath>

#include "sixdof/core/scalar.h"

namespace sixdof {

template <typename T>
Mat3<T> RotX(const T& a) {
  using std::cos;
  using std::sin;
  const T c = cos(a), s = sin(a);
  Mat3<T> m;
  m << T(1), T(0), T(0), T(0), c, s, T(0), -s, c;
  return m;
}

template <typename T>
Mat3<T> RotY(const T& a) {
  using std::cos;
  using std::sin;
  const T c = cos(a), s = sin(a);
  Mat3<T> m;
  m << c, T(0), -s, T(0), T(1), T(0), s, T(0), c;
  return m;
}

template <typename T>
Mat3<T> RotZ(const T& a) {
  using std::cos;
  using std::sin;
  const T c = cos(a), s = sin(a);
  Mat3<T> m;
  m << c, s, T(0), -s, c, T(0), T(0), T(0), T(1);
  return m;
}

template <typename T>
Mat3<T> Skew(const Vec3<T>& w) {
  Mat3<T> m;
  m << T(0), -w.z(), w.y(), w.z(), T(0), -w.x(), -w.y(), w.x(), T(0);
  return m;
}

template <typename T>
Mat3<T> TimesSkew(const Mat3<T>& r, const Vec3<T>& w) {
  Mat3<T> m;
  m.col(0) = r.col(1) * w.z() - r.col(2) * w.y();
  m.col(1) = r.col(2) * w.x() - r.col(0) * w.z();
  m.col(2) = r.col(0) * w.y() - r.col(1) * w.x();
  return m;
}

template <typename T>
Mat3<T> DcmFromEuler321(const T& yaw, const T& pitch, const T& roll) {
  return (RotX(roll) * RotY(pitch) * RotZ(yaw)).transpose();
}

template <typename T>
Vec3<T> Euler321FromDcm(const Mat3<T>& R_NB) {
  using std::asin;
  using std::atan2;
  // R_BN = R_NB^T; with R_BN = RotX(phi) RotY(theta) RotZ(psi):
  //   R_BN(0,1) = cos(theta) sin(psi), R_BN(0,0) = cos(theta) cos(psi), R_BN(0,2) = -sin(theta)
  //   R_BN(1,2) = sin(phi) cos(theta), R_BN(2,2) = cos(phi) cos(theta)
  const T s_theta_raw = -R_NB(2, 0);
  const T s_theta = Value(s_theta_raw) > 1.0 ? T(1.0) : (Value(s_theta_raw) < -1.0 ? T(-1.0) : s_theta_raw);
  const T pitch = asin(s_theta);
  const bool gimbal_lock = std::abs(Value(s_theta)) > 1.0 - 1e-12;
  if (gimbal_lock) {
    // Not differentiable here: yaw absorbs the whole rotation about the vertical.
    const T yaw = atan2(-R_NB(0, 1), R_NB(1, 1));
    return Vec3<T>(yaw, pitch, T(0.0));
  }
  const T yaw = atan2(R_NB(1, 0), R_NB(0, 0));
  const T roll = atan2(R_NB(2, 1), R_NB(2, 2));
  return Vec3<T>(yaw, pitch, roll);
}

template <typename T>
Mat3<T> OrthogonalizeDcm(const Mat3<T>& R, int iterations) {
  Mat3<T> L = R;
  for (int i = 0; i < iterations; ++i) {
    const Mat3<T> inverse_transpose = L.transpose().inverse();
    L = (L + inverse_transpose) * T(0.5);
  }
  return L;
}

#define SIXDOF_INSTANTIATE_ROTATION(T)                                 \
  template Mat3<T> RotX<T>(const T&);                                  \
  template Mat3<T> RotY<T>(const T&);                                  \
  template Mat3<T> RotZ<T>(const T&);                                  \
  template Mat3<T> Skew<T>(const Vec3<T>&);                            \
  template Mat3<T> TimesSkew<T>(const Mat3<T>&, const Vec3<T>&);       \
  template Mat3<T> DcmFromEuler321<T>(const T&, const T&, const T&);   \
  template Vec3<T> Euler321FromDcm<T>(const Mat3<T>&);                 \
  template Mat3<T> OrthogonalizeDcm<T>(const Mat3<T>&, int);
SIXDOF_INSTANTIATE_ROTATION(double)
SIXDOF_INSTANTIATE_ROTATION(Jet)

}  // namespace sixdof
