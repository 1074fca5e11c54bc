// MUMPS (the linear solver inside Ipopt, and the KKT factorisation timer) keeps global state
// and is not thread-safe: every use of it in one process holds the lock LockMumps() returns.
//
// The lock also makes MUMPS' orderings repeat.  Debian's sequential MUMPS 5.5 orders with
// SCOTCH 7 when asked for SCOTCH (mumps_pivot_order 3), for METIS (5: METIS is not linked
// in, and MUMPS falls back to SCOTCH), and when Ipopt's automatic choice (7) meets a large
// matrix (the four-phase launch at 100 Hermite-Simpson intervals per phase, 14,464 rows).
// SCOTCH's nested dissection is randomised, and two things made its permutation of the same
// matrix change: its threads (one per core, their timing decides), from run to run, and its
// random generator, which goes on from one ordering to the next within a process.  The
// factor's size varied (666,573 to 675,524 doubles on the launch) and with it the rounding of
// every Ipopt step: 74 to 1429 iterations for the same command.  The first LockMumps() sets
// SCOTCH_PTHREAD_NUMBER=1 unless the environment sets it, and every LockMumps() calls
// SCOTCH_randomReset of the SCOTCH MUMPS loaded (looked up at run time; nothing without
// one), so each ordering is the same in every run and in every process.
#pragma once

#include <mutex>

namespace ocplab::solvers {

/// Locks the one mutex serialising every MUMPS call of the process, and makes the next
/// SCOTCH ordering repeat (the header comment): the first call sets SCOTCH_PTHREAD_NUMBER=1
/// in the environment when it is unset, every call resets SCOTCH's random generator.
[[nodiscard]] std::unique_lock<std::mutex> LockMumps();

}  // namespace ocplab::solvers
