// VTU/PVD field output of the lattice for ParaView: particles at their current positions with
// displacement, velocity, body, damage (the largest damage of the particle's bonds) and the
// number of its broken bonds.
#pragma once

#include "lattice/lattice_solver.hpp"

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace sb::lattice {

class SnapshotWriter {
public:
  /// interval <= 0 disables the output.
  SnapshotWriter(const std::filesystem::path& out_dir, double interval);
  bool enabled() const { return interval_ > 0; }
  /// True when a snapshot is due at time t (the first at t = 0, then every interval).
  bool due(double t) const { return enabled() && t >= next_ - 1e-15; }
  /// Writes fields/lattice_NNNN.vtu and rewrites lattice.pvd.
  void write(const Solver& solver);
  std::size_t count() const { return files_.size(); }

private:
  std::filesystem::path dir_;
  double interval_, next_ = 0;
  std::vector<std::pair<double, std::string>> files_;
};

} // namespace sb::lattice
