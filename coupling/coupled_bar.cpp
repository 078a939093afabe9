#include "coupling/coupled_bar.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sb::coupling {
namespace {
// n such that n * step = length, or -1.
long whole_steps(double length, double step) {
  const double n = length / step;
  const long r = std::lround(n);
  return std::abs(n - static_cast<double>(r)) < 1e-9 ? r : -1;
}
} // namespace

CoupledBar::CoupledBar(const CoupledBarSpec& s) : spec_(s), weight_{s.z_begin, s.z_end} {
  const long nL = whole_steps(s.z_end, s.spacing);
  const long nC = whole_steps(s.length - s.z_begin, s.mesh_size);
  if (!(s.spacing > 0) || !(s.mesh_size >= s.spacing) || !(s.z_end > s.z_begin) ||
      !(s.z_begin > 0) || !(s.length > s.z_end) || nL < 0 || nC < 0 ||
      whole_steps(s.z_begin, s.spacing) < 0 || whole_steps(s.z_end - s.z_begin, s.mesh_size) < 0)
    throw std::invalid_argument("CoupledBar: the overlap's ends must lie on the lattice's and the "
                                "continuum's grids, with h >= a and 0 < z_begin < z_end < length");
  c_ = std::sqrt(s.modulus / s.density);
  dt_ = s.dt_safety * s.spacing / c_;
  k_bond_ = s.modulus * s.area / s.spacing;
  k_element_ = s.modulus * s.area / s.mesh_size;
  m_particle_ = s.density * s.area * s.spacing;
  const double m_node = s.density * s.area * s.mesh_size;

  for (long i = 0; i <= nL; ++i)
    xL_.push_back(static_cast<double>(i) * s.spacing);
  for (long I = 0; I <= nC; ++I)
    xC_.push_back(s.z_begin + static_cast<double>(I) * s.mesh_size);
  mL_.assign(xL_.size(), 0.0);
  mC_.assign(xC_.size(), 0.0);
  for (std::size_t b = 0; b + 1 < xL_.size(); ++b) {
    wBond_.push_back(weight_.lattice(0.5 * (xL_[b] + xL_[b + 1])));
    mL_[b] += 0.5 * m_particle_ * wBond_[b];
    mL_[b + 1] += 0.5 * m_particle_ * wBond_[b];
  }
  for (std::size_t e = 0; e + 1 < xC_.size(); ++e) {
    wElement_.push_back(weight_.continuum(0.5 * (xC_[e] + xC_[e + 1])));
    mC_[e] += 0.5 * m_node * wElement_[e];
    mC_[e + 1] += 0.5 * m_node * wElement_[e];
  }
  // Every particle in the overlap is tied to the element around it.
  std::vector<Tie> ties;
  for (std::size_t i = 0; i < xL_.size(); ++i) {
    if (!weight_.inside(xL_[i])) continue;
    const double xi = (xL_[i] - s.z_begin) / s.mesh_size;
    const std::size_t e =
        std::min(static_cast<std::size_t>(std::max(0.0, std::floor(xi))), xC_.size() - 2);
    const double r = xi - static_cast<double>(e);
    ties.push_back({i, {e, e + 1}, {1.0 - r, r}});
  }
  constraint_.emplace(std::move(ties), mL_, mC_, 1);
  for (auto* v : {&uL_, &vL_, &uL_prev_})
    v->assign(xL_.size(), 0.0);
  for (auto* v : {&uC_, &vC_, &uC_prev_})
    v->assign(xC_.size(), 0.0);
}

void CoupledBar::set_initial(const std::function<double(double)>& u0,
                             const std::function<double(double)>& v0) {
  for (std::size_t i = 0; i < xL_.size(); ++i) {
    uL_[i] = u0(xL_[i]);
    vL_[i] = v0(xL_[i]);
  }
  for (std::size_t I = 0; I < xC_.size(); ++I) {
    uC_[I] = u0(xC_[I]);
    vC_[I] = v0(xC_[I]);
  }
  // The state before the first step: u(-1) = u(0) - dt v(-1/2).
  for (std::size_t i = 0; i < xL_.size(); ++i)
    uL_prev_[i] = uL_[i] - dt_ * vL_[i];
  for (std::size_t I = 0; I < xC_.size(); ++I)
    uC_prev_[I] = uC_[I] - dt_ * vC_[I];
  time_ = 0;
}

