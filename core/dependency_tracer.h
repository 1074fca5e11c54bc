// Structural sparsity by dependency tracing: a scalar type that carries, beside its value, the
// set of inputs it depends on and the set of input pairs its second derivatives can couple,
// propagated through the same templated model code as the dual numbers (core/model.h).
//
// For v = phi(a, b) the chain rule gives (Griewank and Walther, "Evaluating Derivatives",
// 2nd ed., SIAM 2008, sec. 7.1 for the first-order sets, sec. 7.2 for the second-order ones)
//   grad v = phi_a grad a + phi_b grad b,
//   hess v = phi_a hess a + phi_b hess b + phi_aa (grad a)(grad a)^T
//            + phi_ab [(grad a)(grad b)^T + (grad b)(grad a)^T] + phi_bb (grad b)(grad b)^T,
// so with D(.) the dependency set and S(.) the set of index pairs (j, k) of the Hessian:
//   D(v) = D(a) u D(b),
//   S(v) = S(a) u S(b) u [phi_aa != 0] D(a) x D(a)
//          u [phi_ab != 0] (D(a) x D(b) u D(b) x D(a)) u [phi_bb != 0] D(b) x D(b).
// Linear operations (a + b, a - b, c a, a / c) add no pair; a b adds D(a) x D(b) both ways;
// a / b adds those and D(b) x D(b); a nonlinear function of one argument adds D(a) x D(a), of
// two (pow, atan2, hypot) (D(a) u D(b)) x (D(a) u D(b)); the piecewise-linear abs, fmax, fmin
// and copysign add none (their second derivative vanishes wherever it exists); floor and ceil
// have a zero derivative (D = S = {}).  The sets contain every entry that can be non-zero for
// some value of the inputs (no cancellation is detected), which is the structural pattern.
//
// The value is carried along so that a comparison or ValueOf takes the branch it takes at the
// traced point: a pattern is valid where the model's branches on values do not change its
// structure (core/model.h asks models to branch only on parameters; the exponential atmosphere's
// band choice changes coefficients, not structure).
#pragma once

#include <array>
#include <bitset>
#include <cmath>

namespace ocplab::sparsity {

/// A traced scalar over N inputs: value, dependency set D and Hessian pair set S.
template <int N>
struct Tracer {
  using Set = std::bitset<N>;

  double value = 0.0;
  Set depends;                  ///< j in D: the value may depend on input j.
  std::array<Set, N> couples;   ///< k in couples[j]: d2 value / dz_j dz_k may be non-zero.

  Tracer() = default;
  explicit Tracer(double constant) : value(constant) {}

  /// Input `index` at `input_value`.
  static Tracer Input(double input_value, int index) {
    Tracer t(input_value);
    t.depends.set(index);
    return t;
  }

  Tracer& operator+=(const Tracer& b) { return *this = *this + b; }
  Tracer& operator-=(const Tracer& b) { return *this = *this - b; }
  Tracer& operator*=(const Tracer& b) { return *this = *this * b; }
  Tracer& operator/=(const Tracer& b) { return *this = *this / b; }
  Tracer& operator+=(double b) { value += b; return *this; }
  Tracer& operator-=(double b) { value -= b; return *this; }
  Tracer& operator*=(double b) { value *= b; return *this; }
  Tracer& operator/=(double b) { value /= b; return *this; }

  // ---- Building blocks of the rules in the header comment ----

  /// Adds D(a) x D(b) and D(b) x D(a) to S.
  void Couple(const Set& a, const Set& b) {
    for (int j = 0; j < N; ++j) {
      if (a[j]) couples[j] |= b;
      if (b[j]) couples[j] |= a;
    }
  }
  /// A linear combination of a and b with value `v`: D and S united.
  static Tracer Linear(double v, const Tracer& a, const Tracer& b) {
    Tracer t(v);
    t.depends = a.depends | b.depends;
    for (int j = 0; j < N; ++j) t.couples[j] = a.couples[j] | b.couples[j];
    return t;
  }
  /// A function of a alone with value `v`; `curved`: its second derivative is not zero.
  static Tracer Unary(double v, const Tracer& a, bool curved) {
    Tracer t(v);
    t.depends = a.depends;
    t.couples = a.couples;
    if (curved) t.Couple(a.depends, a.depends);
    return t;
  }
  /// A function of a and b with value `v` and a full second derivative.
  static Tracer Binary(double v, const Tracer& a, const Tracer& b) {
    Tracer t = Linear(v, a, b);
    t.Couple(t.depends, t.depends);
    return t;
  }

  // ---- Arithmetic ----

  friend Tracer operator+(const Tracer& a) { return a; }
  friend Tracer operator-(const Tracer& a) { return Unary(-a.value, a, false); }
  friend Tracer operator+(const Tracer& a, const Tracer& b) {
    return Linear(a.value + b.value, a, b);
  }
  friend Tracer operator-(const Tracer& a, const Tracer& b) {
    return Linear(a.value - b.value, a, b);
  }
  friend Tracer operator*(const Tracer& a, const Tracer& b) {
    Tracer t = Linear(a.value * b.value, a, b);
    t.Couple(a.depends, b.depends);
    return t;
  }
  friend Tracer operator/(const Tracer& a, const Tracer& b) {
    Tracer t = Linear(a.value / b.value, a, b);
    t.Couple(a.depends, b.depends);
    t.Couple(b.depends, b.depends);
    return t;
  }
  friend Tracer operator+(const Tracer& a, double s) { return Unary(a.value + s, a, false); }
  friend Tracer operator+(double s, const Tracer& a) { return Unary(s + a.value, a, false); }
  friend Tracer operator-(const Tracer& a, double s) { return Unary(a.value - s, a, false); }
  friend Tracer operator-(double s, const Tracer& a) { return Unary(s - a.value, a, false); }
  friend Tracer operator*(const Tracer& a, double s) { return Unary(a.value * s, a, false); }
  friend Tracer operator*(double s, const Tracer& a) { return Unary(s * a.value, a, false); }
  friend Tracer operator/(const Tracer& a, double s) { return Unary(a.value / s, a, false); }
  friend Tracer operator/(double s, const Tracer& a) { return Unary(s / a.value, a, true); }

