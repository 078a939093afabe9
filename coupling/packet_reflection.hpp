// The coupling's reflection measurement: a longitudinal Gaussian wave packet runs from the
// lattice through the overlap into the continuum of a CoupledBar; the energy it leaves in the
// lattice-only part, over the energy it brought, is the interface's reflection at its wavelength.
// A reference run with the overlap moved beyond the packet's reach (the same lattice, no
// interface on its way) gives what the initial state sends left on its own (the chain's
// dispersion makes the packet not exactly one-way); it is subtracted.
#pragma once

namespace sb::coupling {

struct PacketSpec {
  double wavelength_per_h = 20;       // lambda / h
  double h_per_a = 2;                 // continuum element size over the lattice spacing (integer)
  double overlap_per_h = 4;           // overlap width over h (integer)
  double envelope_per_wavelength = 1; // the Gaussian envelope's standard deviation over lambda
};

struct PacketResult {
  double incident_energy = 0; // J
  double reflected = 0;       // fraction of the incident energy left in the lattice-only part
  double reference_left = 0;  // the reference run's fraction there (subtracted)
  double energy_drift = 0;    // |E(T) - E(0)| / E(0) of the coupled run
  long steps = 0;
};

/// Runs the coupled bar and the reference (a = 1 m, c = 1 m/s). Throws std::invalid_argument for
/// a wavelength the lattice cannot carry (lambda <= 2 a) or non-integer ratios.
PacketResult measure_packet_reflection(const PacketSpec& spec);

} // namespace sb::coupling
