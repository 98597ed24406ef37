// MPI and hypre started once per process (numerics/mpi_session.hpp).
#include "numerics/mpi_session.hpp"

#include <malloc.h>

#include <cstdlib>

#ifdef TPD_HAVE_MPI
#include <HYPRE_config.h>
#include <HYPRE_utilities.h>
#include <mpi.h>

#include <stdexcept>
#endif

namespace tpd::numerics {

#ifdef TPD_HAVE_MPI
namespace {
bool running() {
  int initialized = 0;
  MPI_Initialized(&initialized);
  return initialized != 0;
}

void finish() {
  int finalized = 0;
  MPI_Finalized(&finalized);
  if (!finalized) {
    HYPRE_Finalize();
    MPI_Finalize();
  }
}
}  // namespace

bool have_mpi() { return true; }

std::string mpi_libraries() {
#ifdef OMPI_MAJOR_VERSION
  const std::string mpi = "Open MPI " + std::to_string(OMPI_MAJOR_VERSION) + "." + std::to_string(OMPI_MINOR_VERSION) + "." +
                          std::to_string(OMPI_RELEASE_VERSION);
#else
  const std::string mpi = "MPI " + std::to_string(MPI_VERSION) + "." + std::to_string(MPI_SUBVERSION);
#endif
  return mpi + ", hypre " + HYPRE_RELEASE_VERSION;
}

void ensure_mpi() {
  if (running()) return;
  int provided = 0;
  if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS)
    throw std::runtime_error("MPI_Init_thread failed");
  HYPRE_Init();
  std::atexit(finish);
}

int world_rank() {
  int rank = 0;
  if (running()) MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  return rank;
}

int world_size() {
  int size = 1;
  if (running()) MPI_Comm_size(MPI_COMM_WORLD, &size);
  return size;
}

std::vector<int> max_over_ranks(std::vector<int> values) {
  if (world_size() == 1 || values.empty()) return values;
  MPI_Allreduce(MPI_IN_PLACE, values.data(), static_cast<int>(values.size()), MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  return values;
}

int from_rank_zero(int value) {
  if (world_size() > 1) MPI_Bcast(&value, 1, MPI_INT, 0, MPI_COMM_WORLD);
  return value;
}

void abort_other_ranks(int code) {
  if (world_size() > 1) MPI_Abort(MPI_COMM_WORLD, code);
}
#else
bool have_mpi() { return false; }
std::string mpi_libraries() { return "without MPI and hypre"; }
void ensure_mpi() {}
int world_rank() { return 0; }
int world_size() { return 1; }
std::vector<int> max_over_ranks(std::vector<int> values) { return values; }
int from_rank_zero(int value) { return value; }
void abort_other_ranks(int) {}
#endif

int launched_ranks() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"})
    if (const char* v = std::getenv(name)) {
      const int n = std::atoi(v);
      if (n > 0) return n;
    }
  return 1;
}

void restore_malloc_defaults() {
  mallopt(M_MMAP_MAX, 65536);  // glibc's default: blocks above the mmap threshold are mapped, and unmapped when freed
}

bool launched_by_mpirun() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"})
    if (std::getenv(name)) return true;
  return false;
}

}  // namespace tpd::numerics
