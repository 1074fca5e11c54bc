# ocplab::papers: the four reproduced papers, their problems registered like any others
# (paper_problems.h) and their reproductions (paper_registry.h).
ocplab_library(papers
  SOURCES paper_problems.cc paper_registry.cc leo_reproduction.cc leo_case_json.cc leo_case_pool.cc
          formation_reproduction.cc
          geo_reproduction.cc thruster_attitude_reproduction.cc
  PUBLIC ocplab::bench ocplab::leo ocplab::formation ocplab::geo ocplab::attitude)
ocplab_install_headers()

# The LEO cycle's Ipopt iteration against one KKT factorisation (benchmarks/leo_kkt.sh).
add_executable(leo_kkt_benchmark leo_kkt_benchmark.cc)
target_link_libraries(leo_kkt_benchmark PRIVATE ocplab::papers)
ocplab_compile_options(leo_kkt_benchmark)
