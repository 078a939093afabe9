#include "continuum/cell_order_cache.hpp"

#include "workbench/base/error.hpp"
#include "workbench/output/atomic_file.hpp"

#include <deal.II/grid/grid_tools.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <fmt/format.h>
#include <fstream>

namespace sb::continuum {

namespace {

constexpr char magic[8] = {'S', 'B', 'H', 'E', 'X', 'O', 'R', '1'};

std::uint64_t cells_hash(const std::vector<dealii::CellData<3>>& cells) {
  std::uint64_t h = 1469598103934665603ULL; // FNV-1a
  const auto mix = [&](std::uint64_t v) {
    for (int b = 0; b < 8; ++b) {
      h ^= (v >> (8 * b)) & 0xff;
      h *= 1099511628211ULL;
    }
  };
  mix(cells.size());
  for (const auto& c : cells)
    for (unsigned int v : c.vertices)
      mix(v);
  return h;
}

template <class T> std::array<unsigned int, 8> sorted_vertices(const T* v) {
  std::array<unsigned int, 8> s{};
  std::copy_n(v, 8, s.begin());
  std::sort(s.begin(), s.end());
  return s;
}

// The cached order if the file holds one for these cells (same count, each cell the same
// vertices), else false.
bool read_order(const std::filesystem::path& file, std::vector<dealii::CellData<3>>& cells) {
  std::ifstream in(file, std::ios::binary);
  char m[8];
  std::uint64_t n = 0;
  if (!in.read(m, 8) || !std::equal(m, m + 8, magic) ||
      !in.read(reinterpret_cast<char*>(&n), sizeof n) || n != cells.size())
    return false;
  std::vector<std::uint32_t> v(8 * n);
  if (!in.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(4 * v.size())))
    return false;
  for (std::size_t c = 0; c < n; ++c) {
    if (sorted_vertices(&v[8 * c]) != sorted_vertices(cells[c].vertices.data())) return false;
  }
  for (std::size_t c = 0; c < n; ++c)
    std::copy_n(v.begin() + 8 * c, 8, cells[c].vertices.begin());
  return true;
}

} // namespace

bool consistently_order_cells_cached(std::vector<dealii::CellData<3>>& cells,
                                     const std::filesystem::path& cache_dir) {
  if (cache_dir.empty()) {
    dealii::GridTools::consistently_order_cells(cells);
    return false;
  }
  const auto file = cache_dir / fmt::format("hex-order-{:016x}.bin", cells_hash(cells));
  if (read_order(file, cells)) return true;
  dealii::GridTools::consistently_order_cells(cells);
  try {
    sb::write_file_atomically(file, [&](std::ostream& out) {
      const std::uint64_t n = cells.size();
      out.write(magic, 8);
      out.write(reinterpret_cast<const char*>(&n), sizeof n);
      for (const auto& c : cells)
        for (unsigned int v : c.vertices) {
          const std::uint32_t x = v;
          out.write(reinterpret_cast<const char*>(&x), sizeof x);
        }
    });
  } catch (const sb::InputError&) {
    // A read-only cache costs the reordering next time, nothing else.
  }
  return false;
}

} // namespace sb::continuum
