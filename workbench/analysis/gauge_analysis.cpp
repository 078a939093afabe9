#include "workbench/analysis/gauge_analysis.hpp"

#include "workbench/base/error.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <string>

namespace sb {
namespace {

[[noreturn]] void bad_signal(const std::string& what) {
  throw InputError("gauge analysis: " + what);
}

void check_signal(const std::vector<double>& t, const std::vector<double>& s) {
  if (t.empty() || s.empty()) bad_signal("empty signal");
  if (t.size() != s.size())
    bad_signal("time has " + std::to_string(t.size()) + " samples but stress has " +
               std::to_string(s.size()));
  if (t.size() < 3) bad_signal("only " + std::to_string(t.size()) + " samples, need >= 3");
  for (size_t i = 0; i < t.size(); ++i) {
    if (!std::isfinite(t[i]) || !std::isfinite(s[i]))
      bad_signal("non-finite sample at index " + std::to_string(i));
    if (i > 0 && !(t[i] > t[i - 1]))
      bad_signal("time not strictly increasing at index " + std::to_string(i) +
                 " (t = " + std::to_string(t[i]) + " s after " + std::to_string(t[i - 1]) + " s)");
  }
  if (!(*std::max_element(s.begin(), s.end()) > 0))
    bad_signal("no compressive stress in the signal (peak <= 0)");
}

/// Time where the segment (i-1, i) crosses `level`, linearly interpolated.
double crossing_time(const std::vector<double>& t, const std::vector<double>& s, size_t i,
                     double level) {
  if (i == 0) return t[0];
  const double ds = s[i] - s[i - 1];
  if (ds == 0) return t[i];
  return t[i - 1] + (level - s[i - 1]) / ds * (t[i] - t[i - 1]);
}

/// Index of the first sample >= level at or after `from` (s.size() if none).
size_t first_at_or_above(const std::vector<double>& s, double level, size_t from) {
  for (size_t i = from; i < s.size(); ++i)
    if (s[i] >= level) return i;
  return s.size();
}

double median_of(std::vector<double> v) {
  const size_t mid = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + mid, v.end());
  double m = v[mid];
  if (v.size() % 2 == 0) m = 0.5 * (m + *std::max_element(v.begin(), v.begin() + mid));
  return m;
}

std::vector<double> running_median(const std::vector<double>& s, size_t half) {
  std::vector<double> m(s.size());
  for (size_t i = 0; i < s.size(); ++i) {
    const size_t lo = i >= half ? i - half : 0;
    const size_t hi = std::min(s.size() - 1, i + half);
    m[i] = median_of(std::vector<double>(s.begin() + lo, s.begin() + hi + 1));
  }
  return m;
}

/// Longest run [a, b] within [lo, hi) whose values span at most `width` (earliest on ties).
std::pair<size_t, size_t> longest_flat_run(const std::vector<double>& m, size_t lo, size_t hi,
                                           double width) {
  std::deque<size_t> maxq, minq; // indices with decreasing / increasing values
  size_t a = lo, best_a = lo, best_b = lo;
  for (size_t b = lo; b < hi; ++b) {
    while (!maxq.empty() && m[maxq.back()] <= m[b])
      maxq.pop_back();
    while (!minq.empty() && m[minq.back()] >= m[b])
      minq.pop_back();
    maxq.push_back(b);
    minq.push_back(b);
    while (m[maxq.front()] - m[minq.front()] > width) {
      ++a;
      if (maxq.front() < a) maxq.pop_front();
      if (minq.front() < a) minq.pop_front();
    }
    if (b - a > best_b - best_a) best_a = a, best_b = b;
  }
  return {best_a, best_b};
}

} // namespace

GaugeMetrics analyse_gauge(const std::vector<double>& t, const std::vector<double>& s,
                           const PlateauRule& rule) {
  check_signal(t, s);
  if (!(rule.band_fraction > 0) || !std::isfinite(rule.band_fraction))
    bad_signal("plateau band_fraction = " + std::to_string(rule.band_fraction) + ", expected > 0");
  GaugeMetrics g;
  const size_t i_peak = static_cast<size_t>(std::max_element(s.begin(), s.end()) - s.begin());
  g.peak = s[i_peak];
  g.peak_time = t[i_peak];

  const size_t i50 = first_at_or_above(s, 0.5 * g.peak, 0);
  const size_t i90 = first_at_or_above(s, 0.9 * g.peak, 0);
  g.arrival_time = crossing_time(t, s, i50, 0.5 * g.peak);
  g.t90 = crossing_time(t, s, i90, 0.9 * g.peak);
  // t10: last up-crossing of 0.1 P before t90 = the sample after the last one below 0.1 P.
  size_t i10 = 0;
  for (size_t j = i90; j-- > 0;)
    if (s[j] < 0.1 * g.peak) {
      i10 = j + 1;
      break;
    }
  g.t10 = crossing_time(t, s, i10, 0.1 * g.peak);
  g.rise_time = g.t90 - g.t10;

  size_t i_release = s.size();
  for (size_t k = i50 + 1; k < s.size(); ++k)
    if (s[k] < 0.5 * g.peak) {
      i_release = k;
      break;
    }
  if (i_release < s.size()) {
    const double ds = s[i_release] - s[i_release - 1]; // < 0
    g.release_time = t[i_release - 1] +
                     (0.5 * g.peak - s[i_release - 1]) / ds * (t[i_release] - t[i_release - 1]);
    g.pulse_duration = *g.release_time - g.arrival_time;
  }

  const std::vector<double> smooth = running_median(s, rule.median_half_window);
  const auto [a, b] = longest_flat_run(smooth, i50, i_release, 2.0 * rule.band_fraction * g.peak);
  g.plateau = median_of(std::vector<double>(s.begin() + a, s.begin() + b + 1));
  g.plateau_start = t[a];
  g.plateau_end = t[b];
  return g;
}

