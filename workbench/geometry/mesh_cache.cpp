// Binary mesh cache. Layout (native endianness, the cache is local to one machine):
//   magic "SBMESH02", int32 kind, then for each array a uint64 count and the raw elements,
//   strings as uint64 length + bytes, in the order written by write_mesh_cache below.
#include "workbench/geometry/mesh_cache.hpp"

#include "workbench/output/atomic_file.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <system_error>
#include <type_traits>

namespace sb {
namespace {

constexpr char kMagic[8] = {'S', 'B', 'M', 'E', 'S', 'H', '0', '2'};
// No array in a cache file is larger than this many elements: guards reads of corrupt counts.
constexpr std::uint64_t kMaxCount = std::uint64_t(1) << 34;

class Writer {
public:
  explicit Writer(std::ostream& out) : out_(out) {}
  template <class T> void pod(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    out_.write(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  template <class T> void array(const std::vector<T>& v) {
    pod(std::uint64_t(v.size()));
    out_.write(reinterpret_cast<const char*>(v.data()), std::streamsize(v.size() * sizeof(T)));
  }
  void string(const std::string& s) {
    pod(std::uint64_t(s.size()));
    out_.write(s.data(), std::streamsize(s.size()));
  }

private:
  std::ostream& out_;
};

class Reader {
public:
  explicit Reader(std::istream& in) : in_(in) {}
  template <class T> bool pod(T& v) {
    return bool(in_.read(reinterpret_cast<char*>(&v), sizeof(T)));
  }
  template <class T> bool array(std::vector<T>& v) {
    std::uint64_t n = 0;
    if (!pod(n) || n > kMaxCount) return false;
    v.resize(n);
    return bool(in_.read(reinterpret_cast<char*>(v.data()), std::streamsize(n * sizeof(T))));
  }
  bool string(std::string& s) {
    std::uint64_t n = 0;
    if (!pod(n) || n > kMaxCount) return false;
    s.resize(n);
    return bool(in_.read(s.data(), std::streamsize(n)));
  }

private:
  std::istream& in_;
};

void write_groups(Writer& w, const std::vector<PhysicalGroup>& groups) {
  w.pod(std::uint64_t(groups.size()));
  for (const auto& g : groups) {
    w.pod(std::int32_t(g.dim));
    w.pod(std::int32_t(g.tag));
    w.string(g.name);
  }
}

bool read_groups(Reader& r, std::vector<PhysicalGroup>& groups) {
  std::uint64_t n = 0;
  if (!r.pod(n) || n > kMaxCount) return false;
  groups.resize(n);
  for (auto& g : groups) {
    std::int32_t dim = 0, tag = 0;
    if (!r.pod(dim) || !r.pod(tag) || !r.string(g.name)) return false;
    g.dim = dim;
    g.tag = tag;
  }
  return true;
}

} // namespace

std::string fnv1a_hex(const std::string& text) {
  std::uint64_t hash = 14695981039346656037ull;
  for (unsigned char c : text) {
    hash ^= c;
    hash *= 1099511628211ull;
  }
  char buffer[17];
  std::snprintf(buffer, sizeof buffer, "%016llx", static_cast<unsigned long long>(hash));
  return buffer;
}

std::optional<Mesh> read_mesh_cache(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return std::nullopt;
  char magic[8];
  if (!in.read(magic, 8) || !std::equal(magic, magic + 8, kMagic)) return std::nullopt;
  Reader r(in);
  Mesh mesh;
  std::int32_t kind = 0;
  if (!r.pod(kind) || (kind != 0 && kind != 1)) return std::nullopt;
  mesh.kind = kind == 0 ? MeshKind::tetrahedral : MeshKind::hexahedral;
  std::uint64_t n_planes = 0;
  if (!r.array(mesh.nodes) || !r.array(mesh.cells) || !r.array(mesh.cell_body) ||
      !read_groups(r, mesh.bodies) || !r.array(mesh.faces) || !r.array(mesh.face_surface) ||
      !read_groups(r, mesh.surfaces) || !r.pod(n_planes) || n_planes > kMaxCount)
    return std::nullopt;
  mesh.planes.resize(n_planes);
  for (auto& p : mesh.planes)
    if (!r.string(p.surface) || !r.pod(p.center) || !r.pod(p.normal) || !r.pod(p.extent_radius))
      return std::nullopt;
  // Consistency of the counts, so a damaged file is refused rather than returned.
  const size_t npc = mesh.nodes_per_cell(), npf = mesh.nodes_per_face();
  if (mesh.cells.size() != npc * mesh.cell_body.size() ||
      mesh.faces.size() != npf * mesh.face_surface.size() ||
      mesh.planes.size() != mesh.surfaces.size() || in.peek() != std::char_traits<char>::eof())
    return std::nullopt;
  return mesh;
}

void write_mesh_cache(const std::filesystem::path& file, const Mesh& mesh) {
  // Atomic with a unique temporary name: several processes may mesh the same scene at once.
  write_file_atomically(file, [&](std::ostream& out) {
    out.write(kMagic, 8);
    Writer w(out);
    w.pod(std::int32_t(mesh.kind == MeshKind::tetrahedral ? 0 : 1));
    w.array(mesh.nodes);
    w.array(mesh.cells);
    w.array(mesh.cell_body);
    write_groups(w, mesh.bodies);
    w.array(mesh.faces);
    w.array(mesh.face_surface);
    write_groups(w, mesh.surfaces);
    w.pod(std::uint64_t(mesh.planes.size()));
    for (const auto& p : mesh.planes) {
      w.string(p.surface);
      w.pod(p.center);
      w.pod(p.normal);
      w.pod(p.extent_radius);
    }
  });
}

} // namespace sb
