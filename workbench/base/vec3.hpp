// Small vector algebra on Vec3 (mesh.hpp), shared by the mesh measures and the realizations, and
// the cross product on raw triples the lattice's boundary faces and contact use.
#pragma once

#include "workbench/geometry/mesh.hpp"

#include <cmath>

namespace sb {

inline Vec3 sub(const Vec3& a, const Vec3& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
/// w = u x v on raw triples (the lattice's positions and displacements are flat arrays).
inline void cross3(const double* u, const double* v, double* w) {
  w[0] = u[1] * v[2] - u[2] * v[1];
  w[1] = u[2] * v[0] - u[0] * v[2];
  w[2] = u[0] * v[1] - u[1] * v[0];
}
inline Vec3 cross(const Vec3& a, const Vec3& b) {
  Vec3 w;
  cross3(a.data(), b.data(), w.data());
  return w;
}
inline double dot(const Vec3& a, const Vec3& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
inline double norm(const Vec3& a) {
  return std::sqrt(dot(a, a));
}

} // namespace sb
