#include "lattice/lattice_run.hpp"

#include "lattice/fabric_correction.hpp"
#include "lattice/lattice_checks.hpp"
#include "lattice/lattice_model.hpp"
#include "lattice/law_parameters.hpp"
#include "lattice/threshold_equalization.hpp"
#include "workbench/run/driver.hpp"

#include <fmt/format.h>

namespace sb::lattice {
std::vector<std::string> validate(const Scene& scene) {
  for (const auto& b : scene.bodies) // law parameters scale with d; their checks do not
    resolve_law_parameters(b, b.lattice_law.empty() ? "elastic" : b.lattice_law,
                           scene.lattice.particle_size);
  return scene_warnings(scene);
}

nlohmann::json describe(const Scene& scene, const std::filesystem::path& cache_dir) {
  LatticeModel model(scene, cache_dir, 1);
  model.setup();
  return model.description();
}

std::string describe_text(const Scene& scene, const std::filesystem::path& cache_dir) {
  const nlohmann::json j = describe(scene, cache_dir);
  std::string out;
  out += fmt::format(
      "  lattice at d = {:.3f} mm, realization {} ({} alpha, {} shear): {} particles, {} bonds; "
      "dt = {:.4g} ns ({:.4g} ns in contact), about {} steps\n",
      j["particle_size_m"].get<double>() * 1e3, j["realization"].get<long>(),
      j["alpha_mode"].get<std::string>(), j["shear_form"].get<std::string>(),
      j["particles"].get<size_t>(), j["bonds"].get<size_t>(),
      j["time_step"]["dt_s"].get<double>() * 1e9, j["dt_in_contact_s"].get<double>() * 1e9,
      j["steps_estimate"].get<long>());
  out += fmt::format("    mean bond length {:.3f} mm, mean nearest spacing {:.3f} mm (requested "
                     "d = {:.3f} mm is the tet mesh size)\n",
                     j["mean_bond_length_m"].get<double>() * 1e3,
                     j["mean_nearest_spacing_m"].get<double>() * 1e3,
                     j["particle_size_m"].get<double>() * 1e3);
  // (the length the laws were resolved with: the same for every body)
  const auto& at = j["bodies"].at(0)["law_parameters"]["thresholds_at_length_m"];
  const bool equalized = j.contains("threshold_equalization");
  if (!at.is_null())
    out += fmt::format("    deformation thresholds per bond: the card's u* x l / {:.4f} mm "
                       "(lattice.thresholds = \"{}\": every bond at the strain u* / {:.4f} mm, "
                       "continuum.bond_length{})\n",
                       at.get<double>() * 1e3, j["thresholds"].get<std::string>(),
                       at.get<double>() * 1e3,
                       equalized ? "; the normal ones also x the bond's ratio below" : "");
  if (equalized) {
    const auto& e = j["threshold_equalization"];
    out += fmt::format("    equalized: each bond's u_c1, u_c2, u_n*, v_ref also x its strain over "
                       "the applied one in a relaxed hydrostatic strain: mean {:.3f}, sd {:.3f}, "
                       "{:.3f} ... {:.3f}; {} of {} bonds outside [{}, {}] keep 1 ({} CG "
                       "iterations, {:.2f} s)\n",
                       e["ratio_mean"].get<double>(), e["ratio_sd"].get<double>(),
                       e["ratio_min"].get<double>(), e["ratio_max"].get<double>(),
                       e["unequalized_bonds"].get<std::size_t>(), e["bonds"].get<std::size_t>(),
                       kMinFactor, kMaxFactor, e["relaxation_iterations"].get<int>(),
                       e["seconds"].get<double>());
  }
  const auto& por = j["porosity"];
  if (por["requested"].get<double>() > 0)
    out += fmt::format("    porosity {:.4f} achieved (requested {:.4f}) in {}: {} particles drawn, "
                       "{} mechanisms (fewer than 4 bonds or a flat star), {} dominating an "
                       "indefinite patch (negative shear springs) and {} in {} clusters cut off "
                       "by the pores removed with them\n",
                       por["achieved"].get<double>(), por["requested"].get<double>(),
                       por["bodies"].dump(), por["removed"].get<long>(),
                       por["mechanisms_removed"].get<long>(), por["indefinite_removed"].get<long>(),
                       por["detached_removed"].get<long>(), por["detached_clusters"].get<long>());
  for (const auto& b : j["bodies"]) {
    if (!b.contains("fabric_correction")) continue;
    const auto& f = b["fabric_correction"];
    const auto axes = [](const nlohmann::json& v) {
      return fmt::format("{:.4f} / {:.4f} / {:.4f}", v[0].get<double>(), v[1].get<double>(),
                         v[2].get<double>());
    };
    if (f["refused"].get<bool>()) {
      out += fmt::format("  warning: {}: lattice.fabric = \"axial\" left its springs as built (the "
                         "fit asked for a = {:+.4f}; |a| < {} is applied; affine M along x / y / "
                         "z over their mean {})\n",
                         b["name"].get<std::string>(), f["a_fit"].get<double>(), kFabricMaxA,
                         axes(f["M_over_mean_before"]));
      continue;
    }
    out +=
        fmt::format("    {:<9} lattice.fabric = \"axial\": springs x {:.4f} (1 {:+.4f} P2(n_z)), "
                    "fitted on {}: affine M along x / y / z over their mean {} -> {}\n",
                    b["name"].get<std::string>(), f["c"].get<double>(), f["a"].get<double>(),
                    f["fitted_on"].get<std::string>(), axes(f["M_over_mean_before"]),
                    axes(f["M_over_mean_after"]));
  }
  const bool matched = j["alpha_mode"] == "matched";
  for (const auto& b : j["bodies"]) {
    const auto& m = b["measured"];
    if (!m.contains("E_Pa")) {
      out += fmt::format("    {:<9} {:<10} no interior particles (each is on the surface, bonded "
                         "to it or to another body): its E, nu and M are not measured\n",
                         b["name"].get<std::string>(), b["law"].get<std::string>());
      continue;
    }
    // `matched` scales the springs so that the relaxed lattice has the card's M and G; the
    // interior's bond virial measures the affine stiffness of those springs (above the card).
    const std::string basis =
        matched ? fmt::format(" (affine: springs k_n x {:.4f}, k_s x {:.4f}, matched relaxed)",
                              b["spring_factors"]["kn"].get<double>(),
                              b["spring_factors"]["ks"].get<double>())
                : "";
    out += fmt::format(
        "    {:<9} {:<10} E {:.2f} GPa (card {:.2f}, {:+.2f} %), nu {:.3f} (card {:.3f}); "
        "uniaxial-strain M along x / y / z {:+.2f} / {:+.2f} / {:+.2f} % against the card's{}\n",
        b["name"].get<std::string>(), b["law"].get<std::string>(), m["E_Pa"].get<double>() * 1e-9,
        b["card"]["E_Pa"].get<double>() * 1e-9, 100 * m["E_error"].get<double>(),
        m["nu"].get<double>(), b["card"]["nu"].get<double>(), 100 * m["M_xx_error"].get<double>(),
        100 * m["M_yy_error"].get<double>(), 100 * m["M_zz_error"].get<double>(), basis);
  }
  for (const auto& w : j["warnings"])
    out += fmt::format("  warning: {}\n", w.get<std::string>());
  return out;
}

MethodResult run(const Scene& scene, const RunContext& ctx) {
  LatticeModel model(scene, ctx.cache_dir, ctx.threads, ctx.out_dir, ctx.progress);
  model.setup();
  return run_model(model, run_settings(scene, ctx));
}

} // namespace sb::lattice