double peak_stress(const std::vector<double>& t, const std::vector<double>& s) {
  check_signal(t, s);
  return *std::max_element(s.begin(), s.end());
}

double arrival_time(const std::vector<double>& t, const std::vector<double>& s) {
  return analyse_gauge(t, s).arrival_time;
}

double rise_time(const std::vector<double>& t, const std::vector<double>& s) {
  return analyse_gauge(t, s).rise_time;
}

double plateau_stress(const std::vector<double>& t, const std::vector<double>& s,
                      const PlateauRule& rule) {
  return analyse_gauge(t, s, rule).plateau;
}

std::optional<double> pulse_duration(const std::vector<double>& t, const std::vector<double>& s) {
  return analyse_gauge(t, s).pulse_duration;
}

double window_plateau(const std::vector<double>& t, const std::vector<double>& s, double arrival,
                      double duration) {
  check_signal(t, s);
  if (!(duration > 0) || !std::isfinite(duration))
    bad_signal("plateau window: pulse duration " + std::to_string(duration) + " s, expected > 0");
  const double from = arrival + kPlateauWindowFrom * duration;
  const double to = arrival + kPlateauWindowTo * duration;
  std::vector<double> window;
  for (size_t i = 0; i < t.size(); ++i)
    if (t[i] >= from && t[i] <= to) window.push_back(s[i]);
  if (window.empty())
    bad_signal("plateau window: no sample between " + std::to_string(from) + " and " +
               std::to_string(to) + " s");
  return median_of(std::move(window));
}

double wave_speed(double z1, double t1, double z2, double t2) {
  const double c = (z2 - z1) / (t2 - t1);
  if (!std::isfinite(c) || !(c > 0))
    throw InputError("wave speed: gauges at z = " + std::to_string(z1) + " and " +
                     std::to_string(z2) + " m with arrivals " + std::to_string(t1) + " and " +
                     std::to_string(t2) + " s give no positive finite speed");
  return c;
}

HugoniotPoint hugoniot_point(double z1, double t1, double z2, double t2, double stress,
                             double rho0) {
  if (!(rho0 > 0) || !std::isfinite(rho0))
    throw InputError("hugoniot point: rho0 = " + std::to_string(rho0) + ", expected > 0");
  if (!std::isfinite(stress)) throw InputError("hugoniot point: stress is not finite");
  HugoniotPoint p;
  p.Us = wave_speed(z1, t1, z2, t2);
  p.stress = stress;
  p.up = stress / (rho0 * p.Us);
  return p;
}

HugoniotPoint hugoniot_point(const GaugeMetrics& upstream, double z_upstream,
                             const GaugeMetrics& downstream, double z_downstream, double rho0) {
  return hugoniot_point(z_upstream, upstream.arrival_time, z_downstream, downstream.arrival_time,
                        upstream.plateau, rho0);
}

