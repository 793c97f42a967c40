#pragma once
// The processes of one run started by Open MPI's mpirun (docs/scale-out.md): rank 0 hands out the
// search's chunks a few at a time to whichever rank asks (a rank on the slow part of the grid simply
// asks less often), evaluates chunks itself, takes every rank's results and alone writes the output.
// Without mpirun, one process as before. mpi.h is included by mpi_cluster.cpp alone.

#include <atomic>
#include <functional>
#include <memory>

#include "search/search.hpp"

namespace wearplace::distributed {

// whether mpirun started this process (its environment says so)
bool started_by_mpirun();
// whether this build has MPI
bool built_with_mpi();

class Cluster {
 public:
  // Initialises MPI when mpirun started this process (Error when this build has no MPI); else one
  // process of rank 0.
  Cluster();
  ~Cluster();  // MPI_Finalize
  Cluster(const Cluster&) = delete;
  Cluster& operator=(const Cluster&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  bool distributed() const { return size_ > 1; }

  // Ends every rank at once with `code` (a failing rank must not leave the others waiting on it).
  [[noreturn]] void abort(int code) const;

  // The ranks' ChunkExchange. Rank 0's takes every rank's results into `results` (its progress counts
  // them all), and its finish() waits for the other ranks' last ones; the others' ask rank 0 for chunks
  // and send it their results (`results` unused), their finish() the last ones. `stop`: set to stop.
  std::unique_ptr<ChunkExchange> exchange(CandidateResults* results, std::function<void(long done, long total)> progress,
                                            const std::atomic<bool>* stop) const;

 private:
  int rank_ = 0, size_ = 1;
  bool initialised_ = false;
};

}  // namespace wearplace::distributed
