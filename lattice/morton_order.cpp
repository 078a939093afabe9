#include "lattice/morton_order.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <numeric>

namespace sb::lattice {
namespace {

// Spreads the low 21 bits of v so that there are two zero bits between each.
std::uint64_t spread_bits(std::uint64_t v) {
  v &= 0x1fffff;
  v = (v | v << 32) & 0x1f00000000ffffULL;
  v = (v | v << 16) & 0x1f0000ff0000ffULL;
  v = (v | v << 8) & 0x100f00f00f00f00fULL;
  v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
  v = (v | v << 2) & 0x1249249249249249ULL;
  return v;
}

} // namespace

std::vector<int> morton_order(const std::vector<double>& xyz) {
  const std::size_t n = xyz.size() / 3;
  double lo[3], hi[3];
  for (int a = 0; a < 3; ++a) {
    lo[a] = std::numeric_limits<double>::max();
    hi[a] = std::numeric_limits<double>::lowest();
  }
  for (std::size_t p = 0; p < n; ++p)
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], xyz[3 * p + a]);
      hi[a] = std::max(hi[a], xyz[3 * p + a]);
    }
  // One common scale for the three axes keeps the cells cubic.
  double extent = 0;
  for (int a = 0; a < 3; ++a)
    extent = std::max(extent, hi[a] - lo[a]);
  const double scale = extent > 0 ? double((1 << 21) - 1) / extent : 0.0;
  std::vector<std::uint64_t> code(n);
  for (std::size_t p = 0; p < n; ++p) {
    std::uint64_t c = 0;
    for (int a = 0; a < 3; ++a)
      c |= spread_bits(static_cast<std::uint64_t>((xyz[3 * p + a] - lo[a]) * scale)) << a;
    code[p] = c;
  }
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return code[a] < code[b]; });
  return order;
}

} // namespace sb::lattice
