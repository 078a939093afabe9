// Stress gauges: sigma_nn averaged over a disk on an (interior) gauge plane.
//
// deal.II keeps no ids on interior faces, so each gauge takes its plane (centre c, unit normal n)
// from the workbench's geometry and finds the cell faces that lie on it (face centre on the plane
// within 1e-6 h, face normal parallel to n). The part of each face inside the disk |x - c| <= R is
// measured with a 4x4 Gauss rule.
//
// The reading on a face is the normal traction that the two cells sharing it exert on each other,
// taken as the linear-acoustic (Godunov) interface state between their mean states: with L the
// cell behind the face (n points from L to R), p = -n.sigma.n (compression > 0), u = v.n and
// Z = rho c_L of each cell's law,
//   p* = (Z_R p_L + Z_L p_R + Z_L Z_R (u_L - u_R)) / (Z_L + Z_R),
// the stress carried by the characteristics p + Z u (from L) and p - Z u (from R) where they meet.
// Equal states give their common stress; a plain mean of the two cells would instead read a
// wrong, early value at an impedance interface (the upstream cell sees the incident stress before
// the reflection returns to its centre), biasing arrival times there by ~h / 2c. The reading is
// upwind by half a cell (h / 2c early) on every plane, so differences of arrival times (wave
// speeds) carry no such bias. A face on the boundary reads its one cell's stress. The gauge is the
// area-weighted mean over its faces, in Pa, compressive positive; the artificial viscosity's q is
// not part of the material stress reported.
//
// Every rank holds every gauge face and sums the same face list in the same order (cell states
// are exchanged by one reduction), so 1 and N ranks read bit-identical values from equal states.
#pragma once

#include "workbench/input/scene.hpp"

#include <deal.II/base/mpi.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/lac/la_parallel_vector.h>

#include <array>
#include <functional>
#include <string>
#include <vector>

namespace sb::continuum {

class GaugeSet {
public:
  using Vector = dealii::LinearAlgebra::distributed::Vector<double>;

  /// Collective. `impedance(body)` = rho c_L of a body. Throws sb::InputError naming the gauge
  /// when no cell face lies on its plane inside its radius (a gauge surface missing from the
  /// mesh, a radius of zero).
  void build(const dealii::Mapping<3>& mapping, const dealii::DoFHandler<3>& dof_handler,
             const std::vector<sb::GaugeSpec>& gauges,
             const std::function<double(unsigned int)>& impedance, MPI_Comm comm);

  /// Current readings, one per gauge (Pa, compression > 0). `cell_stress[slot[c]]` is the mean
  /// stress (xx, yy, zz, xy, xz, yz) of owned active cell c at time t_n; `v_before`, `v_after`
  /// are v_{n-1/2}, v_{n+1/2} (their mean is the velocity at t_n). Collective.
  std::vector<double> read(const std::vector<std::array<double, 6>>& cell_stress,
                           const std::vector<int>& slot, const Vector& v_before,
                           const Vector& v_after) const;

  std::size_t size() const { return areas_.size(); }
  double area(std::size_t g) const { return areas_[g]; }

private:
  struct Face {
    unsigned int gauge = 0;
    int left = -1, right = -1; // indices into the global gauge-cell list (-1: boundary)
    double area = 0;           // m^2 inside the disk
  };
  struct OwnedCell {
    unsigned int global = 0;      // index into the global gauge-cell list
    unsigned int active_cell = 0; // local active cell index
    // mean velocity = sum_k weight_k v(dof_k) (component of dof_k given by the weight vector)
    std::vector<std::pair<dealii::types::global_dof_index, std::array<double, 3>>> stencil;
  };
  std::vector<Face> faces_;       // all ranks' faces, sorted, the same on every rank
  std::vector<double> impedance_; // per global gauge cell
  std::vector<OwnedCell> owned_;  // the gauge cells this rank owns
  std::vector<dealii::Tensor<1, 3>> normals_;
  std::vector<double> areas_;
  MPI_Comm comm_ = MPI_COMM_SELF;
  mutable std::vector<double> buffer_; // 9 per global gauge cell: stress (6), velocity (3)
};

} // namespace sb::continuum
