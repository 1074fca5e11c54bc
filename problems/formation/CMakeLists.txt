# ocplab::formation: fuel-balanced impulsive formation keeping by energy matching (Mok, Choi,
# Cho, Bang 2010, KSAS): the impulse problem, its analytic solution and NLP, the two
# scenarios. Problems depend on core (and the astro library) only.
ocplab_library(formation
  SOURCES impulse_multiphase.cc impulse_problem.cc impulse_quartic.cc impulse_nlp.cc scenario_one.cc
          scenario_two.cc
  PUBLIC ocplab::core ocplab::astro)
ocplab_install_headers()
