#include "pipeline/scoring/metrics.h"
#include "tools/studies/suite.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>

#include "pipeline/core/check.h"
#include "pipeline/scoring/scoring.h"
#include "pipeline/core/yaml_archive.h"
#include "tools/runner/scenario.h"

namespace bifurc {

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

// Every aggregate a suite compares, which direction is worse and its default tolerance, then
// the per-run tolerances (the metric registry, pipeline/scoring/metrics.h).
const std::vector<Tolerance>& DefaultTolerances() {
  static const std::vector<Tolerance> k = [] {
    std::vector<Tolerance> v;
    for (const AggregateMetric& m : AggregateMetricList())
      if (m.default_tolerance) v.push_back({m.name, m.better == Better::kLower, *m.default_tolerance});
    for (const RunMetric& m : RunMetricList())
      if (!m.run_tolerance_key.empty()) v.push_back({m.run_tolerance_key, m.better == Better::kLower, m.run_tolerance});
    return v;
  }();
  return k;
}
std::string Text(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) return "null";
  if (n.IsScalar()) return n.Scalar();
  return EmitYaml(n);
}

class SuiteReader {
 public:
  SuiteReader(std::string name, std::string dir) : dir_(std::move(dir)) { source_.file_name = std::move(name); }

  [[noreturn]] void Fail(const YAML::Node& n, const std::string& key, const std::string& what) const {
    const std::string where = n.IsDefined() ? source_.LocationOf(key, n) : source_.file_name;
    throw InputError(where + ": " + key + ": " + what + " (got " + Text(n) + ")");
  }

  Suite Read(const YAML::Node& root, const std::vector<std::string>& extra) {
    Suite s;
    s.file = source_.file_name;
    if (!root.IsMap()) Fail(root, "suite", "must be a mapping with name and runs");
    for (auto it = root.begin(); it != root.end(); ++it) {
      const std::string key = it->first.as<std::string>();
      if (key != "name" && key != "description" && key != "runs" && key != "tolerances")
        Fail(it->first, key, "unknown key (a suite has name, description, runs, tolerances)");
    }
    if (!root["name"] || !root["name"].IsScalar() || root["name"].Scalar().empty())
      Fail(root["name"], "name", "missing or not a string (every suite names itself; baselines check it)");
    s.name = root["name"].Scalar();
    if (root["description"]) s.description = Text(root["description"]);
    const YAML::Node runs = root["runs"];
    if (!runs || !runs.IsSequence() || runs.size() == 0) Fail(runs, "runs", "must be a non-empty list");
    std::set<std::string> ids;
    for (size_t i = 0; i < runs.size(); ++i) ReadEntry(runs[i], "runs[" + std::to_string(i) + "]", extra, &s, &ids);
    s.tolerances = DefaultTolerances();
    if (const YAML::Node t = root["tolerances"]) {
      if (!t.IsMap()) Fail(t, "tolerances", "must be a mapping metric: tolerance");
      for (auto it = t.begin(); it != t.end(); ++it) {
        const std::string metric = it->first.as<std::string>();
        const std::string key = "tolerances." + metric;
        auto tol = std::find_if(s.tolerances.begin(), s.tolerances.end(),
                                [&](const Tolerance& x) { return x.metric == metric; });
        if (tol == s.tolerances.end()) {
          std::string known;
          for (const Tolerance& x : DefaultTolerances()) known += (known.empty() ? "" : " | ") + x.metric;
          Fail(it->first, key, "unknown metric, must be one of " + known);
        }
        double v = 0;
        try {
          v = it->second.as<double>();
        } catch (const std::exception&) {
          Fail(it->second, key, "must be a number");
        }
        if (!(v >= 0) || !std::isfinite(v)) Fail(it->second, key, "must be >= 0");
        tol->tolerance = v;
      }
    }
    return s;
  }

