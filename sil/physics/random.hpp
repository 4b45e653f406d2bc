#pragma once
// Seeded random numbers whose sequence is fixed by the C++ standard (std::mt19937_64's output is
// specified) with the distributions written here: std::uniform_real_distribution and
// std::normal_distribution are implementation-defined, so a run would not reproduce across
// standard libraries. Box-Muller uses std::log/std::sqrt/std::cos, which are bit-identical on one
// toolchain and libm (what the determinism test checks), not necessarily across libm versions.

#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

namespace divepilot::sil {

class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}

  // 64 raw bits (the engine's next output): bytes of junk frames, indices into a list.
  std::uint64_t bits() noexcept { return engine_(); }

  // Uniform on [0, 1) from the top 53 bits.
  double uniform() noexcept { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }

  // Standard normal (Box-Muller, both values used).
  double normal() noexcept {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    const double u1 = 1.0 - uniform();  // (0, 1]: log is finite
    const double u2 = uniform();
    const double r = std::sqrt(-2.0 * std::log(u1));
    spare_ = r * std::sin(2.0 * std::numbers::pi * u2);
    has_spare_ = true;
    return r * std::cos(2.0 * std::numbers::pi * u2);
  }

 private:
  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace divepilot::sil
