// The material side of the internal force: each body's law and the history of its quadrature
// points, the artificial bulk viscosity, and the one point routine that every force operator
// (matrix-free, FEValues oracle) calls, so they cannot disagree on the physics.
//
// Artificial bulk viscosity (von Neumann-Richtmyer quadratic + Landshoff linear term), acting only
// in compression (volumetric strain rate d = tr(grad v) < 0):
//   q = rho0 L (c_quad L d^2 - c_lin c d),     sigma_total = sigma - q I,
// with L = V_cell^(1/3) / degree the node spacing and c the law's elastic wave speed. It spreads a
// shock over a few cells and damps the ringing behind it; in a uniform state q = 0.
#pragma once

#include "continuum/law_registry.hpp"
#include "workbench/input/scene.hpp"

#include <deal.II/grid/tria.h>

#include <array>
#include <vector>

namespace sb::continuum {

struct ViscositySettings {
  bool on = true;
  double linear = 0.06;
  double quadratic = 1.5;
};

/// What one force evaluation is for.
struct ForceOptions {
  double time = 0;            // s, time of the state u
  double dt = 0;              // s
  double velocity_step = 0;   // s, the step of the velocity update this force enters (contact);
                              // 0: dt (dt/2 on the leapfrog's first step)
  bool commit = false;        // store the laws' new states (exactly once per time step)
  bool viscosity = true;      // include q (if the model has it on); off for the stability estimate
  bool record_stress = false; // fill MaterialModel::recorded_stress for the recorded cells
  // The viscosity's rate tr(grad v_{n-1/2}) from the volumetric strains the last committed step
  // stored, (tr eps(u_n) - tr eps(u_{n-1})) / dt: the time loop's u_n = u_{n-1} + dt v_{n-1/2}
  // makes it the same number (to round-off) without gathering and differentiating v. Off: from v.
  bool rate_from_history = false;
};

/// Stress at one point: the material's, and the viscous pressure added on top for the force.
struct PointStress {
  Sym2 material;
  double q = 0;       // Pa, >= 0
  double q_power = 0; // W/m^3, q * (-tr(grad v)) >= 0, the viscous dissipation rate
  Sym2 total() const { return material - q * dealii::unit_symmetric_tensor<3>(); }
};

/// `rate` = tr(grad v), 1/s (compression < 0), read only with the viscosity on.
template <class Law>
inline PointStress evaluate_point(const Law& law, const typename Law::State& old,
                                  typename Law::State& updated, const Tensor2& grad_u, double rate,
                                  double length, const ViscositySettings& visc,
                                  const ForceOptions& opt) {
  PointStress out;
  if (opt.viscosity && visc.on) {
    if (rate < 0) {
      out.q = law.density() * length *
              (visc.quadratic * length * rate * rate - visc.linear * law.wave_speed() * rate);
      out.q_power = -out.q * rate;
    }
  }
  const PointStep step{opt.time, opt.dt, out.q};
  out.material = law.stress(grad_u, old, updated, step);
  return out;
}

class MaterialModel {
public:
  /// One law per body (scene.bodies in mesh body order, matched by name), states for the locally
  /// owned cells, viscosity from scene.continuum. `n_q`: quadrature points per cell.
  void build(const sb::Scene& scene, const std::vector<std::string>& mesh_body_names,
             const dealii::Triangulation<3>& tria, unsigned int degree, unsigned int n_q);

  std::vector<BodyMaterial>& bodies() { return bodies_; }
  const std::vector<BodyMaterial>& bodies() const { return bodies_; }
  const ViscositySettings& viscosity() const { return viscosity_; }

  /// Index of the first state of this cell in its body's state array (active cell index).
  unsigned int state_offset(unsigned int cell) const { return state_offset_[cell]; }
  /// Node spacing L used by the viscosity, m.
  double cell_length(unsigned int cell) const { return cell_length_[cell]; }

  /// The continuum's share of a coupling's overlap (coupling/bridging_domain.hpp): each cell's
  /// stress, energy and mass scaled by a weight in (0, 1] taken at its centre, by active cell
  /// index. Without weights (the single-method runs) nothing is scaled and nothing is spent.
  void set_cell_weights(std::vector<double> weights) { cell_weight_ = std::move(weights); }
  bool weighted() const { return !cell_weight_.empty(); }
  double cell_weight(unsigned int cell) const {
    return cell_weight_.empty() ? 1.0 : cell_weight_[cell];
  }

  /// Elastic wave speed of each body (m/s) and density (kg/m^3), for dt and reports.
  double wave_speed(unsigned int body) const;
  /// Largest tangent_ratio() of the bodies' laws (the stable step shrinks by its square root).
  double tangent_ratio() const;
  double density(unsigned int body) const;
  std::string law_name(unsigned int body) const;
  /// Memory held by the quadrature-point states of every body, bytes.
  std::size_t state_bytes() const;

  /// With ForceOptions::record_stress, each locally owned cell's mean material stress (xx, yy,
  /// zz, xy, xz, yz) and mean damage are recorded at its slot (-1: a cell not owned here).
  const std::vector<int>& record_slots() const { return record_slot_; }
  std::vector<std::array<double, 6>>& recorded_stress() { return recorded_stress_; }
  const std::vector<std::array<double, 6>>& recorded_stress() const { return recorded_stress_; }
  std::vector<double>& recorded_damage() { return recorded_damage_; }
  const std::vector<double>& recorded_damage() const { return recorded_damage_; }

private:
  std::vector<BodyMaterial> bodies_;
  ViscositySettings viscosity_;
  std::vector<unsigned int> state_offset_;
  std::vector<double> cell_length_;
  std::vector<double> cell_weight_;
  std::vector<int> record_slot_;
  std::vector<std::array<double, 6>> recorded_stress_;
  std::vector<double> recorded_damage_;
};

} // namespace sb::continuum
