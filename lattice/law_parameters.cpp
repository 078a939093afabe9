#include "lattice/law_parameters.hpp"

#include "workbench/base/error.hpp"

#include <fmt/format.h>

namespace sb::lattice {

LawParameters resolve_law_parameters(const Body& body, const std::string& law, double d) {
  if (!is_known_law(law))
    throw InputError(fmt::format("bodies.{}.lattice_law = '{}': expected one of {}", body.name, law,
                                 known_laws()));
  LawParameters p;
  const auto& raw = body.material.lattice;
  const auto& st = body.material.strength;
  const double E = body.elastic.E;
  // u* = sigma d / E: the deformation at which a spring of the lattice carries the strength.
  const auto from_strength = [&](const std::optional<double>& sigma) {
    return sigma ? *sigma * d / E : LawParameters::never;
  };
  if (law == "elastic") return p;
  p.un_star = raw.un_star ? *raw.un_star : from_strength(st.tensile);
  p.us_star = raw.us_star ? *raw.us_star : from_strength(st.shear);
  if (law == "brittle") return p;

  const auto where = [&](const char* key) {
    return fmt::format("bodies.{} (card {}): lattice law '{}' needs lattice.{}", body.name,
                       body.material.file.string(), law, key);
  };
  if (raw.uc1)
    p.uc1 = *raw.uc1;
  else if (st.compressive)
    p.uc1 = from_strength(st.compressive);
  else
    throw InputError(where("uc1") + " or strength.compressive");
  if (raw.uc2) p.uc2 = *raw.uc2;
  if (raw.beta_c1) p.beta_c1 = *raw.beta_c1;
  if (raw.beta_c2) p.beta_c2 = *raw.beta_c2;
  if (raw.lambda_dp) p.lambda_dp = *raw.lambda_dp;
  if (!(p.uc1 > 0) || !(p.uc2 > p.uc1))
    throw InputError(fmt::format("bodies.{}: hydro law needs 0 < uc1 < uc2 (got uc1 = {} m, "
                                 "uc2 = {} m)",
                                 body.name, p.uc1, p.uc2));
  if (p.lambda_dp < 0 || p.lambda_dp > 1)
    throw InputError(fmt::format("bodies.{}: lattice.lambda_dp = {}: expected 0 <= lambda_dp <= 1",
                                 body.name, p.lambda_dp));
  if (p.beta_c1 > 1 || p.beta_c2 > 1)
    throw InputError(fmt::format("bodies.{}: beta_c1 = {}, beta_c2 = {}: the hydro law needs "
                                 "beta <= 1 (a yield cannot stiffen the spring)",
                                 body.name, p.beta_c1, p.beta_c2));
  if (law == "hydro") return p;

  if (!raw.v_ref) throw InputError(where("v_ref"));
  if (!raw.alpha) throw InputError(where("alpha"));
  p.v_ref = *raw.v_ref;
  p.rate_alpha = *raw.alpha;
  if (!(p.v_ref > 0) || !(p.rate_alpha > 0))
    throw InputError(fmt::format("bodies.{}: hydro_rate needs v_ref > 0 and alpha > 0 (got {} "
                                 "m/s, {})",
                                 body.name, p.v_ref, p.rate_alpha));
  return p;
}

} // namespace sb::lattice