 private:
  // A seed in decimal digits that fits 64 bits (stoull would throw out_of_range: exit 3).
  static bool ParseSeed(const std::string& t, uint64_t* seed) {
    if (t.empty() || t.find_first_not_of("0123456789") != std::string::npos) return false;
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), *seed);
    return ec == std::errc() && end == t.data() + t.size();
  }

  std::vector<uint64_t> Seeds(const YAML::Node& n, const std::string& key) const {
    std::vector<uint64_t> seeds;
    auto one = [&](const YAML::Node& x) {
      uint64_t seed = 0;
      if (!ParseSeed(x.IsScalar() ? x.Scalar() : "", &seed))
        Fail(x, key, "must be integers in [0, 2^64): N, [N, M, ...] or \"A..B\"");
      return seed;
    };
    if (!n) return {1};
    if (n.IsSequence()) {
      for (const auto& x : n) seeds.push_back(one(x));
    } else if (n.IsScalar() && n.Scalar().find("..") != std::string::npos) {
      const std::string t = n.Scalar();
      const size_t dots = t.find("..");
      const std::string a = t.substr(0, dots), b = t.substr(dots + 2);
      uint64_t lo = 0, hi = 0;
      if (!ParseSeed(a, &lo) || !ParseSeed(b, &hi))
        Fail(n, key, "must be a range \"A..B\" of integers in [0, 2^64)");
      if (hi < lo || hi - lo > 100000) Fail(n, key, "must be a range A..B with A <= B (at most 100000 seeds)");
      // Not `k <= hi; ++k`: that never ends when hi is the largest seed.
      for (uint64_t k = lo;; ++k) {
        seeds.push_back(k);
        if (k == hi) break;
      }
    } else {
      seeds.push_back(one(n));
    }
    if (seeds.empty()) Fail(n, key, "must name at least one seed");
    return seeds;
  }

  void ReadEntry(const YAML::Node& e, const std::string& key, const std::vector<std::string>& extra, Suite* s,
                 std::set<std::string>* ids) {
    if (!e.IsMap()) Fail(e, key, "must be a mapping {scenario, seeds, set, label}");
    for (auto it = e.begin(); it != e.end(); ++it) {
      const std::string k = it->first.as<std::string>();
      if (k != "scenario" && k != "seeds" && k != "set" && k != "label")
        Fail(it->first, key + "." + k, "unknown key (a run has scenario, seeds, set, label)");
    }
    const YAML::Node sc = e["scenario"];
    if (!sc || !sc.IsScalar()) Fail(sc, key + ".scenario", "missing (the scenario file, relative to the suite)");
    const fs::path file = fs::path(dir_) / sc.Scalar();
    std::error_code ec;
    if (!fs::is_regular_file(file, ec)) Fail(sc, key + ".scenario", "file not found: " + file.string());
    std::vector<std::string> overrides;
    if (const YAML::Node set = e["set"]) {
      if (set.IsMap()) {
        for (auto it = set.begin(); it != set.end(); ++it) {
          const std::string k = it->first.as<std::string>();
          if (!it->second.IsScalar()) Fail(it->second, key + ".set." + k, "must be a scalar value");
          overrides.push_back(k + "=" + it->second.Scalar());
        }
      } else if (set.IsSequence()) {
        for (const auto& x : set) {
          if (!x.IsScalar() || x.Scalar().find('=') == std::string::npos)
            Fail(x, key + ".set", "must be KEY=VALUE strings or a mapping KEY: VALUE");
          overrides.push_back(x.Scalar());
        }
      } else {
        Fail(set, key + ".set", "must be a mapping KEY: VALUE or a list of KEY=VALUE");
      }
      for (const std::string& o : overrides)
        if (o.rfind("seed=", 0) == 0) Fail(set, key + ".set", "sets the seed; list seeds under 'seeds' instead");
    }
    std::string label = e["label"] && e["label"].IsScalar() ? e["label"].Scalar() : file.stem().string();
    if (label.empty() || label.find_first_of("/ \t\"<>&") != std::string::npos)
      Fail(e["label"], key + ".label", "must be a non-empty name without spaces, slashes or quotes");
    for (uint64_t seed : Seeds(e["seeds"], key + ".seeds")) {
      SuiteRun run;
      run.label = label;
      run.seed = seed;
      run.id = label + "/seed" + std::to_string(seed);
      run.scenario_file = file.lexically_normal().string();
      run.overrides.push_back("seed=" + std::to_string(seed));
      run.overrides.insert(run.overrides.end(), overrides.begin(), overrides.end());
      run.overrides.insert(run.overrides.end(), extra.begin(), extra.end());
      if (!ids->insert(run.id).second)
        Fail(e, key, "run " + run.id + " appears twice (give one of them a different label)");
      // Load now: a bad key or value fails before anything runs.
      const Scenario scenario = LoadScenario(run.scenario_file, run.overrides);
      ValidateForRun(scenario);
      s->runs.push_back(run);
    }
  }

  YamlSource source_;
  std::string dir_;
};

