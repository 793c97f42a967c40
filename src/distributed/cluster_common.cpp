// What the cluster does alike with and without MPI.
#include <cstdlib>

#include "distributed/cluster.hpp"

namespace wearplace::distributed {

bool started_by_mpirun() {
  // Open MPI's launcher sets these in every rank's environment (PMIx for 4.x, the older name too)
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK"})
    if (std::getenv(name) != nullptr) return true;
  return false;
}

}  // namespace wearplace::distributed