void CoupledBar::set_end_forces(double lattice_end, double continuum_end) {
  f_lattice_end_ = lattice_end;
  f_continuum_end_ = continuum_end;
}

void CoupledBar::forces(const std::vector<double>& uL, const std::vector<double>& uC,
                        std::vector<double>& fL, std::vector<double>& fC) const {
  fL.assign(uL.size(), 0.0);
  fC.assign(uC.size(), 0.0);
  for (std::size_t b = 0; b < wBond_.size(); ++b) {
    const double f = wBond_[b] * k_bond_ * (uL[b + 1] - uL[b]); // tension pulls the ends together
    fL[b] += f;
    fL[b + 1] -= f;
  }
  for (std::size_t e = 0; e < wElement_.size(); ++e) {
    const double f = wElement_[e] * k_element_ * (uC[e + 1] - uC[e]);
    fC[e] += f;
    fC[e + 1] -= f;
  }
  fL.front() += f_lattice_end_;
  fC.back() += f_continuum_end_;
}

void CoupledBar::step() {
  std::vector<double> fL, fC;
  forces(uL_, uC_, fL, fC);
  for (std::size_t i = 0; i < vL_.size(); ++i)
    vL_[i] += dt_ * fL[i] / mL_[i];
  for (std::size_t I = 0; I < vC_.size(); ++I)
    if (mC_[I] > 0) vC_[I] += dt_ * fC[I] / mC_[I];
  constraint_->correct(vL_, vC_);
  uL_prev_ = uL_;
  uC_prev_ = uC_;
  for (std::size_t i = 0; i < uL_.size(); ++i)
    uL_[i] += dt_ * vL_[i];
  for (std::size_t I = 0; I < uC_.size(); ++I)
    uC_[I] += dt_ * vC_[I];
  time_ += dt_;
}

double CoupledBar::stored(const std::vector<double>& uL0, const std::vector<double>& uL1,
                          const std::vector<double>& uC0, const std::vector<double>& uC1) const {
  double e = 0;
  for (std::size_t b = 0; b < wBond_.size(); ++b)
    e += 0.5 * wBond_[b] * k_bond_ * (uL0[b + 1] - uL0[b]) * (uL1[b + 1] - uL1[b]);
  for (std::size_t x = 0; x < wElement_.size(); ++x)
    e += 0.5 * wElement_[x] * k_element_ * (uC0[x + 1] - uC0[x]) * (uC1[x + 1] - uC1[x]);
  // The end forces' potential, at the mid-step displacement.
  e -= f_lattice_end_ * 0.5 * (uL0.front() + uL1.front());
  e -= f_continuum_end_ * 0.5 * (uC0.back() + uC1.back());
  return e;
}

double CoupledBar::energy() const {
  double kinetic = 0;
  for (std::size_t i = 0; i < vL_.size(); ++i)
    kinetic += 0.5 * mL_[i] * vL_[i] * vL_[i];
  for (std::size_t I = 0; I < vC_.size(); ++I)
    kinetic += 0.5 * mC_[I] * vC_[I] * vC_[I];
  return kinetic + stored(uL_prev_, uL_, uC_prev_, uC_);
}

double CoupledBar::lattice_energy_left_of(double z) const {
  double e = 0;
  for (std::size_t i = 0; i < xL_.size() && xL_[i] < z; ++i)
    e += 0.5 * mL_[i] * vL_[i] * vL_[i];
  for (std::size_t b = 0; b < wBond_.size() && xL_[b + 1] <= z; ++b) // as energy(): u(n) K u(n+1)
    e += 0.5 * wBond_[b] * k_bond_ * (uL_prev_[b + 1] - uL_prev_[b]) * (uL_[b + 1] - uL_[b]);
  return e;
}

double CoupledBar::continuum_stress(double z) const {
  const double xi = (z - spec_.z_begin) / spec_.mesh_size;
  if (xi < 0 || xi > static_cast<double>(wElement_.size()))
    throw std::out_of_range("CoupledBar::continuum_stress: z outside the continuum");
  const std::size_t e = std::min(static_cast<std::size_t>(xi), wElement_.size() - 1);
  return spec_.modulus * (uC_[e + 1] - uC_[e]) / spec_.mesh_size;
}

} // namespace sb::coupling
