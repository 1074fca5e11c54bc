# ocplab::papers: the four reproduced papers, their problems registered like any others
# (paper_problems.h) and their reproductions (paper_registry.h).
ocplab_library(papers
  SOURCES paper_problems.cc paper_registry.cc leo_reproduction.cc formation_reproduction.cc
          geo_reproduction.cc thruster_attitude_reproduction.cc
  PUBLIC ocplab::bench ocplab::leo ocplab::formation ocplab::geo ocplab::attitude)
ocplab_install_headers()
