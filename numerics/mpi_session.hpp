// The process's MPI, started on first use: MPI_Init_thread (funneled: only the thread that started it
// calls MPI) and HYPRE_Init when a part of tpd first needs them (a hypre solve, a run under mpirun), and
// MPI_Finalize at exit. A run that never needs MPI never starts it (it costs about 0.5 s here).
#pragma once
#include <string>
#include <vector>

namespace tpd::numerics {

// Undoes what a library of hypre's chain (Debian's libsuperlu_dist and its dependencies) does when it is
// loaded: mallopt(M_MMAP_MAX, 0), which makes glibc serve large blocks from the heap and keep them resident
// after they are freed (a 1e6-grain bench held 1430 instead of 749 B per grain). Called first in main.
void restore_malloc_defaults();

// Whether this build has MPI and hypre (CMake option TPD_MPI).
bool have_mpi();
// "Open MPI 4.1.4, hypre 2.26.0", or "without MPI and hypre" (for tpd --version).
std::string mpi_libraries();
// Starts MPI and hypre if they are not running yet; a no-op in a build without MPI.
void ensure_mpi();
// Whether the process was started by mpirun / mpiexec / srun (Open MPI's, a PMI or a PMIx launcher's
// environment); then MPI_COMM_WORLD's size is the number of ranks.
bool launched_by_mpirun();
// This process's rank and the number of ranks of MPI_COMM_WORLD (0 and 1 without MPI or before it starts).
int world_rank();
int world_size();
// Ranks mpirun started this process among, from the launcher's environment (1 when not launched by it); what
// a build without MPI checks so that it does not run R copies of one job unawares.
int launched_ranks();
// Element-wise maximum over the ranks of MPI_COMM_WORLD (the values themselves on one rank or without MPI).
std::vector<int> max_over_ranks(std::vector<int> values);
// Rank 0's value on every rank.
int from_rank_zero(int value);
// On several ranks: MPI_Abort(MPI_COMM_WORLD, code), after a failure on this rank that the others cannot
// know of (they may be waiting in a collective). Returns on one rank or without MPI.
void abort_other_ranks(int code);

}  // namespace tpd::numerics
