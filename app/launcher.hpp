// Where this process stands when an MPI launcher (mpirun / mpiexec) started it: read from the
// launcher's environment (Open MPI, MPICH/PMI, PMIx), so the CLI itself needs no MPI library.
// Without a launcher: rank 0 of 1.
#pragma once

#include <cstdlib>

namespace sb::cli {

inline long launcher_value(const char* const (&vars)[3], long fallback) {
  for (const char* var : vars)
    if (const char* v = std::getenv(var)) return std::atol(v);
  return fallback;
}

inline long launcher_size() {
  return launcher_value({"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE"}, 1);
}

inline long launcher_rank() {
  return launcher_value({"OMPI_COMM_WORLD_RANK", "PMI_RANK", "PMIX_RANK"}, 0);
}

} // namespace sb::cli
