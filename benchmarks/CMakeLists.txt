# ocplab::bench: the benchmark matrix (problems x transcriptions x solvers x meshes), its
# report and plots, and the row form of the paper reproductions; the scripts beside it rerun
# the recorded benchmarks.
ocplab_library(bench
  SOURCES bench_matrix.cc gnuplot.cc paper_reproduction.cc
  PUBLIC ocplab::runs)
ocplab_install_headers(
  INTERNAL gnuplot.h)
