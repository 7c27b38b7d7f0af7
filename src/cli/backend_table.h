#pragma once
// The solver back ends of the sixdof command, which it loads on first use (issue #16: start-up):
// Ceres' solver (Fit), Ipopt and NLopt (RunIpopt, RunNlopt) and MPI (the distributor), with the
// 30-odd shared libraries behind them (SuiteSparse, BLAS/LAPACK, MUMPS, Fortran, glog, Open
// MPI...), whose loading was most of every process' start-up. The module sixdof_backends.so
// (backend_module.cc + the library's back-end translation units, src/CMakeLists.txt) exports
// sixdof_backend_table(); the executable's functions of the same names forward to it
// (lazy_backends.cc). The library itself (libsixdof.a) calls the back ends directly.

#include <memory>
#include <string>
#include <vector>

#include "sixdof/identification/fit.h"
#include "sixdof/optimization/design_problem.h"
#include "sixdof/optimization/optimize.h"
#include "sixdof/study/distributor.h"
#include "optimization/solver_adapters.h"

namespace sixdof::cli {

/// Changes with every change of BackendTable (a module of another build is refused).
inline constexpr int kBackendTableVersion = 1;

struct BackendTable {
  int version;          ///< kBackendTableVersion of the module's build
  const char* release;  ///< SIXDOF_VERSION of the module's build
  FitSummary (*fit)(const FitSpec& spec);
  StartResult (*run_ipopt)(DesignProblem& problem, const std::vector<double>& x0, int start,
                           const RecordIteration& record);
  StartResult (*run_nlopt)(DesignProblem& problem, const std::string& algorithm,
                           const std::vector<double>& x0, int start, const RecordIteration& record);
  /// Null without MPI (SIXDOF_WITH_MPI off).
  std::unique_ptr<Distributor> (*make_mpi_distributor)(int threads);
  void (*finalize_mpi)();
};

}  // namespace sixdof::cli

/// The module's one entry point (dlsym name "sixdof_backend_table").
extern "C" const sixdof::cli::BackendTable* sixdof_backend_table();
