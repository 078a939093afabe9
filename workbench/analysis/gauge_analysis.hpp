// Reduction of one sampled gauge signal (time, stress; compression > 0) to the figures compared
// between methods, references and experiment: arrival, peak, plateau, rise time, pulse duration;
// and of two gauges to a wave speed, a Hugoniot point and the structure of the wave between them.
//
// Rules (all levels are fractions of the peak P = max stress):
//  - crossings are linearly interpolated between the two samples around the level;
//  - arrival = first up-crossing of 0.5 P;
//  - rise time = t90 - t10, t90 = first up-crossing of 0.9 P, t10 = the last up-crossing of 0.1 P
//    before t90 (so pre-arrival noise that pokes above 0.1 P does not count);
//  - release = first down-crossing of 0.5 P after the arrival; pulse duration = release - arrival
//    (absent when the signal never falls back below 0.5 P);
//  - plateau: the signal is smoothed by a running median over 2 m + 1 samples (m =
//    median_half_window), and within the pulse (samples from the arrival up to the release) the
//    longest run of consecutive samples is taken whose smoothed values stay inside a band of
//    width 2 band_fraction P (i.e. within +-band_fraction P of the band's middle); the plateau is
//    the median of the raw samples of that run. Ties go to the earliest run.
// Bad signals (empty, fewer than 3 samples, sizes that differ, non-finite values, time not
// strictly increasing, no compressive stress) throw InputError.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace sb {

struct PlateauRule {
  double band_fraction = 0.05;        // half-width of the flatness band, fraction of the peak
  std::size_t median_half_window = 2; // running-median half window, samples
};

struct GaugeMetrics {
  double peak = 0;                      // Pa
  double peak_time = 0;                 // s
  double arrival_time = 0;              // s, 50 % up-crossing
  double t10 = 0, t90 = 0;              // s
  double rise_time = 0;                 // s, t90 - t10
  double plateau = 0;                   // Pa
  double plateau_start = 0;             // s, first sample of the plateau run
  double plateau_end = 0;               // s, last sample of the plateau run
  std::optional<double> release_time;   // s, 50 % down-crossing after arrival
  std::optional<double> pulse_duration; // s, release - arrival
};

/// All single-gauge figures at once (the functions below return parts of it).
GaugeMetrics analyse_gauge(const std::vector<double>& time, const std::vector<double>& stress,
                           const PlateauRule& rule = {});

double peak_stress(const std::vector<double>& time, const std::vector<double>& stress);
double arrival_time(const std::vector<double>& time, const std::vector<double>& stress);
double rise_time(const std::vector<double>& time, const std::vector<double>& stress);
double plateau_stress(const std::vector<double>& time, const std::vector<double>& stress,
                      const PlateauRule& rule = {});
std::optional<double> pulse_duration(const std::vector<double>& time,
                                     const std::vector<double>& stress);

/// Fractions of the pulse duration T between which window_plateau takes its median.
constexpr double kPlateauWindowFrom = 0.15, kPlateauWindowTo = 0.80;

/// The plateau of a pulse of known duration T (a flyer's round trip 2 L / c_L): the median of the
/// samples from arrival + 0.15 T to arrival + 0.80 T. Unlike the flattest-run plateau it does not
/// look for a flat part, so a ramp or a slow rise shows as a low value instead of being skipped.
/// Throws InputError when T <= 0 or no sample lies in the window.
double window_plateau(const std::vector<double>& time, const std::vector<double>& stress,
                      double arrival, double duration);

/// Speed of a wave seen at z1 at t1 and at z2 at t2: (z2 - z1) / (t2 - t1). Throws InputError
/// unless it is finite and positive (the wave must run from gauge 1 to gauge 2).
double wave_speed(double z1, double t1, double z2, double t2);

struct HugoniotPoint {
  double Us = 0;     // shock speed, m/s
  double up = 0;     // particle velocity, m/s
  double stress = 0; // Pa
};

