// Lattice field snapshots (lattice_snapshots.hpp): read back with VTK's own reader, a snapshot
// carries each particle's mass with its velocity, so a user can take momentum balances from the
// files (the mass-weighted sums over a region; a mean over particles weighs a surface layer's
// smaller particles as much as the interior's).
#include "lattice/lattice_snapshots.hpp"
#include "lattice_test_support.hpp"
#include "tests/common/temp_dir.hpp"

#include <gtest/gtest.h>

#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

namespace sb::lattice {
namespace {

TEST(Snapshots, CarryEachParticlesMassSoTheMomentumAddsUpFromTheFile) {
  auto [L, v] = test::colliding_blocks(0.5, 50.0);
  const std::size_t n = L.particle_count();
  const std::vector<double> mass = L.particles.mass;
  auto groups = make_bond_groups(L, {"elastic", "elastic"}, {LawParameters{}, LawParameters{}});
  Solver solver(std::move(L), std::move(groups), {}, SolverSettings{});
  solver.start(v);
  // Just past the gap's closure (0.5 mm at 50 m/s: 10 us), while the blocks push on each other.
  while (solver.time() < 10.5e-6)
    solver.step();
  ASSERT_GT(solver.active_contacts(), 0u);

  const sb::test::TempDir dir("sb_snapshots_");
  SnapshotWriter writer(dir.path);
  writer.write(solver);
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->SetFileName((dir.path / "fields" / "lattice_0000.vtu").c_str());
  reader->Update();
  vtkUnstructuredGrid* grid = reader->GetOutput();
  ASSERT_EQ(grid->GetNumberOfPoints(), static_cast<vtkIdType>(n));
  vtkDataArray* m = grid->GetPointData()->GetArray("mass");
  vtkDataArray* vel = grid->GetPointData()->GetArray("velocity");
  ASSERT_NE(m, nullptr);
  ASSERT_NE(vel, nullptr);
  // The file stores doubles (Float64, compressed without loss): each particle's mass and velocity
  // come back as the lattice and the solver hold them, bit for bit.
  const std::vector<double>& v_now = solver.velocity();
  double p_file = 0, p0 = 0;
  for (std::size_t p = 0; p < n; ++p) {
    const auto id = static_cast<vtkIdType>(p);
    EXPECT_EQ(m->GetTuple1(id), mass[p]) << p;
    for (int a = 0; a < 3; ++a)
      EXPECT_EQ(vel->GetComponent(id, a), v_now[3 * p + a]) << p << " " << a;
    p_file += m->GetTuple1(id) * vel->GetComponent(id, 2);
    p0 += mass[p] * v[3 * p + 2];
  }
  // The momentum summed from the file is the initial one, the first block's mass at 50 m/s:
  // contact forces come in pairs (test_contact.cpp), to rounding.
  EXPECT_NEAR(p_file / p0, 1.0, 1e-10);
}

} // namespace
} // namespace sb::lattice
