#pragma once
/// @file
/// The project's one counter-based random source (CONVENTIONS.md: randomness is data). Every
/// draw is a pure function of integers (a seed, a stream tag, a frame, an index), so draws do
/// not depend on the order or the thread they are made in, and the same seed gives the same
/// bytes on every standard library and compiler: no std::uniform_real_distribution (its
/// algorithm is unspecified), no global state.
///
/// The mixing function is SplitMix64 (Steele, Lea and Flood, "Fast splittable pseudorandom
/// number generators", OOPSLA 2014; the finaliser constants of Stafford's Mix13). std::mt19937_64,
/// which the phantom and robot draws use as a sequential engine, is fully specified by the C++
/// standard; UniformNonzero01 / UniformHalfOpen01 turn its 64-bit outputs into doubles the same way.

#include <cmath>
#include <cstdint>

namespace bifurc {

/// SplitMix64's golden-ratio increment, 2^64 / phi.
constexpr uint64_t kGoldenGamma = 0x9E3779B97F4A7C15ull;

/// SplitMix64's finaliser alone: a bijective, well-mixed 64-bit hash of `z`.
constexpr uint64_t Mix64(uint64_t z) {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

/// SplitMix64 of a counter: the finaliser of `x + kGoldenGamma` (the generator's output for the
/// state `x`).
constexpr uint64_t SplitMix64(uint64_t x) { return Mix64(x + kGoldenGamma); }

/// A double uniform in (0, 1] from the top 53 bits of `bits`: never 0, so log() and Box-Muller
/// are safe. (k + 0.5) / 2^53 rounds to exactly 1.0 for the one top value k = 2^53 - 1 (a
/// probability of 2^-53); the formula stays as it is because every stored result was drawn
/// with it.
constexpr double UniformNonzero01(uint64_t bits) {
  return (static_cast<double>(bits >> 11) + 0.5) * (1.0 / 9007199254740992.0);
}

/// A double uniform in [0, 1) from the top 53 bits of `bits`.
constexpr double UniformHalfOpen01(uint64_t bits) { return static_cast<double>(bits >> 11) * 0x1.0p-53; }

/// A standard normal from two uniforms in (0, 1): the cosine branch of Box-Muller.
inline double BoxMuller(double u1, double u2) {
  return std::sqrt(-2 * std::log(u1)) * std::cos(6.283185307179586 * u2);
}

/// SplitMix64 as a sequential generator: each Next() advances the state by kGoldenGamma and
/// returns its finaliser. A stream is seeded from integers (e.g. the scenario seed xor a
/// stream tag, then the frame index).
struct SplitMix64Stream {
  uint64_t state = 0;
  uint64_t Next() { return Mix64(state += kGoldenGamma); }
  /// Uniform in (0, 1] (UniformNonzero01).
  double Uniform() { return UniformNonzero01(Next()); }
  /// Standard normal (Box-Muller, one of the pair: two Next() per draw).
  double Normal() {
    const double u1 = Uniform(), u2 = Uniform();
    return BoxMuller(u1, u2);
  }
};

}  // namespace bifurc
