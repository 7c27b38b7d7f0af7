#include "bench/cvode_runner.h"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include "sixdof/core/scalar.h"
#include "sixdof/dynamics/dynamics.h"

namespace sixdof::bench {
namespace {

int Rhs(realtype t, N_Vector y, N_Vector ydot, void* user) {
  const auto& model = *static_cast<const Model<double>*>(user);
  const Eigen::Map<const StateVector<double>> state(N_VGetArrayPointer(y));
  Eigen::Map<StateVector<double>>(N_VGetArrayPointer(ydot)) =
      CalcTimeDerivatives<double>(model, t, state, nullptr, nullptr, AeroSwitch::kOn);
  return 0;
}

/// The CVODE objects of one run, released in reverse order.
struct Session {
  SUNContext context = nullptr;
  N_Vector y = nullptr;
  void* memory = nullptr;
  SUNMatrix matrix = nullptr;
  SUNLinearSolver linear = nullptr;
  SUNNonlinearSolver nonlinear = nullptr;
  ~Session() {
    if (memory != nullptr) CVodeFree(&memory);
    if (nonlinear != nullptr) SUNNonlinSolFree(nonlinear);
    if (linear != nullptr) SUNLinSolFree(linear);
    if (matrix != nullptr) SUNMatDestroy(matrix);
    if (y != nullptr) N_VDestroy(y);
    if (context != nullptr) SUNContext_Free(&context);
  }
};

}  // namespace

CvodeRun RunCvode(const Scenario<double>& scenario, CvodeMethod method, double tolerance) {
  CvodeRun run;
  Session s;
  if (SUNContext_Create(nullptr, &s.context) != 0) return run;
  s.y = N_VNew_Serial(kStateSize, s.context);
  Eigen::Map<StateVector<double>>(N_VGetArrayPointer(s.y)) = scenario.initial_state;
  const double t0 = Value(scenario.initial_time_s), t_end = scenario.termination.time_s;
  s.memory = CVodeCreate(method == CvodeMethod::kAdams ? CV_ADAMS : CV_BDF, s.context);
  if (s.memory == nullptr || CVodeInit(s.memory, Rhs, t0, s.y) != CV_SUCCESS) return run;
  CVodeSetUserData(s.memory, const_cast<Model<double>*>(&scenario.model));
  CVodeSStolerances(s.memory, tolerance, tolerance);
  CVodeSetMaxNumSteps(s.memory, 100000000L);
  CVodeSetStopTime(s.memory, t_end);
  if (method == CvodeMethod::kAdams) {
    s.nonlinear = SUNNonlinSol_FixedPoint(s.y, 0, s.context);
    CVodeSetNonlinearSolver(s.memory, s.nonlinear);
  } else {
    s.matrix = SUNDenseMatrix(kStateSize, kStateSize, s.context);
    s.linear = SUNLinSol_Dense(s.y, s.matrix, s.context);
    CVodeSetLinearSolver(s.memory, s.linear, s.matrix);
  }
  realtype t = t0;
  const int flag = CVode(s.memory, t_end, s.y, &t, CV_NORMAL);
  long nfe = 0, nfe_jacobian = 0, steps = 0;
  CVodeGetNumRhsEvals(s.memory, &nfe);
  if (method == CvodeMethod::kBdf) CVodeGetNumLinRhsEvals(s.memory, &nfe_jacobian);
  CVodeGetNumSteps(s.memory, &steps);
  run.ok = flag >= 0;
  run.final_state = Eigen::Map<const StateVector<double>>(N_VGetArrayPointer(s.y));
  run.rhs_evaluations = nfe + nfe_jacobian;
  run.steps = steps;
  return run;
}

}  // namespace sixdof::bench
