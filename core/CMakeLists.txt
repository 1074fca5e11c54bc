# ocplab::core: problem and NLP interfaces, automatic differentiation, parameters,
# trajectories, verification, the problem registry.  ceres/jet.h is used header-only: core
# takes Ceres' include directories, not its library.
ocplab_library(core
  SOURCES derivative_pattern.cc error.cc finite_difference.cc lagrange_interpolation.cc nlp.cc parameters.cc
          phase_setup.cc problem.cc problem_registry.cc sparse_assembly.cc trajectory.cc
          verification.cc
  PUBLIC Eigen3::Eigen Boost::boost)
target_include_directories(ocplab_core SYSTEM PUBLIC
  $<TARGET_PROPERTY:Ceres::ceres,INTERFACE_INCLUDE_DIRECTORIES>)
ocplab_install_headers()
