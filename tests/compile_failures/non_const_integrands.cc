// Must not compile: an integrand whose Integrands is not const, wrapped by WithIntegrals.
#include "ocplab/core/integral_constraints.h"
#include "tests/compile_failures/integrator.h"

namespace {

struct NonConstIntegrands {
  static constexpr int kIntegrals = 1;
  template <typename T>
  void Integrands(const T&, std::span<const T> x, std::span<const T>, std::span<const T>,
                  std::span<T> h) {
    h[0] = x[0];
  }
};

}  // namespace

template class ocplab::WithIntegrals<ocplab::test::Integrator, NonConstIntegrands>;
