#include "workbench/reference/layered_history.hpp"

#include "workbench/base/error.hpp"
#include "workbench/reference/impedance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <string>

namespace sb {
namespace {

/// A wavefront leaving an interface at time t0 into `layer`, running in direction dir (+1 = +z).
struct Front {
  double t0;
  double stress_jump;
  int layer;
  int dir;
  bool operator>(const Front& o) const { return t0 > o.t0; }
};

void check_input(const std::vector<ElasticLayer>& layers, double v, double t_end, double dt_out) {
  auto fail = [](const std::string& what) { throw InputError("exact_layered_history: " + what); };
  if (layers.size() < 2)
    fail("needs a flyer and at least one target layer, got " + std::to_string(layers.size()) +
         " layer(s)");
  for (size_t i = 0; i < layers.size(); ++i) {
    const ElasticLayer& l = layers[i];
    const std::string which = "layer " + std::to_string(i);
    if (!(l.thickness > 0) || !std::isfinite(l.thickness))
      fail(which + " thickness = " + std::to_string(l.thickness) + ", expected > 0");
    if (!(l.density > 0) || !std::isfinite(l.density))
      fail(which + " density = " + std::to_string(l.density) + ", expected > 0");
    if (!(l.longitudinal_speed > 0) || !std::isfinite(l.longitudinal_speed))
      fail(which + " wave speed = " + std::to_string(l.longitudinal_speed) + ", expected > 0");
  }
  if (!(v > 0) || !std::isfinite(v))
    fail("impact velocity = " + std::to_string(v) + ", expected > 0 (toward +z)");
  if (!(t_end > 0) || !std::isfinite(t_end))
    fail("t_end = " + std::to_string(t_end) + ", expected > 0");
  if (!(dt_out > 0) || !std::isfinite(dt_out))
    fail("dt_out = " + std::to_string(dt_out) + ", expected > 0");
}

/// Sorts arrivals by time and merges fronts that arrive together (within tol), dropping groups
/// whose net jumps vanish (e.g. a front that meets nothing new across an impedance-free joint).
std::vector<WaveArrival> merge_arrivals(std::vector<WaveArrival> raw, double tol,
                                        double stress_zero, double velocity_zero) {
  std::sort(raw.begin(), raw.end(),
            [](const WaveArrival& a, const WaveArrival& b) { return a.time < b.time; });
  std::vector<WaveArrival> merged;
  size_t i = 0;
  while (i < raw.size()) {
    WaveArrival group = raw[i];
    size_t j = i + 1;
    for (; j < raw.size() && raw[j].time - group.time <= tol; ++j) {
      group.stress_jump += raw[j].stress_jump;
      group.velocity_jump += raw[j].velocity_jump;
    }
    if (std::abs(group.stress_jump) > stress_zero || std::abs(group.velocity_jump) > velocity_zero)
      merged.push_back(group);
    i = j;
  }
  return merged;
}

} // namespace

LayeredHistory exact_layered_history(const std::vector<ElasticLayer>& layers, double v,
                                     const std::vector<double>& gauge_z, double t_end,
                                     double dt_out, const LayeredHistoryOptions& options) {
  check_input(layers, v, t_end, dt_out);
  const int n_layers = static_cast<int>(layers.size());

  // Interface positions: 0 = flyer back, 1 = contact face (z = 0), i = back of layer i-1.
  std::vector<double> z_interface(n_layers + 1);
  z_interface[0] = -layers[0].thickness;
  z_interface[1] = 0.0;
  for (int i = 1; i < n_layers; ++i)
    z_interface[i + 1] = z_interface[i] + layers[i].thickness;
  std::vector<double> impedance(n_layers), transit(n_layers);
  for (int i = 0; i < n_layers; ++i) {
    impedance[i] = acoustic_impedance(layers[i].density, layers[i].longitudinal_speed);
    transit[i] = layers[i].thickness / layers[i].longitudinal_speed;
  }
  const double total = z_interface[n_layers] - z_interface[0];
  const double z_tol = 1e-9 * total; // a gauge this close to an interface sits on it
  const double merge_tol = 1e-9 * *std::min_element(transit.begin(), transit.end());

  LayeredHistory h;
  const ElasticImpact impact = elastic_impact(impedance[0], impedance[1], v);
  h.impact_stress = impact.stress;
  const double sigma0 = impact.stress;

  // Place the gauges.
  std::vector<std::vector<int>> in_layer(n_layers), on_interface(n_layers + 1);
  std::vector<std::vector<WaveArrival>> raw(gauge_z.size());
  h.gauges.resize(gauge_z.size());
  for (size_t g = 0; g < gauge_z.size(); ++g) {
    const double z = gauge_z[g];
    GaugeHistory& gh = h.gauges[g];
    gh.z = z;
    if (!std::isfinite(z) || z < z_interface[0] - z_tol || z > z_interface[n_layers] + z_tol)
      throw InputError("exact_layered_history: gauge " + std::to_string(g) +
                       " at z = " + std::to_string(z) + " m lies outside the stack [" +
                       std::to_string(z_interface[0]) + ", " +
                       std::to_string(z_interface[n_layers]) + "] m");
    for (int i = 0; i <= n_layers && gh.interface < 0; ++i)
      if (std::abs(z - z_interface[i]) <= z_tol) gh.interface = i;
    if (gh.interface < 0)
      for (int k = 0; k < n_layers; ++k)
        if (z > z_interface[k] && z < z_interface[k + 1]) gh.layer = k;
    if (gh.interface >= 0)
      on_interface[gh.interface].push_back(static_cast<int>(g));
    else
      in_layer[gh.layer].push_back(static_cast<int>(g));
    gh.initial_velocity = (gh.layer == 0 || gh.interface == 0) ? v : 0.0;
  }

  // Impact at t = 0: the contact face jumps to (sigma0, u*) and two fronts leave it.
  std::vector<WaveArrival> contact_raw;
  const WaveArrival impact_event{0.0, sigma0, impact.particle_velocity};
  contact_raw.push_back(impact_event);
  for (int g : on_interface[1])
    raw[g].push_back(impact_event);
  h.traced_until = t_end;
  std::priority_queue<Front, std::vector<Front>, std::greater<Front>> fronts;
  fronts.push({0.0, sigma0, 1, +1});
  fronts.push({0.0, sigma0, 0, -1});

  const double cutoff = options.amplitude_cutoff * sigma0;
  while (!fronts.empty()) {
    const Front f = fronts.top();
    fronts.pop();
    if (++h.fronts_traced > options.max_fronts && options.stop_at_budget) {
      // Fronts leave in time order: every arrival before f.t0 has been recorded.
      h.traced_until = f.t0;
      break;
    }
    if (h.fronts_traced > options.max_fronts)
      throw RunError("exact_layered_history: more than " + std::to_string(options.max_fronts) +
                     " wavefronts before t_end = " + std::to_string(t_end) +
                     " s; raise amplitude_cutoff or shorten t_end");
    const int k = f.layer;
    const double c = layers[k].longitudinal_speed, z_k = impedance[k];
    const double z_start = f.dir > 0 ? z_interface[k] : z_interface[k + 1];
    // Uniaxial-strain plane wave: d_u = dir d_sigma / Z.
    const double du = f.dir * f.stress_jump / z_k;
    for (int g : in_layer[k]) {
      const double t = f.t0 + std::abs(gauge_z[g] - z_start) / c;
      if (t <= t_end) raw[g].push_back({t, f.stress_jump, du});
    }
    const double t_hit = f.t0 + transit[k];
    if (t_hit > t_end) continue;

    // The front reaches interface `end` and splits; the state there jumps by incident +
    // reflected, which equals the transmitted jump (stress and velocity are continuous).
    const int end = f.dir > 0 ? k + 1 : k;
    const int next = f.dir > 0 ? k + 1 : k - 1;
    const bool free_surface = next < 0 || next >= n_layers;
    const double z_next = free_surface ? 0.0 : impedance[next];
    const double r = stress_reflection_coefficient(z_k, z_next);
    const WaveArrival at_interface{t_hit, (1.0 + r) * f.stress_jump, (1.0 - r) * du};
    for (int g : on_interface[end])
      raw[g].push_back(at_interface);
    if (end == 1) contact_raw.push_back(at_interface);

    const double reflected = r * f.stress_jump;
    if (std::abs(reflected) >= cutoff) fronts.push({t_hit, reflected, k, -f.dir});
    if (!free_surface) {
      const double transmitted = (1.0 + r) * f.stress_jump; // T = 1 + R
      if (std::abs(transmitted) >= cutoff) fronts.push({t_hit, transmitted, next, f.dir});
    }
  }

  const double stress_zero = 1e-12 * sigma0, velocity_zero = 1e-12 * v;
  h.contact = merge_arrivals(std::move(contact_raw), merge_tol, stress_zero, velocity_zero);
  h.valid_until = h.traced_until;
  double contact_stress = 0.0;
  for (const WaveArrival& a : h.contact) {
    contact_stress += a.stress_jump;
    if (contact_stress < -options.tension_tolerance * sigma0) {
      h.valid_until = a.time;
      h.contact_opens = true;
      break;
    }
  }

  // Sample on the uniform grid.
  const size_t n_samples = static_cast<size_t>(std::floor(t_end / dt_out * (1 + 1e-12))) + 1;
  h.time.resize(n_samples);
  for (size_t i = 0; i < n_samples; ++i)
    h.time[i] = static_cast<double>(i) * dt_out;
  for (size_t g = 0; g < gauge_z.size(); ++g) {
    GaugeHistory& gh = h.gauges[g];
    gh.arrivals = merge_arrivals(std::move(raw[g]), merge_tol, stress_zero, velocity_zero);
    gh.stress.resize(n_samples);
    gh.particle_velocity.resize(n_samples);
    double s = 0.0, u = gh.initial_velocity;
    size_t next = 0;
    for (size_t i = 0; i < n_samples; ++i) {
      while (next < gh.arrivals.size() && gh.arrivals[next].time <= h.time[i]) {
        s += gh.arrivals[next].stress_jump;
        u += gh.arrivals[next].velocity_jump;
        ++next;
      }
      gh.stress[i] = s;
      gh.particle_velocity[i] = u;
    }
  }
  return h;
}

double stress_at(const GaugeHistory& gauge, double t) {
  double s = 0.0;
  for (const WaveArrival& a : gauge.arrivals) {
    if (a.time > t) break;
    s += a.stress_jump;
  }
  return s;
}

double velocity_at(const GaugeHistory& gauge, double t) {
  double u = gauge.initial_velocity;
  for (const WaveArrival& a : gauge.arrivals) {
    if (a.time > t) break;
    u += a.velocity_jump;
  }
  return u;
}

FirstPlateau first_plateau(const GaugeHistory& gauge, double t_end) {
  FirstPlateau p;
  p.particle_velocity = gauge.initial_velocity;
  if (gauge.arrivals.empty()) {
    p.arrival_time = std::numeric_limits<double>::infinity();
    p.until = t_end;
    return p;
  }
  const WaveArrival& first = gauge.arrivals.front();
  p.arrival_time = first.time;
  p.stress = first.stress_jump;
  p.particle_velocity += first.velocity_jump;
  p.until = gauge.arrivals.size() > 1 ? gauge.arrivals[1].time : t_end;
  return p;
}

} // namespace sb
