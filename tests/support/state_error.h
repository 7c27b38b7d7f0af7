#pragma once
// The difference of two final states in the units that matter for each part, as the
// work-precision study measures error (tests/bench/work_precision.cc) and the right-hand side's
// shortcuts are held to (tests/unit/dynamics/rhs_fast_path_test.cc): the largest of
//   |dp| / |p_ref - p_0|            position, relative to the distance flown
//   |dv| / |v_ref|                  velocity
//   max |d l_B|                     direction cosines (unit-vector components: scale 1)
//   |dw| / max(|w_ref|, 1 rad/s)    body rates

#include <algorithm>

#include "sixdof/dynamics/state.h"

namespace sixdof::testing {

inline double FinalStateError(const StateVector<double>& y, const StateVector<double>& ref,
                              const StateVector<double>& y0) {
  const double dp = (y.segment<3>(0) - ref.segment<3>(0)).norm() /
                    (ref.segment<3>(0) - y0.segment<3>(0)).norm();
  const double dv = (y.segment<3>(3) - ref.segment<3>(3)).norm() / ref.segment<3>(3).norm();
  const double dl = (y.segment<9>(6) - ref.segment<9>(6)).cwiseAbs().maxCoeff();
  const double dw = (y.segment<3>(15) - ref.segment<3>(15)).norm() /
                    std::max(ref.segment<3>(15).norm(), 1.0);
  return std::max({dp, dv, dl, dw});
}

}  // namespace sixdof::testing
