// The bonds of one body, updated by that body's law. The time loop holds a list of groups and
// calls compute() on each (one virtual call per group per step); inside, LawBondGroup<Law> is a
// plain loop over the group's bonds with the law inlined, so an elastic body pays nothing for
// damage or rate state, and the loop names no concrete law (nor the dashpots a scene may add).
#pragma once

#include "lattice/bond_kinematics.hpp"
#include "lattice/lattice.hpp"
#include "lattice/law_parameters.hpp"
#include "lattice/spring_response.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#ifdef _OPENMP
#include <omp.h>
#endif
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace sb::lattice {

/// Per-bond results of a sweep: normal force f_n (tension > 0) and shear force f_s = k_s s
/// (3 per bond), both as acting on the bond's first particle i.
/// Stored packed, 4 per bond (f_n, f_s), so the gathers fetch one bond with one cache access.
struct BondForces {
  std::vector<double> packed;
  void resize(std::size_t bonds) { packed.assign(4 * bonds, 0.0); }
  double fn(std::size_t b) const { return packed[4 * b]; }
  const double* fs(std::size_t b) const { return &packed[4 * b + 1]; }
};

struct BondSweepInput {
  const Bonds* bonds = nullptr;
  const double* u = nullptr;      // displacements, 3 per particle
  const double* strain = nullptr; // local strains, 6 per particle; null: no shear springs
  double time = 0, dt = 0;
  int threads = 1;
  /// Bond dashpots (lattice.bond_viscosity): c per bond, N s/m, on the relative normal velocity
  /// w = (v_j - v_i) . n of the velocities v (3 per particle, the half step before u); null: none.
  /// Beside the law's spring, not part of it: f_n += c w. The previous update's force c w_prev did
  /// the leapfrog's work c w_prev (w_prev + w) / 2 dt on the step since (its force times the
  /// central displacement, (u_{n+1} - u_{n-1}) / 2): that is the dissipation counted (c w^2 dt
  /// would overcount the fastest modes by up to (1 - cos omega dt) / 2); w replaces w_prev.
  const double* dashpot = nullptr;
  const double* v = nullptr;
  double* dashpot_rate = nullptr; // w of the previous update, per bond (in and out)
};

class BondGroup {
public:
  BondGroup(std::size_t begin, std::size_t end, const LawParameters& p)
      : begin_(begin), end_(end), params_(p) {}
  virtual ~BondGroup() = default;
  /// f_n and f_s of every bond of the group at the current deformation; advances law history.
  virtual void compute(const BondSweepInput& in, BondForces& out) = 0;
  /// Elastic energy the springs hold now (recoverable), J.
  virtual double stored_energy(const BondSweepInput& in) const = 0;
  /// 0 intact .. 1 broken, per bond of the group (index b - begin()).
  virtual double damage(std::size_t b) const = 0;
  virtual std::size_t broken_count() const = 0;
  /// True when the law is f_n = k_n delta whatever the deformation, with no state: the solver
  /// may then skip the per-bond sweep and compute the particle forces in one fused pass.
  virtual bool linear() const = 0;
  /// The law's stable-step contribution: the largest tangent stiffness of its normal springs
  /// over k_n (the Gershgorin bound scales the body's k_n by it, stable_time_step.hpp).
  virtual double tangent_ratio() const = 0;

  double dissipated() const { return dissipated_; } // J, accumulated since the start
  /// J dissipated by the bond dashpots of the group (numerical, not the law's), since the start.
  double dashpot_dissipated() const { return dashpot_dissipated_; }
  std::size_t begin() const { return begin_; }
  std::size_t end() const { return end_; }

protected:
  std::size_t begin_, end_;
  LawParameters params_;
  double dissipated_ = 0;
  double dashpot_dissipated_ = 0;
};

/// Deformations of bond b (both springs); s receives the shear deformation vector.
inline BondDeformation bond_deformation(const BondSweepInput& in, std::size_t b, double* s) {
  const Bonds& B = *in.bonds;
  const int i = B.i[b], j = B.j[b];
  const double* n = B.normal(b);
  shear_deformation(in.strain + 6 * i, in.strain + 6 * j, n, B.length(b), s);
  BondDeformation d;
  d.delta = normal_deformation(in.u, i, j, n);
  d.shear_norm = std::sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
  d.kn = B.kn[b];
  d.ks = B.ks[b];
  d.length = B.length(b);
  d.time = in.time;
  d.dt = in.dt;
  return d;
}

/// Laws that switch off negative shear springs near yielded bonds declare
/// `static constexpr bool guards_negative_shear = true` and `static bool yielded(const State&)`.
template <class Law, class = void> struct GuardsNegativeShear : std::false_type {};
template <class Law>
struct GuardsNegativeShear<Law, std::void_t<decltype(Law::guards_negative_shear)>>
    : std::bool_constant<Law::guards_negative_shear> {};

inline int omp_thread() {
#ifdef _OPENMP
  return omp_get_thread_num();
#else
  return 0;
#endif
}

/// Deformations of bond b when the lattice has no shear springs (shear form "none").
inline BondDeformation normal_only_deformation(const BondSweepInput& in, std::size_t b) {
  const Bonds& B = *in.bonds;
  BondDeformation d;
  d.delta = normal_deformation(in.u, B.i[b], B.j[b], B.normal(b));
  d.kn = B.kn[b];
  d.ks = 0.0;
  d.length = B.length(b);
  d.time = in.time;
  d.dt = in.dt;
  return d;
}

/// Laws that are f_n = k_n delta everywhere declare `static constexpr bool linear = true`.
template <class Law, class = void> struct IsLinearLaw : std::false_type {};
template <class Law>
struct IsLinearLaw<Law, std::void_t<decltype(Law::linear)>> : std::bool_constant<Law::linear> {};

/// Laws whose tangent stiffness can exceed k_n declare `static double tangent_ratio(params)`.
template <class Law, class = void> struct HasTangentRatio : std::false_type {};
template <class Law>
struct HasTangentRatio<Law,
                       std::void_t<decltype(Law::tangent_ratio(std::declval<LawParameters>()))>>
    : std::true_type {};

template <class Law> class LawBondGroup final : public BondGroup {
public:
  LawBondGroup(std::size_t begin, std::size_t end, const LawParameters& p)
      : BondGroup(begin, end, p) {
    if constexpr (Law::stateful) state_.resize(end - begin);
  }

  void compute(const BondSweepInput& in, BondForces& out) override {
    // Shear form "none": normal springs only; the dashpots only where the scene asks for them.
    if (in.dashpot)
      in.strain ? sweep<true, true>(in, out) : sweep<false, true>(in, out);
    else
      in.strain ? sweep<true, false>(in, out) : sweep<false, false>(in, out);
  }

  double stored_energy(const BondSweepInput& in) const override {
    const long b0 = static_cast<long>(begin_), b1 = static_cast<long>(end_);
    double energy = 0;
    std::vector<unsigned char> near; // (output time only: a local copy is fine)
    if constexpr (GuardsNegativeShear<Law>::value) near = yielded_particles(in);
#pragma omp parallel for num_threads(in.threads) schedule(static) reduction(+ : energy)
    for (long b = b0; b < b1; ++b) {
      double s[3];
      BondDeformation d = in.strain ? bond_deformation(in, b, s) : normal_only_deformation(in, b);
      if constexpr (GuardsNegativeShear<Law>::value)
        d.near_yield = near[in.bonds->i[b]] || near[in.bonds->j[b]];
      typename Law::State scratch{};
      energy += Law::stored_energy(params_, state_for(b, scratch), d);
    }
    return energy;
  }

  double damage(std::size_t b) const override {
    if constexpr (Law::stateful) return Law::damage(state_[b - begin_]);
    return 0.0;
  }

  bool linear() const override {
    return IsLinearLaw<Law>::value;
  }

  double tangent_ratio() const override {
    if constexpr (HasTangentRatio<Law>::value) return Law::tangent_ratio(params_);
    return 1.0;
  }

  std::size_t broken_count() const override {
    std::size_t count = 0;
    if constexpr (Law::stateful)
      for (const auto& st : state_)
        count += Law::damage(st) >= 1.0 ? 1 : 0;
    return count;
  }

private:
  template <bool WithShear, bool WithDashpot>
  void sweep(const BondSweepInput& in, BondForces& out) {
    constexpr bool guard = GuardsNegativeShear<Law>::value;
    const long b0 = static_cast<long>(begin_), b1 = static_cast<long>(end_);
    double* f = out.packed.data();
    const double* ks = in.bonds->ks.data();
    double dissipated = 0, dashpot_work = 0;
    const unsigned char* near = nullptr;
    if constexpr (guard) {
      if (near_.empty()) near_ = yielded_particles(in);
      near = near_.data();
      newly_yielded_.resize(in.threads);
    }
#pragma omp parallel num_threads(in.threads) reduction(+ : dissipated, dashpot_work)
    {
      std::vector<int>* newly = nullptr;
      if constexpr (guard) {
        newly = &newly_yielded_[omp_thread()];
        newly->clear();
      }
#pragma omp for schedule(static)
      for (long b = b0; b < b1; ++b) {
        double s[3] = {0, 0, 0};
        BondDeformation d = WithShear ? bond_deformation(in, b, s) : normal_only_deformation(in, b);
        typename Law::State scratch{};
        typename Law::State& st = state_for(b, scratch);
        bool was_yielded = false;
        if constexpr (guard) {
          d.near_yield = near[in.bonds->i[b]] || near[in.bonds->j[b]];
          was_yielded = Law::yielded(st);
        }
        const SpringResponse r = Law::respond(params_, st, d);
        f[4 * b] = r.fn;
        if constexpr (WithDashpot) {
          const double w =
              normal_deformation(in.v, in.bonds->i[b], in.bonds->j[b], in.bonds->normal(b));
          // A broken bond is a contact that only pushes: its dashpot acts in compression only.
          bool acts = true;
          if constexpr (Law::stateful) acts = d.delta < 0 || Law::damage(st) < 1.0;
          const double w_prev = in.dashpot_rate[b], w_now = acts ? w : 0.0;
          f[4 * b] += in.dashpot[b] * w_now;
          dashpot_work += in.dashpot[b] * w_prev * 0.5 * (w_prev + w_now) * in.dt;
          in.dashpot_rate[b] = w_now;
        }
        if constexpr (WithShear) {
          const double k = r.shear_factor * ks[b];
          f[4 * b + 1] = k * s[0];
          f[4 * b + 2] = k * s[1];
          f[4 * b + 3] = k * s[2];
        }
        if constexpr (Law::stateful) dissipated += r.dissipated;
        if constexpr (guard)
          if (!was_yielded && Law::yielded(st)) newly->push_back(static_cast<int>(b));
      }
    }
    dissipated_ += dissipated;
    dashpot_dissipated_ += dashpot_work;
    // Yield is for good (D*, u_p* only grow): mark the particles of the newly yielded bonds after
    // the sweep, so that every bond of this update saw the same flags (any thread count).
    if constexpr (guard)
      for (const auto& list : newly_yielded_)
        for (int b : list)
          near_[in.bonds->i[b]] = near_[in.bonds->j[b]] = 1;
  }

  // Particles with a yielded bond of this group (from the states of the last update).
  std::vector<unsigned char> yielded_particles(const BondSweepInput& in) const {
    const Bonds& B = *in.bonds;
    int n = 0;
    for (std::size_t b = begin_; b < end_; ++b)
      n = std::max({n, B.i[b] + 1, B.j[b] + 1});
    std::vector<unsigned char> near(n, 0);
    fill_yielded(B, near);
    return near;
  }
  void fill_yielded(const Bonds& B, std::vector<unsigned char>& near) const {
    std::fill(near.begin(), near.end(), 0);
    for (std::size_t b = begin_; b < end_; ++b)
      if (Law::yielded(state_[b - begin_])) near[B.i[b]] = near[B.j[b]] = 1;
  }
  typename Law::State& state_for(long b, typename Law::State& scratch) {
    if constexpr (Law::stateful) return state_[b - begin_];
    return scratch;
  }
  const typename Law::State& state_for(long b, const typename Law::State& scratch) const {
    if constexpr (Law::stateful) return state_[b - begin_];
    return scratch;
  }
  std::vector<typename Law::State> state_;
  std::vector<unsigned char> near_;             // particles with a yielded bond of this group
  std::vector<std::vector<int>> newly_yielded_; // per thread, bonds that yielded in this update
};

/// A group of `law` (a name from known_laws()) over bonds [begin, end). Throws InputError for an
/// unknown law.
std::unique_ptr<BondGroup> make_bond_group(const std::string& law, std::size_t begin,
                                           std::size_t end, const LawParameters& p);

/// One group per law range of the lattice (Lattice::groups), body b with law[b] and params[b].
std::vector<std::unique_ptr<BondGroup>> make_bond_groups(const Lattice& lattice,
                                                         const std::vector<std::string>& law,
                                                         const std::vector<LawParameters>& params);

} // namespace sb::lattice