  // ---- Comparisons, on the value ----

#define OCPLAB_TRACER_COMPARISON(op)                                                   \
  friend bool operator op(const Tracer& a, const Tracer& b) { return a.value op b.value; } \
  friend bool operator op(const Tracer& a, double s) { return a.value op s; }           \
  friend bool operator op(double s, const Tracer& a) { return s op a.value; }
  OCPLAB_TRACER_COMPARISON(<)
  OCPLAB_TRACER_COMPARISON(>)
  OCPLAB_TRACER_COMPARISON(<=)
  OCPLAB_TRACER_COMPARISON(>=)
  OCPLAB_TRACER_COMPARISON(==)
  OCPLAB_TRACER_COMPARISON(!=)
#undef OCPLAB_TRACER_COMPARISON
};

// ---- Functions, found by argument-dependent lookup as for ceres::Jet ----

#define OCPLAB_TRACER_CURVED(name)                                  \
  template <int N>                                                  \
  Tracer<N> name(const Tracer<N>& a) {                              \
    return Tracer<N>::Unary(std::name(a.value), a, true);           \
  }
OCPLAB_TRACER_CURVED(sqrt)
OCPLAB_TRACER_CURVED(cbrt)
OCPLAB_TRACER_CURVED(exp)
OCPLAB_TRACER_CURVED(exp2)
OCPLAB_TRACER_CURVED(expm1)
OCPLAB_TRACER_CURVED(log)
OCPLAB_TRACER_CURVED(log2)
OCPLAB_TRACER_CURVED(log10)
OCPLAB_TRACER_CURVED(log1p)
OCPLAB_TRACER_CURVED(sin)
OCPLAB_TRACER_CURVED(cos)
OCPLAB_TRACER_CURVED(tan)
OCPLAB_TRACER_CURVED(asin)
OCPLAB_TRACER_CURVED(acos)
OCPLAB_TRACER_CURVED(atan)
OCPLAB_TRACER_CURVED(sinh)
OCPLAB_TRACER_CURVED(cosh)
OCPLAB_TRACER_CURVED(tanh)
OCPLAB_TRACER_CURVED(erf)
OCPLAB_TRACER_CURVED(erfc)
#undef OCPLAB_TRACER_CURVED

/// x^2 (ceres::norm of a real Jet).
template <int N>
Tracer<N> norm(const Tracer<N>& a) {
  return Tracer<N>::Unary(a.value * a.value, a, true);
}

template <int N>
Tracer<N> abs(const Tracer<N>& a) {
  return Tracer<N>::Unary(std::abs(a.value), a, false);
}
template <int N>
Tracer<N> fabs(const Tracer<N>& a) {
  return abs(a);
}
template <int N>
Tracer<N> floor(const Tracer<N>& a) {
  return Tracer<N>(std::floor(a.value));
}
template <int N>
Tracer<N> ceil(const Tracer<N>& a) {
  return Tracer<N>(std::ceil(a.value));
}

/// Two-argument functions: Tracer with Tracer, and with a double on either side.
#define OCPLAB_TRACER_BINARY(name, combine)                                        \
  template <int N>                                                                 \
  Tracer<N> name(const Tracer<N>& a, const Tracer<N>& b) {                         \
    return Tracer<N>::combine(std::name(a.value, b.value), a, b);                  \
  }                                                                                \
  template <int N>                                                                 \
  Tracer<N> name(const Tracer<N>& a, double s) {                                   \
    return name(a, Tracer<N>(s));                                                  \
  }                                                                                \
  template <int N>                                                                 \
  Tracer<N> name(double s, const Tracer<N>& b) {                                   \
    return name(Tracer<N>(s), b);                                                  \
  }
OCPLAB_TRACER_BINARY(pow, Binary)
OCPLAB_TRACER_BINARY(atan2, Binary)
OCPLAB_TRACER_BINARY(hypot, Binary)
OCPLAB_TRACER_BINARY(fmax, Linear)
OCPLAB_TRACER_BINARY(fmin, Linear)
OCPLAB_TRACER_BINARY(copysign, Linear)
#undef OCPLAB_TRACER_BINARY

template <int N>
bool isfinite(const Tracer<N>& a) {
  return std::isfinite(a.value);
}
template <int N>
bool isnan(const Tracer<N>& a) {
  return std::isnan(a.value);
}
template <int N>
bool isinf(const Tracer<N>& a) {
  return std::isinf(a.value);
}

/// The traced value (the counterpart of ocplab::ValueOf for dual numbers).
template <int N>
double ValueOf(const Tracer<N>& a) {
  return a.value;
}

}  // namespace ocplab::sparsity
