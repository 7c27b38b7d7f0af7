#pragma once
// One Dormand-Prince 8(5,3) step with its 7th-order dense output (Hairer, Norsett & Wanner,
// "Solving ODEs I", 2nd ed., II.5-II.6, code DOP853; coefficients in dop853_coefficients.h).
// Twelve stages make the 8th-order solution (eleven evaluations: the first is f at the start);
// f at the new point is the next step's first stage (FSAL) and the dense output's 13th; stages
// 14-16 complete the dense output, on its first use only (Dop853Dense, a DenseCompletion), so
// a step that no sample or event looks into costs twelve evaluations. The error norm
// is Hairer's blend of the 5th- and 3rd-order estimates,
//   err = |h| E5 / sqrt(n (E5 + 0.01 E3)),  E_k = sum_i (e_k,i / sc_i)^2,
// with sc_i = atol + rtol max(|y0_i|, |y1_i|), on value parts only.

#include <array>
#include <cmath>
#include <type_traits>

#include "sixdof/core/scalar.h"
#include "simulation/dop853_coefficients.h"
#include "simulation/dopri5_step.h"

namespace sixdof {

/// Hairer's DOP853 error norm from the two estimates (value parts; <= 1 accepts).
template <typename T, int N>
double Dop853ErrorNorm(const Eigen::Matrix<T, N, 1>& e5, const Eigen::Matrix<T, N, 1>& e3,
                       const Eigen::Matrix<T, N, 1>& y0, const Eigen::Matrix<T, N, 1>& y1,
                       double h, double rtol, double atol) {
  double sum5 = 0.0, sum3 = 0.0;
  for (int i = 0; i < N; ++i) {
    const double sc = atol + rtol * std::max(std::abs(Value(y0(i))), std::abs(Value(y1(i))));
    const double r5 = Value(e5(i)) / sc, r3 = Value(e3(i)) / sc;
    sum5 += r5 * r5;
    sum3 += r3 * r3;
  }
  double denominator = sum5 + 0.01 * sum3;
  if (denominator <= 0.0) denominator = 1.0;
  return std::abs(h) * sum5 * std::sqrt(1.0 / (N * denominator));
}

/// What a step keeps for its dense output: the stages 1, 6-12 and 13 (f at the new point
/// before any correction of the state; evaluated on completion when the stepper corrected it).
template <typename T, int N, typename Rhs>
class Dop853Dense final : public DenseCompletion<T, N> {
 public:
  using V = Eigen::Matrix<T, N, 1>;
  std::remove_reference_t<Rhs>* rhs = nullptr;
  double t = 0.0, h = 0.0;
  V y0, y1;
  std::array<V, 8> k;    ///< stages 1, 6, 7, ..., 12
  V k13;
  bool have_k13 = false;

