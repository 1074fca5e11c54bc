// MUMPS (the linear solver inside Ipopt, and the KKT factorisation timer) keeps global state
// and is not thread-safe: every use of it in one process holds this mutex.
#pragma once

#include <mutex>

namespace ocplab::solvers {

/// The one mutex serialising every MUMPS call of the process.
std::mutex& MumpsMutex();

}  // namespace ocplab::solvers
