// Throughput of the lattice time loop: bond updates per second (one bond update = one bond
// through a whole step: its normal and shear spring, the strain sweep and gathers that feed it)
// for each physics variant, on one lattice, as ratios to a baseline measured in the same run:
//  - the bare force kernel (ElasticOperator::apply, conservative shear, no time loop around it)
//    against a full elastic step (integration, rollers, stability checks): "physics a scene does
//    not use costs nothing" (issue 3: within 1.1x);
//  - shear forms: none (normal springs only) / paper / conservative;
//  - laws: elastic / brittle / hydro / hydro_rate (the same lattice, laws that never break);
//  - hydro with bond dashpots (lattice.bond_viscosity = 0.1) against hydro without.
//
// The machine may be shared: every figure is the best of `repeats` runs, the variants taking
// turns in each round.
//
// usage: lattice_throughput [side_mm=30] [d_mm=1] [steps=200] [threads=1] [repeats=5]
#include "lattice/elastic_operator.hpp"
#include "lattice/lattice_build.hpp"
#include "lattice/lattice_solver.hpp"
#include "workbench/geometry/geometry.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <functional>
#include <random>
#include <string>

using namespace sb;
using namespace sb::lattice;

namespace {

// CPU time of the process (all threads): on a shared machine wall time measures the neighbours;
// the rates below are per core (bond updates per CPU second).
struct Timer {
  std::clock_t c0 = std::clock();
  double cpu() const { return double(std::clock() - c0) / CLOCKS_PER_SEC; }
};

double run_solver(const Lattice& L, ShearForm form, const std::string& law, int steps, int threads,
                  double bond_viscosity = 0) {
  LawParameters p;
  // Strengths far beyond what the random velocities reach, yield well inside: the laws take
  // their full code path (history, rate average) without breaking anything.
  p.un_star = p.us_star = 1e-3;
  p.uc1 = 1e-9;
  p.uc2 = 1e-3;
  p.beta_c1 = 0.5;
  p.v_ref = 1.0;
  p.rate_alpha = 0.43;
  SolverSettings s;
  s.shear_form = form;
  s.threads = threads;
  s.bond_viscosity = bond_viscosity;
  Lattice copy = L;
  auto groups = make_bond_groups(copy, {law}, {p});
  Solver solver(std::move(copy), std::move(groups), {}, s);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> U(-1, 1);
  std::vector<double> v(3 * L.particle_count());
  for (double& x : v)
    x = U(rng);
  solver.start(v);
  const Timer t;
  for (int k = 0; k < steps; ++k)
    solver.step();
  return static_cast<double>(steps) * L.bond_count() / t.cpu();
}

double run_kernel(const Lattice& L, ShearForm form, int steps, int threads) {
  ElasticOperator K(L, form, threads);
  std::vector<double> u(3 * L.particle_count(), 1e-9), f(u.size());
  const Timer t;
  for (int k = 0; k < steps; ++k) {
    K.apply(u.data(), f.data());
    u[0] += 1e-12 * f[0]; // keep the loop honest
  }
  return static_cast<double>(steps) * L.bond_count() / t.cpu();
}

} // namespace

int main(int argc, char** argv) {
  const double side = argc > 1 ? std::atof(argv[1]) : 30.0;
  const double d = argc > 2 ? std::atof(argv[2]) : 1.0;
  const int steps = argc > 3 ? std::atoi(argv[3]) : 200;
  const int threads = argc > 4 ? std::atoi(argv[4]) : 1;
  const int repeats = argc > 5 ? std::atoi(argv[5]) : 5;
  const Mesh mesh = generate_mesh(
      std::filesystem::path(SB_SOURCE_DIR) / "tests/lattice/data/box.geo",
      {{"lx", side}, {"ly", side}, {"lz", side}}, d * 1e-3, MeshKind::tetrahedral, {});
  const Lattice L = build_lattice(mesh, {{"block", 2680, 40e9, 0.2}}, AlphaMode::local);
  std::printf("lattice: %zu particles, %zu bonds (%.1f per particle), %d steps, %d thread(s), "
              "best of %d interleaved rounds\n",
              L.particle_count(), L.bond_count(), double(L.bond_count()) / L.particle_count(),
              steps, threads, repeats);
  struct Variant {
    const char* name;
    std::function<double()> rate;
    double best = 0;
  };
  const auto kernel = [&](ShearForm form) {
    return [&, form] { return run_kernel(L, form, steps, threads); };
  };
  const auto step = [&](ShearForm form, const char* law) {
    return [&, form, law] { return run_solver(L, form, law, steps, threads); };
  };
  std::vector<Variant> variants{
      {"bare kernel, conservative shear", kernel(ShearForm::conservative)},
      {"bare kernel, normal springs only", kernel(ShearForm::none)},
      {"bare kernel, paper shear", kernel(ShearForm::paper)},
      {"step, elastic, conservative", step(ShearForm::conservative, "elastic")},
      {"step, elastic, paper", step(ShearForm::paper, "elastic")},
      {"step, elastic, normal springs only", step(ShearForm::none, "elastic")},
      {"step, brittle, conservative", step(ShearForm::conservative, "brittle")},
      {"step, hydro, conservative", step(ShearForm::conservative, "hydro")},
      {"step, hydro_rate, conservative", step(ShearForm::conservative, "hydro_rate")},
      // Per bond update; the dashpots also shorten the step by sqrt(1 + zeta^2) - zeta.
      {"step, hydro, conservative, dashpots 0.1",
       [&] { return run_solver(L, ShearForm::conservative, "hydro", steps, threads, 0.1); }}};
  // Interleaved rounds: a slow spell of the shared machine hits every variant alike.
  for (int r = 0; r < repeats; ++r)
    for (Variant& v : variants)
      v.best = std::max(v.best, v.rate());
  const double base = variants[0].best;
  std::printf("%-44s %12.4g bond-updates/cpu-s  (baseline)\n", variants[0].name, base);
  for (std::size_t k = 1; k < variants.size(); ++k)
    std::printf("%-44s %12.4g bond-updates/cpu-s  %.3fx baseline\n", variants[k].name,
                variants[k].best, variants[k].best / base);
  return 0;
}
