// Forward-mode dual numbers used for automatic differentiation: ceres::Jet<double, N> for
// first derivatives and the nested Jet<Jet<double, N>, N> for second derivatives (forward
// over forward).  Ceres defines the arithmetic of a Jet<T, N> with scalars of type T only;
// for the nested Jet, T is itself a Jet, so `0.5 * x` or `x < 1.0` would not compile in a
// user's model.  The overloads below add the plain-double forms (found by argument-dependent
// lookup, hence in namespace ceres): arithmetic, compound assignment, comparisons (on the
// value part only), pow, and atan2, hypot, fmax, fmin with one double argument; and the same
// arithmetic and comparisons with integers (`2 * x`, `x > 0`) for both kinds of Jet.  A Jet
// cannot be built from a double by conversion (its constructors are explicit and a nested Jet
// would need two): write Constant<T>(c), or T{} for zero.
#pragma once

#include <ceres/jet.h>

#include <concepts>

namespace ocplab {

template <int N>
using Dual = ceres::Jet<double, N>;
template <int N>
using Dual2 = ceres::Jet<ceres::Jet<double, N>, N>;

/// The constant c as a T (double, Dual<N> or Dual2<N>), with zero derivatives.
template <typename T>
T Constant(double c) {
  return T{} + c;
}

/// The plain value of a double or a (nested) dual number.
inline double ValueOf(double x) { return x; }
template <typename T, int N>
double ValueOf(const ceres::Jet<T, N>& x) {
  return ValueOf(x.a);
}

}  // namespace ocplab

namespace ceres {

#define OCPLAB_DUAL2_ARITHMETIC(op)                                                    \
  template <int N>                                                                     \
  inline Jet<Jet<double, N>, N> operator op(const Jet<Jet<double, N>, N>& f, double s) { \
    return f op Jet<double, N>(s);                                                     \
  }                                                                                    \
  template <int N>                                                                     \
  inline Jet<Jet<double, N>, N> operator op(double s, const Jet<Jet<double, N>, N>& f) { \
    return Jet<double, N>(s) op f;                                                     \
  }
OCPLAB_DUAL2_ARITHMETIC(+)
OCPLAB_DUAL2_ARITHMETIC(-)
OCPLAB_DUAL2_ARITHMETIC(*)
OCPLAB_DUAL2_ARITHMETIC(/)
#undef OCPLAB_DUAL2_ARITHMETIC

#define OCPLAB_DUAL2_COMPARISON(op)                                          \
  template <int N>                                                           \
  inline bool operator op(const Jet<Jet<double, N>, N>& f, double s) {       \
    return f.a.a op s;                                                       \
  }                                                                          \
  template <int N>                                                           \
  inline bool operator op(double s, const Jet<Jet<double, N>, N>& f) {       \
    return s op f.a.a;                                                       \
  }
OCPLAB_DUAL2_COMPARISON(<)
OCPLAB_DUAL2_COMPARISON(>)
OCPLAB_DUAL2_COMPARISON(<=)
OCPLAB_DUAL2_COMPARISON(>=)
#undef OCPLAB_DUAL2_COMPARISON

#define OCPLAB_DUAL2_COMPOUND(op)                                                    \
  template <int N>                                                                   \
  inline Jet<Jet<double, N>, N>& operator op(Jet<Jet<double, N>, N>& f, double s) {  \
    return f op Jet<double, N>(s);                                                   \
  }
OCPLAB_DUAL2_COMPOUND(+=)
OCPLAB_DUAL2_COMPOUND(-=)
OCPLAB_DUAL2_COMPOUND(*=)
OCPLAB_DUAL2_COMPOUND(/=)
#undef OCPLAB_DUAL2_COMPOUND

// Two-argument functions with one plain double, for Jet<double, N> and the nested Jet.
#define OCPLAB_DUAL_MIXED_FUNCTION(name)                                    \
  template <typename T, int N>                                              \
  inline Jet<T, N> name(const Jet<T, N>& f, double s) {                     \
    return name(f, Jet<T, N>(T(s)));                                        \
  }                                                                         \
  template <typename T, int N>                                              \
  inline Jet<T, N> name(double s, const Jet<T, N>& f) {                     \
    return name(Jet<T, N>(T(s)), f);                                        \
  }
OCPLAB_DUAL_MIXED_FUNCTION(atan2)
OCPLAB_DUAL_MIXED_FUNCTION(hypot)
OCPLAB_DUAL_MIXED_FUNCTION(fmax)
OCPLAB_DUAL_MIXED_FUNCTION(fmin)
#undef OCPLAB_DUAL_MIXED_FUNCTION

template <int N>
inline Jet<Jet<double, N>, N> pow(double base, const Jet<Jet<double, N>, N>& exponent) {
  return pow(Jet<double, N>(base), exponent);
}

// Integers with either kind of Jet: converted to double, then the forms above or Ceres' own.
#define OCPLAB_DUAL_INTEGER_ARITHMETIC(op)                                    \
  template <typename T, int N, std::integral I>                               \
  inline Jet<T, N> operator op(const Jet<T, N>& f, I s) {                     \
    return f op static_cast<double>(s);                                       \
  }                                                                           \
  template <typename T, int N, std::integral I>                               \
  inline Jet<T, N> operator op(I s, const Jet<T, N>& f) {                     \
    return static_cast<double>(s) op f;                                       \
  }
OCPLAB_DUAL_INTEGER_ARITHMETIC(+)
OCPLAB_DUAL_INTEGER_ARITHMETIC(-)
OCPLAB_DUAL_INTEGER_ARITHMETIC(*)
OCPLAB_DUAL_INTEGER_ARITHMETIC(/)
#undef OCPLAB_DUAL_INTEGER_ARITHMETIC

#define OCPLAB_DUAL_INTEGER_COMPARISON(op)                                    \
  template <typename T, int N, std::integral I>                               \
  inline bool operator op(const Jet<T, N>& f, I s) {                          \
    return f op static_cast<double>(s);                                       \
  }                                                                           \
  template <typename T, int N, std::integral I>                               \
  inline bool operator op(I s, const Jet<T, N>& f) {                          \
    return static_cast<double>(s) op f;                                       \
  }
OCPLAB_DUAL_INTEGER_COMPARISON(<)
OCPLAB_DUAL_INTEGER_COMPARISON(>)
OCPLAB_DUAL_INTEGER_COMPARISON(<=)
OCPLAB_DUAL_INTEGER_COMPARISON(>=)
#undef OCPLAB_DUAL_INTEGER_COMPARISON

}  // namespace ceres
