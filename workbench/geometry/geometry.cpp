// gmsh import: parse a .geo's DefineConstant list, mesh it through the gmsh C++ API with overridden
// constants, and convert the result into an sb::Mesh (SI units, compact node numbering).
#include "workbench/geometry/geometry.hpp"

#include "workbench/base/error.hpp"
#include "workbench/base/text.hpp"
#include "workbench/geometry/mesh_cache.hpp"
#include "workbench/geometry/mesh_realization.hpp"
#include "workbench/output/atomic_file.hpp"

#include <gmsh.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <mutex>
#include <sstream>
#include <unordered_map>
#include <utility>

#include <fcntl.h>
#include <unistd.h>

namespace sb {
namespace {

// The .geo files in meshes/ are in millimetres; the Mesh is in metres.
constexpr double kGeoUnit = 1e-3;
// Bump when the Mesh layout or the conversion below changes: old cache files are then not hit.
constexpr const char* kCacheFormat = "sbmesh-2";
// gmsh element types (gmsh's numbering).
constexpr int kTriangle = 2, kQuadrangle = 3, kTetrahedron = 4, kHexahedron = 5;

std::string read_text(const std::filesystem::path& file) {
  return read_file_text(file, "geometry file");
}

std::string number_text(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

/// One DefineConstant entry: the variable and the ONELAB name through which it is overridden
/// (empty when the entry has no Name attribute, which makes it not overridable).
struct GeoConstant {
  std::string name;
  std::string onelab_name;
};

std::string strip_comments(const std::string& s) {
  std::string out;
  for (size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '"') { // copy strings verbatim
      size_t j = s.find('"', i + 1);
      if (j == std::string::npos) j = s.size() - 1;
      out.append(s, i, j - i + 1);
      i = j;
    } else if (s.compare(i, 2, "//") == 0) {
      while (i < s.size() && s[i] != '\n')
        ++i;
      out += '\n';
    } else if (s.compare(i, 2, "/*") == 0) {
      size_t j = s.find("*/", i + 2);
      i = j == std::string::npos ? s.size() : j + 1;
      out += ' ';
    } else {
      out += s[i];
    }
  }
  return out;
}

// Splits `s` at commas outside brackets and strings.
std::vector<std::string> split_top_level(const std::string& s) {
  std::vector<std::string> parts(1);
  int depth = 0;
  bool in_string = false;
  for (char c : s) {
    if (c == '"') in_string = !in_string;
    if (!in_string) {
      if (c == '{' || c == '(' || c == '[') ++depth;
      if (c == '}' || c == ')' || c == ']') --depth;
      if (c == ',' && depth == 0) {
        parts.emplace_back();
        continue;
      }
    }
    parts.back() += c;
  }
  return parts;
}

// The entries of every `DefineConstant[ name = value | {value, attributes...}, ... ];` block.
std::vector<GeoConstant> parse_define_constants(const std::string& geo_text) {
  const std::string text = strip_comments(geo_text);
  std::vector<GeoConstant> constants;
  const std::string keyword = "DefineConstant";
  for (size_t at = text.find(keyword); at != std::string::npos;
       at = text.find(keyword, at + keyword.size())) {
    size_t open = text.find_first_not_of(" \t\r\n", at + keyword.size());
    if (open == std::string::npos || text[open] != '[') continue;
    int depth = 0;
    size_t close = open;
    for (; close < text.size(); ++close) {
      if (text[close] == '[') ++depth;
      if (text[close] == ']' && --depth == 0) break;
    }
    for (const std::string& entry : split_top_level(text.substr(open + 1, close - open - 1))) {
      const size_t eq = entry.find('=');
      if (eq == std::string::npos) continue;
      GeoConstant c{trim(entry.substr(0, eq)), ""};
      const size_t name_at = entry.find("Name", eq);
      if (name_at != std::string::npos) {
        const size_t q0 = entry.find('"', name_at);
        const size_t q1 = q0 == std::string::npos ? q0 : entry.find('"', q0 + 1);
        if (q1 != std::string::npos) c.onelab_name = entry.substr(q0 + 1, q1 - q0 - 1);
      }
      if (!c.name.empty()) constants.push_back(c);
    }
  }
  return constants;
}

/// One gmsh API session: gmsh keeps global state, so sessions are serialised, and each one starts
/// from a cleared ONELAB database (ONELAB values survive gmsh::finalize in gmsh 4.8.4).
class GmshSession {
public:
  GmshSession() : lock_(mutex()) {
    gmsh::initialize(0, nullptr, /*readConfigFiles=*/false);
    gmsh::option::setNumber("General.Terminal", std::getenv("SB_GMSH_VERBOSE") ? 1 : 0);
    gmsh::option::setNumber("General.Verbosity", std::getenv("SB_GMSH_VERBOSE") ? 5 : 1);
    gmsh::onelab::clear();
  }
  ~GmshSession() {
    try {
      gmsh::onelab::clear();
      gmsh::finalize();
    } catch (...) {
    }
  }
  GmshSession(const GmshSession&) = delete;
  GmshSession& operator=(const GmshSession&) = delete;

private:
  static std::mutex& mutex() {
    static std::mutex m;
    return m;
  }
  std::lock_guard<std::mutex> lock_;
};

/// Sends the process's stdout to /dev/null while alive: gmsh's blossom recombination prints
/// "WARNING: shrinks.length==shrinks_max" with printf, past gmsh's own logger, which would mix into
/// the CLI's output. Not used when SB_GMSH_VERBOSE is set. (Output of other threads during the
/// meshing is lost too; meshing happens before any solver thread runs.)
class QuietStdout {
public:
  QuietStdout() {
    if (std::getenv("SB_GMSH_VERBOSE")) return;
    std::cout.flush();
    std::fflush(stdout);
    saved_ = ::dup(STDOUT_FILENO);
    const int null = ::open("/dev/null", O_WRONLY);
    if (saved_ >= 0 && null >= 0) ::dup2(null, STDOUT_FILENO);
    if (null >= 0) ::close(null);
  }
  ~QuietStdout() {
    if (saved_ < 0) return;
    std::fflush(stdout);
    ::dup2(saved_, STDOUT_FILENO);
    ::close(saved_);
  }
  QuietStdout(const QuietStdout&) = delete;
  QuietStdout& operator=(const QuietStdout&) = delete;

private:
  int saved_ = -1;
};

// gmsh 4.8.4 reports errors by throwing the message as a std::string.
template <class F> void call_gmsh(const std::filesystem::path& geo, const char* what, F&& f) {
  try {
    f();
  } catch (std::string message) {
    std::replace(message.begin(), message.end(), '\n', ' '); // InputError is one line
    throw InputError(geo.string() + ": gmsh failed to " + what + ": " + message);
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(geo.string() + ": gmsh failed to " + what + ": " + e.what());
  }
}

std::string kind_name(MeshKind kind) {
  return kind == MeshKind::tetrahedral ? "tetrahedral" : "hexahedral";
}

// Converts the meshed gmsh model into a Mesh.
Mesh extract_mesh(const std::filesystem::path& geo, MeshKind kind) {
  Mesh mesh;
  mesh.kind = kind;
  const int cell_type = kind == MeshKind::tetrahedral ? kTetrahedron : kHexahedron;
  const int face_type = kind == MeshKind::tetrahedral ? kTriangle : kQuadrangle;

  // Bodies: the 3D physical groups; every volume must belong to exactly one.
  gmsh::vectorpair groups;
  gmsh::model::getPhysicalGroups(groups, 3);
  std::unordered_map<int, int> body_of_group;
  for (const auto& [dim, tag] : groups) {
    std::string name;
    gmsh::model::getPhysicalName(dim, tag, name);
    if (name.empty()) name = "volume_group_" + std::to_string(tag);
    body_of_group[tag] = static_cast<int>(mesh.bodies.size());
    mesh.bodies.push_back({3, tag, name});
  }
  gmsh::vectorpair volumes;
  gmsh::model::getEntities(volumes, 3);
  if (volumes.empty()) throw InputError(geo.string() + ": the geometry has no volume");
  std::vector<std::size_t> cell_node_tags;
  for (const auto& [dim, tag] : volumes) {
    std::vector<int> physical;
    gmsh::model::getPhysicalGroupsForEntity(dim, tag, physical);
    if (physical.size() != 1)
      throw InputError(geo.string() + ": volume " + std::to_string(tag) + " is in " +
                       std::to_string(physical.size()) +
                       " physical volumes, expected exactly one (every body needs a name)");
    std::vector<int> types;
    std::vector<std::vector<std::size_t>> element_tags, node_tags;
    gmsh::model::mesh::getElements(types, element_tags, node_tags, dim, tag);
    size_t n_cells = 0;
    for (size_t t = 0; t < types.size(); ++t) {
      if (types[t] != cell_type)
        throw InputError(geo.string() + ": the " + kind_name(kind) + " mesh of volume " +
                         std::to_string(tag) + " contains gmsh element type " +
                         std::to_string(types[t]) + " (expected only type " +
                         std::to_string(cell_type) + ")");
      n_cells += element_tags[t].size();
      cell_node_tags.insert(cell_node_tags.end(), node_tags[t].begin(), node_tags[t].end());
      mesh.cell_body.insert(mesh.cell_body.end(), element_tags[t].size(),
                            body_of_group.at(physical[0]));
    }
    if (n_cells == 0)
      throw InputError(geo.string() + ": meshing failed: no " + kind_name(kind) +
                       " cells in volume " + std::to_string(tag));
  }

  // Nodes: only those of 3D cells, in ascending gmsh tag order, scaled to metres.
  std::vector<std::size_t> all_tags;
  std::vector<double> coords, parametric;
  gmsh::model::mesh::getNodes(all_tags, coords, parametric, -1, -1, false, false);
  std::size_t max_tag = 0;
  for (std::size_t t : all_tags)
    max_tag = std::max(max_tag, t);
  std::vector<int> index(max_tag + 1, -1);
  for (std::size_t t : cell_node_tags)
    index.at(t) = 0;
  std::vector<size_t> position(max_tag + 1, 0);
  for (size_t i = 0; i < all_tags.size(); ++i)
    position[all_tags[i]] = i;
  for (std::size_t t = 0; t <= max_tag; ++t) {
    if (index[t] < 0) continue;
    index[t] = static_cast<int>(mesh.nodes.size());
    const double* x = &coords[3 * position[t]];
    mesh.nodes.push_back({x[0] * kGeoUnit, x[1] * kGeoUnit, x[2] * kGeoUnit});
  }
  mesh.cells.reserve(cell_node_tags.size());
  for (std::size_t t : cell_node_tags)
    mesh.cells.push_back(index[t]);

  // Surfaces: every element of every 2D physical group, interior ones included.
  gmsh::model::getPhysicalGroups(groups, 2);
  for (const auto& [dim, tag] : groups) {
    std::string name;
    gmsh::model::getPhysicalName(dim, tag, name);
    if (name.empty()) name = "surface_group_" + std::to_string(tag);
    const int surface = static_cast<int>(mesh.surfaces.size());
    mesh.surfaces.push_back({2, tag, name});
    std::vector<int> entities;
    gmsh::model::getEntitiesForPhysicalGroup(dim, tag, entities);
    size_t n_faces = 0;
    for (int entity : entities) {
      std::vector<int> types;
      std::vector<std::vector<std::size_t>> element_tags, node_tags;
      gmsh::model::mesh::getElements(types, element_tags, node_tags, 2, entity);
      for (size_t t = 0; t < types.size(); ++t) {
        if (types[t] != face_type)
          throw InputError(geo.string() + ": the " + kind_name(kind) + " mesh of surface '" + name +
                           "' contains gmsh element type " + std::to_string(types[t]) +
                           " (expected only type " + std::to_string(face_type) + ")");
        for (std::size_t node : node_tags[t]) {
          if (node > max_tag || index[node] < 0)
            throw InputError(geo.string() + ": surface '" + name +
                             "' has a node on no 3D cell (is it on a volume?)");
          mesh.faces.push_back(index[node]);
        }
        n_faces += element_tags[t].size();
        mesh.face_surface.insert(mesh.face_surface.end(), element_tags[t].size(), surface);
      }
    }
    if (n_faces == 0)
      throw InputError(geo.string() + ": meshing failed: physical surface '" + name +
                       "' has no elements");
  }
  for (size_t s = 0; s < mesh.surfaces.size(); ++s)
    mesh.planes.push_back(fit_gauge_plane(mesh, static_cast<int>(s)));
  return mesh;
}

Mesh run_gmsh(const std::filesystem::path& geo, const std::vector<GeoConstant>& constants,
              const std::map<std::string, double>& values, MeshKind kind, long realization) {
  GmshSession session;
  // ONELAB values set before the file is parsed replace the DefineConstant defaults.
  std::map<std::string, std::string> onelab_of;
  for (const auto& c : constants)
    onelab_of[c.name] = c.onelab_name;
  for (const auto& [name, value] : values)
    gmsh::onelab::setNumber(onelab_of[name], {value});
  call_gmsh(geo, "read the geometry", [&] { gmsh::open(geo.string()); });
  for (const auto& [name, value] : values) { // the override really took effect
    std::vector<double> got;
    gmsh::onelab::getNumber(onelab_of[name], got);
    if (got.size() != 1 || got[0] != value)
      throw InputError(geo.string() + ": parameter '" + name + "' = " + number_text(value) +
                       " was not applied by gmsh (is its DefineConstant read-only?)");
  }
  call_gmsh(geo, "mesh the geometry", [&] {
    QuietStdout quiet;
    if (realization != 0) { // the surface mesh, moved, then the volume on it
      gmsh::model::mesh::generate(2);
      perturb_surface_mesh(realization);
    }
    gmsh::model::mesh::generate(3);
  });
  Mesh mesh;
  call_gmsh(geo, "export the mesh", [&] { mesh = extract_mesh(geo, kind); });
  return mesh;
}

} // namespace

std::vector<std::string> geometry_parameter_names(const std::filesystem::path& geo) {
  std::vector<std::string> names;
  for (const auto& c : parse_define_constants(read_text(geo)))
    names.push_back(c.name);
  return names;
}

Mesh generate_mesh(const std::filesystem::path& geo,
                   const std::map<std::string, double>& parameters, double size_m, MeshKind kind,
                   const std::filesystem::path& cache_dir, long realization) {
  if (realization != 0 && kind != MeshKind::tetrahedral)
    throw InputError(geo.string() + ": realizations apply to tetrahedral meshes only");
  const std::string text = read_text(geo);
  const std::vector<GeoConstant> constants = parse_define_constants(text);
  auto find = [&](const std::string& name) {
    return std::find_if(constants.begin(), constants.end(),
                        [&](const GeoConstant& c) { return c.name == name; });
  };
  std::string known;
  for (const auto& c : constants)
    known += (known.empty() ? "" : ", ") + c.name;
  if (!(size_m > 0) || !std::isfinite(size_m))
    throw InputError(geo.string() + ": mesh size " + number_text(size_m) +
                     " m, expected a positive length");

  std::map<std::string, double> values;
  for (const auto& [name, value] : parameters) {
    if (name == "h" || name == "kind")
      throw InputError(geo.string() + ": geometry parameter '" + name +
                       "' is set by the method's mesh size and kind, not by an override");
    auto c = find(name);
    if (c == constants.end())
      throw InputError(geo.string() + ": unknown geometry parameter '" + name +
                       "', the file defines: " + known);
    if (c->onelab_name.empty())
      throw InputError(geo.string() + ": geometry parameter '" + name +
                       "' has no Name attribute in its DefineConstant and cannot be overridden");
    if (!std::isfinite(value))
      throw InputError(geo.string() + ": geometry parameter '" + name +
                       "' = " + number_text(value) + ", expected a finite number");
    values[name] = value;
  }
  for (const char* name : {"h", "kind"}) {
    auto c = find(name);
    if (c == constants.end() || c->onelab_name.empty())
      throw InputError(geo.string() + ": the geometry must declare DefineConstant '" + name +
                       "' with a Name attribute (the workbench sets it)");
  }
  values["h"] = size_m / kGeoUnit;
  values["kind"] = kind == MeshKind::tetrahedral ? 0 : 1;

  std::filesystem::path cache_file;
  if (!cache_dir.empty()) {
    std::string key = std::string(kCacheFormat) + "\n" + GMSH_API_VERSION + "\n" + text + "\n";
    for (const auto& [name, value] : values)
      key += name + "=" + number_text(value) + "\n";
    if (realization != 0) // the perturbation's version and amplitude are part of the mesh
      key += "realization=" + std::to_string(realization) + " " + kRealizationVersion + " " +
             number_text(kRealizationAmplitude) + "\n";
    cache_file = cache_dir /
                 (geo.stem().string() + "-" + kind_name(kind) + "-" + fnv1a_hex(key) + ".sbmesh");
    if (auto cached = read_mesh_cache(cache_file)) return std::move(*cached);
  }
  Mesh mesh;
  try {
    mesh = run_gmsh(geo, constants, values, kind, realization);
  } catch (const InputError& e) {
    // gmsh's words name no key: say which case values built the geometry it refused.
    std::string set;
    for (const auto& [name, value] : parameters)
      set += (set.empty() ? "" : ", ") +
             ("geometry.parameters." + name + " = " + number_text(value) + " mm");
    throw InputError(std::string(e.what()) + (set.empty()
                                                  ? " (with the .geo's default constants)"
                                                  : " (with " + set + "; check these values)"));
  }
  if (!cache_file.empty()) {
    try {
      write_mesh_cache(cache_file, mesh);
    } catch (const std::exception& e) {
      throw InputError(cache_file.string() + ": cannot write the mesh cache: " + e.what());
    }
  }
  return mesh;
}

} // namespace sb
