// The matrix-free internal force f_i = sum_cells int sigma(u, v) : grad(phi_i) dx with MatrixFree
// + FEEvaluation (sum factorisation, no matrix), vector FE_Q(degree), Gauss quadrature with
// degree + 1 points per direction. Each cell batch holds cells of one body only (vectorisation
// categories = material_id, strict), so the law is chosen once per batch by std::visit and the
// point loop runs the law's inlined routine. Laws work in double: the quadrature-point gradient is
// unpacked lane by lane (Debian's VectorizedArray<double> has one lane anyway).
//
// Threads: deal.II 9.4 disables MatrixFree's own task parallelism when TBB is oneAPI (as in
// Debian), so apply() deals the cell batches out to MultithreadInfo::n_threads() threads in
// fixed chunks, round robin, each thread integrating into its own copy of the destination, and
// sums the copies (ghost entries included) before the MPI compress.
#pragma once

#include "continuum/material_model.hpp"

#include <deal.II/base/multithread_info.h>
#include <deal.II/base/vectorization.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/la_parallel_vector.h>
#include <deal.II/matrix_free/fe_evaluation.h>
#include <deal.II/matrix_free/matrix_free.h>

#include <cstdint>
#include <thread>
#include <vector>

namespace sb::continuum {

template <int degree> class InternalForceOperator {
public:
  using Vector = dealii::LinearAlgebra::distributed::Vector<double>;
  using VA = dealii::VectorizedArray<double>;
  static constexpr unsigned int n_q_1d = degree + 1;
  static constexpr unsigned int n_q_points = n_q_1d * n_q_1d * n_q_1d;

  void reinit(const dealii::Mapping<3>& mapping, const dealii::DoFHandler<3>& dof_handler,
              MaterialModel& model) {
    model_ = &model;
    constraints_.clear();
    constraints_.close();
    typename dealii::MatrixFree<3, double>::AdditionalData data;
    data.tasks_parallel_scheme = dealii::MatrixFree<3, double>::AdditionalData::none; // see above
    data.mapping_update_flags = dealii::update_gradients | dealii::update_JxW_values;
    const auto& tria = dof_handler.get_triangulation();
    data.cell_vectorization_category.assign(tria.n_active_cells(), 0);
    for (const auto& cell : tria.active_cell_iterators())
      if (cell->is_locally_owned())
        data.cell_vectorization_category[cell->active_cell_index()] = cell->material_id();
    data.cell_vectorization_categories_strict = true;
    mf_.reinit(mapping, dof_handler, constraints_, dealii::QGauss<1>(n_q_1d), data);

    const unsigned int width = VA::size();
    batch_cell_.assign(std::size_t(mf_.n_cell_batches()) * width, 0);
    batch_body_.assign(mf_.n_cell_batches(), 0);
    for (unsigned int b = 0; b < mf_.n_cell_batches(); ++b) {
      batch_body_[b] = mf_.get_cell_iterator(b, 0)->material_id();
      for (unsigned int l = 0; l < mf_.n_active_entries_per_cell_batch(b); ++l)
        batch_cell_[b * width + l] = mf_.get_cell_iterator(b, l)->active_cell_index();
    }
    batch_q_power_.assign(mf_.n_cell_batches(), 0.0);
    volumetric_strain_.assign(std::size_t(mf_.n_cell_batches()) * width * n_q_points, 0.0);
  }

  void initialize_dof_vector(Vector& v) const { mf_.initialize_dof_vector(v); }
  const dealii::MatrixFree<3, double>& matrix_free() const { return mf_; }

  /// f = internal force at displacement u and velocity v (v is read only for the viscosity, and
  /// not at all with opt.rate_from_history).
  void apply(const Vector& u, const Vector& v, Vector& f, const ForceOptions& opt) const {
    opt_ = opt;
    velocity_ = &v;
    const bool with_v = opt.viscosity && model_->viscosity().on && !opt.rate_from_history;
    if (with_v) v.update_ghost_values();
    const unsigned int n_batches = mf_.n_cell_batches();
    const unsigned int n_threads =
        std::min<unsigned int>(dealii::MultithreadInfo::n_threads(), 1 + n_batches / 256);
    if (n_threads <= 1) {
      mf_.cell_loop(&InternalForceOperator::cell_range, this, f, u, true);
    } else {
      u.update_ghost_values();
      thread_dst_.resize(n_threads - 1);
      f.zero_out_ghost_values(); // (the ghost state; the entries are zeroed below)
      for (auto& d : thread_dst_) {
        if (d.size() != f.size()) mf_.initialize_dof_vector(d);
        d.zero_out_ghost_values();
      }
      // Locally owned and ghost entries: what the cells write and the copies' sum reads.
      const unsigned int n_local = f.locally_owned_size() + f.get_partitioner()->n_ghost_indices();
      const auto destination = [&](unsigned int t) { return t == 0 ? &f : &thread_dst_[t - 1]; };
      std::vector<std::thread> pool;
      for (unsigned int t = 0; t < n_threads; ++t)
        pool.emplace_back([this, dst = destination(t), &u, t, n_threads, n_batches, n_local] {
          for (unsigned int i = 0; i < n_local; ++i) // each thread zeroes its own copy
            dst->local_element(i) = 0;
          for (unsigned int first = t * kChunk; first < n_batches; first += n_threads * kChunk)
            cell_range(mf_, *dst, u, {first, std::min(n_batches, first + kChunk)});
        });
      for (auto& th : pool)
        th.join();
      // The copies summed into f by the threads, each over its own range of entries (per entry
      // in copy order, as one thread would).
      pool.clear();
      for (unsigned int t = 0; t < n_threads; ++t)
        pool.emplace_back([this, &f, t, n_threads, n_local] {
          const unsigned int i0 = static_cast<unsigned int>(std::uint64_t(n_local) * t / n_threads),
                             i1 = static_cast<unsigned int>(std::uint64_t(n_local) * (t + 1) /
                                                            n_threads);
          for (const auto& d : thread_dst_)
            for (unsigned int i = i0; i < i1; ++i)
              f.local_element(i) += d.local_element(i);
        });
      for (auto& th : pool)
        th.join();
      f.compress(dealii::VectorOperation::add);
      u.zero_out_ghost_values();
    }
    if (with_v) v.zero_out_ghost_values();
  }

  /// Viscous dissipation rate of the last apply(), W (this rank's cells).
  double viscous_power() const {
    double p = 0;
    for (double x : batch_q_power_)
      p += x;
    return p;
  }

  /// Stored and dissipated energy of the laws at displacement u, J (this rank's cells).
  LawEnergy energy(const Vector& u) const {
    LawEnergy total;
    u.update_ghost_values();
    dealii::FEEvaluation<3, degree, n_q_1d, 3, double> phi(mf_);
    for (unsigned int b = 0; b < mf_.n_cell_batches(); ++b) {
      phi.reinit(b);
      phi.gather_evaluate(u, dealii::EvaluationFlags::gradients);
      std::visit(
          [&](const auto& m) {
            using Law = typename std::decay_t<decltype(m)>::LawType;
            for (unsigned int q = 0; q < n_q_points; ++q) {
              const auto grad = phi.get_gradient(q);
              const VA jxw = phi.JxW(q);
              for (unsigned int l = 0; l < mf_.n_active_entries_per_cell_batch(b); ++l) {
                const LawEnergy e = m.law.energy(lane(grad, l), state_of<Law>(m, b, l, q));
                const double w = jxw[l] * model_->cell_weight(batch_cell_[b * VA::size() + l]);
                total.stored += e.stored * w;
                total.dissipated += e.dissipated * w;
              }
            }
          },
          model_->bodies()[batch_body_[b]]);
    }
    u.zero_out_ghost_values();
    return total;
  }

private:
  // Batches are handed out in chunks, round robin: the batches are sorted by body, and a body's
  // law can cost three times another's (the rock bundle against Hooke), so contiguous ranges left
  // one thread with 60 % of the work on the headline. Fixed chunks keep the sums' order, and so
  // the result, independent of timing.
  static constexpr unsigned int kChunk = 64;

  static Tensor2 lane(const dealii::Tensor<2, 3, VA>& t, unsigned int l) {
    Tensor2 out;
    for (unsigned int i = 0; i < 3; ++i)
      for (unsigned int j = 0; j < 3; ++j)
        out[i][j] = t[i][j][l];
    return out;
  }

  template <class Law, class M>
  const typename Law::State& state_of(const M& m, unsigned int b, unsigned int l,
                                      unsigned int q) const {
    static const typename Law::State none{};
    if constexpr (Law::has_state)
      return m.states[model_->state_offset(batch_cell_[b * VA::size() + l]) + q];
    else
      return none;
  }

  void cell_range(const dealii::MatrixFree<3, double>& mf, Vector& dst, const Vector& src,
                  const std::pair<unsigned int, unsigned int>& range) const {
    dealii::FEEvaluation<3, degree, n_q_1d, 3, double> phi(mf), phi_v(mf);
    for (unsigned int b = range.first; b < range.second; ++b)
      std::visit([&](auto& m) { cell_batch(m, phi, phi_v, b, dst, src); },
                 model_->bodies()[batch_body_[b]]);
  }

  template <class M>
  void cell_batch(M& m, dealii::FEEvaluation<3, degree, n_q_1d, 3, double>& phi,
                  dealii::FEEvaluation<3, degree, n_q_1d, 3, double>& phi_v, unsigned int b,
                  Vector& dst, const Vector& src) const {
    using Law = typename M::LawType;
    const ForceOptions& opt = opt_;
    const auto& visc = model_->viscosity();
    const bool viscous = opt.viscosity && visc.on;
    const bool with_v = viscous && !opt.rate_from_history; // else the rate from the strain history
    const unsigned int lanes = mf_.n_active_entries_per_cell_batch(b);
    phi.reinit(b);
    phi.gather_evaluate(src, dealii::EvaluationFlags::gradients);
    if (with_v) {
      phi_v.reinit(b);
      phi_v.gather_evaluate(*velocity_, dealii::EvaluationFlags::gradients);
    }
    double length[VA::size()] = {}, q_power = 0;
    unsigned int cell[VA::size()] = {};
    for (unsigned int l = 0; l < lanes; ++l) {
      cell[l] = batch_cell_[b * VA::size() + l];
      length[l] = model_->cell_length(cell[l]);
    }
    // A coupling's overlap: the cells' share of the energy (MaterialModel::set_cell_weights).
    const bool weighted = model_->weighted();
    VA weight = 1.0;
    if (weighted)
      for (unsigned int l = 0; l < lanes; ++l)
        weight[l] = model_->cell_weight(cell[l]);
    std::array<double, 6> mean[VA::size()] = {};
    double volume[VA::size()] = {}, damage[VA::size()] = {};
    typename Law::State scratch{};
    for (unsigned int q = 0; q < n_q_points; ++q) {
      const auto grad = phi.get_gradient(q);
      dealii::Tensor<2, 3, VA> grad_v;
      if (with_v) grad_v = phi_v.get_gradient(q);
      const VA jxw = phi.JxW(q);
      dealii::Tensor<2, 3, VA> sigma;
      for (unsigned int l = 0; l < lanes; ++l) {
        const auto& old = state_of<Law>(m, b, l, q);
        typename Law::State* updated = &scratch;
        if constexpr (Law::has_state)
          if (opt.commit) updated = &m.states[model_->state_offset(cell[l]) + q];
        double& vol_prev = volumetric_strain_[(std::size_t(b) * VA::size() + l) * n_q_points + q];
        const double vol = grad[0][0][l] + grad[1][1][l] + grad[2][2][l];
        double rate = 0;
        if (with_v)
          rate = grad_v[0][0][l] + grad_v[1][1][l] + grad_v[2][2][l];
        else if (viscous)
          rate = (vol - vol_prev) / opt.dt;
        if (opt.commit) vol_prev = vol;
        const PointStress ps =
            evaluate_point(m.law, old, *updated, lane(grad, l), rate, length[l], visc, opt);
        // sigma_total = sigma - q I into the lane, entry by entry (raw entries xx yy zz xy xz yz)
        const Sym2& s = ps.material;
        for (unsigned int d = 0; d < 3; ++d)
          sigma[d][d][l] = s.access_raw_entry(d) - ps.q;
        sigma[0][1][l] = sigma[1][0][l] = s.access_raw_entry(3);
        sigma[0][2][l] = sigma[2][0][l] = s.access_raw_entry(4);
        sigma[1][2][l] = sigma[2][1][l] = s.access_raw_entry(5);
        q_power += ps.q_power * jxw[l] * (weighted ? weight[l] : 1.0);
        if (opt.record_stress) {
          const double w = jxw[l];
          for (unsigned int k = 0; k < 6; ++k)
            mean[l][k] += w * s.access_raw_entry(k);
          volume[l] += w;
          damage[l] += w * m.law.damage(*updated);
        }
      }
      if (weighted) sigma *= weight;
      phi.submit_gradient(sigma, q);
    }
    phi.integrate_scatter(dealii::EvaluationFlags::gradients, dst);
    batch_q_power_[b] = q_power;
    if (opt.record_stress)
      for (unsigned int l = 0; l < lanes; ++l) {
        const int slot = model_->record_slots()[cell[l]];
        for (int k = 0; k < 6; ++k)
          model_->recorded_stress()[slot][k] = mean[l][k] / volume[l];
        model_->recorded_damage()[slot] = damage[l] / volume[l];
      }
  }

  dealii::MatrixFree<3, double> mf_;
  dealii::AffineConstraints<double> constraints_;
  MaterialModel* model_ = nullptr;
  std::vector<unsigned int> batch_cell_; // active cell index of (batch, lane)
  std::vector<unsigned int> batch_body_;
  mutable ForceOptions opt_;
  mutable const Vector* velocity_ = nullptr;
  mutable std::vector<double> batch_q_power_;
  mutable std::vector<double> volumetric_strain_; // tr eps per (batch, lane, point), last commit
  mutable std::vector<Vector> thread_dst_;        // per-thread destinations beyond the first
};

} // namespace sb::continuum
