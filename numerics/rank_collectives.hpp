// Collectives over the ranks of MPI_COMM_WORLD for trivially copyable values, in rank order and the same on
// every rank: all-to-all of per-rank lists, all-gather of lists (any or equal sizes), rank 0's list to all,
// element-wise maximum and sum, a barrier.
// With one rank (or without MPI) each is the identity; counts travel as elements of T, never as bytes.
#pragma once
#include <algorithm>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <span>
#include <vector>

#ifdef TPD_HAVE_MPI
#include <mpi.h>
#endif

namespace tpd::numerics {

template <class T>
using PerRank = std::vector<std::vector<T>>;

#ifdef TPD_HAVE_MPI
// T as one MPI element (T's bytes), so that counts and offsets are in elements: in bytes, an int overflows
// at 2^31 B (1.3e7 grains of a whole gather).
template <class T>
MPI_Datatype element_type() {
  static const MPI_Datatype type = [] {
    MPI_Datatype t;
    MPI_Type_contiguous(static_cast<int>(sizeof(T)), MPI_BYTE, &t);
    MPI_Type_commit(&t);
    return t;
  }();
  return type;
}

// An element count or offset as MPI's int; more than 2^31 - 1 elements is an error, said the same way on
// every rank that meets it.
inline int element_count(std::size_t n) {
  if (n > static_cast<std::size_t>(std::numeric_limits<int>::max()))
    throw std::length_error("tpd: " + std::to_string(n) + " elements in one MPI message, more than 2^31 - 1");
  return static_cast<int>(n);
}
#endif

// out[q] of every rank to rank q; returns what each rank sent to this one, in rank order.
template <class T>
PerRank<T> all_to_all(const PerRank<T>& out) {
  static_assert(std::is_trivially_copyable_v<T>);
  const int ranks = static_cast<int>(out.size());
  if (ranks == 1) return out;
  PerRank<T> in(out.size());
#ifdef TPD_HAVE_MPI
  const std::size_t R = out.size();
  std::vector<int> send_count(R), recv_count(R), send_at(R), recv_at(R);
  for (std::size_t q = 0; q < R; ++q) send_count[q] = element_count(out[q].size());
  MPI_Alltoall(send_count.data(), 1, MPI_INT, recv_count.data(), 1, MPI_INT, MPI_COMM_WORLD);
  std::size_t s = 0, r = 0;
  for (std::size_t q = 0; q < R; ++q) {
    send_at[q] = element_count(s), s += static_cast<std::size_t>(send_count[q]);
    recv_at[q] = element_count(r), r += static_cast<std::size_t>(recv_count[q]);
  }
  std::vector<T> send(s), recv(r);
  for (std::size_t q = 0; q < R; ++q) std::copy(out[q].begin(), out[q].end(), send.begin() + send_at[q]);
  MPI_Alltoallv(send.data(), send_count.data(), send_at.data(), element_type<T>(), recv.data(), recv_count.data(),
                recv_at.data(), element_type<T>(), MPI_COMM_WORLD);
  for (std::size_t q = 0; q < R; ++q)
    in[q].assign(recv.begin() + recv_at[q], recv.begin() + recv_at[q] + recv_count[q]);
#endif
  return in;
}

// Every rank's `mine`, one after the other in rank order, on every rank (one buffer: no copies of it).
template <class T>
std::vector<T> all_gather(const std::vector<T>& mine, int ranks) {
  static_assert(std::is_trivially_copyable_v<T>);
  if (ranks == 1) return mine;
  std::vector<T> all;
#ifdef TPD_HAVE_MPI
  const int count_here = element_count(mine.size());
  std::vector<int> count(static_cast<std::size_t>(ranks)), at(static_cast<std::size_t>(ranks));
  MPI_Allgather(&count_here, 1, MPI_INT, count.data(), 1, MPI_INT, MPI_COMM_WORLD);
  std::size_t total = 0;
  for (std::size_t q = 0; q < count.size(); ++q) at[q] = element_count(total), total += static_cast<std::size_t>(count[q]);
  all.resize(total);
  MPI_Allgatherv(mine.data(), count_here, element_type<T>(), all.data(), count.data(), at.data(), element_type<T>(),
                 MPI_COMM_WORLD);
#endif
  return all;
}

// The same for a `mine` of the same size on every rank: one collective instead of two.
template <class T>
std::vector<T> all_gather_equal(const std::vector<T>& mine, int ranks) {
  static_assert(std::is_trivially_copyable_v<T>);
  if (ranks == 1) return mine;
  std::vector<T> all(mine.size() * static_cast<std::size_t>(ranks));
#ifdef TPD_HAVE_MPI
  MPI_Allgather(mine.data(), element_count(mine.size()), element_type<T>(), all.data(), element_count(mine.size()),
                element_type<T>(), MPI_COMM_WORLD);
#endif
  return all;
}

// Rank 0's `v` (its size and its values) on every rank, in place.
template <class T>
void broadcast_from_zero([[maybe_unused]] std::vector<T>& v, int ranks) {
  static_assert(std::is_trivially_copyable_v<T>);
  if (ranks == 1) return;
#ifdef TPD_HAVE_MPI
  unsigned long long size = v.size();
  MPI_Bcast(&size, 1, MPI_UNSIGNED_LONG_LONG, 0, MPI_COMM_WORLD);
  v.resize(static_cast<std::size_t>(size));
  MPI_Bcast(v.data(), element_count(v.size()), element_type<T>(), 0, MPI_COMM_WORLD);
#endif
}

// Every rank waits here for the others (what timings are taken between).
inline void barrier(int ranks) {
  if (ranks == 1) return;
#ifdef TPD_HAVE_MPI
  MPI_Barrier(MPI_COMM_WORLD);
#endif
}

// Element-wise maximum over the ranks, in place.
inline void max_over_ranks_in_place([[maybe_unused]] std::span<double> v, int ranks) {
  if (ranks == 1) return;
#ifdef TPD_HAVE_MPI
  MPI_Allreduce(MPI_IN_PLACE, v.data(), element_count(v.size()), MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
#endif
}

// Element-wise sum over the ranks, in place, added up in rank order (MPI_Allreduce's order is the library's):
// the same bits on every rank, and for one rank the value itself.
inline void sum_over_ranks_in_place(std::span<double> v, int ranks) {
  if (ranks == 1) return;
  const std::vector<double> all = all_gather_equal(std::vector<double>(v.begin(), v.end()), ranks);  // rank q's at q n
  for (std::size_t k = 0; k < v.size(); ++k) {
    double sum = 0.0;
    for (std::size_t q = 0; q < static_cast<std::size_t>(ranks); ++q) sum += all[q * v.size() + k];
    v[k] = sum;
  }
}

}  // namespace tpd::numerics
