# ocplab::attitude: attitude hold by asymmetric-thruster off-modulation during a delta-V
# burn (Oh 1999): dynamics, thruster geometry, allocation, pulse modulation, closed loop.
# Problems depend on core only; the LP / QP allocations take their solver as a callback.
ocplab_library(attitude
  SOURCES attitude_kinematics.cc thruster_geometry.cc allocation.cc allocation_nlp.cc
          pulse_modulation.cc closed_loop.cc
  PUBLIC ocplab::core)
ocplab_install_headers()
