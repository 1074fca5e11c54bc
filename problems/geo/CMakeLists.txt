# ocplab::geo: GEO station keeping by mean elements (Kim et al. 2006), depends on core and
# astro.
ocplab_library(geo
  SOURCES cowell_propagation.cc geo_elements.cc geo_mean_model.cc impulse.cc mft_target_nlp.cc ns_targeting_multiphase.cc
          station_keeping_planner.cc
  PUBLIC ocplab::core ocplab::astro)
ocplab_install_headers()
