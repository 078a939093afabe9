#include "coupling/packet_reflection.hpp"

#include "coupling/coupled_bar.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sb::coupling {
namespace {
double round_up(double x, double step) {
  return std::ceil(x / step - 1e-9) * step;
}
} // namespace

PacketResult measure_packet_reflection(const PacketSpec& p) {
  const double a = 1.0, c = 1.0;
  const double h = std::round(p.h_per_a) * a;
  const double lambda = p.wavelength_per_h * h;
  if (!(lambda > 2 * a) || std::abs(p.h_per_a - std::round(p.h_per_a)) > 1e-12 ||
      std::abs(p.overlap_per_h - std::round(p.overlap_per_h)) > 1e-12 || p.overlap_per_h < 1)
    throw std::invalid_argument("measure_packet_reflection: need lambda > 2 a and integer h / a "
                                "and overlap / h");
  const double w = std::round(p.overlap_per_h) * h;
  const double sigma = p.envelope_per_wavelength * lambda;
  const double k = 2 * M_PI / lambda;
  // The packet's speeds: the chain's phase speed at k (its carrier) and the slower of the two
  // sides' group speeds (lumped P1 has the chain's dispersion at its own spacing).
  const double phase = 2 * c / (a * k) * std::sin(k * a / 2);
  const double group =
      std::max(0.25 * c, std::min(c * std::cos(k * a / 2), c * std::cos(k * h / 2)));
  const double run = w + 12 * sigma; // the packet's centre goes from 6 sigma before to 6 after
  const double T = run / group;

  CoupledBarSpec s;
  s.spacing = a;
  s.mesh_size = h;
  s.z_begin = round_up(c * T + 12 * sigma, h);
  s.z_end = s.z_begin + w;
  s.length = round_up(s.z_end + c * T + 12 * sigma, h);
  const double x0 = s.z_begin - 6 * sigma;

  CoupledBar bar(s);
  const double dt = bar.dt();
  // u = f(x - phase t); the velocity is given at t = -dt/2.
  const auto f = [&](double x) {
    const double r = x - x0;
    return 1e-3 * std::exp(-r * r / (2 * sigma * sigma)) * std::cos(k * r);
  };
  const auto dfdx = [&](double x) {
    const double r = x - x0;
    const double g = std::exp(-r * r / (2 * sigma * sigma));
    return 1e-3 * g * (-r / (sigma * sigma) * std::cos(k * r) - k * std::sin(k * r));
  };
  const auto u0 = [&](double x) { return f(x); };
  const auto v0 = [&](double x) { return -phase * dfdx(x + phase * dt / 2); };

  CoupledBarSpec far = s; // the reference: the same lattice, its overlap beyond the packet's reach
  far.z_begin = s.length + round_up(c * T + 12 * sigma, h);
  far.z_end = far.z_begin + w;
  far.length = far.z_end + 4 * h;
  CoupledBar reference(far);

  bar.set_initial(u0, v0);
  reference.set_initial(u0, v0);
  PacketResult out;
  // The whole packet is left of the overlap at t = 0; measured the same way as what is left there.
  out.incident_energy = bar.lattice_energy_left_of(s.z_begin);
  const double e0 = bar.energy();
  const long steps = static_cast<long>(std::ceil(T / dt));
  for (long n = 0; n < steps; ++n) {
    bar.step();
    reference.step();
  }
  out.steps = steps;
  const double left = bar.lattice_energy_left_of(s.z_begin);
  const double left_reference = reference.lattice_energy_left_of(s.z_begin);
  out.reflected = (left - left_reference) / out.incident_energy;
  out.reference_left = left_reference / out.incident_energy;
  out.energy_drift = std::abs(bar.energy() - e0) / e0;
  return out;
}

} // namespace sb::coupling
