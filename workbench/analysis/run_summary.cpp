#include "workbench/analysis/run_summary.hpp"

#include "workbench/analysis/gauge_analysis.hpp"
#include "workbench/base/error.hpp"
#include "workbench/input/material.hpp"

#include <cmath>

namespace sb {

namespace {
/// The flyer's round trip 2 L / c_L, the duration of the elastic pulse it launches (0 when the
/// scene has no flyer body).
double flyer_round_trip(const Scene& scene) {
  const int f = scene.body_index(scene.flyer);
  if (f < 0) return 0;
  const Body& b = scene.bodies[static_cast<size_t>(f)];
  return 2 * (b.z_max - b.z_min) / longitudinal_wave_speed(b.elastic, b.material.density);
}
} // namespace

nlohmann::json gauge_figures(const Scene& scene, const GaugeRecord& record) {
  nlohmann::json out = nlohmann::json::object();
  const double round_trip = flyer_round_trip(scene);
  std::vector<std::optional<GaugeMetrics>> metrics;
  for (size_t g = 0; g < record.names.size(); ++g) {
    nlohmann::json j;
    try {
      const GaugeMetrics m = analyse_gauge(record.time, record.stress[g]);
      j["arrival_s"] = m.arrival_time;
      j["peak_Pa"] = m.peak;
      j["peak_time_s"] = m.peak_time;
      j["plateau_Pa"] = m.plateau;
      j["rise_time_s"] = m.rise_time;
      if (round_trip > 0) {
        try {
          j["plateau_window_Pa"] =
              window_plateau(record.time, record.stress[g], m.arrival_time, round_trip);
        } catch (const InputError&) { // the record ends before the window: no such figure
        }
      }
      if (m.pulse_duration) j["pulse_duration_s"] = *m.pulse_duration;
      metrics.push_back(m);
    } catch (const InputError& e) {
      j["signal"] = "none";
      j["why"] = e.what();
      metrics.push_back(std::nullopt);
    }
    out[record.names[g]] = j;
  }
  // Wave speed and Hugoniot point of the layer between consecutive gauges.
  nlohmann::json pairs = nlohmann::json::array();
  for (size_t g = 1; g < record.names.size() && g < scene.gauges.size(); ++g) {
    if (!metrics[g - 1] || !metrics[g]) continue;
    const double z1 = scene.gauges[g - 1].plane.center[2], z2 = scene.gauges[g].plane.center[2];
    const double dt = metrics[g]->arrival_time - metrics[g - 1]->arrival_time;
    if (!(dt > 0)) continue;
    // The layer between the gauges: the body holding their midpoint.
    const double zm = 0.5 * (z1 + z2);
    const Body* layer = nullptr;
    for (const auto& b : scene.bodies)
      if (b.name != scene.flyer && zm > b.z_min && zm < b.z_max) layer = &b;
    nlohmann::json p;
    p["from"] = record.names[g - 1];
    p["to"] = record.names[g];
    p["wave_speed_m_per_s"] =
        wave_speed(z1, metrics[g - 1]->arrival_time, z2, metrics[g]->arrival_time);
    try {
      WaveRule rule; // an elastic precursor runs no faster than the layer's c_L
      if (layer)
        rule.elastic_speed = longitudinal_wave_speed(layer->elastic, layer->material.density);
      const WaveStructure w = classify_wave(record.time, record.stress[g - 1], z1, record.time,
                                            record.stress[g], z2, rule);
      p["wave"] = {{"kind", w.kind}, {"why", w.why}, {"main_speed_m_per_s", w.main_speed}};
      if (w.kind == "two_wave") {
        p["wave"]["precursor_speed_m_per_s"] = w.precursor_speed;
        p["wave"]["precursor_level"] = w.precursor_level;
      }
    } catch (const InputError& e) {
      p["wave"] = {{"kind", "unknown"}, {"why", e.what()}};
    }
    if (layer) {
      const HugoniotPoint h =
          hugoniot_point(*metrics[g - 1], z1, *metrics[g], z2, layer->material.density);
      p["layer"] = layer->name;
      p["Us_m_per_s"] = h.Us;
      p["up_m_per_s"] = h.up;
      p["stress_Pa"] = h.stress;
    }
    pairs.push_back(p);
  }
  nlohmann::json result;
  result["gauges"] = out;
  result["between_gauges"] = pairs;
  return result;
}

} // namespace sb