/// Hugoniot point of a layer of initial density rho0 from the shock's arrival at two gauges in it
/// and the stress behind it: Us = dz/dt, up = stress / (rho0 Us) (momentum jump condition).
HugoniotPoint hugoniot_point(double z1, double t1, double z2, double t2, double stress,
                             double rho0);

/// Same from two analysed gauges; the stress is the upstream (first-reached) gauge's plateau,
/// the state of the incident shock before it meets anything downstream (a gauge at the next
/// interface records the transmitted stress instead).
HugoniotPoint hugoniot_point(const GaugeMetrics& upstream, double z_upstream,
                             const GaugeMetrics& downstream, double z_downstream, double rho0);

/// What the wave between two gauges is (classify_wave):
///  - two_wave: the front has a shoulder at the downstream gauge (a run of samples flat within
///    +-band P at a level between 0.05 P and 0.75 P lasting at least shoulder_fraction of its
///    foot-to-t90 time): an elastic precursor, then the main (plastic) wave. Each wave's speed:
///    the precursor's from the foot (last up-crossing of 0.05 P before t90) at both gauges, the
///    main wave's from the crossing of the level halfway between the shoulder and the peak.
///    A shoulder is an elastic precursor only if it gains more than two sample intervals on the
///    main wave between the gauges and, where the layer's elastic wave speed c_L is given, runs
///    no faster than (1 + precursor_tolerance) c_L: no elastic wave of the unshocked layer
///    outruns c_L. A faster foot is the leading edge of a front smeared by the scheme (the
///    continuum's viscous shock in a solid that stiffens under it) or broken into a dispersive
///    wave train (a lattice of stiffening springs); such a front is judged steady or ramp below,
///    and `why` names the foot;
///  - ramp: no precursor, and the rise time (t90 - t10) grows (or shrinks) from one gauge to the
///    other by more than rise_tolerance of the larger plus two sample intervals: the front is not
///    steady (a wave that spreads as it runs, such as a compression ramp in a softening solid);
///  - steady: the same rise time within that tolerance: a steady shock (or an elastic step),
///    whose speed and particle velocity are a Hugoniot point.
struct WaveRule {
  double rise_tolerance = 0.25;
  double shoulder_band = 0.05;    // fraction of the peak
  double shoulder_fraction = 0.3; // of the front's duration
  double elastic_speed = 0;       // m/s, the layer's c_L (0: unknown, no speed test)
  // How much faster than c_L a precursor may read. Its speed is read at the foot (5 % of the
  // peak), which runs early where the front differs in shape between the gauges (an interface
  // gauge), and a lattice's own c_L along the impact is up to 4 % above the card's (README "The
  // lattice is not isotropic"). On the headline's marble (c_L 4072 m/s) the continuum's elastic
  // precursor at 550 m/s reads 1.078 c_L (h = 0.5 mm), the feet of shocks in the stiffened
  // marble 1.15-1.44 c_L (both methods, 550-1000 m/s): 1.1 lies between. c_L is that of the
  // body's elastic set; an eos_j2 layer's precursor runs at its EOS's bulk modulus plus 4/3 G,
  // which may differ from it by a few %.
  double precursor_tolerance = 0.1;
};

struct WaveStructure {
  std::string kind;                              // "steady" | "ramp" | "two_wave"
  std::string why;                               // the measured figures that decided it
  double main_speed = 0;                         // m/s
  double precursor_speed = 0;                    // m/s (two_wave only)
  double precursor_level = 0;                    // fraction of the downstream peak (two_wave only)
  double rise_upstream = 0, rise_downstream = 0; // s
};

/// Throws InputError for bad signals (as analyse_gauge) or a wave that does not run from z1 to z2.
WaveStructure classify_wave(const std::vector<double>& t1, const std::vector<double>& s1, double z1,
                            const std::vector<double>& t2, const std::vector<double>& s2, double z2,
                            const WaveRule& rule = {});

} // namespace sb
