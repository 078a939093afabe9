#include "continuum/material_point.hpp"

#include "continuum/law_registry.hpp"
#include "workbench/base/error.hpp"

#include <cmath>
#include <fmt/format.h>

namespace sb::continuum {

std::vector<MaterialSample> drive_material_point(const sb::Body& body, const LawContext& ctx,
                                                 StrainPathKind kind,
                                                 const StrainSchedule& schedule) {
  const BodyMaterial material = ContinuumLaws::make(body, ctx);
  const std::array<double, 9> G0 = path_gradient(kind);
  std::vector<MaterialSample> out;
  std::visit(
      [&](const auto& m) {
        using Law = typename std::decay_t<decltype(m)>::LawType;
        typename Law::State state{}, next{};
        for (std::size_t k = 0; k < schedule.time.size(); ++k) {
          Tensor2 grad_u;
          for (unsigned int a = 0; a < 3; ++a)
            for (unsigned int c = 0; c < 3; ++c)
              grad_u[a][c] = schedule.strain[k] * G0[3 * a + c];
          PointStep step;
          step.time = schedule.time[k];
          step.dt = k > 0 ? schedule.time[k] - schedule.time[k - 1] : 0.0;
          next = state;
          const Sym2 s = m.law.stress(grad_u, state, next, step);
          state = next;
          MaterialSample sample;
          sample.time = step.time;
          sample.strain = schedule.strain[k];
          // Voigt order of the driver: xx yy zz yz xz xy.
          sample.stress = {s[0][0], s[1][1], s[2][2], s[1][2], s[0][2], s[0][1]};
          sample.damage = m.law.damage(state);
          for (double v : sample.stress)
            if (!std::isfinite(v))
              throw RunError(fmt::format("material point of body '{}' (continuum law '{}'): "
                                         "non-finite stress at path strain {:.4g}",
                                         body.name, Law::name, sample.strain));
          out.push_back(sample);
        }
      },
      material);
  return out;
}

} // namespace sb::continuum
