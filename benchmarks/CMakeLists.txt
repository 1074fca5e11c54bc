# ocplab::bench: the benchmark matrix (problems x transcriptions x solvers x meshes) and the
# row form of the paper reproductions; the scripts beside it rerun the recorded benchmarks.
ocplab_library(bench
  SOURCES bench_matrix.cc gnuplot.cc paper_reproduction.cc sweep.cc sweep_journal.cc
          case_pool.cc mpi_world.cc
  PUBLIC ocplab::solve)
# MPI is optional: without it `sweep` runs on worker processes only (its --help says which).
find_package(MPI COMPONENTS CXX QUIET)
if(MPI_CXX_FOUND)
  target_link_libraries(ocplab_bench PRIVATE MPI::MPI_CXX)
  target_compile_definitions(ocplab_bench PRIVATE OCPLAB_WITH_MPI)
  message(STATUS "ocplab: MPI found (${MPI_CXX_LIBRARY_VERSION_STRING}): sweep runs under mpirun")
else()
  message(STATUS "ocplab: MPI not found: sweep runs on local worker processes only")
endif()
ocplab_install_headers()
