// The MPI ranks of a program started by `mpirun -n N` (Open MPI; optional at build time):
// the same program runs once per rank, each rank solves its share of the cases (the k-th
// case still to run goes to rank k mod N) and journals it in its own shard, and rank 0
// merges the shards once every rank has finished.  A program not started by mpirun (no
// OMPI_COMM_WORLD_SIZE or PMI_SIZE in its environment) never initialises MPI.
#pragma once

namespace ocplab::runs {

/// Whether this build has MPI (CMake found it).
bool MpiBuilt();

/// The number of ranks mpirun started (OMPI_COMM_WORLD_SIZE or PMI_SIZE), 1 outside mpirun;
/// read from the environment, without initialising MPI.
int LaunchedWorldSize();

struct MpiWorld {
  int rank = 0;
  int size = 1;
};

/// The world of this process: under mpirun with MPI built, MPI initialised (once; finalised
/// at exit) and this rank of the world; otherwise rank 0 of 1.
MpiWorld JoinMpiWorld();

/// True on every rank when `ok` is true on every rank (a no-op outside MPI).
bool AllRanksOk(const MpiWorld& world, bool ok);

/// Waits for every rank (a no-op outside MPI).
void Barrier(const MpiWorld& world);

}  // namespace ocplab::runs
