#include "workbench/input/case_file.hpp"

#include "workbench/base/error.hpp"
#include "workbench/geometry/geometry.hpp"
#include "workbench/input/case_schema.hpp"
#include "workbench/input/law_pairs.hpp"
#include "workbench/input/scene_checks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fmt/format.h>
#include <limits>

namespace sb {
namespace fs = std::filesystem;
namespace {

std::string list_cards(const fs::path& dir) {
  std::vector<std::string> names;
  if (fs::is_directory(dir))
    for (const auto& e : fs::directory_iterator(dir))
      if (e.path().extension() == ".toml") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  std::string s;
  for (const auto& n : names)
    s += (s.empty() ? "" : ", ") + n;
  return s.empty() ? "none" : s;
}

Scene read_case(const fs::path& case_file, const std::vector<std::string>& overrides) {
  if (!fs::exists(case_file))
    throw InputError(fmt::format("{}: case file not found", case_file.string()));
  ParameterTable t(case_schema(), case_file.string());
  t.load_file();
  for (const auto& o : overrides)
    t.apply_override(o);

  const std::string label = case_file.string();
  const fs::path base = case_file.parent_path();
  Scene s;
  s.case_file = case_file;
  s.geometry = base / t.string("geometry.file");
  if (!fs::exists(s.geometry))
    throw InputError(fmt::format("{}: key 'geometry.file' = \"{}\": file {} not found", label,
                                 t.string("geometry.file"), s.geometry.string()));
  s.input_files = {case_file, s.geometry};
  for (const auto& name : t.instances("geometry.parameters")) {
    // Every constant of a shockbench .geo is a size (thickness, diameter, gap): positive.
    const double v = t.number("geometry.parameters." + name);
    if (!(v > 0))
      throw InputError(fmt::format("{}: key 'geometry.parameters.{}' = {:g} mm: expected a "
                                   "positive length (the .geo's constants are thicknesses, "
                                   "diameters and the flyer's gap)",
                                   label, name, v * 1e3));
    s.geometry_parameters[name] = v * 1e3; // .geo is in mm
  }

  const fs::path cards = base / t.string("materials.dir");
  for (const auto& name : t.instances("bodies")) {
    const std::string p = "bodies." + name + ".";
    Body b;
    b.name = name;
    const std::string card = t.string(p + "material");
    const fs::path card_file = cards / (card + ".toml");
    if (!fs::exists(card_file))
      throw InputError(
          fmt::format("{}: key '{}material' = \"{}\": unknown material (cards in {}: {})", label, p,
                      card, cards.string(), list_cards(cards)));
    b.material = read_material_card(card_file);
    s.input_files.push_back(card_file);
    b.elastic_set = t.string(p + "elastic_set");
    if (b.elastic_set == "default") b.elastic_set = b.material.default_elastic_set;
    try {
      b.elastic = b.material.elastic_set(b.elastic_set);
    } catch (const InputError& e) {
      throw InputError(fmt::format("{}: key '{}elastic_set': {}", label, p, e.what()));
    }
    if (t.has(p + "nu")) b.elastic.nu = t.number(p + "nu");
    // bodies.X.law names both methods' laws; lattice_law / continuum_law override one side
    // when given at the same level (both in the file, or both by --set): a --set of law
    // replaces the file's per-method keys.
    if (t.given(p + "law")) {
      const auto pair = law_pair(t.string(p + "law"));
      const bool law_set = t.source(p + "law") == "--set";
      for (const auto& [key, value] :
           {std::pair{p + "lattice_law", pair->lattice}, {p + "continuum_law", pair->continuum}})
        if (!t.given(key) || (law_set && t.source(key) != "--set"))
          t.set_derived(key, value, "from " + p + "law");
    }
    b.lattice_law = t.string(p + "lattice_law");
    b.continuum_law = t.string(p + "continuum_law");
    overlay_law_constants(t, p, b.material);
    if (b.continuum_law == "eos_j2" && !b.material.eos)
      throw InputError(fmt::format("{}: key '{}continuum_law' = \"eos_j2\": card {} has no [eos]",
                                   label, p, card_file.string()));
    s.bodies.push_back(std::move(b));
  }
  if (s.bodies.empty())
    throw InputError(fmt::format("{}: missing key 'bodies.<name>.material' (no bodies)", label));

  s.flyer = t.string("impact.flyer");
  if (s.body_index(s.flyer) < 0)
    throw InputError(
        fmt::format("{}: key 'impact.flyer' = \"{}\": not one of the bodies", label, s.flyer));
  s.impact_velocity = t.number("impact.velocity");
  s.bodies[s.body_index(s.flyer)].initial_velocity = {0.0, 0.0, s.impact_velocity};
  s.end_time = t.number("time.end");

  for (const auto& name : t.instances("gauges")) {
    const std::string p = "gauges." + name + ".";
    GaugeSpec g;
    g.name = name;
    g.surface = t.string(p + "surface");
    g.radius = t.number(p + "radius");
    g.plane.surface = g.surface;
    s.gauges.push_back(g);
  }
  s.roller_surfaces = t.string_list("boundary.rollers");

  std::vector<std::string> body_names;
  for (const auto& b : s.bodies)
    body_names.push_back(b.name);
  s.lattice = LatticeSettings::parse(t, body_names);
  s.continuum = ContinuumSettings::parse(t, mean_bond_length(s.lattice.particle_size),
                                         "from lattice.particle_size");
  s.coupling = CouplingSettings::parse(t, body_names);

  s.output.gauge_interval = t.number("output.gauge_interval");
  s.output.snapshot_interval = t.number("output.snapshot_interval");
  s.sweep_axes = t.string_list("sweep.vary");
  if (t.has("experiment.gauges")) {
    s.experiment_gauges = base / t.string("experiment.gauges");
    if (!fs::exists(s.experiment_gauges))
      throw InputError(fmt::format("{}: key 'experiment.gauges' = \"{}\": file {} not found", label,
                                   t.string("experiment.gauges"), s.experiment_gauges.string()));
    s.input_files.push_back(s.experiment_gauges);
  }
  s.resolved_toml = t.resolved_toml();
  return s;
}

// The interface plane is the top of the lattice region: the highest of lattice_region.z_max and
// the listed bodies' tops; both regions must hold part of the scene.
void place_coupling_planes(Scene& s, const std::string& label) {
  CouplingSettings& c = *s.coupling;
  double z_i = c.z_max.value_or(std::numeric_limits<double>::lowest());
  for (const auto& name : c.lattice_bodies)
    z_i = std::max(z_i, s.body(name).z_max);
  double bottom = std::numeric_limits<double>::max(), top = std::numeric_limits<double>::lowest();
  for (const auto& b : s.bodies) {
    bottom = std::min(bottom, b.z_min);
    top = std::max(top, b.z_max);
  }
  const std::string key =
      c.z_max ? "coupling.lattice_region.z_max" : "coupling.lattice_region.bodies";
  if (!(z_i > bottom) || !(z_i < top))
    throw InputError(
        fmt::format("{}: key '{}': the interface plane z = {:.4g} mm leaves one region "
                    "empty (the scene spans z = {:.4g} .. {:.4g} mm; the lattice takes "
                    "what is below the plane, the continuum what is above)",
                    label, key, z_i * 1e3, bottom * 1e3, top * 1e3));
  c.interface_z = z_i;
  c.overlap_end_z = z_i + c.overlap_per_particle_size * s.lattice.particle_size;
  if (!(c.overlap_end_z < top))
    throw InputError(
        fmt::format("{}: key 'coupling.overlap' = {:g}: the overlap ends at z = {:.4g} "
                    "mm, beyond the scene's top at {:.4g} mm",
                    label, c.overlap_per_particle_size, c.overlap_end_z * 1e3, top * 1e3));
}

} // namespace

const Body& Scene::body(const std::string& name) const {
  const int i = body_index(name);
  if (i < 0) throw std::out_of_range("no body named " + name);
  return bodies[static_cast<size_t>(i)];
}

int Scene::body_index(const std::string& name) const {
  for (size_t i = 0; i < bodies.size(); ++i)
    if (bodies[i].name == name) return static_cast<int>(i);
  return -1;
}

fs::path default_cache_dir() {
  if (const char* env = std::getenv("SB_CACHE_DIR")) return env;
  if (const char* home = std::getenv("HOME")) return fs::path(home) / ".cache" / "shockbench";
  return fs::temp_directory_path() / "shockbench-cache";
}

Scene load_scene_without_geometry(const fs::path& case_file,
                                  const std::vector<std::string>& overrides) {
  return read_case(case_file, overrides);
}

Scene load_scene(const fs::path& case_file, const std::vector<std::string>& overrides,
                 const fs::path& cache_dir) {
  Scene s = read_case(case_file, overrides);
  const std::string label = case_file.string();

  // Geometry constants must exist in the .geo.
  const auto known = geometry_parameter_names(s.geometry);
  for (const auto& [name, value] : s.geometry_parameters)
    if (std::find(known.begin(), known.end(), name) == known.end()) {
      std::string list;
      for (const auto& k : known)
        list += (list.empty() ? "" : ", ") + k;
      throw InputError(fmt::format("{}: key 'geometry.parameters.{}': {} defines no such constant "
                                   "(it has: {})",
                                   label, name, s.geometry.filename().string(), list));
    }

  // The coarser of the two method sizes gives the planes; both meshes share the same geometry.
  const double size = std::max(s.lattice.particle_size, s.continuum.mesh_size);
  const Mesh mesh =
      generate_mesh(s.geometry, s.geometry_parameters, size, MeshKind::tetrahedral, cache_dir);
  for (auto& b : s.bodies) {
    const int bi = mesh.body_index(b.name);
    if (bi < 0)
      throw InputError(fmt::format("{}: key 'bodies.{}': {} has no physical volume \"{}\"", label,
                                   b.name, s.geometry.filename().string(), b.name));
    b.z_min = std::numeric_limits<double>::max();
    b.z_max = std::numeric_limits<double>::lowest();
    const int npc = mesh.nodes_per_cell();
    for (size_t c = 0; c < mesh.n_cells(); ++c) {
      if (mesh.cell_body[c] != bi) continue;
      for (int k = 0; k < npc; ++k) {
        const Vec3& x = mesh.nodes[static_cast<size_t>(mesh.cells[c * npc + k])];
        b.z_min = std::min(b.z_min, x[2]);
        b.z_max = std::max(b.z_max, x[2]);
        b.lateral_extent = std::max(b.lateral_extent, std::hypot(x[0], x[1]));
      }
    }
    b.volume = body_volume(mesh, bi);
  }
  for (const auto& pv : mesh.bodies)
    if (s.body_index(pv.name) < 0)
      throw InputError(fmt::format("{}: missing key 'bodies.{}.material': volume \"{}\" of {} has "
                                   "no material",
                                   label, pv.name, pv.name, s.geometry.filename().string()));
  for (const auto& r : s.roller_surfaces)
    if (mesh.surface_index(r) < 0)
      throw InputError(fmt::format("{}: key 'boundary.rollers': {} has no physical surface \"{}\"",
                                   label, s.geometry.filename().string(), r));
  for (auto& g : s.gauges) {
    const int si = mesh.surface_index(g.surface);
    if (si < 0)
      throw InputError(fmt::format("{}: key 'gauges.{}.surface' = \"{}\": {} has no such physical "
                                   "surface",
                                   label, g.name, g.surface, s.geometry.filename().string()));
    g.plane = mesh.planes[static_cast<size_t>(si)];
    // The gauge disk must lie on the surface (and so inside the body it cuts).
    if (g.radius > g.plane.extent_radius * (1.0 + 1e-9))
      throw InputError(
          fmt::format("{}: key 'gauges.{}.radius' = {:.6g} mm: the gauge disk leaves "
                      "the body (surface \"{}\" reaches only {:.6g} mm from its centre)",
                      label, g.name, g.radius * 1e3, g.surface, g.plane.extent_radius * 1e3));
  }
  if (s.coupling) place_coupling_planes(s, label);
  refuse_impossible_scene(s);
  return s;
}

} // namespace sb