// NaN for null.
double Value(const json& j, const std::string& key) {
  if (!j.contains(key) || j[key].is_null()) return std::numeric_limits<double>::quiet_NaN();
  if (j[key].is_boolean()) return j[key].get<bool>() ? 1 : 0;
  return j[key].get<double>();
}

bool Worse(double base, double now, const Tolerance& t) {
  if (std::isnan(base)) return false;  // nothing to hold against
  if (std::isnan(now)) return true;    // a metric that existed is gone
  return t.higher_is_worse ? now > base + t.tolerance + 1e-12 : now < base - t.tolerance - 1e-12;
}

std::string XmlEscape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      default: o += c;
    }
  }
  return o;
}

}  // namespace

Suite ParseSuite(const std::string& text, const std::string& name, const std::string& dir,
                 const std::vector<std::string>& extra_overrides) {
  SuiteReader reader(name, dir);
  return reader.Read(ParseYamlText(text, name), extra_overrides);
}

Suite LoadSuite(const std::string& path, const std::vector<std::string>& extra_overrides) {
  SuiteReader reader(path, fs::path(path).parent_path().string());
  const YAML::Node root = ParseYamlFile(path);
  if (!root || root.IsNull()) throw InputError(path + ": empty file (expected a suite: name, runs)");
  return reader.Read(root, extra_overrides);
}

std::vector<SuiteRunResult> RunSuite(const Suite& suite, const SuiteRunOptions& o) {
  // Every run's scenario and stage keys first, and the last run that needs each stage.
  std::vector<Scenario> scenarios;
  std::vector<StageKeys> keys;
  std::map<uint64_t, size_t> last_use;
  RunOptions ko;
  ko.jobs = o.jobs;
  for (const SuiteRun& run : suite.runs) {
    scenarios.push_back(LoadScenario(run.scenario_file, run.overrides));  // names file:line:col
    try {
      ValidateForRun(scenarios.back());
    } catch (const InputError& e) {
      throw InputError("run " + run.id + " (" + run.scenario_file + "): " + e.what());
    }
    keys.push_back(KeysOf(scenarios.back(), ko));
    for (uint64_t key : keys.back().of) last_use[key] = scenarios.size() - 1;
  }
  StageCache cache(16);
  std::vector<SuiteRunResult> results;
  for (size_t i = 0; i < suite.runs.size(); ++i) {
    const SuiteRun& run = suite.runs[i];
    if (o.on_run_start) o.on_run_start(i, run);
    RunOptions ro;
    ro.jobs = o.jobs;
    ro.cache = &cache;
    ro.cancel = o.cancel;
    if (o.on_progress)
      ro.on_progress = [&o, i](const std::string& stage, size_t done, size_t n) { o.on_progress(i, stage, done, n); };
    RunResult r;
    try {
      r = RunScenario(scenarios[i], ro, keys[i]);
    } catch (const InputError& e) {
      throw InputError("run " + run.id + " (" + run.scenario_file + "): " + e.what());
    }
    // After its last run a stage leaves the cache (the result keeps what it needs).
    for (uint64_t key : keys[i].of)
      if (last_use[key] == i) cache.Forget(key);
    SuiteRunResult kept = SuiteRunResultOf(run, r);
    if (o.on_run_done) o.on_run_done(i, r, &kept);
    results.push_back(std::move(kept));
  }
  return results;
}

SuiteRunResult SuiteRunResultOf(const SuiteRun& run, const RunResult& result) {
  SuiteRunResult x;
  x.run = run;
  x.metrics = RunMetricsJson(result.score, &result.segmentation->quality);
  x.seconds = result.total_seconds;
  return x;
}

json AggregateMetrics(const std::vector<SuiteRunResult>& runs) {
  std::vector<json> metrics;
  metrics.reserve(runs.size());
  for (const SuiteRunResult& r : runs) metrics.push_back(r.metrics);
  return AggregateRunMetrics(metrics);
}

