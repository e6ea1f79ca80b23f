// `mpirun -n K bedload campaign FILE`: the cases spread over K ranks. Rank 0
// is the coordinator: it hands out the pending cases one at a time to any
// rank that has a free slot (itself included), logs where each started and
// how it ended, and, once every rank has stopped, analyses the pairs and
// writes the table. Messages are small point-to-point ones (a request, a
// case index, an outcome text); the case folders must be on a file system
// every rank sees. Built only when CMake finds MPI (BEDLOAD_HAVE_MPI).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "case_pool.hpp"

namespace bedload::app {

// True when this process was started by an MPI launcher with more than one rank.
bool launchedWithManyRanks();

// MPI_Init for the life of the object (when launched by an MPI launcher); in
// a build without MPI the constructor throws, saying so.
class MpiSession {
 public:
  MpiSession();
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }

 private:
  int rank_ = 0, size_ = 1;
};

#ifdef BEDLOAD_HAVE_MPI
// The coordinator (rank 0) or a worker (other ranks). `started` and `finished`
// are called on rank 0 with the case, the rank and (for finished) the outcome.
using RankReport = std::function<void(std::size_t index, int rank, const std::string& outcome)>;
std::unique_ptr<CaseSource> mpiCaseSource(const MpiSession& session, std::vector<std::size_t> pending,
                                          RankReport started, RankReport finished);
#endif

}  // namespace bedload::app
