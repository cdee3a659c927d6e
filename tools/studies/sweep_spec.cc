#include "tools/studies/sweep_spec.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "pipeline/core/check.h"
#include "pipeline/core/random.h"

namespace bifurc {

namespace {

[[noreturn]] void Bad(const std::string& assignment, const std::string& what) {
  throw InputError("--param " + assignment + ": " + what + " (got " +
                   assignment.substr(assignment.find('=') == std::string::npos ? 0 : assignment.find('=') + 1) + ")");
}

bool ToNumber(const std::string& s, double* out) {
  if (s.empty()) return false;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size() || !std::isfinite(v)) return false;
  *out = v;
  return true;
}

bool ToInteger(const std::string& s, long long* out) {
  if (s.empty()) return false;
  char* end = nullptr;
  const long long v = std::strtoll(s.c_str(), &end, 10);
  if (end != s.c_str() + s.size()) return false;
  *out = v;
  return true;
}

std::vector<std::string> Split(const std::string& s, char sep) {
  std::vector<std::string> out;
  size_t start = 0;
  while (true) {
    const size_t k = s.find(sep, start);
    out.push_back(s.substr(start, k == std::string::npos ? std::string::npos : k - start));
    if (k == std::string::npos) break;
    start = k + 1;
  }
  return out;
}

std::string Trim(const std::string& s) {
  const size_t a = s.find_first_not_of(" \t"), b = s.find_last_not_of(" \t");
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

// The sweep's own, fully specified randomness (pipeline/core/random.h).
double Uniform01(uint64_t seed, uint64_t a, uint64_t b) {
  return UniformNonzero01(SplitMix64(SplitMix64(seed ^ 0x5ee9u) ^ SplitMix64(a * 0x100000001b3ULL + b)));
}

}  // namespace

std::string FormatValue(double v) {
  char buf[40];
  std::snprintf(buf, sizeof(buf), "%.12g", v);
  std::string s = buf;
  if (s == "-0") s = "0";
  return s;
}

ParamSpec ParseParam(const std::string& assignment) {
  const size_t eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) Bad(assignment, "must be KEY=SPEC");
  ParamSpec p;
  p.key = Trim(assignment.substr(0, eq));
  p.text = Trim(assignment.substr(eq + 1));
  if (p.key.empty() || p.key.find_first_of(" \t=,") != std::string::npos) Bad(assignment, "KEY must be a dotted scenario key");
  if (p.text.empty()) Bad(assignment, "SPEC is empty");
  const std::string& t = p.text;
  // Distributions: NAME(ARGS).
  const size_t open = t.find('(');
  if (open != std::string::npos) {
    if (t.back() != ')') Bad(assignment, "a distribution is NAME(ARGS)");
    const std::string name = t.substr(0, open);
    std::vector<std::string> args = Split(t.substr(open + 1, t.size() - open - 2), ',');
    for (auto& a : args) a = Trim(a);
    if (name == "choice") {
      if (args.empty() || std::any_of(args.begin(), args.end(), [](const std::string& a) { return a.empty(); }))
        Bad(assignment, "choice(V1,V2,...) needs values");
      p.kind = ParamSpec::Kind::kChoice;
      p.values = args;
      return p;
    }
    if (name != "uniform" && name != "loguniform" && name != "randint")
      Bad(assignment, "unknown distribution, must be uniform(A,B) | loguniform(A,B) | randint(A,B) | choice(...)");
    if (args.size() != 2 || !ToNumber(args[0], &p.lo) || !ToNumber(args[1], &p.hi))
      Bad(assignment, name + "(A,B) needs two numbers");
    if (!(p.lo < p.hi)) Bad(assignment, name + "(A,B) needs A < B");
    if (name == "loguniform") {
      if (p.lo <= 0) Bad(assignment, "loguniform(A,B) needs 0 < A < B");
      p.kind = ParamSpec::Kind::kLogUniform;
    } else if (name == "randint") {
      long long a = 0, b = 0;
      if (!ToInteger(args[0], &a) || !ToInteger(args[1], &b)) Bad(assignment, "randint(A,B) needs integers");
      // Exact as doubles, and B - A + 1 fits a 64-bit integer (found by the sweep_spec fuzzer).
      constexpr long long kExact = 1LL << 53;
      if (a < -kExact || a > kExact || b < -kExact || b > kExact)
        Bad(assignment, "randint(A,B) needs integers within +-9007199254740992");
      p.kind = ParamSpec::Kind::kRandInt;
    } else {
      p.kind = ParamSpec::Kind::kUniform;
    }
    return p;
  }
  // Integer range A..B.
  const size_t dots = t.find("..");
  if (dots != std::string::npos) {
    long long a = 0, b = 0;
    if (!ToInteger(t.substr(0, dots), &a) || !ToInteger(t.substr(dots + 2), &b)) Bad(assignment, "A..B needs integers");
    if (b < a) Bad(assignment, "A..B needs A <= B");
    if (static_cast<unsigned long long>(b) - static_cast<unsigned long long>(a) >= 1000000ull)  // no signed overflow
      Bad(assignment, "A..B has more than 1000000 values");
    for (long long k = a; k <= b; ++k) p.values.push_back(std::to_string(k));
    return p;
  }
  // Number range A:B:STEP.
  if (t.find(':') != std::string::npos) {
    const std::vector<std::string> parts = Split(t, ':');
    double a = 0, b = 0, step = 0;
    if (parts.size() != 3 || !ToNumber(parts[0], &a) || !ToNumber(parts[1], &b) || !ToNumber(parts[2], &step))
      Bad(assignment, "A:B:STEP needs numbers");
    if (!(step > 0)) Bad(assignment, "A:B:STEP needs STEP > 0");
    if (b < a) Bad(assignment, "A:B:STEP needs A <= B");
    const double count = std::floor((b - a) / step + 1e-9);
    if (count >= 1000000) Bad(assignment, "A:B:STEP has more than 1000000 values");
    for (long long k = 0; k <= static_cast<long long>(count); ++k) p.values.push_back(FormatValue(a + k * step));
    return p;
  }
  // A list, or one value.
  for (std::string v : Split(t, ',')) {
    v = Trim(v);
    if (v.empty()) Bad(assignment, "a list has an empty value");
    p.values.push_back(v);
  }
  return p;
}

