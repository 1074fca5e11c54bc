# ocplab::transcriptions: problem + mesh -> sparse NLP, NLP solution -> trajectory.
ocplab_library(transcriptions
  SOURCES collocation_program.cc collocation_scheme.cc collocation_transcription.cc
          hermite_simpson.cc legendre_gauss_lobatto.cc legendre_gauss_radau.cc
          legendre_points.cc mesh.cc multiphase_program.cc multiple_shooting.cc nlp_size.cc
          phase_program.cc registry.cc transcription.cc trapezoidal.cc variable_layout.cc
  PUBLIC ocplab::core)
ocplab_install_headers(
  INTERNAL collocation_program.h pseudospectral_shape.h)
