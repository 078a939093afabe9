// The bonds of one body, updated by that body's law. The pipeline (bonded_forces.hpp) holds a
// list of groups and calls each thread's share of every group inside one parallel region (a few
// virtual calls per group per step, no barrier between groups); inside, LawBondGroup<Law> is a
// plain loop over the group's bonds with the law inlined, so an elastic body pays nothing for
// damage or rate state, and the loop names no concrete law (nor the dashpots a scene may add).
// One pass per bond: the deformations, the law, and the bond's force added to both particles
// (and its shear stress to both H for the conservative shear), split between threads without
// write conflicts by thread_partition.hpp.
#pragma once

#include "lattice/bond_kinematics.hpp"
#include "lattice/lattice.hpp"
#include "lattice/law_parameters.hpp"
#include "lattice/spring_response.hpp"
#include "lattice/thread_partition.hpp"
#include "workbench/input/lattice_settings.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace sb::lattice {

/// Per-bond results of a sweep: normal force f_n (tension > 0) and shear force f_s = k_s s
/// (3 per bond), both as acting on the bond's first particle i.
/// Stored packed, 4 per recorded bond (f_n, f_s): every bond in bond order (resize), or only the
/// bonds record() names, in bond order (a run's gauges: the sweep then stores 32 bytes per step
/// for those alone, not for every bond, and holds one bit per bond for the map, with each 64-bond
/// word's count of rows before it; none: no map at all).
struct BondForces {
  std::vector<double> packed;
  // With `every` false: bond b recorded when bit b % 64 of word b / 64 is set (empty: none).
  std::vector<std::uint64_t> recorded;
  std::vector<int> rows_before; // per word of `recorded`, the rows of the bonds before it
  std::size_t mapped = 0;       // bonds the map covers (0: none recorded)
  bool every = true;            // every bond recorded, bond b in row b
  void resize(std::size_t bonds) {
    every = true;
    recorded.clear();
    rows_before.clear();
    mapped = 0;
    packed.assign(4 * bonds, 0.0);
  }
  void record(std::size_t bonds, const std::vector<int>& which);
  /// True when the rows are laid out for a lattice of `bonds` bonds.
  bool sized_for(std::size_t bonds) const {
    return every ? packed.size() == 4 * bonds : recorded.empty() || mapped == bonds;
  }
  /// Bond -> row in packed, -1 when not recorded; a copy a sweep keeps in registers.
  struct RowMap {
    bool every;
    const std::uint64_t* recorded; // null: none recorded
    const int* rows_before;
    long operator()(std::size_t b) const {
      if (every) return static_cast<long>(b);
      if (!recorded) return -1;
      const std::uint64_t word = recorded[b / 64], below = (std::uint64_t{1} << (b % 64)) - 1;
      if (!((word >> (b % 64)) & 1)) return -1;
      return rows_before[b / 64] + __builtin_popcountll(word & below);
    }
  };
  RowMap row_map() const {
    return {every, recorded.empty() ? nullptr : recorded.data(), rows_before.data()};
  }
  /// The row of bond b; throws std::logic_error for a bond that is not recorded.
  std::size_t row(std::size_t b) const;
  double fn(std::size_t b) const { return packed[4 * row(b)]; }
  const double* fs(std::size_t b) const { return &packed[4 * row(b) + 1]; }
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

/// Where a sweep puts its results: the recorded bonds' f_n, f_s, and the particle sums it adds to.
///  - force[3p..] += the bonded force: +-f_n n for both shear forms and none, and +-f_s too for
///    `paper` (the seed's reading of Eq. 4: +f_s on i, -f_s on j);
///  - hstress[6p..] += H_p = 1/2 sum_{b at p} T_b, T_b = l sym(f_s (x) n), for `conservative`
///    (the multi-body shear force comes from H afterwards, force_gather.hpp); null otherwise.
struct BondTargets {
  BondForces* bonds = nullptr;
  double* force = nullptr;
  double* hstress = nullptr;
  ShearForm form = ShearForm::none; // none: no shear springs (in.strain is null)
};

class BondGroup {
public:
  BondGroup(std::size_t begin, std::size_t end, const LawParameters& p)
      : begin_(begin), end_(end), params_(p) {}
  virtual ~BondGroup() = default;
  /// One update of the group's bonds at the current deformation, in three calls: prepare() on
  /// one thread, then sweep_owned() by every thread t of `part` (inside one parallel region),
  /// then sweep_cross() and finish() on one thread (the bonds whose j another thread owns, then
  /// the law history's bookkeeping). Advances the law history; writes and adds to `out`.
  virtual void prepare(const BondSweepInput& in, const ThreadPartition& part) = 0;
  virtual void sweep_owned(const BondSweepInput& in, const BondTargets& out, int t) = 0;
  virtual void sweep_cross(const BondSweepInput& in, const BondTargets& out) = 0;
  virtual void finish() = 0;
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

/// What a bond's deformations read, as plain pointers taken once per sweep: the sweep's stores
/// (forces, H, law history) could alias a vector's or an input's fields, so the compiler would
/// load those again for every bond.
struct BondArrays {
  const int *i, *j;
  const BondScalar *geometry, *kn, *ks;
  const float* threshold_factor; // null: every factor 1
  const double *u, *strain;
  double time, dt;
  static BondArrays of(const BondSweepInput& in) {
    const Bonds& B = *in.bonds;
    return {
        B.i.data(),  B.j.data(),  B.geometry.data(),
        B.kn.data(), B.ks.data(), B.threshold_factor.empty() ? nullptr : B.threshold_factor.data(),
        in.u,        in.strain,   in.time,
        in.dt};
  }
};

/// Deformations of bond b's normal spring with u_i = ui, u_j = uj and its normal n (no shear
/// springs: k_s = 0).
[[gnu::always_inline]] inline BondDeformation normal_only_deformation(const BondArrays& A, long b,
                                                                      v4d ui, v4d uj, v4d n) {
  BondDeformation d;
  d.delta = normal_deformation(ui, uj, n);
  d.kn = A.kn[b];
  d.ks = 0.0;
  d.length = A.geometry[4 * b + 3];
  if (A.threshold_factor) d.normal_factor = A.threshold_factor[b];
  d.time = A.time;
  d.dt = A.dt;
  return d;
}

/// Deformations of both springs of bond b; s receives the shear deformation vector (lanes x, y,
/// z).
[[gnu::always_inline]] inline BondDeformation bond_deformation(const BondArrays& A, long b, v4d ui,
                                                               v4d uj, v4d n, v4d& s) {
  BondDeformation d = normal_only_deformation(A, b, ui, uj, n);
  s = shear_deformation(A.strain + 6 * A.i[b], A.strain + 6 * A.j[b], n, d.length);
  d.shear2 = dot3(s, s);
  d.ks = A.ks[b];
  return d;
}

/// Both, at the input's displacements (the shear one when the input has strains).
[[gnu::always_inline]] inline BondDeformation bond_deformation(const BondSweepInput& in, long b,
                                                               v4d& s) {
  const BondArrays A = BondArrays::of(in);
  const v4d ui = load3(in.u + 3 * A.i[b]), uj = load3(in.u + 3 * A.j[b]);
  const v4d n = load3_of4(A.geometry + 4 * b);
  s = splat(0.0);
  return in.strain ? bond_deformation(A, b, ui, uj, n, s)
                   : normal_only_deformation(A, b, ui, uj, n);
}

/// Laws that switch off negative shear springs near yielded bonds declare
/// `static constexpr bool guards_negative_shear = true` and `static bool yielded(const State&)`.
template <class Law, class = void> struct GuardsNegativeShear : std::false_type {};
template <class Law>
struct GuardsNegativeShear<Law, std::void_t<decltype(Law::guards_negative_shear)>>
    : std::bool_constant<Law::guards_negative_shear> {};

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

