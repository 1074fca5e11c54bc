// What a user writes to couple phases (core/multiphase_problem.h): a linkage between the end
// of one phase and the start of another, and an event at one end of a phase, each a class
// whose function is a template on the scalar type T, like a model's (core/model.h), so that
// its derivatives come from the same automatic differentiation.
//
// Linkage from phase a (ending at t_a with state x_a) to phase b (starting at t_b with x_b):
//   c_L <= c(t_a, x_a, t_b, x_b, s, dv) <= c_U,
// s the static parameters it reads, dv the components of the jumps of the linkage
// (core/multiphase_problem.h, Jump), e.g. a stage's dry mass dropped,
//   c = [t_b - t_a; r_b - r_a; v_b - v_a; m_b - (m_a - m_dry)] = 0.
//   static constexpr LinkageDimensions kDimensions;
//   template <typename T> void Linkage(const T& t_a, std::span<const T> x_a, const T& t_b,
//       std::span<const T> x_b, std::span<const T> s, std::span<const T> dv,
//       std::span<T> c) const;
// Event at one end (time t, state x) of a phase:
//   c_L <= c(t, x, s) <= c_U,   e.g. equal orbital energies of two satellites after a jump.
//   static constexpr EventDimensions kDimensions;
//   template <typename T> void Event(const T& t, std::span<const T> x, std::span<const T> s,
//       std::span<T> c) const;
// The same rules for T as in a model: math calls unqualified after `using std::sqrt;`,
// Constant<T>(c) for a constant, branch on doubles only.  CheckLinkage and CheckEvent turn a
// function that is missing, misspelt, not const or with other arguments into a compiler error
// naming it and its expected signature (as core/model_checks.h does for a model's).
#pragma once

#include <concepts>
#include <memory>
#include <span>

#include "ocplab/core/dual_numbers.h"
#include "ocplab/core/endpoint_function.h"

namespace ocplab {

/// Sizes of a linkage's arguments and outputs.
struct LinkageDimensions {
  int states_before = 0;  ///< nx of the phase that ends (a).
  int states_after = 0;   ///< nx of the phase that starts (b).
  int statics = 0;        ///< Static parameters read (s).
  int jumps = 0;          ///< Jump components read (dv), over all jumps of the linkage.
  int constraints = 0;    ///< Outputs c.
};

/// Sizes of an event's arguments and outputs.
struct EventDimensions {
  int states = 0;       ///< nx of the phase.
  int statics = 0;      ///< Static parameters read (s).
  int constraints = 0;  ///< Outputs c.
};

/// A class meant as a linkage: it declares `static constexpr LinkageDimensions kDimensions`.
/// Its function is checked where it is used (CheckLinkage), so that a Linkage with the wrong
/// signature or constness is an error that names it, not an unsatisfied constraint.
template <typename L>
concept LinkageModel = requires {
  { L::kDimensions } -> std::convertible_to<LinkageDimensions>;
};

/// A class meant as an event: it declares `static constexpr EventDimensions kDimensions`; its
/// function is checked where it is used (CheckEvent).
template <typename E>
concept EventModel = requires {
  { E::kDimensions } -> std::convertible_to<EventDimensions>;
};

namespace linkage_checks {

/// The expected signatures: callable on a const linkage or event with arguments of type T.
template <typename L, typename T>
concept LinkageFor = requires(const L& linkage, const T& t, std::span<const T> in,
                              std::span<T> out) { linkage.Linkage(t, in, t, in, in, in, out); };
template <typename E, typename T>
concept EventFor = requires(const E& event, const T& t, std::span<const T> in,
                            std::span<T> out) { event.Event(t, in, in, out); };

}  // namespace linkage_checks

/// Static assertions on linkage L, for the scalar types its endpoint function evaluates it
/// with (double, Dual<n>, Dual2<n>, n the size of w); `true` when they all hold.
template <LinkageModel L>
consteval bool CheckLinkage() {
  using linkage_checks::LinkageFor;
  constexpr LinkageDimensions d = L::kDimensions;
  static_assert(d.states_before >= 1 && d.states_after >= 1 && d.statics >= 0 &&
                    d.jumps >= 0 && d.constraints >= 1,
                "ocplab linkage: kDimensions needs states on both sides and constraints >= 1");
  constexpr int kInputs = 2 + d.states_before + d.states_after + d.statics + d.jumps;
  static_assert(LinkageFor<L, double> && LinkageFor<L, Dual<kInputs>> &&
                    LinkageFor<L, Dual2<kInputs>>,
                "ocplab linkage: Linkage must be `template <typename T> void Linkage(const T& t_a, "
                "std::span<const T> x_a, const T& t_b, std::span<const T> x_b, "
                "std::span<const T> s, std::span<const T> dv, std::span<T> c) const` (missing, "
                "misspelt, not const, not a template on T or with other arguments?)");
  return true;
}

/// Static assertions on event E, as CheckLinkage's; `true` when they all hold.
template <EventModel E>
consteval bool CheckEvent() {
  using linkage_checks::EventFor;
  constexpr EventDimensions d = E::kDimensions;
  static_assert(d.states >= 1 && d.statics >= 0 && d.constraints >= 1,
                "ocplab event: kDimensions needs states >= 1 and constraints >= 1");
  constexpr int kInputs = 1 + d.states + d.statics;
  static_assert(EventFor<E, double> && EventFor<E, Dual<kInputs>> && EventFor<E, Dual2<kInputs>>,
                "ocplab event: Event must be `template <typename T> void Event(const T& t, "
                "std::span<const T> x, std::span<const T> s, std::span<T> c) const` (missing, "
                "misspelt, not const, not a template on T or with other arguments?)");
  return true;
}

/// The linkage as an endpoint function of w = [t_a, x_a, t_b, x_b, s, dv].
template <LinkageModel L>
std::shared_ptr<const EndpointFunction> MakeLinkageFunction(L linkage) {
  static_assert(CheckLinkage<L>());
  static constexpr LinkageDimensions d = L::kDimensions;
  constexpr int kInputs = 2 + d.states_before + d.states_after + d.statics + d.jumps;
  const auto function = [linkage](const auto* w, auto* c) {
    using T = std::remove_cvref_t<decltype(*w)>;
    const T* x_b = w + 2 + d.states_before;
    linkage.Linkage(w[0], std::span<const T>(w + 1, d.states_before), w[1 + d.states_before],
                    std::span<const T>(x_b, d.states_after),
                    std::span<const T>(x_b + d.states_after, d.statics),
                    std::span<const T>(x_b + d.states_after + d.statics, d.jumps),
                    std::span<T>(c, d.constraints));
  };
  return std::make_shared<AutoDiffEndpointFunction<kInputs, d.constraints, decltype(function)>>(
      function);
}

/// The event as an endpoint function of w = [t, x, s].
template <EventModel E>
std::shared_ptr<const EndpointFunction> MakeEventFunction(E event) {
  static_assert(CheckEvent<E>());
  static constexpr EventDimensions d = E::kDimensions;
  constexpr int kInputs = 1 + d.states + d.statics;
  const auto function = [event](const auto* w, auto* c) {
    using T = std::remove_cvref_t<decltype(*w)>;
    event.Event(w[0], std::span<const T>(w + 1, d.states),
                std::span<const T>(w + 1 + d.states, d.statics), std::span<T>(c, d.constraints));
  };
  return std::make_shared<AutoDiffEndpointFunction<kInputs, d.constraints, decltype(function)>>(
      function);
}

}  // namespace ocplab
