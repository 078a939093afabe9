#include "lattice/vec4.hpp"

namespace sb::lattice {

namespace {
bool& baseline_forced() {
  static bool forced = false;
  return forced;
}
} // namespace

bool cpu_has_avx2() {
  static const bool avx2 = (__builtin_cpu_init(), __builtin_cpu_supports("avx2"));
  return avx2 && !baseline_forced();
}

void force_baseline_kernels(bool on) {
  baseline_forced() = on;
}

} // namespace sb::lattice
