// The entry point of sixdof_backends.so (cli/backend_table.h): the module's own back ends.
// Built into the module only (src/CMakeLists.txt), never into the executable.

#include <glog/logging.h>

#include "cli/backend_table.h"
#include "study/distributor_internal.h"

namespace sixdof::cli {
namespace {

FitSummary FitQuietly(const FitSpec& spec) {
  // Ceres reports through glog (e.g. "Terminating: Residual and Jacobian evaluation failed");
  // everything it says is in the summary and fit.json, so its log lines are not repeated.
  FLAGS_minloglevel = google::GLOG_FATAL;
  return Fit(spec);
}

const BackendTable kTable = {
    kBackendTableVersion,
    SIXDOF_VERSION,
    &FitQuietly,
    &RunIpopt,
    &RunNlopt,
#if SIXDOF_WITH_MPI
    &detail::MakeMpiDistributor,
    &detail::FinalizeMpi,
#else
    nullptr,
    nullptr,
#endif
};

}  // namespace
}  // namespace sixdof::cli

extern "C" const sixdof::cli::BackendTable* sixdof_backend_table() { return &sixdof::cli::kTable; }
