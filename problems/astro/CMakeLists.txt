# ocplab::astro: the astrodynamics models shared by the satellite problems (depends on core).
ocplab_library(astro
  SOURCES astronomical_time.cc canonical_units.cc exponential_atmosphere.cc kennewell_atmosphere.cc
          orbital_elements.cc sun_moon_ephemeris.cc two_body_propagation.cc
  PUBLIC ocplab::core)
ocplab_install_headers()
