// `shockbench material CASE --body NAME --path P --strain X --rate R --out DIR`: one body's laws
// along a homogeneous strain path, the continuum law at one quadrature point and the lattice law
// on blocks of that body's lattice (one per realization), loading and unloading. Writes
// material.csv (every curve), material.json (the figures) and material.png/.svg; prints, per
// method, the peak path stress and the largest difference of each lattice block from the
// continuum curve over the path.
#include "app/commands.hpp"
#include "app/material_study.hpp"
#include "workbench/analysis/ensemble.hpp"
#include "workbench/base/error.hpp"
#include "workbench/input/case_file.hpp"
#include "workbench/output/atomic_file.hpp"
#include "workbench/output/plot.hpp"
#include "workbench/reference/scene_reference.hpp"

#include "continuum/material_point.hpp"
#include "lattice/material_block.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fmt/format.h>
#include <set>

namespace sb::cli {
namespace {

double peak_path_stress(StrainPathKind kind, const std::vector<MaterialSample>& c) {
  double m = 0;
  for (const auto& s : c)
    m = std::max(m, std::abs(path_stress(kind, s.stress)));
  return m;
}

std::string csv_of(const std::vector<MaterialCurve>& curves) {
  std::string out = "method,law,realization,time_s,strain,sigma_xx_pa,sigma_yy_pa,sigma_zz_pa,"
                    "sigma_yz_pa,sigma_xz_pa,sigma_xy_pa,pressure_pa,tau_eq_pa,damage\n";
  for (const auto& c : curves)
    for (const auto& s : c.samples) {
      out +=
          fmt::format("{},{},{},{:.9g},{:.9g}", c.method, c.law, c.realization, s.time, s.strain);
      for (double v : s.stress)
        out += fmt::format(",{:.9g}", v);
      out += fmt::format(",{:.9g},{:.9g},{:.6g}\n", pressure(s.stress),
                         equivalent_shear_stress(s.stress), s.damage);
    }
  return out;
}

} // namespace

MaterialStudy run_material_study(const Scene& scene, const Body& body, const MaterialDrive& drive,
                                 int threads, const std::filesystem::path& cache_dir) {
  const StrainPathKind kind = drive.kind;
  const double peak_strain = drive.peak_strain, rate = drive.rate;
  const int steps_per_leg = drive.steps_per_leg;
  const StrainSchedule schedule = strain_schedule(peak_strain, rate, steps_per_leg);
  MaterialStudy study;
  study.kind = kind;
  using clock = std::chrono::steady_clock;
  {
    const auto t0 = clock::now();
    study.curves.push_back(
        {"continuum", body.continuum_law, 0,
         continuum::drive_material_point(body, continuum::law_context(scene), kind, schedule), 0});
    study.curves.back().wall_s = std::chrono::duration<double>(clock::now() - t0).count();
  }
  for (long r = 0; r < drive.realizations; ++r) {
    const auto t0 = clock::now();
    const long realization = scene.lattice.realization + r;
    lattice::MaterialBlock block = lattice::build_material_block(
        scene, body, cache_dir, realization, drive.block_cells, threads);
    lattice::BlockDriveReport rep;
    MaterialCurve c{"lattice", block.law, realization,
                    lattice::drive_material_block(block, kind, schedule, threads, &rep), 0};
    c.wall_s = std::chrono::duration<double>(clock::now() - t0).count();
    if (rep.unconverged > 0)
      study.warnings.push_back(fmt::format(
          "lattice block r{}: {} of {} increments did not reach equilibrium (worst residual "
          "{:.3g} x the tolerance)",
          realization, rep.unconverged, schedule.time.size(), rep.worst_residual));
    study.curves.push_back(std::move(c));
  }
  if (study.curves.empty()) throw InputError("material: this build has no method");

  // Figures: each curve's peak; each lattice block against the continuum curve.
  nlohmann::json& j = study.figures;
  j = {{"case", scene.case_file.string()}, {"body", body.name},
       {"material", body.material.name},   {"path", strain_path_name(kind)},
       {"peak_strain", peak_strain},       {"strain_rate_per_s", rate},
       {"steps_per_leg", steps_per_leg},   {"block_cells", drive.block_cells},
       {"warnings", study.warnings}};
  const MaterialCurve* reference = nullptr;
  for (const auto& c : study.curves)
    if (c.method == "continuum") reference = &c;
  std::vector<double> differences, peaks;
  for (const auto& c : study.curves) {
    const double peak = peak_path_stress(kind, c.samples);
    nlohmann::json cj = {{"method", c.method},
                         {"law", c.law},
                         {"realization", c.realization},
                         {"peak_path_stress_pa", peak},
                         {"final_damage", c.samples.back().damage},
                         {"wall_time_s", c.wall_s}};
    if (reference && &c != reference) {
      const double d = curve_difference(kind, c.samples, reference->samples);
      cj["difference_from_continuum"] = d;
      differences.push_back(d);
      peaks.push_back(peak);
    }
    j["curves"].push_back(cj);
  }
  if (!differences.empty()) {
    j["lattice_difference_from_continuum"] = ensemble_json(ensemble_stat(differences));
    j["lattice_peak_path_stress_pa"] = ensemble_json(ensemble_stat(peaks));
  }
  return study;
}

std::string material_study_text(const MaterialStudy& study) {
  const auto& j = study.figures;
  std::string out = fmt::format(
      "material point: body {} ({}), path {}, peak strain {:.4g}, rate {:.3g} /s\n",
      j["body"].get<std::string>(), j["material"].get<std::string>(), j["path"].get<std::string>(),
      j["peak_strain"].get<double>(), j["strain_rate_per_s"].get<double>());
  for (std::size_t k = 0; k < study.curves.size(); ++k) {
    const auto& c = study.curves[k];
    const auto& cj = j["curves"][k];
    out += fmt::format("  {:<9} {:<10} r{:<2} peak {:9.4g} MPa, final damage {:.3f}", c.method,
                       c.law, c.realization, cj["peak_path_stress_pa"].get<double>() * 1e-6,
                       c.samples.back().damage);
    if (cj.contains("difference_from_continuum"))
      out += fmt::format(", largest difference from the continuum {:.2f} % of its peak",
                         100 * cj["difference_from_continuum"].get<double>());
    out += fmt::format(" ({:.2f} s)\n", c.wall_s);
  }
  if (j.contains("lattice_difference_from_continuum")) {
    const auto& d = j["lattice_difference_from_continuum"];
    const auto& p = j["lattice_peak_path_stress_pa"];
    out += fmt::format("  lattice over {} block(s): difference {:.2f} % +- {:.2f} % (95 % CI), "
                       "peak {:.4g} +- {:.3g} MPa\n",
                       d["n"].get<int>(), 100 * d["mean"].get<double>(),
                       100 * d["ci95_half_width"].get<double>(), 1e-6 * p["mean"].get<double>(),
                       1e-6 * p["ci95_half_width"].get<double>());
  }
  return out;
}

void write_material_study(const std::filesystem::path& dir, const Body& body,
                          const MaterialStudy& study) {
  std::filesystem::create_directories(dir);
  write_file_atomically(dir / "material.csv", csv_of(study.curves));
  write_file_atomically(dir / "material.json", study.figures.dump(2) + "\n");
  const StrainPathKind kind = study.kind;
  Plot plot;
  plot.title = fmt::format("{} ({}): {}", body.name, body.material.name, strain_path_name(kind));
  plot.xlabel = "path strain";
  plot.ylabel = kind == StrainPathKind::uniaxial_strain ? "-sigma_zz [MPa]"
                : kind == StrainPathKind::hydrostatic   ? "pressure [MPa]"
                                                        : "sigma_xz [MPa]";
  for (const auto& c : study.curves) {
    Series s;
    s.label = c.method == "continuum" ? "continuum " + c.law
                                      : fmt::format("lattice {} r{}", c.law, c.realization);
    for (const auto& p : c.samples) {
      s.x.push_back(p.strain);
      s.y.push_back(path_stress(kind, p.stress) * 1e-6);
    }
    plot.series.push_back(std::move(s));
  }
  render_plot(plot, dir / "material");
}

int material(const Options& o, const MaterialOptions& m) {
  const Scene scene = load_scene(o.case_file, o.overrides, o.cache_dir);
  const int bi = scene.body_index(m.body);
  if (bi < 0) {
    std::string names;
    for (const auto& b : scene.bodies)
      names += (names.empty() ? "" : ", ") + b.name;
    throw InputError(fmt::format("--body '{}': the case {} has no such body (bodies: {})", m.body,
                                 o.case_file.string(), names));
  }
  const Body& body = scene.bodies[bi];
  MaterialDrive drive = m.drive;
  drive.kind = parse_strain_path(m.path);
  drive.realizations = o.realizations;
  // Bad values stop before any block is built.
  strain_schedule(drive.peak_strain, drive.rate, drive.steps_per_leg);
  const MaterialStudy study = run_material_study(scene, body, drive, o.threads, o.cache_dir);
  for (const auto& w : study.warnings)
    fmt::print(stderr, "shockbench: warning: {}\n", w);
  write_material_study(o.out, body, study);
  fmt::print("{}", material_study_text(study));
  fmt::print("  wrote {}\n", (o.out / "material.csv").string());
  return 0;
}

} // namespace sb::cli

