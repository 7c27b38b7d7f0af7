// The sixdof command's back ends (cli/backend_table.h), loaded on first use: these functions
// stand in the executable for the library's back-end translation units, which are built into
// sixdof_backends.so instead, and forward to the module's table. A process that never fits,
// optimizes or runs under an MPI launcher never loads it (tests/cli/startup_cli_test.cc).

#include <dlfcn.h>

#include <atomic>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <system_error>

#include "cli/backend_table.h"
#include "study/distributor_internal.h"

namespace sixdof {
namespace {

std::atomic<const cli::BackendTable*> g_loaded{nullptr};

/// <directory of this executable>/SIXDOF_BACKENDS_PATH (src/CMakeLists.txt).
std::filesystem::path ModulePath() {
  std::error_code error;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error) throw std::runtime_error("cannot find the sixdof executable: /proc/self/exe: " + error.message());
  return (exe.parent_path() / SIXDOF_BACKENDS_PATH).lexically_normal();
}

const cli::BackendTable* Load() {
  const std::string path = ModulePath().string();
  // RTLD_GLOBAL: Open MPI's own plug-ins look for its symbols in the global scope.
  void* module = dlopen(path.c_str(), RTLD_NOW | RTLD_GLOBAL);
  if (module == nullptr) {
    const char* why = dlerror();
    throw std::runtime_error("cannot load the solver back ends: " + std::string(why ? why : path));
  }
  using Entry = const cli::BackendTable* (*)();
  const auto entry = reinterpret_cast<Entry>(dlsym(module, "sixdof_backend_table"));
  const cli::BackendTable* table = entry != nullptr ? entry() : nullptr;
  if (table == nullptr || table->version != cli::kBackendTableVersion ||
      std::strcmp(table->release, SIXDOF_VERSION) != 0) {
    throw std::runtime_error(path + " is not the solver back ends of sixdof " SIXDOF_VERSION);
  }
  g_loaded.store(table);
  return table;
}

/// The module's table, loaded by the first call (thread-safe; a failed load throws and the
/// next call tries again).
const cli::BackendTable& Backends() {
  static const cli::BackendTable* const table = Load();
  return *table;
}

}  // namespace

FitSummary Fit(const FitSpec& spec) { return Backends().fit(spec); }

StartResult RunIpopt(DesignProblem& problem, const std::vector<double>& x0, int start,
                     const RecordIteration& record) {
  return Backends().run_ipopt(problem, x0, start, record);
}

StartResult RunNlopt(DesignProblem& problem, const std::string& algorithm,
                     const std::vector<double>& x0, int start, const RecordIteration& record) {
  return Backends().run_nlopt(problem, algorithm, x0, start, record);
}

#if SIXDOF_WITH_MPI
namespace detail {

std::unique_ptr<Distributor> MakeMpiDistributor(int threads) {
  if (!LaunchedByMpiLauncher()) return nullptr;  // as the module's would: no need to load it
  return Backends().make_mpi_distributor(threads);
}

void FinalizeMpi() {
  // Nothing to finalize when the module was never loaded.
  if (const cli::BackendTable* table = g_loaded.load()) table->finalize_mpi();
}

}  // namespace detail
#endif

}  // namespace sixdof