std::string Regression::Describe() const {
  std::ostringstream os;
  os << metric << ": " << baseline << " -> " << now << " (tolerance " << tolerance << ")";
  return os.str();
}

json BaselineJson(const Suite& suite, const std::vector<SuiteRunResult>& runs) {
  json b;
  b["suite"] = suite.name;
  b["bifurc_version"] = "0.1.0";
  b["aggregate"] = AggregateMetrics(runs);
  b["runs"] = json::object();
  for (const SuiteRunResult& r : runs) b["runs"][r.run.id] = r.metrics;
  return b;
}

std::vector<Regression> RunRegressions(const SuiteRunResult& run, const json& base, const Suite& suite) {
  std::vector<Regression> out;
  const json& m = run.metrics;
  auto tolerance = [&suite](const std::string& key) {
    return std::find_if(suite.tolerances.begin(), suite.tolerances.end(),
                        [&key](const Tolerance& x) { return x.metric == key; })
        ->tolerance;
  };
  for (const RunMetric& x : RunMetricList()) {
    const char* key = x.name.c_str();
    if (x.regression_when_lost && base.contains(key) && base[key].is_boolean() && base[key].get<bool>() &&
        !m[key].get<bool>())
      out.push_back({x.name, 1, 0, 0});
    if (x.run_tolerance_key.empty()) continue;
    const double t = tolerance(x.run_tolerance_key);
    const double b0 = Value(base, key), now = Value(m, key);
    if (!std::isnan(b0) && !std::isnan(now) && now > b0 + t) out.push_back({x.name, b0, now, t});
  }
  return out;
}

void CheckBaseline(const Suite& suite, const json& baseline, const std::string& file) {
  if (!baseline.is_object() || !baseline.contains("suite") || !baseline["suite"].is_string() ||
      !baseline.contains("aggregate") || !baseline.contains("runs") || !baseline["runs"].is_object())
    throw InputError(file + ": not a suite baseline (expected {suite, aggregate, runs}; write one with --update-baseline)");
  if (baseline["suite"].get<std::string>() != suite.name)
    throw InputError(file + ": suite: is the baseline of suite '" +
                     Printable(baseline["suite"].get<std::string>(), 60) + "', not '" + suite.name + "' (" +
                     suite.file + ")");
  std::set<std::string> now, then;
  for (const SuiteRun& r : suite.runs) now.insert(r.id);
  for (auto it = baseline["runs"].begin(); it != baseline["runs"].end(); ++it) then.insert(it.key());
  if (now != then) {
    std::string only_now, only_then;
    for (const auto& id : now)
      if (!then.count(id)) only_now += (only_now.empty() ? "" : ", ") + id;
    for (const auto& id : then)
      if (!now.count(id)) only_then += (only_then.empty() ? "" : ", ") + id;
    throw InputError(file + ": runs: the baseline's runs differ from the suite's (only in the suite: " +
                     (only_now.empty() ? "none" : only_now) + "; only in the baseline: " +
                     (only_then.empty() ? "none" : only_then) + "); rewrite it with --update-baseline");
  }
  // Every value the comparison reads after the runs, checked now: a baseline that fails after an
  // hour of runs is a bad input found too late.
  auto short_text = [](const json& j) {
    return Printable(j.dump(-1, ' ', false, json::error_handler_t::replace), 40);
  };
  const json& agg = baseline["aggregate"];
  if (!agg.is_object())
    throw InputError(file + ": aggregate: must be an object of metrics (got " + short_text(agg) + ")");
  for (const Tolerance& t : suite.tolerances)
    if (agg.contains(t.metric) && !agg[t.metric].is_number() && !agg[t.metric].is_null())
      throw InputError(file + ": aggregate." + t.metric + ": must be a number or null (got " +
                       short_text(agg[t.metric]) + ")");
  for (auto it = baseline["runs"].begin(); it != baseline["runs"].end(); ++it) {
    const std::string where = file + ": runs." + Printable(it.key(), 60);
    if (!it->is_object()) throw InputError(where + ": must be an object of metrics (got " + short_text(*it) + ")");
    for (const RunMetric& x : RunMetricList()) {
      const std::string& key = x.name;
      if (x.regression_when_lost && it->contains(key) && !(*it)[key].is_boolean())
        throw InputError(where + "." + key + ": must be true or false (got " + short_text((*it)[key]) + ")");
      if (!x.run_tolerance_key.empty() && it->contains(key) && !(*it)[key].is_number() && !(*it)[key].is_null())
        throw InputError(where + "." + key + ": must be a number or null (got " + short_text((*it)[key]) + ")");
    }
  }
}

