#include "continuum/material_model.hpp"

#include "workbench/base/error.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace sb::continuum {

void MaterialModel::build(const sb::Scene& scene, const std::vector<std::string>& mesh_body_names,
                          const dealii::Triangulation<3>& tria, unsigned int degree,
                          unsigned int n_q) {
  viscosity_ = {scene.continuum.viscosity, scene.continuum.viscosity_linear,
                scene.continuum.viscosity_quadratic};
  const LawContext ctx = law_context(scene);
  bodies_.clear();
  for (const auto& name : mesh_body_names) {
    const sb::Body* body = nullptr;
    for (const auto& b : scene.bodies)
      if (b.name == name) body = &b;
    if (!body)
      throw sb::InputError(fmt::format("continuum: mesh body '{}' has no material in the scene "
                                       "(every physical volume needs a [bodies.{}] entry)",
                                       name, name));
    bodies_.push_back(ContinuumLaws::make(*body, ctx));
  }
  for (const auto& b : scene.bodies) {
    bool found = false;
    for (const auto& name : mesh_body_names)
      found = found || name == b.name;
    if (!found)
      throw sb::InputError(fmt::format("continuum: body '{}' is not a physical volume of the "
                                       "geometry {}",
                                       b.name, scene.geometry.string()));
  }

  const unsigned int n_cells = tria.n_active_cells();
  state_offset_.assign(n_cells, 0);
  cell_length_.assign(n_cells, 0.0);
  record_slot_.assign(n_cells, -1);
  recorded_stress_.clear();
  recorded_damage_.clear();
  std::vector<unsigned int> count(bodies_.size(), 0);
  for (const auto& cell : tria.active_cell_iterators()) {
    if (cell->is_artificial()) continue;
    cell_length_[cell->active_cell_index()] = std::cbrt(cell->measure()) / degree;
    if (!cell->is_locally_owned()) continue;
    record_slot_[cell->active_cell_index()] = static_cast<int>(recorded_stress_.size());
    recorded_stress_.push_back({});
    recorded_damage_.push_back(0.0);
    const unsigned int body = cell->material_id();
    state_offset_[cell->active_cell_index()] = count.at(body)++ * n_q;
  }
  for (unsigned int b = 0; b < bodies_.size(); ++b)
    std::visit(
        [&](auto& m) {
          using Law = typename std::decay_t<decltype(m)>::LawType;
          if constexpr (Law::has_state) m.states.assign(std::size_t(count[b]) * n_q, {});
        },
        bodies_[b]);
}

double MaterialModel::wave_speed(unsigned int body) const {
  return std::visit([](const auto& m) { return m.law.wave_speed(); }, bodies_.at(body));
}
double MaterialModel::tangent_ratio() const {
  double r = 1.0;
  for (const auto& b : bodies_)
    r = std::max(r, std::visit([](const auto& m) { return m.law.tangent_ratio(); }, b));
  return r;
}
double MaterialModel::density(unsigned int body) const {
  return std::visit([](const auto& m) { return m.law.density(); }, bodies_.at(body));
}
std::size_t MaterialModel::state_bytes() const {
  std::size_t bytes = 0;
  for (const auto& b : bodies_)
    std::visit([&](const auto& m) { bytes += m.states.capacity() * sizeof(m.states[0]); }, b);
  return bytes;
}

std::string MaterialModel::law_name(unsigned int body) const {
  return std::visit([](const auto& m) { return std::string(m.law.name); }, bodies_.at(body));
}

} // namespace sb::continuum
