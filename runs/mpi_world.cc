#include "ocplab/runs/mpi_world.h"

#include <cstdlib>

#if defined(OCPLAB_WITH_MPI)
#include <mpi.h>
#endif

namespace ocplab::runs {

int LaunchedWorldSize() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"}) {
    if (const char* value = std::getenv(name)) return std::max(1, std::atoi(value));
  }
  return 1;
}

#if defined(OCPLAB_WITH_MPI)

bool MpiBuilt() { return true; }

MpiWorld JoinMpiWorld() {
  if (LaunchedWorldSize() <= 1) return {};
  int initialised = 0;
  MPI_Initialized(&initialised);
  if (!initialised) {
    MPI_Init(nullptr, nullptr);
    std::atexit([] {
      int finalised = 0;
      MPI_Finalized(&finalised);
      if (!finalised) MPI_Finalize();
    });
  }
  MpiWorld world;
  MPI_Comm_rank(MPI_COMM_WORLD, &world.rank);
  MPI_Comm_size(MPI_COMM_WORLD, &world.size);
  return world;
}

bool AllRanksOk(const MpiWorld& world, bool ok) {
  if (world.size <= 1) return ok;
  int mine = ok ? 1 : 0, all = 0;
  MPI_Allreduce(&mine, &all, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  return all == 1;
}

void Barrier(const MpiWorld& world) {
  if (world.size > 1) MPI_Barrier(MPI_COMM_WORLD);
}

#else

bool MpiBuilt() { return false; }

MpiWorld JoinMpiWorld() { return {}; }

bool AllRanksOk(const MpiWorld&, bool ok) { return ok; }

void Barrier(const MpiWorld&) {}

#endif

}  // namespace ocplab::runs
