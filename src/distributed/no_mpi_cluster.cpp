// The cluster of a build without MPI: one process; started by mpirun, it says how to get MPI.
#include <cstdlib>

#include "core/error.hpp"
#include "distributed/cluster.hpp"

namespace wearplace::distributed {

bool built_with_mpi() { return false; }

Cluster::Cluster() {
  if (started_by_mpirun())
    throw InputError("this wearplace was built without MPI, and mpirun started it",
                     "install libopenmpi-dev (scripts/install-deps.sh does) and build again; or split the run with --shard i/N and merge");
}

Cluster::~Cluster() = default;

void Cluster::abort(int code) const { std::_Exit(code); }

std::unique_ptr<ChunkExchange> Cluster::exchange(CandidateResults*, std::function<void(long, long)>, const std::atomic<bool>*) const {
  throw Error(ExitCode::kUnexpected, "a cluster exchange asked for in a build without MPI");
}

}  // namespace wearplace::distributed
