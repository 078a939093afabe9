// VTU/PVD field output of the lattice for ParaView: particles at their current positions with
// displacement, velocity, body, damage (the largest damage of the particle's bonds), the
// number of its broken bonds and its mass (for momentum balances over a region of the files).
#pragma once

#include "lattice/lattice_solver.hpp"

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace sb::lattice {

class SnapshotWriter {
public:
  /// The driver decides when (output.snapshot_interval, workbench/run/driver.hpp).
  explicit SnapshotWriter(const std::filesystem::path& out_dir);
  /// Writes fields/lattice_NNNN.vtu and rewrites lattice.pvd.
  void write(const Solver& solver);
  std::size_t count() const { return files_.size(); }

private:
  std::filesystem::path dir_;
  std::vector<std::pair<double, std::string>> files_;
};

} // namespace sb::lattice
