#pragma once
// SUNDIALS CVODE on sixdof's right-hand side, for the work-precision study only
// (work_precision.cc; built when CMake finds libsundials-dev). Adams (variable order up to
// 12) with fixed-point iteration, or BDF (up to 5) with Newton and a dense difference-quotient
// Jacobian, whose evaluations are counted too. No [l_B] orthogonality correction (CVODE has
// no hook after a step that may change the state).

#include "sixdof/simulation/scenario.h"

namespace sixdof::bench {

enum class CvodeMethod { kAdams, kBdf };

struct CvodeRun {
  bool ok = false;
  StateVector<double> final_state;
  long rhs_evaluations = 0;  ///< f calls, including those of the Jacobian's difference quotients
  long steps = 0;
};

/// Integrates the scenario from its initial state to termination.time_s (no events, no
/// output) with rtol = atol = tolerance.
CvodeRun RunCvode(const Scenario<double>& scenario, CvodeMethod method, double tolerance);

}  // namespace sixdof::bench
