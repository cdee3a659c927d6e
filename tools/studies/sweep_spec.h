#pragma once
/// @file
/// Parameter specs of `bifurc sweep` (docs/sweeps.md): `--param KEY=SPEC` expands to a list of
/// values (a grid), or, with `--random N`, is a distribution sampled by a Latin hypercube.
///
///   SPEC := A:B:STEP        numbers A, A+STEP, ... up to B (inclusive, within 1e-9 STEP)
///         | A..B            integers A to B
///         | V1,V2,...       a list (numbers or words)
///         | V               one value
///         | uniform(A,B) | loguniform(A,B) | randint(A,B) | choice(V1,V2,...)   (--random only)
///
/// Values are kept as the text a scenario override gets (`KEY=VALUE`), formatted with at most
/// 12 significant digits so that 0.1 + 0.2 stays "0.3".

#include <cstdint>
#include <string>
#include <vector>

namespace bifurc {

/// One `--param KEY=SPEC`.
struct ParamSpec {
  std::string key;                   ///< dotted scenario key, e.g. pipeline.delta_bd_mm
  std::string text;                  ///< the SPEC as given
  enum class Kind { kGrid, kUniform, kLogUniform, kRandInt, kChoice } kind = Kind::kGrid;
  std::vector<std::string> values;   ///< kGrid and kChoice
  double lo = 0, hi = 0;             ///< kUniform, kLogUniform, kRandInt
};

/// Parses `KEY=SPEC`. Throws InputError naming the option, the key and the spec:
/// `--param pipeline.delta_s_px=5:x: A:B:STEP needs numbers (got 5:x)`.
ParamSpec ParseParam(const std::string& assignment);

/// The values of a grid spec (a distribution is an InputError: it needs --random).
std::vector<std::string> GridValues(const ParamSpec& spec);

/// `n` samples of several specs by a Latin hypercube (one stratum per sample and parameter,
/// strata permuted independently per parameter; a grid spec is a choice over its values).
/// Deterministic from `seed`. Returns samples[i][p].
std::vector<std::vector<std::string>> LatinHypercube(const std::vector<ParamSpec>& specs, int n, uint64_t seed);

/// The value of one spec at a quantile `u` in [0, 1): uniform and loguniform between lo and hi,
/// randint's integers lo..hi, a grid or choice's values in equal parts (what LatinHypercube
/// draws in its strata).
std::string SampleValue(const ParamSpec& spec, double u);

/// One independent draw of every spec (no hypercube: the draws of an unbounded stream, e.g.
/// the Python module's training stream), a function of (`seed`, `index`) only. Returns
/// sample[p].
std::vector<std::string> IndependentSample(const std::vector<ParamSpec>& specs, uint64_t seed, uint64_t index);

/// The most configurations a grid may have (beyond it: --random N, or fewer values).
inline constexpr size_t kMaxGridConfigurations = 10000000;

/// How many configurations the product of the specs' grids has; InputError beyond
/// kMaxGridConfigurations, found before anything is built.
size_t GridSize(const std::vector<ParamSpec>& specs);

/// The cartesian product of the specs' grids (the last spec varies fastest); InputError when
/// GridSize would.
std::vector<std::vector<std::string>> GridProduct(const std::vector<ParamSpec>& specs);

/// A number as sweep values are written (at most 12 significant digits).
std::string FormatValue(double v);

}  // namespace bifurc