  void Complete(DenseSegment<T, N>* segment) const override;
};

/// One step of h from (t, y, f0 = f(t, y)): y_new and error_norm into *out (f_new and the
/// dense output are not made: FinishDop853Step, after acceptance), the stages into *stages.
/// Eleven evaluations of rhs.
template <typename T, int N, typename Rhs>
void AttemptDop853Step(Rhs&& rhs, double t, const Eigen::Matrix<T, N, 1>& y,
                       const Eigen::Matrix<T, N, 1>& f0, double h, double rtol, double atol,
                       Dopri5Result<T, N>* out, Dop853Dense<T, N, Rhs>* stages) {
  using V = Eigen::Matrix<T, N, 1>;
  using namespace dop853;
  const T th(h);
  const V& k1 = f0;
  const V k2 = rhs(t + c2 * h, V(y + th * (a21 * k1)));
  const V k3 = rhs(t + c3 * h, V(y + th * (a31 * k1 + a32 * k2)));
  const V k4 = rhs(t + c4 * h, V(y + th * (a41 * k1 + a43 * k3)));
  const V k5 = rhs(t + c5 * h, V(y + th * (a51 * k1 + a53 * k3 + a54 * k4)));
  const V k6 = rhs(t + c6 * h, V(y + th * (a61 * k1 + a64 * k4 + a65 * k5)));
  const V k7 = rhs(t + c7 * h, V(y + th * (a71 * k1 + a74 * k4 + a75 * k5 + a76 * k6)));
  const V k8 =
      rhs(t + c8 * h, V(y + th * (a81 * k1 + a84 * k4 + a85 * k5 + a86 * k6 + a87 * k7)));
  const V k9 = rhs(t + c9 * h, V(y + th * (a91 * k1 + a94 * k4 + a95 * k5 + a96 * k6 +
                                           a97 * k7 + a98 * k8)));
  const V k10 = rhs(t + c10 * h, V(y + th * (a101 * k1 + a104 * k4 + a105 * k5 + a106 * k6 +
                                             a107 * k7 + a108 * k8 + a109 * k9)));
  const V k11 = rhs(t + c11 * h, V(y + th * (a111 * k1 + a114 * k4 + a115 * k5 + a116 * k6 +
                                             a117 * k7 + a118 * k8 + a119 * k9 + a1110 * k10)));
  const V k12 = rhs(t + h, V(y + th * (a121 * k1 + a124 * k4 + a125 * k5 + a126 * k6 +
                                       a127 * k7 + a128 * k8 + a129 * k9 + a1210 * k10 +
                                       a1211 * k11)));
  const V slope = b1 * k1 + b6 * k6 + b7 * k7 + b8 * k8 + b9 * k9 + b10 * k10 + b11 * k11 +
                  b12 * k12;
  out->y_new = y + th * slope;
  const V e3 = slope - bhh1 * k1 - bhh2 * k9 - bhh3 * k12;
  const V e5 = er1 * k1 + er6 * k6 + er7 * k7 + er8 * k8 + er9 * k9 + er10 * k10 + er11 * k11 +
               er12 * k12;
  out->error_norm = Dop853ErrorNorm<T, N>(e5, e3, y, out->y_new, h, rtol, atol);
  stages->rhs = &rhs;
  stages->t = t;
  stages->h = h;
  stages->y0 = y;
  stages->y1 = out->y_new;
  stages->k = {k1, k6, k7, k8, k9, k10, k11, k12};
  stages->have_k13 = false;
}

/// After acceptance: f_new = f(t + h, y_new) (one evaluation) and the pending dense output.
template <typename T, int N, typename Rhs>
void FinishDop853Step(Dopri5Result<T, N>* out, Dop853Dense<T, N, Rhs>* stages) {
  out->f_new = (*stages->rhs)(stages->t + stages->h, out->y_new);
  stages->k13 = out->f_new;
  stages->have_k13 = true;
  out->dense.pending = stages;
}

template <typename T, int N, typename Rhs>
void Dop853Dense<T, N, Rhs>::Complete(DenseSegment<T, N>* ds) const {
  using namespace dop853;
  const T th(h);
  const V f13 = have_k13 ? k13 : V((*rhs)(t + h, y1));
  const V& k1 = k[0];
  const V& k6 = k[1];
  const V& k7 = k[2];
  const V& k8 = k[3];
  const V& k9 = k[4];
  const V& k10 = k[5];
  const V& k11 = k[6];
  const V& k12 = k[7];
  const V& y = y0;
  const V k14 = (*rhs)(t + c14 * h, V(y + th * (a141 * k1 + a147 * k7 + a148 * k8 + a149 * k9 +
                                                a1410 * k10 + a1411 * k11 + a1412 * k12 +
                                                a1413 * f13)));
  const V k15 = (*rhs)(t + c15 * h, V(y + th * (a151 * k1 + a156 * k6 + a157 * k7 + a158 * k8 +
                                                a1511 * k11 + a1512 * k12 + a1513 * f13 +
                                                a1514 * k14)));
  const V k16 = (*rhs)(t + c16 * h, V(y + th * (a161 * k1 + a166 * k6 + a167 * k7 + a168 * k8 +
                                                a169 * k9 + a1613 * f13 + a1614 * k14 +
                                                a1615 * k15)));
  ds->SetEnds(t, h, y0, k1, y1, f13);
  ds->seventh_order = true;
  V* rows[4] = {&ds->r5, &ds->r6, &ds->r7, &ds->r8};
  for (int r = 0; r < 4; ++r) {
    const double* w = d[r];
    *rows[r] = th * (w[0] * k1 + w[1] * k6 + w[2] * k7 + w[3] * k8 + w[4] * k9 + w[5] * k10 +
                     w[6] * k11 + w[7] * k12 + w[8] * f13 + w[9] * k14 + w[10] * k15 +
                     w[11] * k16);
  }
}

}  // namespace sixdof
