// Exact 1D stress history of a layered plate impact (uniaxial strain, linear elasticity), valid
// until lateral release reaches the gauge (not modelled here) or until the flyer/target contact
// would have to carry tension (reported as valid_until).
//
// Geometry along z: layer 0 is the flyer, occupying [-h0, 0] and moving at v toward +z; layers
// 1..N-1 are the target, bonded to each other, from z = 0 on. Free surfaces at z = -h0 and at the
// back of the last layer. Time is measured from impact.
//
// Method: characteristic (ray) tracing. Every wavefront carries a stress jump d_sigma and runs at
// c_L of its layer; at an interface it splits into a transmitted (T d_sigma) and a reflected
// (R d_sigma) front (workbench/reference/impedance.hpp; a free surface has R = -1). The state at a
// point is the sum of the jumps of all fronts that have passed it, which is exact for linear
// elasticity. Fronts weaker than amplitude_cutoff * impact stress are dropped, and fronts after
// t_end are not followed.
#pragma once

#include <cstddef>
#include <vector>

namespace sb {

struct ElasticLayer {
  double thickness = 0;          // m, along z
  double density = 0;            // kg/m^3
  double longitudinal_speed = 0; // c_L, m/s
};

/// One wavefront passing a gauge: jumps in stress (compression > 0) and particle velocity (+z).
struct WaveArrival {
  double time = 0;          // s from impact
  double stress_jump = 0;   // Pa
  double velocity_jump = 0; // m/s
};

struct GaugeHistory {
  double z = 0;                // m (z = 0 at the impact face)
  int layer = -1;              // layer holding the gauge; -1 when it sits on an interface
  int interface = -1;          // interface index when on one (0 = flyer back, 1 = contact face,
                               // i = back of layer i-1), else -1
  double initial_velocity = 0; // m/s before any wave arrives (v inside the flyer, else 0)
  std::vector<WaveArrival> arrivals;     // time-ordered, simultaneous fronts merged
  std::vector<double> stress;            // Pa, on LayeredHistory::time
  std::vector<double> particle_velocity; // m/s, on LayeredHistory::time
};

struct LayeredHistory {
  std::vector<double> time;         // uniform grid 0, dt_out, ... <= t_end
  std::vector<GaugeHistory> gauges; // in the order of gauge_z
  std::vector<WaveArrival> contact; // arrivals at the flyer/target contact face (z = 0)
  double impact_stress = 0;         // elastic impedance match of layers 0 and 1, Pa
  /// First time the bonded solution puts the contact face in tension (the flyer would then
  /// separate and the history after it is no longer the physical one); t_end when that does not
  /// happen before t_end (see contact_opens).
  double valid_until = 0;
  bool contact_opens = false;
  std::size_t fronts_traced = 0;
  /// With LayeredHistoryOptions::stop_at_budget: the time up to which every front was traced
  /// (the history is complete before it); t_end when the budget sufficed.
  double traced_until = 0;
};

struct LayeredHistoryOptions {
  double amplitude_cutoff = 1e-6;    // drop fronts with |d_sigma| < cutoff * impact stress
  double tension_tolerance = 1e-6;   // contact is tensile when sigma < -tolerance * impact stress
  std::size_t max_fronts = 20000000; // guard against runaway front counts (throws RunError)
  bool stop_at_budget = false;       // instead of throwing, stop there (traced_until, valid_until)
};

/// The exact layered history at the gauge positions gauge_z (m; a gauge on an interface is
/// well-defined because stress and velocity are continuous there). Throws InputError for fewer
/// than two layers, non-positive thickness / density / speed / v / t_end / dt_out, or a gauge
/// outside [-h0, back of the last layer].
LayeredHistory exact_layered_history(const std::vector<ElasticLayer>& layers, double v,
                                     const std::vector<double>& gauge_z, double t_end,
                                     double dt_out, const LayeredHistoryOptions& options = {});

/// Exact stress (Pa) and particle velocity (m/s) of a gauge at time t (sum of arrivals <= t).
double stress_at(const GaugeHistory& gauge, double t);
double velocity_at(const GaugeHistory& gauge, double t);

/// The first wave at a gauge: its arrival time and the constant state behind it until the next
/// front. For a gauge on a free surface the stress stays 0 and the velocity carries the arrival.
struct FirstPlateau {
  double arrival_time = 0;      // s; +inf when nothing arrives before t_end
  double stress = 0;            // Pa, behind the first front
  double particle_velocity = 0; // m/s, behind the first front
  double until = 0;             // s, time of the next front (t_end when none follows)
};
FirstPlateau first_plateau(const GaugeHistory& gauge, double t_end);

} // namespace sb
