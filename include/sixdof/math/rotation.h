#pragma once
// Rotations on the scalar T. Conventions (core/notation.h): R_AB takes B components to A
// components, x_A = R_AB x_B. "Passive" elementary rotations RotX/Y/Z(angle) are the
// matrices of the report's eq 28: the components in a frame rotated by `angle` about the
// axis, e.g. RotZ(a) = [[c, s, 0], [-s, c, 0], [0, 0, 1]].

#include "sixdof/core/eigen_types.h"

namespace sixdof {

template <typename T>
Mat3<T> RotX(const T& angle_rad);
template <typename T>
Mat3<T> RotY(const T& angle_rad);
template <typename T>
Mat3<T> RotZ(const T& angle_rad);

/// Skew-symmetric matrix [w x] with [w x] v = w x v.
template <typename T>
Mat3<T> Skew(const Vec3<T>& w);

/// r [w x], the rate of a direction cosine matrix r turning at w in its own axes (eq 3): the
/// 18 products of the nonzero entries, the same values as r * Skew(w).
template <typename T>
Mat3<T> TimesSkew(const Mat3<T>& r, const Vec3<T>& w);

/// R_NB from 3-2-1 Euler angles (yaw psi about z, pitch theta about y, roll phi about x) of B
/// relative to N: R_BN = RotX(phi) RotY(theta) RotZ(psi), R_NB = R_BN^T.
template <typename T>
Mat3<T> DcmFromEuler321(const T& yaw_rad, const T& pitch_rad, const T& roll_rad);

/// 3-2-1 Euler angles (yaw, pitch, roll) of R_NB. Yaw and roll in (-pi, pi], pitch in
/// [-pi/2, pi/2]. At pitch = +-90 deg (gimbal lock) roll is set to zero.
template <typename T>
Vec3<T> Euler321FromDcm(const Mat3<T>& R_NB);

/// The report's orthogonality correction of [l_B] (TERM, option f):
/// L <- (L + (L^T)^-1) / 2, applied `iterations` times (the report uses 3).
template <typename T>
Mat3<T> OrthogonalizeDcm(const Mat3<T>& R, int iterations);

}  // namespace sixdof