namespace sb::cli {

nlohmann::json compare_material_points(const Scene& s, const Options& o) {
  nlohmann::json out = nlohmann::json::object();
  double impact_stress = 0; // the elastic match of the flyer on the specimen, when it has one
  try {
    impact_stress = scene_reference(s, 1e-8).history.impact_stress;
  } catch (const InputError&) {
  }
  std::set<std::string> done;
  for (const auto& b : s.bodies) {
    if (b.lattice_law == "elastic" && b.continuum_law == "elastic") continue;
    const std::string key = fmt::format("{}|{}|{}|{}|{}", b.material.name, b.elastic_set,
                                        b.elastic.nu, b.lattice_law, b.continuum_law);
    if (!done.insert(key).second) continue;
    // Beyond the strain of the impact stress in this body, at a shock front's rate.
    const double strain =
        impact_stress > 0 ? 1.5 * impact_stress / constrained_modulus(b.elastic) : 0.01;
    MaterialDrive drive;
    drive.kind = StrainPathKind::uniaxial_strain; // the plate impact's path
    drive.peak_strain = strain;
    drive.rate = 1e5;
    drive.steps_per_leg = 40;
    drive.realizations = o.realizations;
    const MaterialStudy st = run_material_study(s, b, drive, o.threads, o.cache_dir);
    write_material_study(o.out / "material" / b.name, b, st);
    out[b.name] = st.figures;
    out[b.name]["plot"] = "material/" + b.name + "/material.png";
    if (!o.quiet) fmt::print(stderr, "{}", material_study_text(st));
  }
  return out;
}

} // namespace sb::cli
