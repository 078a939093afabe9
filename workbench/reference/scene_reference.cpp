#include "workbench/reference/scene_reference.hpp"

#include "workbench/base/error.hpp"
#include "workbench/input/dlsm_card_keys.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <tuple>

namespace sb {
namespace {

// A rock law (not the rate form, which lifts the springs' curve with the rate) that follows the
// card's Hugoniot: its uniaxial loading curve is closed form.
bool follows_hugoniot(const Body& b) {
  return b.continuum_law == "rock" && b.material.law_constant("lattice.hugoniot_stress");
}

ElasticPlasticMaterial elastic_plastic_material(const Body& b, const Scene& scene) {
  const double c_L = longitudinal_wave_speed(b.elastic, b.material.density);
  ElasticPlasticMaterial m;
  m.rho0 = b.material.density;
  if (b.continuum_law == "eos_j2") {
    m.C0 = b.material.eos->C0;
    m.s = b.material.eos->s;
    m.shear_modulus = LameConstants::from_young(b.elastic.E, b.elastic.nu).mu;
    m.yield = b.material.strength.yield.value_or(0.0);
  } else if (follows_hugoniot(b)) {
    // The springs over the continuum's bond length, as its rock law has them (both methods
    // carry the card's Hugoniot above the crossing, which is all a single shock reaches).
    // (hugoniot_stiffening says so when the card has no [eos].)
    const std::string where = "bodies." + b.name + ": exact reference";
    m.springs =
        hugoniot_stiffening(b, *b.material.law_constant("lattice.hugoniot_stress"),
                            hydro_strains(b, scene.continuum.bond_length, where + " "), where);
    m.C0 = b.material.eos->C0;
    m.s = b.material.eos->s;
    m.springs_modulus = b.material.density * c_L * c_L;
  } else {
    m.C0 = c_L; // acoustic
  }
  return m;
}

bool same_material(const Body& a, const Body& b) {
  return a.material.name == b.material.name && a.elastic_set == b.elastic_set &&
         a.elastic.nu == b.elastic.nu && a.continuum_law == b.continuum_law &&
         a.material.law_constant("lattice.hugoniot_stress") ==
             b.material.law_constant("lattice.hugoniot_stress");
}

// Why a rock's match is not exact, or empty: one shock from rest needs U >= c_L (slower, the
// springs' yield runs ahead as a precursor ramp), and a state the springs follow the Hugoniot to.
std::string rock_match_limit(const Body& b, const ElasticPlasticMaterial& m,
                             const TwoWaveState& st) {
  const double c_L = std::sqrt(m.springs_modulus / m.rho0);
  const double top = *b.material.law_constant("lattice.hugoniot_stress");
  if (st.shock_speed < c_L * (1 - 1e-9)) // (an elastic impact's U is c_L to round-off)
    return fmt::format("no exact reference for this scene: the shock the card's Hugoniot gives {} "
                       "({:.4g} GPa) runs at {:.1f} m/s, below its elastic wave speed {:.1f} m/s, "
                       "so the springs' yield runs ahead of it as a precursor ramp, which the "
                       "shock match does not trace; the methods are compared with each other only",
                       b.name, st.stress * 1e-9, st.shock_speed, c_L);
  if (st.stress > top)
    return fmt::format("no exact reference for this scene: the shock state in {} ({:.4g} GPa) "
                       "lies above lattice.hugoniot_stress = {:.4g} GPa, beyond which its springs "
                       "no longer follow the card's Hugoniot; the methods are compared with each "
                       "other only",
                       b.name, st.stress * 1e-9, top * 1e-9);
  return {};
}

// The elastic-plastic shock match flyer -> first target material, at the gauges in that material
// (the run of abutting bodies of the same card, set and law), until the first release can arrive.
void elastic_plastic_reference(const Scene& scene, const std::vector<const Body*>& stack, double z0,
                               double dt_out, SceneReference& ref) {
  const Body& flyer = scene.body(scene.flyer);
  std::size_t run = 1;
  while (run < stack.size() && same_material(*stack[run], *stack[0]))
    ++run;
  const double run_end = stack[run - 1]->z_max;
  for (const auto& g : scene.gauges)
    if (g.plane.center[2] > run_end + 1e-9) {
      ref.kind = "none";
      ref.why =
          fmt::format("no exact reference for this scene: gauge {} at z = {:.3f} mm lies "
                      "beyond the first target material ({}, to z = {:.3f} mm), where the "
                      "elastic-plastic match does not reach",
                      g.name, g.plane.center[2] * 1e3, stack[0]->material.name, run_end * 1e3);
      return;
    }
  const ElasticPlasticMaterial mf = elastic_plastic_material(flyer, scene);
  const ElasticPlasticMaterial mt = elastic_plastic_material(*stack[0], scene);
  const ElasticPlasticImpact ep = elastic_plastic_impact(mf, mt, scene.impact_velocity);
  for (const auto& [body, m, st] :
       {std::tuple{&flyer, &mf, &ep.flyer}, std::tuple{stack[0], &mt, &ep.target}})
    if (m->springs)
      if (std::string why = rock_match_limit(*body, *m, *st); !why.empty()) {
        ref.kind = "none";
        ref.why = why;
        return;
      }
  ref.kind = mt.springs ? "hugoniot_shock" : "elastic_plastic_shock";
  ref.why =
      mt.springs
          ? fmt::format("shock impedance match {} -> {} on the card's Hugoniot (its rock follows "
                        "it, lattice.hugoniot_stress): {:.4g} GPa at u = {:.1f} m/s, one shock at "
                        "{:.1f} m/s",
                        flyer.name, stack[0]->name, ep.target.stress * 1e-9, ep.contact_velocity,
                        ep.target.shock_speed)
          : fmt::format("elastic-plastic shock impedance match {} -> {}: {:.4g} GPa at u = "
                        "{:.1f} m/s{}",
                        flyer.name, stack[0]->name, ep.target.stress * 1e-9, ep.contact_velocity,
                        ep.target.two_waves
                            ? fmt::format(" behind an elastic precursor of {:.4g} GPa",
                                          ep.target.precursor_stress * 1e-9)
                            : "");
  ref.elastic_plastic = ep;

  // The earliest a release can reach a gauge at depth z: from the flyer's free back (its
  // fastest wave there, back at the release speed of its shocked state, then into the target at
  // the target's) or from the end of the target material (the same on the target side).
  const double hf = flyer.z_max - flyer.z_min, L = run_end - z0;
  const double cf = mf.release_speed(ep.flyer.eta), ct = mt.release_speed(ep.target.eta);
  const auto release_at = [&](double z) {
    return std::min(hf / ep.flyer.precursor_speed + hf / cf + z / ct,
                    L / ep.target.precursor_speed + (L - z) / ct);
  };
  ref.gauges.clear();
  ref.record = GaugeRecord();
  double until = std::min(scene.end_time, ref.lateral_release_time);
  ref.valid_until_reason = until == scene.end_time ? "end time" : "lateral release reaches a gauge";
  for (const auto& g : scene.gauges) {
    const double z = g.plane.center[2] - z0;
    const double t_rel = ref.impact_time + release_at(z);
    ref.gauges.push_back({g.name, g.plane.center[2], ref.impact_time + z / ep.target.shock_speed,
                          ep.target.stress, t_rel});
    if (t_rel < until) {
      until = t_rel;
      ref.valid_until_reason = fmt::format("the first release can reach gauge {}", g.name);
    }
    ref.record.names.push_back(g.name);
  }
  ref.valid_until = until;
  std::vector<double> row(scene.gauges.size());
  const auto n_rows = static_cast<std::size_t>(std::floor(until / dt_out * (1 + 1e-12)));
  for (std::size_t k = 0; k <= n_rows; ++k) {
    const double t = static_cast<double>(k) * dt_out;
    for (std::size_t g = 0; g < scene.gauges.size(); ++g) {
      const double tau = t - ref.impact_time, z = scene.gauges[g].plane.center[2] - z0;
      row[g] = tau < z / ep.target.precursor_speed ? 0.0
               : tau < z / ep.target.shock_speed   ? ep.target.precursor_stress
                                                   : ep.target.stress;
    }
    ref.record.add_row(t, row);
  }
}

} // namespace

SceneReference scene_reference(const Scene& scene, double dt_out) {
  SceneReference ref;
  const Body& flyer = scene.body(scene.flyer);

  // Layers: the flyer, then every other body in order of z. A 1D stack needs them to abut.
  std::vector<const Body*> stack;
  for (const auto& b : scene.bodies)
    if (b.name != scene.flyer) stack.push_back(&b);
  std::sort(stack.begin(), stack.end(), [](auto a, auto b) { return a->z_min < b->z_min; });
  if (stack.empty()) throw InputError(scene.case_file.string() + ": the flyer hits nothing");
  const double tol = 1e-6 * (stack.back()->z_max - flyer.z_min);
  for (size_t i = 1; i < stack.size(); ++i)
    if (std::abs(stack[i]->z_min - stack[i - 1]->z_max) > tol)
      throw InputError(fmt::format("{}: bodies {} and {} do not abut along z: no layered reference",
                                   scene.case_file.string(), stack[i - 1]->name, stack[i]->name));
  const double gap = stack.front()->z_min - flyer.z_max;
  if (gap < -tol)
    throw InputError(fmt::format("{}: the flyer overlaps {} ({} mm)", scene.case_file.string(),
                                 stack.front()->name, gap * 1e3));
  ref.impact_time = std::max(gap, 0.0) / scene.impact_velocity;

  auto layer_of = [](const Body& b) {
    return ElasticLayer{b.z_max - b.z_min, b.material.density,
                        longitudinal_wave_speed(b.elastic, b.material.density)};
  };
  ref.layer_bodies.push_back(flyer.name);
  ref.layers.push_back(layer_of(flyer));
  for (const Body* b : stack) {
    ref.layer_bodies.push_back(b->name);
    ref.layers.push_back(layer_of(*b));
  }

  // Gauge positions measured from the impact face (the specimen front).
  const double z0 = stack.front()->z_min;
  std::vector<double> gauge_z;
  for (const auto& g : scene.gauges)
    gauge_z.push_back(g.plane.center[2] - z0);

  const double t_end = std::max(scene.end_time - ref.impact_time, 0.0);
  // A long run of a thin stack has more fronts than are worth tracing: the history stops at a
  // budget (about a second of tracing) and says where.
  LayeredHistoryOptions options;
  options.max_fronts = kReferenceFrontBudget;
  options.stop_at_budget = true;
  ref.history =
      exact_layered_history(ref.layers, scene.impact_velocity, gauge_z, t_end, dt_out, options);

  // Lateral release: without rollers on the lateral faces, a release wave leaves the rim of the
  // impact face at impact and reaches the edge of a gauge disk (radius r_g, depth z) no earlier
  // than hypot(R - r_g, z) / c_max later (c_max: the fastest longitudinal speed of any layer).
  const bool confined = std::find(scene.roller_surfaces.begin(), scene.roller_surfaces.end(),
                                  "lateral") != scene.roller_surfaces.end();
  ref.confined = confined;
  ref.lateral_release_time = std::numeric_limits<double>::infinity();
  if (!confined) {
    double c_max = 0, rim = std::numeric_limits<double>::max();
    for (const auto& l : ref.layers)
      c_max = std::max(c_max, l.longitudinal_speed);
    for (const Body* b : stack)
      rim = std::min(rim, b->lateral_extent);
    rim = std::min(rim, flyer.lateral_extent);
    for (size_t g = 0; g < scene.gauges.size(); ++g) {
      const double d = std::hypot(std::max(rim - scene.gauges[g].radius, 0.0), gauge_z[g]);
      ref.lateral_release_time = std::min(ref.lateral_release_time, ref.impact_time + d / c_max);
    }
  }
  const double contact_valid = ref.impact_time + ref.history.valid_until;
  ref.valid_until = std::min({scene.end_time, contact_valid, ref.lateral_release_time});
  const bool cut = ref.history.traced_until < t_end;
  ref.valid_until_reason =
      ref.valid_until == scene.end_time ? "end time"
      : ref.valid_until == contact_valid
          ? (cut && !ref.history.contact_opens
                 ? fmt::format("more than {} wavefronts: the exact history is traced this far",
                               kReferenceFrontBudget)
                 : std::string("the flyer separates from the specimen"))
          : "lateral release reaches a gauge";

  for (size_t g = 0; g < scene.gauges.size(); ++g) {
    const FirstPlateau p = first_plateau(ref.history.gauges[g], t_end);
    ref.gauges.push_back({scene.gauges[g].name, scene.gauges[g].plane.center[2],
                          ref.impact_time + p.arrival_time, p.stress, ref.impact_time + p.until});
  }

  // Exact history on the lab clock, at rest before impact, up to where it holds.
  for (const auto& g : scene.gauges)
    ref.record.names.push_back(g.name);
  std::vector<double> row(scene.gauges.size());
  const auto n_rows = static_cast<size_t>(std::floor(ref.valid_until / dt_out * (1 + 1e-12)));
  for (size_t k = 0; k <= n_rows; ++k) {
    const double t = static_cast<double>(k) * dt_out;
    for (size_t g = 0; g < scene.gauges.size(); ++g)
      row[g] = t < ref.impact_time ? 0.0 : stress_at(ref.history.gauges[g], t - ref.impact_time);
    ref.record.add_row(t, row);
  }

  // Shock impedance match flyer -> first layer. A card without [eos] is taken as acoustic
  // (Us = c_L, s = 0), which makes the match the elastic one for that side.
  const Body& target = *stack.front();
  const auto hugoniot = [](const Body& b) {
    return b.material.eos
               ? LinearHugoniot{b.material.density, b.material.eos->C0, b.material.eos->s}
               : elastic_hugoniot(b.material.density,
                                  longitudinal_wave_speed(b.elastic, b.material.density));
  };
  ref.shock = shock_impedance_match(hugoniot(flyer), hugoniot(target), scene.impact_velocity);

  // Which reference the bodies' continuum laws admit (header comment).
  std::string damaging, plastic;
  for (const auto& b : scene.bodies) {
    const std::string item =
        fmt::format("{}{} ({})", damaging.empty() ? "" : ", ", b.name, b.continuum_law);
    const bool rock = b.continuum_law == "rock" || b.continuum_law == "rock_rate";
    if (rock && !follows_hugoniot(b)) damaging += item;
    if (b.continuum_law == "eos_j2" || follows_hugoniot(b))
      plastic += (plastic.empty() ? "" : ", ") + b.name;
  }
  if (!damaging.empty()) {
    ref.kind = "none";
    ref.why = fmt::format("no exact reference for this scene: {} carry rock damage or rate laws, "
                          "which have no closed form; the methods are compared with each other "
                          "only",
                          damaging);
    return ref;
  }
  if (plastic.empty()) {
    ref.kind = "layered_elastic";
    ref.why = "layered elastic history (uniaxial strain)";
    return ref;
  }
  elastic_plastic_reference(scene, stack, z0, dt_out, ref);
  return ref;
}

} // namespace sb
