#include "lattice/elasticity_measure.hpp"

#include "lattice/bonded_forces.hpp"
#include "lattice/law_elastic.hpp"

#include <utility>

namespace sb::lattice {

SymTensor bond_virial_stress(const Lattice& L, const BondForces& f,
                             const std::vector<int>& particles) {
  SymTensor s{};
  double volume = 0;
  const auto& A = L.adjacency;
  for (int p : particles) {
    volume += L.particles.volume[p];
    for (int q = A.row[p]; q < A.row[p + 1]; ++q) {
      const int b = A.bond[q];
      const auto n = L.bonds.normal(b);
      const double* fs = f.fs(b);
      const double F[3] = {f.fn(b) * n[0] + fs[0], f.fn(b) * n[1] + fs[1], f.fn(b) * n[2] + fs[2]};
      const double h = 0.5 * L.bonds.length(b);
      s[0] += h * F[0] * n[0];
      s[1] += h * F[1] * n[1];
      s[2] += h * F[2] * n[2];
      s[3] += h * 0.5 * (F[1] * n[2] + F[2] * n[1]);
      s[4] += h * 0.5 * (F[0] * n[2] + F[2] * n[0]);
      s[5] += h * 0.5 * (F[0] * n[1] + F[1] * n[0]);
    }
  }
  for (double& v : s)
    v /= volume;
  return s;
}

std::vector<double> affine_displacements(const Lattice& L, const std::array<double, 9>& G,
                                         double scale) {
  const std::size_t n = L.particle_count();
  std::vector<double> u(3 * n);
  for (std::size_t p = 0; p < n; ++p)
    for (int a = 0; a < 3; ++a) {
      double v = 0;
      for (int c = 0; c < 3; ++c)
        v += G[3 * a + c] * L.particles.position[3 * p + c];
      u[3 * p + a] = scale * v;
    }
  return u;
}

BondForces affine_bond_forces(const Lattice& L, const std::array<double, 9>& G, int threads) {
  std::vector<double> u = affine_displacements(L, G);
  BondedWork work(L, ShearForm::conservative);
  LawBondGroup<ElasticLaw> all(0, L.bond_count(), LawParameters{});
  BondSweepInput in;
  in.u = u.data();
  in.threads = threads;
  sweep_bonds(L, ShearForm::conservative, {&all}, in, work);
  return std::move(work.forces); // (a copy would hold every bond's forces twice)
}

namespace {

// Isotropic constants of a measured 6x6 stiffness (the header's formulas).
void isotropic_part(MeasuredElasticity& m) {
  double Ciijj = 0, Cijij = 0;
  for (int I = 0; I < 3; ++I)
    for (int J = 0; J < 3; ++J)
      Ciijj += m.C[I][J];
  for (int I = 0; I < 3; ++I)
    Cijij += m.C[I][I];
  // Off-diagonal tensor shears: sigma_yz under eps_yz = eps_zy = 1/2 is C_yzyz (+ C_yzzy)/2 = mu.
  for (int I = 3; I < 6; ++I)
    Cijij += 2.0 * m.C[I][I];
  m.K = Ciijj / 9.0;
  m.mu = (Cijij - Ciijj / 3.0) / 10.0;
  m.lambda = m.K - 2.0 * m.mu / 3.0;
  m.E = m.mu * (3.0 * m.lambda + 2.0 * m.mu) / (m.lambda + m.mu);
  m.nu = m.lambda / (2.0 * (m.lambda + m.mu));
  m.M_zz = m.C[2][2];
}

} // namespace

std::vector<MeasuredElasticity>
measure_elasticity(const Lattice& L, const std::vector<std::vector<int>>& particle_sets,
                   int threads) {
  std::vector<MeasuredElasticity> out(particle_sets.size());
  bool any = false;
  for (std::size_t k = 0; k < particle_sets.size(); ++k) {
    const auto& particles = particle_sets[k];
    MeasuredElasticity& m = out[k];
    m.particles = particles.size();
    if (particles.empty()) continue;
    any = true;
    double mass = 0, volume = 0;
    for (int p : particles) {
      mass += L.particles.mass[p];
      volume += L.particles.volume[p];
    }
    m.density = mass / volume;
  }
  if (!any) return out;
  // Unit strains J = xx yy zz yz xz xy (tensor components: eps_yz = eps_zy = 1/2 for J = yz).
  static const int ia[6] = {0, 1, 2, 1, 0, 0}, ib[6] = {0, 1, 2, 2, 2, 1};
  for (int J = 0; J < 6; ++J) {
    std::array<double, 9> G{};
    if (J < 3) {
      G[3 * ia[J] + ib[J]] = 1.0;
    } else {
      G[3 * ia[J] + ib[J]] = 0.5;
      G[3 * ib[J] + ia[J]] = 0.5;
    }
    const BondForces f = affine_bond_forces(L, G, threads);
    for (std::size_t k = 0; k < particle_sets.size(); ++k) {
      if (particle_sets[k].empty()) continue;
      const SymTensor s = bond_virial_stress(L, f, particle_sets[k]);
      for (int I = 0; I < 6; ++I)
        out[k].C[I][J] = s[I];
    }
  }
  for (auto& m : out)
    if (m.particles > 0) isotropic_part(m);
  return out;
}

MeasuredElasticity measure_elasticity(const Lattice& L, const std::vector<int>& particles,
                                      int threads) {
  return measure_elasticity(L, std::vector<std::vector<int>>{particles}, threads).front();
}

std::vector<int> interior_particles(const Lattice& L, int body) {
  std::vector<int> out;
  const auto& A = L.adjacency;
  for (std::size_t p = 0; p < L.particle_count(); ++p) {
    if (L.particles.on_surface[p]) continue;
    if (body >= 0 && L.particles.body[p] != body) continue;
    bool own = true;
    for (int q = A.row[p]; q < A.row[p + 1] && own; ++q) {
      if (body >= 0 && L.bonds.body[A.bond[q]] != body) own = false;
      if (L.particles.on_surface[A.neighbour[q]]) own = false;
    }
    if (own) out.push_back(static_cast<int>(p));
  }
  return out;
}

} // namespace sb::lattice
