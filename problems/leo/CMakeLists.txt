# ocplab::leo: the LEO altitude-maintenance problems (Park et al. 2008); header-only models
# plus their compile-time checks. Problems depend on core (and the astro library) only.
ocplab_library(leo
  SOURCES leo_altitude.cc
  PUBLIC ocplab::core ocplab::astro)
ocplab_install_headers()