  void prepare(const BondSweepInput& in, const ThreadPartition& part) override {
    if (!split_.made_for_this(*in.bonds, part))
      split_ = BondSplit::make(*in.bonds, begin_, end_, part);
    bi_ = in.bonds->i.data(); // (for finish())
    bj_ = in.bonds->j.data();
    tally_.resize(part.threads() + 1); // the last: the cross bonds
    for (Tally& t : tally_) {
      t.dissipated = t.dashpot_work = 0;
      t.newly_yielded.clear(); // (keeps its buffer: no allocation in the time loop)
    }
    if constexpr (GuardsNegativeShear<Law>::value)
      if (near_.empty()) near_ = yielded_particles(in);
  }

  void sweep_owned(const BondSweepInput& in, const BondTargets& out, int t) override {
    for (const BondSplit::Segment& seg : split_.segments[t])
      dispatch(in, out, seg.begin, seg.end, nullptr, seg.owned_end, tally_[t]);
  }

  void sweep_cross(const BondSweepInput& in, const BondTargets& out) override {
    const long n = static_cast<long>(split_.cross.size());
    dispatch(in, out, 0, n, split_.cross.data(), std::numeric_limits<int>::max(), tally_.back());
  }

  void finish() override {
    for (const Tally& t : tally_) {
      dissipated_ += t.dissipated;
      dashpot_dissipated_ += t.dashpot_work;
    }
    // Yield is for good (D*, u_p* only grow): mark the particles of the newly yielded bonds after
    // the sweep, so that every bond of this update saw the same flags (any thread count).
    if constexpr (GuardsNegativeShear<Law>::value)
      for (const Tally& t : tally_)
        for (int b : t.newly_yielded)
          near_[bi_[b]] = near_[bj_[b]] = 1;
  }

