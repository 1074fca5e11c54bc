# ocplab::bench: the benchmark matrix (problems x transcriptions x solvers x meshes) and the
# row form of the paper reproductions; the scripts beside it rerun the recorded benchmarks.
ocplab_library(bench
  SOURCES bench_matrix.cc gnuplot.cc paper_reproduction.cc sweep.cc sweep_journal.cc
          case_pool.cc
  PUBLIC ocplab::solve)
ocplab_install_headers()