std::vector<std::string> GridValues(const ParamSpec& spec) {
  if (spec.kind != ParamSpec::Kind::kGrid)
    throw InputError("--param " + spec.key + "=" + spec.text + ": a distribution needs --random N");
  return spec.values;
}

size_t GridSize(const std::vector<ParamSpec>& specs) {
  size_t n = 1;
  for (const ParamSpec& s : specs) {
    n *= GridValues(s).size();  // each at most 1000001 values and n <= 10^7: no overflow
    if (n > kMaxGridConfigurations)
      throw InputError("--param: the grid has more than " + std::to_string(kMaxGridConfigurations) +
                       " configurations (use --random N, or fewer values)");
  }
  return n;
}

std::vector<std::vector<std::string>> GridProduct(const std::vector<ParamSpec>& specs) {
  // Sized first: a grid too big fails at once instead of after building gigabytes of rows.
  std::vector<std::vector<std::string>> rows;
  rows.reserve(GridSize(specs));
  rows.emplace_back();
  for (const ParamSpec& s : specs) {
    const std::vector<std::string> values = GridValues(s);
    std::vector<std::vector<std::string>> next;
    next.reserve(rows.size() * values.size());
    for (const auto& r : rows)
      for (const std::string& v : values) {
        next.push_back(r);
        next.back().push_back(v);
      }
    rows = std::move(next);
  }
  return rows;
}

std::string SampleValue(const ParamSpec& s, double u) {
  switch (s.kind) {
    case ParamSpec::Kind::kUniform: return FormatValue(s.lo + u * (s.hi - s.lo));
    case ParamSpec::Kind::kLogUniform: return FormatValue(s.lo * std::pow(s.hi / s.lo, u));
    case ParamSpec::Kind::kRandInt: {
      const long long lo = static_cast<long long>(s.lo), hi = static_cast<long long>(s.hi);
      return std::to_string(std::min(hi, lo + static_cast<long long>(std::floor(u * (hi - lo + 1)))));
    }
    case ParamSpec::Kind::kGrid:
    case ParamSpec::Kind::kChoice:
      break;
  }
  return s.values[std::min(s.values.size() - 1, static_cast<size_t>(std::floor(u * s.values.size())))];
}

std::vector<std::vector<std::string>> LatinHypercube(const std::vector<ParamSpec>& specs, int n, uint64_t seed) {
  BIFURC_CHECK(n > 0);
  std::vector<std::vector<std::string>> out(n, std::vector<std::string>(specs.size()));
  for (size_t p = 0; p < specs.size(); ++p) {
    // A permutation of the strata (Fisher-Yates on the sweep's own random stream).
    std::vector<int> perm(n);
    for (int i = 0; i < n; ++i) perm[i] = i;
    for (int i = n - 1; i > 0; --i) {
      const int j = static_cast<int>(Uniform01(seed, 2 * p, i) * (i + 1));
      std::swap(perm[i], perm[std::min(j, i)]);
    }
    for (int i = 0; i < n; ++i) {
      const double u = (perm[i] + Uniform01(seed, 2 * p + 1, i)) / n;  // in stratum perm[i]
      out[i][p] = SampleValue(specs[p], u);
    }
  }
  return out;
}

std::vector<std::string> IndependentSample(const std::vector<ParamSpec>& specs, uint64_t seed, uint64_t index) {
  std::vector<std::string> out;
  // One random stream per parameter (2^40 + p), apart from LatinHypercube's (2p, 2p + 1).
  for (size_t p = 0; p < specs.size(); ++p) out.push_back(SampleValue(specs[p], Uniform01(seed, (uint64_t(1) << 40) + p, index)));
  return out;
}

}  // namespace bifurc