std::vector<Regression> CompareWithBaseline(const Suite& suite, const std::vector<SuiteRunResult>& runs,
                                            const json& baseline, const std::string& file) {
  CheckBaseline(suite, baseline, file);
  for (const SuiteRunResult& r : runs)
    if (!baseline["runs"].contains(r.run.id))
      throw InputError(file + ": runs: has no run " + r.run.id + "; rewrite it with --update-baseline");
  std::vector<Regression> out;
  const json agg = AggregateMetrics(runs);
  for (const Tolerance& t : suite.tolerances) {
    if (t.metric.rfind("run_", 0) == 0) continue;  // per run, not aggregates
    const double b = Value(baseline["aggregate"], t.metric), n = Value(agg, t.metric);
    if (Worse(b, n, t)) out.push_back({t.metric, b, n, t.tolerance});
  }
  return out;
}

std::string SuiteJUnit(const Suite& suite, const std::vector<SuiteRunResult>& runs, const json* baseline,
                       bool run_checks) {
  std::ostringstream cases;
  int failures = 0;
  double total = 0;
  for (const SuiteRunResult& r : runs) {
    total += r.seconds;
    cases << "    <testcase classname=\"" << XmlEscape(suite.name + "." + r.run.label) << "\" name=\"seed"
          << r.run.seed << "\" time=\"" << r.seconds << "\">\n";
    if (baseline && (*baseline)["runs"].contains(r.run.id)) {
      const auto reg = RunRegressions(r, (*baseline)["runs"][r.run.id], suite);
      if (!reg.empty() && !run_checks) {
        // Per-run checks off (--no-run-checks): the verdict is the aggregate's alone.
        std::string msg;
        for (const Regression& x : reg) msg += (msg.empty() ? "" : "; ") + x.Describe();
        cases << "      <skipped message=\"" << XmlEscape("per-run checks off (--no-run-checks): " + msg)
              << "\"/>\n";
      } else if (!reg.empty()) {
        ++failures;
        std::string msg;
        for (const Regression& x : reg) msg += (msg.empty() ? "" : "; ") + x.Describe();
        cases << "      <failure message=\"" << XmlEscape(msg) << "\" type=\"regression\">" << XmlEscape(msg)
              << "</failure>\n";
      }
    }
    cases << "      <system-out>" << XmlEscape(r.summary_line + "\n" + r.metrics.dump()) << "</system-out>\n"
          << "    </testcase>\n";
  }
  if (baseline) {
    const auto reg = CompareWithBaseline(suite, runs, *baseline, "baseline");
    cases << "    <testcase classname=\"" << XmlEscape(suite.name) << "\" name=\"aggregate\" time=\"0\">\n";
    if (!reg.empty()) {
      ++failures;
      std::string msg;
      for (const Regression& x : reg) msg += (msg.empty() ? "" : "; ") + x.Describe();
      cases << "      <failure message=\"" << XmlEscape(msg) << "\" type=\"regression\">" << XmlEscape(msg)
            << "</failure>\n";
    }
    cases << "      <system-out>" << XmlEscape(AggregateMetrics(runs).dump()) << "</system-out>\n    </testcase>\n";
  }
  const size_t tests = runs.size() + (baseline ? 1 : 0);
  std::ostringstream x;
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<testsuites name=\"bifurc suite\" tests=\"" << tests << "\" failures=\"" << failures << "\" time=\""
    << total << "\">\n"
    << "  <testsuite name=\"" << XmlEscape(suite.name) << "\" tests=\"" << tests << "\" failures=\"" << failures
    << "\" errors=\"0\" time=\"" << total << "\">\n"
    << cases.str() << "  </testsuite>\n</testsuites>\n";
  return x.str();
}

}  // namespace bifurc