namespace {

struct Front {
  GaugeMetrics m;
  double foot = 0;                // last up-crossing of 0.05 P before t90, s
  std::optional<double> shoulder; // level of the flat run in the front, Pa
  double shoulder_duration = 0;   // s
  double dt = 0;                  // median sample interval, s
};

Front front_of(const std::vector<double>& t, const std::vector<double>& s, const WaveRule& rule) {
  Front f;
  f.m = analyse_gauge(t, s);
  const double P = f.m.peak;
  const size_t i90 = first_at_or_above(s, 0.9 * P, 0);
  size_t i05 = 0;
  for (size_t j = i90; j-- > 0;)
    if (s[j] < 0.05 * P) {
      i05 = j + 1;
      break;
    }
  f.foot = crossing_time(t, s, i05, 0.05 * P);
  std::vector<double> steps;
  for (size_t k = 1; k < t.size(); ++k)
    steps.push_back(t[k] - t[k - 1]);
  f.dt = median_of(steps);
  if (i90 > i05 + 2) {
    const std::vector<double> smooth = running_median(s, 1);
    const auto [a, b] = longest_flat_run(smooth, i05, i90, 2.0 * rule.shoulder_band * P);
    const double level = median_of(std::vector<double>(s.begin() + a, s.begin() + b + 1));
    const double duration = t[b] - t[a];
    if (b > a + 2 && level > 0.05 * P && level < 0.75 * P &&
        duration >= rule.shoulder_fraction * (f.m.t90 - f.foot)) {
      f.shoulder = level;
      f.shoulder_duration = duration;
    }
  }
  return f;
}

// First up-crossing of `level` (linear interpolation).
double crossing_of(const std::vector<double>& t, const std::vector<double>& s, double level) {
  const size_t i = first_at_or_above(s, level, 0);
  return i < s.size() ? crossing_time(t, s, i, level) : t.back();
}

} // namespace

WaveStructure classify_wave(const std::vector<double>& t1, const std::vector<double>& s1, double z1,
                            const std::vector<double>& t2, const std::vector<double>& s2, double z2,
                            const WaveRule& rule) {
  const Front a = front_of(t1, s1, rule), b = front_of(t2, s2, rule);
  WaveStructure w;
  w.rise_upstream = a.m.rise_time;
  w.rise_downstream = b.m.rise_time;
  std::string foot; // a shoulder that is not an elastic precursor, and why
  if (b.shoulder) {
    const double level = *b.shoulder / b.m.peak;
    const std::string shoulder =
        fmt::format("a shoulder at {:.0f} % of the peak at the second gauge", 100 * level);
    double precursor_speed = 0, main_speed = 0;
    try {
      precursor_speed = wave_speed(z1, a.foot, z2, b.foot);
      // The main wave: halfway between the shoulder and the peak at each gauge (the upstream
      // gauge's shoulder where it has one, else the same fraction of its peak).
      const double la = 0.5 * ((a.shoulder ? *a.shoulder / a.m.peak : level) + 1.0);
      const double lb = 0.5 * (level + 1.0);
      main_speed = wave_speed(z1, crossing_of(t1, s1, la * a.m.peak), z2,
                              crossing_of(t2, s2, lb * b.m.peak));
    } catch (const InputError& e) { // speeds that cannot be read leave it to the rise times
      foot = fmt::format("{} whose speed cannot be read ({}); ", shoulder, e.what());
    }
    const double c_max = (1 + rule.precursor_tolerance) * rule.elastic_speed;
    if (foot.empty() && rule.elastic_speed > 0 && precursor_speed > c_max)
      foot = fmt::format("{} runs at {:.0f} m/s, faster than the layer's elastic wave speed {:.0f} "
                         "m/s allows ({:.0f}): a foot of the front, not an elastic precursor; ",
                         shoulder, precursor_speed, rule.elastic_speed, c_max);
    // Two waves part as they run: the precursor must gain more than two sample intervals on the
    // main wave between the gauges, or the shoulder is a step in one front read twice.
    if (foot.empty() &&
        !((z2 - z1) * (1 / main_speed - 1 / precursor_speed) > 2.0 * std::max(a.dt, b.dt)))
      foot = fmt::format("{} runs at {:.0f} m/s, not ahead of its main wave (read halfway to the "
                         "peak: {:.0f} m/s) by more than two samples between the gauges: not a "
                         "precursor; ",
                         shoulder, precursor_speed, main_speed);
    if (foot.empty()) {
      w.kind = "two_wave";
      w.precursor_level = level;
      w.precursor_speed = precursor_speed;
      w.main_speed = main_speed;
      w.why = fmt::format("a precursor at {:.0f} % of the peak for {:.3f} us at the second gauge, "
                          "running at {:.0f} m/s ahead of the main wave at {:.0f} m/s",
                          100 * level, b.shoulder_duration * 1e6, precursor_speed, main_speed);
      return w;
    }
  }
  w.main_speed = wave_speed(z1, a.m.arrival_time, z2, b.m.arrival_time);
  const double allowed = rule.rise_tolerance * std::max(w.rise_upstream, w.rise_downstream) +
                         2.0 * std::max(a.dt, b.dt);
  const double change = w.rise_downstream - w.rise_upstream;
  w.kind = std::abs(change) <= allowed ? "steady" : "ramp";
  w.why = fmt::format("{}rise time {:.3f} us -> {:.3f} us ({} than the {:.3f} us a steady front "
                      "allows)",
                      foot, w.rise_upstream * 1e6, w.rise_downstream * 1e6,
                      std::abs(change) <= allowed ? "changes less" : "changes more", allowed * 1e6);
  return w;
}

} // namespace sb
