#include "workbench/scene_reference.hpp"

#include "workbench/error.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>

namespace sb {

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
  return ref;
}

} // namespace sb
