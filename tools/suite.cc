#include "tools/suite.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>

#include "pipeline/core/check.h"
#include "pipeline/scoring/scoring.h"
#include "pipeline/core/yaml_archive.h"
#include "tools/scenario.h"

namespace bifurc {

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

// Aggregate metrics, which direction is worse, and the default tolerance.
const std::vector<Tolerance>& DefaultTolerances() {
  static const std::vector<Tolerance> k = {
      {"target_error_mean_mm", true, 0.5},   {"target_error_median_mm", true, 0.5},
      {"target_error_p90_mm", true, 1.0},    {"target_found_rate", false, 0.0},
      {"success_rate", false, 0.0},          {"false_positives_per_scan", true, 0.0},
      {"insertion_hit_rate", false, 0.0},    {"mean_iou", false, 0.01},
      // Per run (each a JUnit test case), not aggregates: the target error may grow this much
      // (mm), the false positives this many; losing success, the target or an insertion hit
      // is always a regression of the run.
      {"run_target_error_mm", true, 2.0},
      {"run_false_positives", true, 0.0},
  };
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

double Percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const double pos = q * (v.size() - 1);
  const size_t i = static_cast<size_t>(std::floor(pos));
  const double f = pos - i;
  return i + 1 < v.size() ? v[i] * (1 - f) + v[i + 1] * f : v[i];
}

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

RunResult RunSuiteEntry(const SuiteRun& run, const RunOptions& options) {
  const Scenario s = LoadScenario(run.scenario_file, run.overrides);
  try {
    return RunScenario(s, options);
  } catch (const InputError& e) {
    throw InputError("run " + run.id + " (" + run.scenario_file + "): " + e.what());
  }
}

SuiteRunResult SuiteRunResultOf(const SuiteRun& run, const RunResult& result) {
  SuiteRunResult x;
  x.run = run;
  x.metrics = ScoreMetricsJson(result.score);
  x.metrics["mean_iou"] = result.segmentation->quality.mean_iou;
  x.metrics["mean_dice"] = result.segmentation->quality.mean_dice;
  // Vessel typing (issue 25): per-track accuracy, only when pipeline.vessel_typing is on.
  if (result.scenario.pipeline.vessel_typing != VesselTypingMode::kNone)
    x.metrics["typing_accuracy"] = result.pipeline.typing_score.accuracy;
  x.seconds = result.total_seconds;
  return x;
}

json AggregateMetrics(const std::vector<SuiteRunResult>& runs) {
  std::vector<double> errors;
  int covered = 0, found = 0, success = 0, fps = 0, ranged = 0, hits = 0, empty = 0;
  double iou = 0, typing = 0;
  int typed_runs = 0;
  for (const SuiteRunResult& r : runs) {
    const json& m = r.metrics;
    if (m.contains("typing_accuracy")) typing += m["typing_accuracy"].get<double>(), ++typed_runs;
    if (m["target_covered"].get<bool>()) {
      ++covered;
      if (m["target_found"].get<bool>()) ++found;
    }
    if (!m["target_bifurcation_error_mm"].is_null()) errors.push_back(m["target_bifurcation_error_mm"].get<double>());
    success += m["success"].get<bool>();
    fps += m["false_positives"].get<int>();
    // Insertion hits count where there was a target to insert above and a safe range; runs
    // whose range is empty are counted apart (never as misses).
    const bool range_empty = m.value("insertion_range_empty", !m.value("insertion_range_available", true));
    if (range_empty) ++empty;
    if (m["target_covered"].get<bool>() && !range_empty) {
      ++ranged;
      hits += m["insertion_hit"].get<bool>();
    }
    iou += m["mean_iou"].get<double>();
  }
  const double n = static_cast<double>(runs.size());
  auto rate = [](int a, int b) { return b > 0 ? json(double(a) / b) : json(nullptr); };
  json a;
  a["runs"] = runs.size();
  a["runs_target_covered"] = covered;
  a["runs_target_found"] = found;
  double mean = 0, var = 0;
  for (double e : errors) mean += e;
  if (!errors.empty()) mean /= errors.size();
  for (double e : errors) var += (e - mean) * (e - mean);
  a["target_error_mean_mm"] = errors.empty() ? json(nullptr) : json(mean);
  a["target_error_sd_mm"] = errors.size() < 2 ? json(nullptr) : json(std::sqrt(var / (errors.size() - 1)));
  a["target_error_median_mm"] = errors.empty() ? json(nullptr) : json(Percentile(errors, 0.5));
  a["target_error_p90_mm"] = errors.empty() ? json(nullptr) : json(Percentile(errors, 0.9));
  a["target_found_rate"] = rate(found, covered);
  a["success_rate"] = runs.empty() ? json(nullptr) : json(success / n);
  a["false_positives_per_scan"] = runs.empty() ? json(nullptr) : json(fps / n);
  a["insertion_hit_rate"] = rate(hits, ranged);
  a["runs_insertion_scored"] = ranged;
  a["runs_insertion_range_empty"] = empty;
  a["mean_iou"] = runs.empty() ? json(nullptr) : json(iou / n);
  // Only in suites whose runs type vessels, so that other suites' aggregates keep their keys.
  if (typed_runs > 0) a["typing_accuracy_mean"] = typing / typed_runs;
  return a;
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
  auto flag = [&](const char* key) {
    if (base.contains(key) && base[key].is_boolean() && base[key].get<bool>() && !m[key].get<bool>())
      out.push_back({std::string(key), 1, 0, 0});
  };
  flag("success");
  flag("target_found");
  flag("insertion_hit");
  auto tolerance = [&suite](const char* metric) {
    return std::find_if(suite.tolerances.begin(), suite.tolerances.end(),
                        [metric](const Tolerance& x) { return x.metric == metric; })
        ->tolerance;
  };
  const double fp0 = Value(base, "false_positives"), fp = Value(m, "false_positives");
  const double fp_tol = tolerance("run_false_positives");
  if (!std::isnan(fp0) && fp > fp0 + fp_tol) out.push_back({"false_positives", fp0, fp, fp_tol});
  const Tolerance t{"run_target_error_mm", true, tolerance("run_target_error_mm")};
  const double e0 = Value(base, "target_bifurcation_error_mm"), e = Value(m, "target_bifurcation_error_mm");
  if (!std::isnan(e0) && !std::isnan(e) && e > e0 + t.tolerance)
    out.push_back({"target_bifurcation_error_mm", e0, e, t.tolerance});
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
    for (const char* key : {"success", "target_found", "insertion_hit"})
      if (it->contains(key) && !(*it)[key].is_boolean())
        throw InputError(where + "." + key + ": must be true or false (got " + short_text((*it)[key]) + ")");
    for (const char* key : {"false_positives", "target_bifurcation_error_mm"})
      if (it->contains(key) && !(*it)[key].is_number() && !(*it)[key].is_null())
        throw InputError(where + "." + key + ": must be a number or null (got " + short_text((*it)[key]) + ")");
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
