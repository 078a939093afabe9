// Measures of a Mesh: body volumes, surface areas and the plane of a surface (for gauges).
#include "workbench/base/vec3.hpp"
#include "workbench/geometry/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <utility>

namespace sb {
namespace {

// Volume of a trilinear hexahedron (gmsh/VTK node order) as the integral of det J over the unit
// cube. det J has degree <= 2 in each reference coordinate, so 2 Gauss points per direction are
// exact.
double hex_volume(const Vec3* x) {
  static const double corner[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                                      {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  const double g[2] = {0.5 - 0.5 / std::sqrt(3.0), 0.5 + 0.5 / std::sqrt(3.0)};
  double volume = 0;
  for (double xi : g)
    for (double eta : g)
      for (double zeta : g) {
        const double q[3] = {xi, eta, zeta};
        Vec3 jac[3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}}; // jac[r] = dx/dq_r
        for (int a = 0; a < 8; ++a) {
          double f[3], df[3]; // 1D shape factor and its derivative per reference direction
          for (int r = 0; r < 3; ++r) {
            f[r] = corner[a][r] > 0 ? q[r] : 1 - q[r];
            df[r] = corner[a][r] > 0 ? 1 : -1;
          }
          const double dn[3] = {df[0] * f[1] * f[2], f[0] * df[1] * f[2], f[0] * f[1] * df[2]};
          for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c)
              jac[r][c] += dn[r] * x[a][c];
        }
        volume += 0.125 * dot(jac[0], cross(jac[1], jac[2])); // Gauss weight (1/2)^3
      }
  return volume;
}

// Area vector of a face (triangle, or planar quad via its diagonals); its norm is the area.
Vec3 face_area_vector(const Mesh& mesh, size_t face) {
  const int n = mesh.nodes_per_face();
  const int* f = &mesh.faces[face * n];
  const Vec3& a = mesh.nodes[f[0]];
  if (n == 3) {
    Vec3 c = cross(sub(mesh.nodes[f[1]], a), sub(mesh.nodes[f[2]], a));
    return {0.5 * c[0], 0.5 * c[1], 0.5 * c[2]};
  }
  Vec3 c = cross(sub(mesh.nodes[f[2]], a), sub(mesh.nodes[f[3]], mesh.nodes[f[1]]));
  return {0.5 * c[0], 0.5 * c[1], 0.5 * c[2]};
}

// Eigenvector of the smallest eigenvalue of a symmetric 3x3 matrix (cyclic Jacobi rotations).
Vec3 smallest_eigenvector(double a[3][3]) {
  double v[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (int sweep = 0; sweep < 50; ++sweep) {
    const double off = a[0][1] * a[0][1] + a[0][2] * a[0][2] + a[1][2] * a[1][2];
    const double diag = a[0][0] * a[0][0] + a[1][1] * a[1][1] + a[2][2] * a[2][2];
    if (off <= 1e-30 * diag) break;
    for (int p = 0; p < 2; ++p)
      for (int q = p + 1; q < 3; ++q) {
        if (a[p][q] == 0) continue;
        const double theta = (a[q][q] - a[p][p]) / (2 * a[p][q]);
        const double t = (theta >= 0 ? 1 : -1) / (std::abs(theta) + std::sqrt(theta * theta + 1));
        const double c = 1 / std::sqrt(t * t + 1), s = t * c;
        for (int k = 0; k < 3; ++k) { // a <- a J (columns p, q)
          const double akp = a[k][p], akq = a[k][q];
          a[k][p] = c * akp - s * akq;
          a[k][q] = s * akp + c * akq;
        }
        for (int k = 0; k < 3; ++k) { // a <- J^T a (rows p, q)
          const double apk = a[p][k], aqk = a[q][k];
          a[p][k] = c * apk - s * aqk;
          a[q][k] = s * apk + c * aqk;
        }
        for (int k = 0; k < 3; ++k) { // v <- v J
          const double vkp = v[k][p], vkq = v[k][q];
          v[k][p] = c * vkp - s * vkq;
          v[k][q] = s * vkp + c * vkq;
        }
      }
  }
  int m = 0;
  for (int k = 1; k < 3; ++k)
    if (a[k][k] < a[m][m]) m = k;
  return {v[0][m], v[1][m], v[2][m]};
}

double point_segment_distance(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = sub(b, a);
  const double len2 = dot(ab, ab);
  double t = len2 > 0 ? dot(sub(p, a), ab) / len2 : 0;
  t = std::clamp(t, 0.0, 1.0);
  return norm(sub(p, {a[0] + t * ab[0], a[1] + t * ab[1], a[2] + t * ab[2]}));
}

} // namespace

double tet_volume(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  return dot(sub(b, a), cross(sub(c, a), sub(d, a))) / 6.0;
}

double body_volume(const Mesh& mesh, int body) {
  const int n = mesh.nodes_per_cell();
  double volume = 0;
  for (size_t c = 0; c < mesh.n_cells(); ++c) {
    if (mesh.cell_body[c] != body) continue;
    const int* v = &mesh.cells[c * n];
    if (n == 4) {
      volume += tet_volume(mesh.nodes[v[0]], mesh.nodes[v[1]], mesh.nodes[v[2]], mesh.nodes[v[3]]);
    } else {
      Vec3 x[8];
      for (int a = 0; a < 8; ++a)
        x[a] = mesh.nodes[v[a]];
      volume += hex_volume(x);
    }
  }
  return volume;
}

double hex_cell_size(const Mesh& mesh, size_t cell) {
  const int* v = &mesh.cells[cell * 8];
  Vec3 x[8];
  for (int a = 0; a < 8; ++a)
    x[a] = mesh.nodes[static_cast<size_t>(v[a])];
  // gmsh's hexahedron: 0-3 the bottom quad, 4-7 the top one above them.
  constexpr int faces[6][4] = {{0, 1, 2, 3}, {4, 5, 6, 7}, {0, 1, 5, 4},
                               {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  double a_max = 0;
  for (const auto& f : faces)
    a_max = std::max(a_max, 0.5 * norm(cross(sub(x[f[2]], x[f[0]]), sub(x[f[3]], x[f[1]]))));
  return std::abs(hex_volume(x)) / a_max;
}

double surface_area(const Mesh& mesh, int surface) {
  double area = 0;
  for (size_t f = 0; f < mesh.face_surface.size(); ++f)
    if (mesh.face_surface[f] == surface) area += norm(face_area_vector(mesh, f));
  return area;
}

GaugePlane fit_gauge_plane(const Mesh& mesh, int surface) {
  GaugePlane plane;
  plane.surface = mesh.surfaces.at(surface).name;
  const int n = mesh.nodes_per_face();

  // Area-weighted centroid; for a planar quad the vertex mean is close enough (the quads of the
  // extruded meshes are near-parallelograms, for which it is exact).
  double area = 0;
  Vec3 centroid{0, 0, 0};
  std::set<int> nodes;
  std::map<std::pair<int, int>, int> edge_count;
  for (size_t f = 0; f < mesh.face_surface.size(); ++f) {
    if (mesh.face_surface[f] != surface) continue;
    const double a = norm(face_area_vector(mesh, f));
    const int* v = &mesh.faces[f * n];
    for (int k = 0; k < n; ++k) {
      nodes.insert(v[k]);
      for (int d = 0; d < 3; ++d)
        centroid[d] += a * mesh.nodes[v[k]][d] / n;
      const int p = v[k], q = v[(k + 1) % n];
      ++edge_count[{std::min(p, q), std::max(p, q)}];
    }
    area += a;
  }
  if (nodes.empty()) return plane;
  for (double& c : centroid)
    c /= area;
  plane.center = centroid;

  // Least-squares plane through the nodes: the normal is the direction of least spread.
  Vec3 mean{0, 0, 0};
  for (int i : nodes)
    for (int d = 0; d < 3; ++d)
      mean[d] += mesh.nodes[i][d] / nodes.size();
  double cov[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
  for (int i : nodes) {
    const Vec3 r = sub(mesh.nodes[i], mean);
    for (int p = 0; p < 3; ++p)
      for (int q = 0; q < 3; ++q)
        cov[p][q] += r[p] * r[q];
  }
  Vec3 normal = smallest_eigenvector(cov);
  const double len = norm(normal);
  for (double& c : normal)
    c /= len;
  // Orient along +z (the impact direction); a plane containing z is oriented by y, then x.
  const double eps = 1e-9;
  const int axis = std::abs(normal[2]) > eps ? 2 : (std::abs(normal[1]) > eps ? 1 : 0);
  if (normal[axis] < 0)
    for (double& c : normal)
      c = -c;
  plane.normal = normal;

  // Largest disk around the centroid inside the surface: distance to the nearest boundary edge
  // (an edge used by exactly one face of the surface).
  double radius = std::numeric_limits<double>::infinity();
  for (const auto& [edge, count] : edge_count)
    if (count == 1)
      radius = std::min(radius, point_segment_distance(centroid, mesh.nodes[edge.first],
                                                       mesh.nodes[edge.second]));
  plane.extent_radius = std::isfinite(radius) ? radius : 0.0;
  return plane;
}

} // namespace sb
