#include "lattice/lattice_summary.hpp"

#include "lattice/elasticity_measure.hpp"
#include "lattice/lattice_frequency.hpp"
#include "workbench/input/material.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace sb::lattice {

nlohmann::json describe_model(const Scene& scene, const SceneModel& m, int threads) {
  const Lattice& L = m.lattice;
  nlohmann::json j;
  j["particles"] = L.particle_count();
  j["bonds"] = L.bond_count();
  j["mesh_nodes"] = m.build.mesh_nodes;
  j["tets"] = m.build.tets;
  j["inverted_tets"] = m.build.inverted_tets;
  j["mean_bond_length_m"] = L.mean_bond_length();
  j["mean_nearest_spacing_m"] = L.mean_nearest_spacing();
  j["particle_size_m"] = scene.lattice.particle_size;
  j["realization"] = scene.lattice.realization;
  j["alpha_mode"] = enum_name(scene.lattice.alpha_mode);
  j["thresholds"] = enum_name(scene.lattice.thresholds);
  j["fabric"] = enum_name(scene.lattice.fabric);
  if (const auto& e = m.equalization)
    j["threshold_equalization"] = {{"relaxation_iterations", e->iterations},
                                   {"ratio_mean", e->mean},
                                   {"ratio_sd", e->sd},
                                   {"ratio_min", e->min},
                                   {"ratio_max", e->max},
                                   {"unequalized_bonds", e->unequalized},
                                   {"bonds", e->bonds},
                                   {"seconds", e->seconds}};
  j["shear_form"] = enum_name(scene.lattice.shear_form);
  j["bonded_components"] =
      L.particle_count()
          ? *std::max_element(L.particles.component.begin(), L.particles.component.end()) + 1
          : 0;
  j["strain_stencil"] = {{"rank_deficient_particles", L.stencil.rank_deficient.size()},
                         {"min_eigen_ratio", L.stencil.min_eigen_ratio}};
  j["porosity"] = {{"requested", m.porosity.requested},
                   {"achieved", m.porosity.achieved},
                   {"eligible_particles", m.porosity.eligible},
                   {"removed", m.porosity.removed},
                   {"mechanisms_removed", m.porosity.mechanisms},
                   {"indefinite_removed", m.porosity.indefinite},
                   {"detached_removed", m.porosity.detached},
                   {"detached_clusters", m.porosity.clusters},
                   {"seed", scene.lattice.seed},
                   {"bodies", m.porous_bodies}};
  j["rollers"] = {{"surfaces", scene.roller_surfaces}, {"particles", m.rollers.size()}};
  nlohmann::json bodies = nlohmann::json::array();
  std::vector<std::vector<int>> interiors;
  for (std::size_t b = 0; b < L.body_names.size(); ++b)
    interiors.push_back(interior_particles(L, static_cast<int>(b)));
  const std::vector<MeasuredElasticity> measured = measure_elasticity(L, interiors, threads);
  for (std::size_t b = 0; b < L.body_names.size(); ++b) {
    const Body& body = scene.bodies[m.scene_body[b]];
    std::size_t particles = 0, bonds = 0;
    for (int pb : L.particles.body)
      particles += pb == static_cast<int>(b);
    for (int bb : L.bonds.body)
      bonds += bb == static_cast<int>(b);
    // Affine constants of the lattice; with "relaxed" alpha the springs are stiffened by
    // 1 / kappa_M, so the affine figure is divided by it to compare the relaxed one with the card.
    // With "matched" the figure is the affine one of the matched springs (their factors beside).
    MeasuredElasticity me = measured[b];
    const double kappa = m.relaxation_kappa[b];
    me.E *= kappa;
    me.M_zz *= kappa;
    const double M_xx = me.C[0][0] * kappa, M_yy = me.C[1][1] * kappa;
    nlohmann::json e;
    e["name"] = body.name;
    e["law"] = m.laws[b];
    e["particles"] = particles;
    e["bonds"] = bonds;
    e["alpha_eq7_per_m"] = m.build.body_alpha[b];
    e["relaxation_kappa_M"] = m.relaxation_kappa[b];
    e["spring_factors"] = {{"kn", m.spring_factors[b].first}, {"ks", m.spring_factors[b].second}};
    if (b < m.fabric.size()) {
      const FabricCorrection& f = m.fabric[b];
      e["fabric_correction"] = {
          {"fitted_on", f.interior ? "interior" : "every bond"},
          {"refused", f.refused},
          {"a_fit", f.a_fit},
          {"a", f.a},
          {"c", f.c},
          {"M_over_mean_before", {f.M_before[0], f.M_before[1], f.M_before[2]}},
          {"M_over_mean_after", {f.M_after[0], f.M_after[1], f.M_after[2]}}};
    }
    e["card"] = {{"E_Pa", body.elastic.E},
                 {"nu", body.elastic.nu},
                 {"M_Pa", constrained_modulus(body.elastic)},
                 {"c_L_m_per_s", longitudinal_wave_speed(body.elastic, body.material.density)}};
    if (me.particles > 0) {
      const bool matched = scene.lattice.alpha_mode == AlphaMode::matched;
      e["measured"] = {{"basis", matched        ? "affine (bond virial) of the matched springs"
                                 : kappa == 1.0 ? "affine (bond virial)"
                                                : "affine x kappa_M"},
                       {"interior_particles", me.particles},
                       {"E_Pa", me.E},
                       {"nu", me.nu},
                       {"M_zz_Pa", me.M_zz},
                       {"E_error", me.E / body.elastic.E - 1},
                       {"nu_error", me.nu - body.elastic.nu},
                       {"M_zz_error", me.M_zz / constrained_modulus(body.elastic) - 1},
                       // The isotropic part (E, nu) hides a direction dependence; the
                       // uniaxial-strain moduli along the axes show it (thin plates meshed by
                       // gmsh are stiffer across their thickness).
                       {"M_xx_Pa", M_xx},
                       {"M_yy_Pa", M_yy},
                       {"M_xx_error", M_xx / constrained_modulus(body.elastic) - 1},
                       {"M_yy_error", M_yy / constrained_modulus(body.elastic) - 1},
                       {"c_L_zz_m_per_s", std::sqrt(me.M_zz / me.density)}};
    } else {
      e["measured"] = {{"interior_particles", 0}, {"note", "no interior particles"}};
    }
    const LawParameters& p = m.parameters[b];
    const auto finite_or_null = [](double v) {
      return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
    };
    e["law_parameters"] = {
        {"un_star_m", finite_or_null(p.un_star)},
        {"us_star_m", finite_or_null(p.us_star)},
        {"uc1_m", finite_or_null(p.uc1)},
        {"uc2_m", finite_or_null(p.uc2)},
        {"beta_c1", p.beta_c1},
        {"beta_c2", p.beta_c2},
        {"lambda_dp", p.lambda_dp},
        {"v_ref_m_per_s", finite_or_null(p.v_ref)},
        {"rate_alpha", p.rate_alpha},
        // lattice.thresholds = "strain": the length the u* above are at
        // (a bond of length l has them times l / this); null: every bond
        {"thresholds_at_length_m", p.threshold_per_length > 0
                                       ? nlohmann::json(1.0 / p.threshold_per_length)
                                       : nlohmann::json(nullptr)}};
    bodies.push_back(e);
  }
  j["bodies"] = bodies;
  return j;
}

