#pragma once
// The default --threads of the commands that run many flights (montecarlo, a robust optimize).

#include <algorithm>
#include <cstdlib>
#include <thread>

namespace sixdof::cli {

/// Every core of the machine, shared by the ranks an MPI launcher started on it (OpenMPI's
/// OMPI_COMM_WORLD_LOCAL_SIZE, MPICH's MPI_LOCALNRANKS).
inline int DefaultThreads() {
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  for (const char* name : {"OMPI_COMM_WORLD_LOCAL_SIZE", "MPI_LOCALNRANKS"}) {
    const char* value = std::getenv(name);
    const long ranks = value != nullptr ? std::strtol(value, nullptr, 10) : 0;
    if (ranks > 0) return std::max(1, cores / static_cast<int>(std::min<long>(ranks, cores)));
  }
  return cores;
}

}  // namespace sixdof::cli
