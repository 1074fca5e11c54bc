// 3-vectors of a scalar type T and the reductions used by the models:
//
//   Dot(a, b) = a_x b_x + a_y b_y + a_z b_z,  SquaredNorm(a) = Dot(a, a),
//   Norm(a) = sqrt(SquaredNorm(a)),  Apply(M, a) = M a  (3x3 times 3-vector).
//
// Written out instead of Eigen's dot(), squaredNorm(), norm() and operator*, because those
// still do not compile for a nested ceres::Jet even with core/dual_numbers.h: Eigen 3.4's
// reductions (DenseBase::redux, used by sum() and by every matrix product) build Scalar(0)
// from an int, and a nested Jet has no constructor from an int or a double
// (core/dual_numbers.h lists that limit). Element-wise Eigen operations, cross() and
// Constant(T{}) are fine for every T.
#pragma once

#include <cmath>

#include <Eigen/Core>

namespace ocplab::problems::astro {

/// Column 3-vector of scalar type T (double or ceres::Jet, possibly nested).
template <typename T>
using Vector3 = Eigen::Matrix<T, 3, 1>;

/// 3x3 matrix of scalar type T.
template <typename T>
using Matrix3 = Eigen::Matrix<T, 3, 3>;

/// Dot product a . b.
template <typename T>
T Dot(const Vector3<T>& a, const Vector3<T>& b) {
  return a.x() * b.x() + a.y() * b.y() + a.z() * b.z();
}

/// Squared Euclidean norm |a|^2.
template <typename T>
T SquaredNorm(const Vector3<T>& a) {
  return Dot(a, a);
}

/// Euclidean norm |a|.
template <typename T>
T Norm(const Vector3<T>& a) {
  using std::sqrt;
  return sqrt(SquaredNorm(a));
}

/// Matrix-vector product M a.
template <typename T>
Vector3<T> Apply(const Matrix3<T>& m, const Vector3<T>& a) {
  return Vector3<T>(m(0, 0) * a.x() + m(0, 1) * a.y() + m(0, 2) * a.z(),
                    m(1, 0) * a.x() + m(1, 1) * a.y() + m(1, 2) * a.z(),
                    m(2, 0) * a.x() + m(2, 1) * a.y() + m(2, 2) * a.z());
}

}  // namespace ocplab::problems::astro
