# ocplab::runs: many solves at once: the parameter sweep, the worker processes that run
# independent cases (Ipopt is not thread-safe: a process is the unit of parallelism), the MPI
# world whose ranks share them, and the journal that lets a killed run resume.
ocplab_library(runs
  SOURCES sweep.cc sweep_journal.cc case_pool.cc mpi_world.cc run_record.cc
  PUBLIC ocplab::solve)
# MPI is optional: without it `sweep` runs on worker processes only (its --help says which).
find_package(MPI COMPONENTS CXX QUIET)
if(MPI_CXX_FOUND)
  target_link_libraries(ocplab_runs PRIVATE MPI::MPI_CXX)
  target_compile_definitions(ocplab_runs PRIVATE OCPLAB_WITH_MPI)
  message(STATUS "ocplab: MPI found (${MPI_CXX_LIBRARY_VERSION_STRING}): sweep runs under mpirun")
else()
  message(STATUS "ocplab: MPI not found: sweep runs on local worker processes only")
endif()
ocplab_install_headers(
  INTERNAL sweep_journal.h)
