// Lattice field snapshots (lattice_snapshots.hpp): read back with VTK's own reader, a snapshot
// carries each particle's mass with its velocity, so a user can take momentum balances from the
// files (the mass-weighted sums over a region; a mean over particles weighs a surface layer's
// smaller particles as much as the interior's).
#include "lattice/lattice_snapshots.hpp"
#include "lattice_test_support.hpp"

#include <gtest/gtest.h>

#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <filesystem>
#include <random>

namespace sb::lattice {
namespace {

TEST(Snapshots, CarryEachParticlesMassSoTheMomentumAddsUpFromTheFile) {
  auto [L, v] = test::colliding_blocks(0.5, 50.0);
  const std::size_t n = L.particle_count();
  const std::vector<double> mass = L.particles.mass;
  auto groups = make_bond_groups(L, {"elastic", "elastic"}, {LawParameters{}, LawParameters{}});
  Solver solver(std::move(L), std::move(groups), {}, SolverSettings{});
  solver.start(v);
  // Past the gap's closure (0.5 mm at 50 m/s: 10 us), so the blocks push on each other.
  while (solver.time() < 12e-6)
    solver.step();
  ASSERT_GT(solver.first_contact_time(), 0.0);

  std::random_device device;
  const auto dir = std::filesystem::temp_directory_path() / ("sb_snap_" + std::to_string(device()));
  SnapshotWriter writer(dir);
  writer.write(solver);
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->SetFileName((dir / "fields" / "lattice_0000.vtu").c_str());
  reader->Update();
  vtkUnstructuredGrid* grid = reader->GetOutput();
  ASSERT_EQ(grid->GetNumberOfPoints(), static_cast<vtkIdType>(n));
  vtkDataArray* m = grid->GetPointData()->GetArray("mass");
  vtkDataArray* vel = grid->GetPointData()->GetArray("velocity");
  ASSERT_NE(m, nullptr);
  ASSERT_NE(vel, nullptr);
  // The file's doubles are the solver's (binary, double precision): the momentum summed from the
  // file in particle order is the solver's own sum in the same order, bit for bit.
  double p_file = 0, p_solver = 0;
  for (std::size_t p = 0; p < n; ++p) {
    EXPECT_EQ(m->GetTuple1(static_cast<vtkIdType>(p)), mass[p]) << p;
    p_file +=
        m->GetTuple1(static_cast<vtkIdType>(p)) * vel->GetComponent(static_cast<vtkIdType>(p), 2);
    p_solver += mass[p] * solver.velocity()[3 * p + 2];
  }
  EXPECT_EQ(p_file, p_solver);
  // And that sum is the initial momentum (contact forces come in pairs; test_contact.cpp): the
  // first block's mass at 50 m/s.
  double p0 = 0;
  for (std::size_t p = 0; p < n; ++p)
    p0 += mass[p] * v[3 * p + 2];
  EXPECT_NEAR(p_file / p0, 1.0, 1e-10);
  std::error_code ec;
  std::filesystem::remove_all(dir, ec);
}

} // namespace
} // namespace sb::lattice
