#pragma once
// A random source whose numbers are the same on every platform and library:
// std::uniform_real_distribution is implementation-defined, so we map the raw
// 64-bit output of mt19937_64 (fully specified by the standard) ourselves.
#include <cstdint>
#include <random>

namespace abrade {

class Rng {
  public:
    explicit Rng(std::uint64_t seed) : engine_(seed) {}
    /// Uniform in [0, 1) with 53 random bits.
    double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
    /// Uniform in [a, b).
    double uniform(double a, double b) { return a + (b - a) * uniform(); }

  private:
    std::mt19937_64 engine_;
};

} // namespace abrade