  double stored_energy(const BondSweepInput& in) const override {
    const long b0 = static_cast<long>(begin_), b1 = static_cast<long>(end_);
    double energy = 0;
    std::vector<unsigned char> near; // (output time only: a local copy is fine)
    if constexpr (GuardsNegativeShear<Law>::value) near = yielded_particles(in);
#pragma omp parallel for num_threads(in.threads) schedule(static) reduction(+ : energy)
    for (long b = b0; b < b1; ++b) {
      v4d s;
      BondDeformation d = bond_deformation(in, b, s);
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
  // The far end j of a bond is a neighbour in space but not always in memory (a space-filling
  // curve jumps): its displacement, strain, force and H are fetched this many bonds ahead.
  static constexpr long kPrefetch = 12;
  template <ShearForm Form>
  static void prefetch_particle(const BondSweepInput& in, const BondTargets& out, int j) {
    __builtin_prefetch(in.u + 3 * j);
    __builtin_prefetch(out.force + 3 * j, 1);
    if constexpr (Form != ShearForm::none) __builtin_prefetch(in.strain + 6 * j);
    if constexpr (Form == ShearForm::conservative) __builtin_prefetch(out.hstress + 6 * j, 1);
  }

  // What one thread's part of a sweep adds up besides the forces (its own cache line).
  struct alignas(64) Tally {
    double dissipated = 0, dashpot_work = 0;
    std::vector<int> newly_yielded; // bonds that yielded in this update
  };

  void dispatch(const BondSweepInput& in, const BondTargets& out, long k0, long k1, const int* list,
                int owned_end, Tally& tally) {
    const bool dash = in.dashpot != nullptr;
    switch (in.strain ? out.form : ShearForm::none) {
    case ShearForm::conservative:
      return dash ? run<ShearForm::conservative, true>(in, out, k0, k1, list, owned_end, tally)
                  : run<ShearForm::conservative, false>(in, out, k0, k1, list, owned_end, tally);
    case ShearForm::paper:
      return dash ? run<ShearForm::paper, true>(in, out, k0, k1, list, owned_end, tally)
                  : run<ShearForm::paper, false>(in, out, k0, k1, list, owned_end, tally);
    case ShearForm::none:
      return dash ? run<ShearForm::none, true>(in, out, k0, k1, list, owned_end, tally)
                  : run<ShearForm::none, false>(in, out, k0, k1, list, owned_end, tally);
    }
  }

  // The sweep compiled twice (lattice/vec4.hpp): 4-wide operations as AVX2 instructions where the
  // CPU has them, else as SSE2 pairs; the same bits either way.
  template <ShearForm Form, bool WithDashpot>
  void run(const BondSweepInput& in, const BondTargets& out, long k0, long k1, const int* list,
           int owned_end, Tally& tally) {
    if (cpu_has_avx2())
      sweep_avx2<Form, WithDashpot>(in, out, k0, k1, list, owned_end, tally);
    else
      sweep<Form, WithDashpot>(in, out, k0, k1, list, owned_end, tally);
  }
  template <ShearForm Form, bool WithDashpot>
  __attribute__((target("avx2"))) void sweep_avx2(const BondSweepInput& in, const BondTargets& out,
                                                  long k0, long k1, const int* list, int owned_end,
                                                  Tally& tally) {
    sweep<Form, WithDashpot>(in, out, k0, k1, list, owned_end, tally);
  }

  // Bonds list[k] (or k itself without a list) for k in [k0, k1), skipping those whose j is at or
  // beyond owned_end (a later thread's). Consecutive bonds of the same i keep i's sums in
  // registers (a store per bond would chain each bond on the previous one's).
  template <ShearForm Form, bool WithDashpot>
  SB_INLINE void sweep(const BondSweepInput& in, const BondTargets& out, long k0, long k1,
                       const int* list, int owned_end, Tally& tally) {
    constexpr bool guard = GuardsNegativeShear<Law>::value;
    constexpr bool with_shear = Form != ShearForm::none;
    const BondArrays A = BondArrays::of(in);
    const int* bi = A.i;
    const int* bj = A.j;
    const BondScalar* ks = A.ks;
    const LawParameters p = params_; // a local: no store of the sweep can alias it (one copy,
    // with its shared_ptr's count, per segment: a few per step)
    // The group's histories (state_for()'s, as a local pointer; null for a stateless law).
    typename Law::State* state = Law::stateful ? state_.data() : nullptr;
    const long first = static_cast<long>(begin_);
    double* f = out.bonds->packed.data();
    const BondForces::RowMap row_of = out.bonds->row_map();
    double* F = out.force;
    double* H = out.hstress;
    const unsigned char* near = nullptr;
    if constexpr (guard) near = near_.data();
    double dissipated = 0, dashpot_work = 0;
    long k = k0;
    while (k < k1) {
      const int i = bi[list ? list[k] : k];
      const v4d ui = load3(A.u + 3 * i);
      // i's sums, in registers: F_i, and H_i as (xx yy zz yz) and (-, -, xz, xy).
      v4d Fi = splat(0.0), Hi_lo = splat(0.0), Hi_hi = splat(0.0);
      for (; k < k1; ++k) {
        const long b = list ? list[k] : k;
        if (bi[b] != i) break;
        const int j = bj[b];
        if (!list && k + kPrefetch < k1) prefetch_particle<Form>(in, out, bj[k + kPrefetch]);
        if (j >= owned_end) continue;
        const v4d uj = load3(A.u + 3 * j);
        const BondScalar* g = A.geometry + 4 * b; // n, l
        const v4d n = load3_of4(g);
        v4d s = splat(0.0);
        BondDeformation d = with_shear ? bond_deformation(A, b, ui, uj, n, s)
                                       : normal_only_deformation(A, b, ui, uj, n);
        typename Law::State scratch{};
        typename Law::State& st = state ? state[b - first] : scratch;
        bool was_yielded = false;
        if constexpr (guard) {
          d.near_yield = near[i] || near[j];
          was_yielded = Law::yielded(st);
        }
        const SpringResponse r = Law::respond(p, st, d);
        double fn = r.fn;
        if constexpr (WithDashpot) {
          const double w = normal_deformation(load3(in.v + 3 * i), load3(in.v + 3 * j), n);
          // A broken bond is a contact that only pushes: its dashpot acts in compression only.
          bool acts = true;
          if constexpr (Law::stateful) acts = d.delta < 0 || Law::damage(st) < 1.0;
          const double w_prev = in.dashpot_rate[b], w_now = acts ? w : 0.0;
          fn += in.dashpot[b] * w_now;
          dashpot_work += in.dashpot[b] * w_prev * 0.5 * (w_prev + w_now) * in.dt;
          in.dashpot_rate[b] = w_now;
        }
        if constexpr (Law::stateful) dissipated += r.dissipated;
        if constexpr (guard)
          if (!was_yielded && Law::yielded(st)) tally.newly_yielded.push_back(static_cast<int>(b));
        v4d Fb = splat(fn) * n; // the bond's force on i
        v4d fs = splat(0.0);    // its shear spring's force f_s
        if constexpr (with_shear) {
          fs = splat(r.shear_factor * ks[b]) * s;
          if constexpr (Form == ShearForm::paper) Fb += fs;
          if constexpr (Form == ShearForm::conservative) {
            // 1/2 T_b = 1/2 l sym(f_s (x) n): the same for both ends (f_s and n flip together);
            // diagonal h f_s,a n_a, off-diagonal (h / 2) (f_s,a n_b + f_s,b n_a), h = l / 2.
            const double h = 0.5 * g[3];
            const v4d diagonal = (splat(h) * fs) * n;
            const v4d off =
                splat(0.5 * h) *
                (__builtin_shuffle(fs, v4l{1, 0, 0, 3}) * __builtin_shuffle(n, v4l{2, 2, 1, 3}) +
                 __builtin_shuffle(fs, v4l{2, 2, 1, 3}) * __builtin_shuffle(n, v4l{1, 0, 0, 3}));
            // (xx yy zz yz) and, for entries 2-5, (-0, -0, xz, xy): -0 adds exactly nothing.
            const v4d t_lo = __builtin_shuffle(diagonal, off, v4l{0, 1, 2, 4});
            const v4d t_hi = __builtin_shuffle(off, splat(-0.0), v4l{4, 5, 1, 2});
            double* Hj = H + 6 * j;
            const v4d hj_lo = load4(Hj) + t_lo, hj_hi = load4(Hj + 2) + t_hi;
            store4(Hj + 2, hj_hi);
            store4(Hj, hj_lo); // (after: entries 2, 3 are hj_lo's)
            Hi_lo += t_lo;
            Hi_hi += t_hi;
          }
        }
        if (const long row = row_of(b); row >= 0) {
          f[4 * row] = fn;
          for (int c = 0; c < 3; ++c)
            f[4 * row + 1 + c] = fs[c];
        }
        double* Fj = F + 3 * j;
        for (int a = 0; a < 3; ++a)
          Fj[a] -= Fb[a];
        Fi += Fb;
      }
      for (int a = 0; a < 3; ++a)
        F[3 * i + a] += Fi[a];
      if constexpr (Form == ShearForm::conservative) {
        for (int c = 0; c < 4; ++c)
          H[6 * i + c] += Hi_lo[c];
        H[6 * i + 4] += Hi_hi[2];
        H[6 * i + 5] += Hi_hi[3];
      }
    }
    tally.dissipated += dissipated;
    tally.dashpot_work += dashpot_work;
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
  std::vector<unsigned char> near_; // particles with a yielded bond of this group
  BondSplit split_;                 // the group's bonds per thread
  std::vector<Tally> tally_;        // per thread, then the cross bonds'
  const int *bi_ = nullptr, *bj_ = nullptr;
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
