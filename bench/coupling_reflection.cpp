// The bridging-domain interface on its 1D verification problem (coupling/coupled_bar.hpp):
// reflected / incident energy of a longitudinal Gaussian packet (envelope sigma = lambda) that
// runs from the lattice (spacing a) through a 4 h overlap into the continuum (linear elements of
// size h), against lambda / h, for h = a, 2 a and 4 a; the reference-run share subtracted from
// each (packet_reflection.hpp) is printed beside it, and the coupled run's energy drift.
//
// usage: coupling_reflection [short]   (short: three wavelengths at h = 2 a, for CTest)
#include "coupling/packet_reflection.hpp"

#include <cstdio>
#include <cstring>
#include <vector>

using namespace sb::coupling;

int main(int argc, char** argv) {
  const bool quick = argc > 1 && std::strcmp(argv[1], "short") == 0;
  const std::vector<double> ratios = quick ? std::vector<double>{2} : std::vector<double>{1, 2, 4};
  const std::vector<double> wavelengths =
      quick ? std::vector<double>{2, 10, 20}
            : std::vector<double>{2, 3, 4, 5, 6, 8, 10, 15, 20, 30, 40};
  std::printf("bridging-domain reflection of a Gaussian packet, overlap 4 h, envelope sigma = "
              "lambda\n");
  std::printf("%5s %9s %14s %16s %13s %8s\n", "h/a", "lambda/h", "reflected %", "reference left %",
              "energy drift", "steps");
  for (double r : ratios)
    for (double l : wavelengths) {
      if (!(l * r > 2.0)) continue; // the lattice carries lambda > 2 a only
      PacketSpec p;
      p.h_per_a = r;
      p.wavelength_per_h = l;
      const PacketResult out = measure_packet_reflection(p);
      std::printf("%5.0f %9.0f %14.4f %16.4f %13.2e %8ld\n", r, l, 100 * out.reflected,
                  100 * out.reference_left, out.energy_drift, out.steps);
    }
  return 0;
}