nlohmann::json time_step_json(const Solver& s) {
  const bool measured = s.settings().time_step == TimeStepMode::measured;
  return {{"dt_s", s.dt()},
          {"dt_initial_s", s.dt_initial()},
          {"dt_critical_bound_s", s.bound().dt_critical},
          {"omega_max_bound_rad_per_s", s.bound().omega_max},
          {"critical_particle", s.bound().critical_particle},
          {"dt_safety", s.settings().dt_safety},
          {"bond_viscosity", s.settings().bond_viscosity},
          {"dt_over_bound", s.dt() / s.bound().dt_critical},
          {"mode", enum_name(s.settings().time_step)},
          {"omega_max_gershgorin_rad_per_s",
           measured ? nlohmann::json(nullptr) : nlohmann::json(s.gershgorin_bound().omega_max)},
          {"omega_max_measured_rad_per_s",
           measured ? nlohmann::json(s.measured_omega()) : nlohmann::json(nullptr)},
          // (in the measured mode dt_critical_bound_s, omega_max_bound_rad_per_s and
          // dt_over_bound hold the measured omega with the contact's rows)
          {"bound", measured
                        ? fmt::format("Lanczos omega_max of the bonded springs ({} steps), with "
                                      "the contact candidates' row sums added to omega^2 "
                                      "(lattice_frequency.hpp); with bond dashpots the "
                                      "Gershgorin rows of M^-1 C shorten it",
                                      kLanczosSteps)
                        : std::string("Gershgorin row sums of M^-1 K (normal, shear coupling, "
                                      "contact candidates); with bond dashpots those of M^-1 C "
                                      "shorten it (stable_time_step.hpp)")}};
}

nlohmann::json energy_json(const EnergyBalance& e) {
  return {{"kinetic_J", e.kinetic},       {"spring_J", e.spring},   {"contact_J", e.contact},
          {"dissipated_J", e.dissipated}, {"damping_J", e.damping}, {"total_J", e.total()}};
}

} // namespace sb::lattice
