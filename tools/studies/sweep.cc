#include "pipeline/scoring/metrics.h"
#include "tools/studies/sweep.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>

#include "pipeline/scoring/causes.h"
#include "pipeline/core/check.h"
#include "pipeline/core/file_io.h"
#include "pipeline/core/yaml_archive.h"
#include "tools/runner/progress.h"
#include "tools/runner/runner.h"
#include "tools/runner/scenario.h"
#include "tools/studies/suite.h"

namespace bifurc {

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

constexpr const char* kSweepVersion = "sweep-v3";  // v2: insertion_range_empty columns; v3: diagnosis columns

// The per-row metrics written to results.csv, in order, with their types (the metric registry,
// pipeline/scoring/metrics.h).
const std::vector<std::pair<std::string, MetricType>>& MetricColumns() {
  static const std::vector<std::pair<std::string, MetricType>> k = [] {
    std::vector<std::pair<std::string, MetricType>> v;
    for (const RunMetric& m : RunMetricList())
      if (m.sweep_column) v.emplace_back(m.name, m.type);
    return v;
  }();
  return k;
}

// Aggregate columns of aggregate.csv (the registry's sweep columns).
const std::vector<std::string>& AggregateColumns() {
  static const std::vector<std::string> k = [] {
    std::vector<std::string> v;
    for (const AggregateMetric& m : AggregateMetricList())
      if (m.sweep_column) v.push_back(m.name);
    return v;
  }();
  return k;
}

std::vector<std::string> SplitCsvLine(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') cell += '"', ++i;
      else if (c == '"') quoted = false;
      else cell += c;
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.push_back(cell);
      cell.clear();
    } else {
      cell += c;
    }
  }
  out.push_back(cell);
  return out;
}

std::string MetricCell(const json& v, MetricType t) {
  if (v.is_null()) return "";
  switch (t) {
    case MetricType::kBool: return v.get<bool>() ? "1" : "0";
    case MetricType::kInt: return std::to_string(v.get<int>());
    case MetricType::kNumber: return FormatValue(v.get<double>());
    case MetricType::kCategory: return CsvCell(v.get<std::string>());
  }
  return "";
}
json MetricFromCell(const std::string& s, MetricType t) {
  if (s.empty()) return nullptr;
  switch (t) {
    case MetricType::kBool: return s == "1";
    case MetricType::kInt: return std::stoi(s);
    case MetricType::kNumber: return std::stod(s);
    case MetricType::kCategory: return s;
  }
  return nullptr;
}

bool IsSuiteFile(const std::string& path) {
  const YAML::Node n = ParseYamlFile(path);
  return n.IsMap() && n["runs"];
}

}  // namespace

const std::vector<std::pair<std::string, bool>>& SweepObjectives() {
  static const std::vector<std::pair<std::string, bool>> k = [] {
    std::vector<std::pair<std::string, bool>> v;
    for (const AggregateMetric& m : AggregateMetricList())
      if (m.objective) v.emplace_back(m.name, m.better == Better::kHigher);
    v.emplace_back("match_chi2", false);  // --match's distance to the targets (not a metric of runs)
    return v;
  }();
  return k;
}

std::string SweepObjectiveNames() {
  std::string names;
  for (const auto& [name, higher] : SweepObjectives())
    names += (names.empty() ? "" : " | ") + name + (higher ? " (max)" : " (min)");
  return names;
}

MatchTarget ParseMatchTarget(const std::string& text) {
  const std::string where = "--match " + text + ": ";
  const size_t eq = text.find('='), slash = text.find('/', eq == std::string::npos ? 0 : eq);
  if (eq == std::string::npos || slash == std::string::npos)
    throw InputError(where + "must be METRIC=VALUE/SCALE, e.g. success_rate=0.857/0.13");
  MatchTarget t;
  t.metric = text.substr(0, eq);
  const std::vector<std::string>& cols = AggregateColumns();
  if (t.metric == "runs" || std::find(cols.begin(), cols.end(), t.metric) == cols.end()) {
    std::string names;
    for (const auto& c : cols)
      if (c != "runs") names += (names.empty() ? "" : " | ") + c;
    throw InputError(where + "unknown metric " + t.metric + " (one of " + names + ")");
  }
  auto number = [&](const std::string& v, const char* what) {
    char* end = nullptr;
    const double x = std::strtod(v.c_str(), &end);
    if (v.empty() || end != v.c_str() + v.size() || !std::isfinite(x))
      throw InputError(where + what + " must be a number (got " + v + ")");
    return x;
  };
  t.value = number(text.substr(eq + 1, slash - eq - 1), "VALUE");
  t.scale = number(text.substr(slash + 1), "SCALE");
  if (!(t.scale > 0)) throw InputError(where + "SCALE must be > 0 (got " + text.substr(slash + 1) + ")");
  return t;
}

void AddMatch(const std::vector<MatchTarget>& targets, json* agg) {
  if (targets.empty()) return;
  double chi2 = 0;
  for (const MatchTarget& t : targets) {
    const json& v = (*agg)[t.metric];
    if (!v.is_number()) {
      chi2 = std::numeric_limits<double>::infinity();
      (*agg)["match_z." + t.metric] = nullptr;
      continue;
    }
    const double z = (v.get<double>() - t.value) / t.scale;
    (*agg)["match_z." + t.metric] = z;
    chi2 += z * z;
  }
  // JSON has no infinity: an unmatchable configuration is null, which ranks last.
  (*agg)["match_chi2"] = std::isfinite(chi2) ? json(chi2) : json(nullptr);
}

// --- Planning ----------------------------------------------------------------------------

SweepPlan PlanSweep(const SweepDefinition& d) {
  SweepPlan plan;
  plan.definition = d;
  if (d.params.empty()) throw InputError("--param: a sweep needs at least one --param KEY=SPEC");
  if (d.random < 0) throw InputError("--random " + std::to_string(d.random) + ": must be > 0");
  std::vector<ParamSpec> specs;
  std::optional<ParamSpec> seed_spec;
  std::set<std::string> keys;
  for (const std::string& a : d.params) {
    ParamSpec p = ParseParam(a);
    if (!keys.insert(p.key).second) throw InputError("--param " + a + ": " + p.key + " is swept twice");
    if (p.key == "seed") {
      if (p.kind != ParamSpec::Kind::kGrid) throw InputError("--param " + a + ": seed takes a list or a range A..B");
      for (const std::string& v : p.values)
        if (v.empty() || v.find_first_not_of("0123456789") != std::string::npos)
          throw InputError("--param " + a + ": seeds must be non-negative integers (got " + v + ")");
      seed_spec = p;
    } else {
      specs.push_back(p);
    }
  }
  plan.config_params = specs;
  if (d.random > 0) {
    plan.configs = specs.empty() ? std::vector<std::vector<std::string>>{{}} : LatinHypercube(specs, d.random, d.random_seed);
  } else {
    plan.configs = GridProduct(specs);
  }
  // The population.
  std::error_code ec;
  if (!fs::is_regular_file(d.base, ec)) throw InputError(d.base + ": file not found (a scenario or a suite)");
  std::string identity = std::string(kSweepVersion) + "\n";
  std::vector<PopulationMember> base;
  if (IsSuiteFile(d.base)) {
    const Suite suite = LoadSuite(d.base, d.overrides);
    for (const SuiteRun& r : suite.runs) {
      PopulationMember m{r.id, r.label, r.scenario_file, r.seed, {}};
      for (const std::string& o : r.overrides)
        if (o.rfind("seed=", 0) != 0) m.overrides.push_back(o);
      base.push_back(m);
    }
    identity += "suite " + d.base + "\n" + ReadTextFile(d.base) + "\n";
  } else {
    const Scenario s = LoadScenario(d.base, d.overrides);
    base.push_back({"", fs::path(d.base).stem().string(), d.base, s.seed, d.overrides});
  }
  if (seed_spec) {
    // Every distinct base entry (label) crossed with the swept seeds.
    std::vector<PopulationMember> entries;
    std::set<std::string> labels;
    for (const PopulationMember& m : base)
      if (labels.insert(m.label).second) entries.push_back(m);
    for (const PopulationMember& e : entries)
      for (const std::string& v : seed_spec->values) {
        PopulationMember m = e;
        m.seed = std::stoull(v);
        plan.population.push_back(m);
      }
  } else {
    plan.population = base;
  }
  std::set<std::string> ids;
  for (PopulationMember& m : plan.population) {
    m.id = m.label + "/seed" + std::to_string(m.seed);
    if (!ids.insert(m.id).second) throw InputError(d.base + ": the population has " + m.id + " twice");
    identity += "member " + m.id + " " + m.file + " " + HashHex(HashText(ReadTextFile(m.file)));
    for (const auto& o : m.overrides) identity += " " + o;
    identity += "\n";
  }
  for (const ParamSpec& p : specs) identity += "param " + p.key + "=" + p.text + "\n";
  if (seed_spec) identity += "param seed=" + seed_spec->text + "\n";
  identity += "random " + std::to_string(d.random) + " " + std::to_string(d.random_seed) + "\n";
  plan.hash = HashHex(HashText(identity));
  // Validate: every configuration on the first member, every member on the first configuration.
  auto check = [&](size_t c, size_t m) {
    std::vector<std::string> o = plan.population[m].overrides;
    o.push_back("seed=" + std::to_string(plan.population[m].seed));
    for (size_t p = 0; p < specs.size(); ++p) o.push_back(specs[p].key + "=" + plan.configs[c][p]);
    try {
      ValidateForRun(LoadScenario(plan.population[m].file, o));
    } catch (const InputError& e) {
      // Name the sweep parameter when the bad value came from one.
      const std::string what = e.what();
      for (size_t p = 0; p < specs.size(); ++p)
        if (what.find("--set " + specs[p].key + "=") != std::string::npos)
          throw InputError("--param " + specs[p].key + "=" + specs[p].text + ": " +
                           what.substr(what.find(": ") + 2));
      throw;
    }
  };
  for (size_t c = 0; c < plan.configs.size(); ++c) check(c, 0);
  for (size_t m = 1; m < plan.population.size(); ++m) check(0, m);
  return plan;
}

// --- Results files --------------------------------------------------------------------------

namespace {

// What a finished sweep needs to be written from its rows alone (also stored in sweep.json,
// so that bifurc merge needs no scenario files).
struct SweepMeta {
  std::string hash;
  std::vector<std::string> param_keys;
  std::vector<std::vector<std::string>> configs;
  std::vector<std::string> member_ids;
  int shard = 1, shards = 1;
  json definition;
};

json MetaJson(const SweepMeta& m) {
  return {{"version", kSweepVersion}, {"hash", m.hash},     {"param_keys", m.param_keys},
          {"configs", m.configs},     {"population", m.member_ids}, {"shard", m.shard},
          {"shards", m.shards},       {"definition", m.definition}};
}

SweepMeta MetaFromJson(const json& j, const std::string& file) {
  try {
    SweepMeta m;
    if (j.at("version").get<std::string>() != kSweepVersion) throw std::runtime_error("version");
    m.hash = j.at("hash").get<std::string>();
    m.param_keys = j.at("param_keys").get<std::vector<std::string>>();
    m.configs = j.at("configs").get<std::vector<std::vector<std::string>>>();
    m.member_ids = j.at("population").get<std::vector<std::string>>();
    m.shard = j.at("shard").get<int>();
    m.shards = j.at("shards").get<int>();
    m.definition = j.at("definition");
    return m;
  } catch (const std::exception&) {
    throw InputError(file + ": not a bifurc sweep description (sweep.json of this version)");
  }
}

SweepMeta MetaOf(const SweepPlan& plan, const SweepOptions& o) {
  SweepMeta m;
  m.hash = plan.hash;
  for (const ParamSpec& p : plan.config_params) m.param_keys.push_back(p.key);
  m.configs = plan.configs;
  for (const PopulationMember& p : plan.population) m.member_ids.push_back(p.id);
  m.shard = o.shard;
  m.shards = o.shards;
  m.definition = {{"base", plan.definition.base},
                  {"set", plan.definition.overrides},
                  {"params", plan.definition.params},
                  {"random", plan.definition.random},
                  {"random_seed", plan.definition.random_seed}};
  return m;
}

// Which shard (1-based) a row belongs to: by anatomy when there are at least as many
// anatomies as shards (each shard then simulates only its own), else by row.
int ShardOf(size_t row, size_t members, int shards) {
  if (shards <= 1) return 1;
  const size_t member = row % members;
  return static_cast<int>((members >= static_cast<size_t>(shards) ? member : row) % shards) + 1;
}

std::string ResultsHeader(const SweepMeta& m) {
  std::string h = "row,config,run,label,seed";
  for (const auto& k : m.param_keys) h += "," + CsvCell(k);
  for (const auto& [k, t] : MetricColumns()) h += "," + k;
  return h + "\n";
}

// The CSV line of a row (without the newline).
std::string RowLine(size_t row, const SweepMeta& m, const PopulationMember& member, const json& metrics) {
  const size_t n = m.member_ids.size();
  const size_t c = row / n;
  std::ostringstream os;
  os << row << "," << c << "," << CsvCell(member.id) << "," << CsvCell(member.label) << "," << member.seed;
  for (const std::string& v : m.configs[c]) os << "," << CsvCell(v);
  for (const auto& [k, t] : MetricColumns()) os << "," << MetricCell(metrics.contains(k) ? metrics[k] : json(nullptr), t);
  return os.str();
}

// Parses a results line back into (row, metrics).
std::pair<size_t, json> ParseRowLine(const std::string& line, const SweepMeta& m) {
  const std::vector<std::string> cells = SplitCsvLine(line);
  const size_t fixed = 5 + m.param_keys.size();
  if (cells.size() != fixed + MetricColumns().size()) throw std::runtime_error("columns");
  json metrics;
  for (size_t i = 0; i < MetricColumns().size(); ++i)
    metrics[MetricColumns()[i].first] = MetricFromCell(cells[fixed + i], MetricColumns()[i].second);
  return {std::stoull(cells[0]), metrics};
}

// rows.journal: "ROW<TAB>CSV<TAB>CHECKSUM\n" per finished row. Returns the valid rows; a torn
// or corrupt line (a kill mid-write) is dropped, and the journal rewritten without it.
std::map<size_t, std::string> ReadJournal(const std::string& path, const SweepMeta& meta) {
  std::map<size_t, std::string> rows;
  std::error_code ec;
  if (!fs::exists(path, ec)) return rows;
  const std::string text = ReadTextFile(path);
  size_t pos = 0;
  bool dropped = false;
  while (pos < text.size()) {
    const size_t end = text.find('\n', pos);
    if (end == std::string::npos) {  // torn trailing line
      dropped = true;
      break;
    }
    const std::string line = text.substr(pos, end - pos);
    pos = end + 1;
    const size_t t1 = line.find('\t'), t2 = line.rfind('\t');
    bool ok = t1 != std::string::npos && t2 != t1;
    if (ok) {
      const std::string body = line.substr(0, t2);
      ok = HashHex(HashText(body)) == line.substr(t2 + 1);
      if (ok) {
        try {
          const size_t row = std::stoull(line.substr(0, t1));
          const std::string csv = line.substr(t1 + 1, t2 - t1 - 1);
          ParseRowLine(csv, meta);
          ok = row < meta.configs.size() * meta.member_ids.size() && ParseRowLine(csv, meta).first == row;
          if (ok) rows.emplace(row, csv);
        } catch (const std::exception&) {
          ok = false;
        }
      }
    }
    dropped |= !ok;
  }
  if (dropped) {
    std::string clean;
    for (const auto& [row, csv] : rows) {
      const std::string body = std::to_string(row) + "\t" + csv;
      clean += body + "\t" + HashHex(HashText(body)) + "\n";
    }
    WriteFileAtomic(path, clean);
  }
  return rows;
}

double NumberAt(const json& j, const std::string& k) {
  return j.contains(k) && j[k].is_number() ? j[k].get<double>() : std::numeric_limits<double>::quiet_NaN();
}

// Ranks configurations by the objective (ties: success rate, then mean error, then index).
std::vector<size_t> Rank(const std::vector<json>& aggregates, const std::string& objective) {
  bool higher = true;
  for (const auto& [name, h] : SweepObjectives())
    if (name == objective) higher = h;
  std::vector<size_t> order(aggregates.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  auto key = [&](size_t i, const std::string& k, bool hi) {
    const double v = NumberAt(aggregates[i], k);
    if (std::isnan(v)) return -std::numeric_limits<double>::infinity();
    return hi ? v : -v;
  };
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    const double ka = key(a, objective, higher), kb = key(b, objective, higher);
    if (ka != kb) return ka > kb;
    const double sa = key(a, "success_rate", true), sb = key(b, "success_rate", true);
    if (sa != sb) return sa > sb;
    const double fa = key(a, "false_positives_per_scan", false), fb = key(b, "false_positives_per_scan", false);
    if (fa != fb) return fa > fb;
    return key(a, "target_error_mean_mm", false) > key(b, "target_error_mean_mm", false);
  });
  return order;
}

std::string AggCell(const json& v) {
  if (v.is_null()) return "";
  if (v.is_number_integer() || v.is_number_unsigned()) return std::to_string(v.get<long long>());
  return FormatValue(v.get<double>());
}

// Two decimals for people (the CSV files keep 12 significant digits).
std::string Short(const json& v) {
  if (v.is_null()) return "-";
  std::ostringstream os;
  os << std::fixed << std::setprecision(v.is_number_integer() ? 0 : 2) << v.get<double>();
  return os.str();
}


bool AllNumeric(const std::vector<std::string>& v) {
  for (const auto& s : v) {
    char* end = nullptr;
    std::strtod(s.c_str(), &end);
    if (s.empty() || end != s.c_str() + s.size()) return false;
  }
  return true;
}

// Figures: a line plot for one swept key, heatmaps for two (gnuplot). Returns a note.
std::string WriteSweepFigures(const fs::path& dir, const SweepMeta& m, const std::vector<json>& agg,
                              const std::string& objective) {
  if (m.param_keys.empty() || m.param_keys.size() > 2)
    return "figures: only for one or two swept keys (besides seed)";
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0)
    return "figures skipped: gnuplot not found (tools/setup.sh installs gnuplot-nox)";
  const fs::path fig = dir / "figures";
  std::error_code ec;
  fs::create_directories(fig, ec);
  if (ec) return "figures skipped: " + fig.string() + ": cannot create directory: " + ec.message();
  const std::vector<std::string> metrics = {"success_rate", "target_error_mean_mm", "false_positives_per_scan",
                                            "insertion_hit_rate"};
  const std::vector<std::string> titles = {"success rate", "mean target error (mm)", "false positives per scan",
                                           "insertion-hit rate"};
  std::ostringstream gp;
  gp << "# bifurc sweep figure (edit and rerun: cd figures && gnuplot sweep.gp)\n"
     << "set terminal pngcairo size 1500,1100 font 'Sans,10' noenhanced\nset datafile missing 'nan'\n";
  // Distinct values of each key, in first-seen order (the grid order).
  std::vector<std::vector<std::string>> levels(m.param_keys.size());
  for (const auto& c : m.configs)
    for (size_t p = 0; p < c.size(); ++p)
      if (std::find(levels[p].begin(), levels[p].end(), c[p]) == levels[p].end()) levels[p].push_back(c[p]);
  auto xtics = [&](size_t p) {
    std::string t = "set xtics (";
    for (size_t i = 0; i < levels[p].size(); ++i) t += (i ? ", " : "") + std::string("'") + levels[p][i] + "' " + std::to_string(i);
    return t + ")\n";
  };
  std::string out_name;
  if (m.param_keys.size() == 1) {
    out_name = "sweep_lines.png";
    const bool numeric = AllNumeric(levels[0]);
    std::ostringstream data;
    for (size_t c = 0; c < agg.size(); ++c) {
      data << (numeric ? m.configs[c][0] : std::to_string(std::find(levels[0].begin(), levels[0].end(), m.configs[c][0]) - levels[0].begin()));
      for (const auto& k : metrics) data << " " << (std::isnan(NumberAt(agg[c], k)) ? std::string("nan") : FormatValue(NumberAt(agg[c], k)));
      data << " " << (std::isnan(NumberAt(agg[c], "target_error_p90_mm")) ? std::string("nan") : FormatValue(NumberAt(agg[c], "target_error_p90_mm")));
      data << "\n";
    }
    WriteFileAtomic((fig / "sweep.dat").string(), data.str());
    gp << "set output '../" << out_name << "'\nset multiplot layout 2,2 title '" << m.param_keys[0]
       << " swept: aggregates over " << m.member_ids.size() << " anatomies'\nset grid\nunset key\n";
    if (!numeric) gp << xtics(0);
    for (size_t i = 0; i < metrics.size(); ++i) {
      gp << "set title '" << titles[i] << "'\nset xlabel '" << m.param_keys[0] << "'\n";
      if (i == 1) gp << "set key top left\nplot 'sweep.dat' using 1:3 with linespoints pt 7 title 'mean', '' using 1:6 with linespoints pt 5 title 'p90'\nunset key\n";
      else gp << "plot 'sweep.dat' using 1:" << (i + 2) << " with linespoints pt 7 lw 2\n";
    }
    gp << "unset multiplot\n";
  } else {
    out_name = "sweep_heatmap.png";
    std::ostringstream data;
    for (size_t c = 0; c < agg.size(); ++c) {
      const size_t ix = std::find(levels[0].begin(), levels[0].end(), m.configs[c][0]) - levels[0].begin();
      const size_t iy = std::find(levels[1].begin(), levels[1].end(), m.configs[c][1]) - levels[1].begin();
      data << ix << " " << iy;
      for (const auto& k : metrics) data << " " << (std::isnan(NumberAt(agg[c], k)) ? std::string("nan") : FormatValue(NumberAt(agg[c], k)));
      data << "\n";
    }
    WriteFileAtomic((fig / "sweep.dat").string(), data.str());
    std::string ytics = "set ytics (";
    for (size_t i = 0; i < levels[1].size(); ++i) ytics += (i ? ", " : "") + std::string("'") + levels[1][i] + "' " + std::to_string(i);
    ytics += ")\n";
    gp << "set output '../" << out_name << "'\nset multiplot layout 2,2 title '" << m.param_keys[0] << " x "
       << m.param_keys[1] << ": aggregates over " << m.member_ids.size() << " anatomies'\n"
       << xtics(0) << ytics << "set xlabel '" << m.param_keys[0] << "'\nset ylabel '" << m.param_keys[1] << "'\n"
       << "set xrange [-0.5:" << levels[0].size() - 0.5 << "]\nset yrange [-0.5:" << levels[1].size() - 0.5 << "]\n"
       // Viridis (perceptually uniform, readable in grey) at its five standard stops.
       << "set palette defined (0 '#440154', 1 '#3b528b', 2 '#21918c', 3 '#5ec962', 4 '#fde725')\n"
       << "set style textbox opaque fillcolor 'white' noborder margins 0.5,0.5\n";
    for (size_t i = 0; i < metrics.size(); ++i)
      gp << "set title '" << titles[i] << "'\nplot 'sweep.dat' using 1:2:" << (i + 3)
         << " with image notitle, '' using 1:2:(sprintf('%.2f', $" << (i + 3) << ")) with labels boxed font 'Sans,7' notitle\n";
    gp << "unset multiplot\n";
  }
  WriteFileAtomic((fig / "sweep.gp").string(), gp.str());
  const std::string cmd = "cd " + ShellQuote(fig.string()) + " && gnuplot sweep.gp > gnuplot.log 2>&1";
  if (std::system(cmd.c_str()) != 0) return "figure failed: see figures/gnuplot.log";
  fs::remove(fig / "gnuplot.log", ec);
  return "figure: " + (dir / out_name).string() + " (objective " + objective + ")";
}

// Leave-one-out over the population: tune the configuration on all anatomies but one, score
// the held-out one with it.
std::string CrossValidate(const fs::path& dir, const SweepMeta& m, const std::map<size_t, json>& rows,
                          const SweepOptions& o, const std::vector<size_t>& in_sample_rank) {
  const std::string& objective = o.objective;
  const size_t nm = m.member_ids.size(), nc = m.configs.size();
  if (nm < 2) return "cv: leave-one-out needs at least 2 anatomies";
  auto member_runs = [&](size_t c, size_t skip) {
    std::vector<SuiteRunResult> runs;
    for (size_t k = 0; k < nm; ++k) {
      if (k == skip) continue;
      SuiteRunResult r;
      r.metrics = rows.at(c * nm + k);
      runs.push_back(r);
    }
    return runs;
  };
  std::ostringstream csv;
  csv << "fold,held_out,config";
  for (const auto& k : m.param_keys) csv << "," << CsvCell(k);
  csv << ",in_sample_" << objective << ",held_out_success,held_out_target_error_mm,held_out_false_positives,"
      << "held_out_insertion_hit\n";
  std::vector<SuiteRunResult> held;
  double in_sample_sum = 0;
  int in_sample_n = 0;
  for (size_t k = 0; k < nm; ++k) {
    std::vector<json> agg(nc);
    for (size_t c = 0; c < nc; ++c) {
      agg[c] = AggregateMetrics(member_runs(c, k));
      AddMatch(o.match, &agg[c]);
    }
    const size_t best = Rank(agg, objective).front();
    SuiteRunResult h;
    h.metrics = rows.at(best * nm + k);
    held.push_back(h);
    const double v = NumberAt(agg[best], objective);
    if (!std::isnan(v)) in_sample_sum += v, ++in_sample_n;
    csv << k << "," << CsvCell(m.member_ids[k]) << "," << best;
    for (const auto& v2 : m.configs[best]) csv << "," << CsvCell(v2);
    csv << "," << AggCell(agg[best][objective]) << "," << (h.metrics["success"].get<bool>() ? 1 : 0) << ","
        << AggCell(h.metrics["target_bifurcation_error_mm"]) << "," << h.metrics["false_positives"].get<int>() << ","
        << (h.metrics["insertion_hit"].get<bool>() ? 1 : 0) << "\n";
  }
  WriteFileAtomic((dir / "cv.csv").string(), csv.str());
  json held_agg = AggregateMetrics(held);
  AddMatch(o.match, &held_agg);
  std::vector<SuiteRunResult> all;
  for (size_t k = 0; k < nm; ++k) {
    SuiteRunResult r;
    r.metrics = rows.at(in_sample_rank.front() * nm + k);
    all.push_back(r);
  }
  json in_agg = AggregateMetrics(all);
  AddMatch(o.match, &in_agg);
  std::ostringstream os;
  os << "leave-one-out over " << nm << " anatomies (cv.csv), objective " << objective << ":\n"
     << "  tuned on all (in sample): " << objective << " " << Short(in_agg[objective]) << ", success rate "
     << Short(in_agg["success_rate"]) << ", mean error " << Short(in_agg["target_error_mean_mm"])
     << " mm, FP/scan " << Short(in_agg["false_positives_per_scan"]) << "\n"
     << "  mean in-sample " << objective << " of the folds: "
     << (in_sample_n ? Short(json(in_sample_sum / in_sample_n)) : std::string("-")) << "\n"
     << "  held out: " << objective << " " << Short(held_agg[objective]) << ", success rate "
     << Short(held_agg["success_rate"]) << ", mean error " << Short(held_agg["target_error_mean_mm"])
     << " mm, FP/scan " << Short(held_agg["false_positives_per_scan"]) << "\n";
  return os.str();
}

// A configuration's name in the cause tables: "config C: KEY=VALUE ...".
std::string ConfigName(const SweepMeta& m, size_t c) {
  std::string s = "config " + std::to_string(c) + ":";
  for (size_t p = 0; p < m.param_keys.size(); ++p) s += " " + m.param_keys[p] + "=" + m.configs[c][p];
  return s;
}

// Everything written from the rows of a whole sweep.
void Finish(const fs::path& dir, const SweepMeta& m, const std::map<size_t, std::string>& lines,
            const SweepOptions& o) {
  std::string results = ResultsHeader(m);
  std::map<size_t, json> rows;
  for (const auto& [row, csv] : lines) {
    results += csv + "\n";
    rows[row] = ParseRowLine(csv, m).second;
  }
  WriteFileAtomic((dir / "results.csv").string(), results);
  const size_t nm = m.member_ids.size(), nc = m.configs.size();
  std::vector<json> agg(nc);
  std::ostringstream acsv;
  acsv << "config";
  for (const auto& k : m.param_keys) acsv << "," << CsvCell(k);
  for (const auto& k : AggregateColumns()) acsv << "," << k;
  if (!o.match.empty()) acsv << ",match_chi2";
  acsv << "\n";
  for (size_t c = 0; c < nc; ++c) {
    std::vector<SuiteRunResult> runs;
    for (size_t k = 0; k < nm; ++k) {
      SuiteRunResult r;
      r.metrics = rows.at(c * nm + k);
      runs.push_back(r);
    }
    agg[c] = AggregateMetrics(runs);
    AddMatch(o.match, &agg[c]);
    acsv << c;
    for (const auto& v : m.configs[c]) acsv << "," << CsvCell(v);
    for (const auto& k : AggregateColumns()) acsv << "," << AggCell(agg[c][k]);
    if (!o.match.empty()) acsv << "," << AggCell(agg[c]["match_chi2"]);
    acsv << "\n";
  }
  WriteFileAtomic((dir / "aggregate.csv").string(), acsv.str());
  // Why runs failed, per configuration (docs/diagnosis.md): causes.json.
  std::vector<json> row_metrics;
  std::vector<std::string> row_config;
  for (size_t c = 0; c < nc; ++c)
    for (size_t k = 0; k < nm; ++k) row_metrics.push_back(rows.at(c * nm + k)), row_config.push_back(ConfigName(m, c));
  json causes = CauseTable(row_metrics, row_config);
  for (size_t c = 0; c < nc; ++c) {
    causes["groups"][c]["config"] = c;
    for (size_t p = 0; p < m.param_keys.size(); ++p) causes["groups"][c]["params"][m.param_keys[p]] = m.configs[c][p];
  }
  WriteFileAtomic((dir / "causes.json").string(), causes.dump(2) + "\n");
  const std::vector<size_t> rank = Rank(agg, o.objective);
  std::ostringstream summary;
  summary << "sweep: " << nc << " configuration(s) x " << nm << " anatom" << (nm == 1 ? "y" : "ies") << " = "
          << nc * nm << " rows (results.csv, aggregate.csv)\n"
          << "best by " << o.objective << ":\n";
  for (size_t i = 0; i < std::min<size_t>(5, rank.size()); ++i) {
    const size_t c = rank[i];
    summary << "  " << i + 1 << ". config " << c << ":";
    for (size_t p = 0; p < m.param_keys.size(); ++p) summary << " " << m.param_keys[p] << "=" << m.configs[c][p];
    summary << "  success " << Short(agg[c]["success_rate"]) << ", error mean " << Short(agg[c]["target_error_mean_mm"])
            << " / median " << Short(agg[c]["target_error_median_mm"]) << " / p90 " << Short(agg[c]["target_error_p90_mm"])
            << " mm, FP/scan " << Short(agg[c]["false_positives_per_scan"]) << ", insertion hits "
            << Short(agg[c]["insertion_hit_rate"]);
    if (agg[c].contains("cannulation_success_rate"))
      summary << ", cannulation " << Short(agg[c]["cannulation_success_rate"]);
    summary << "\n";
    if (!o.match.empty()) {
      summary << "     match_chi2 " << Short(agg[c]["match_chi2"]) << ":";
      for (const MatchTarget& t : o.match)
        summary << " " << t.metric << " " << Short(agg[c][t.metric]) << " (target " << FormatValue(t.value)
                << ", z " << Short(agg[c]["match_z." + t.metric]) << ")";
      summary << "\n";
    }
  }
  summary << CauseTableText(causes, "causes of failure per configuration (causes.json, docs/diagnosis.md):");
  json result{{"command", "sweep"}, {"hash", m.hash}, {"rows", nc * nm}, {"configurations", nc},
              {"population", nm}, {"objective", o.objective}, {"best_config", rank.front()},
              {"best_aggregate", agg[rank.front()]}, {"causes", "causes.json"}};
  if (o.figures) summary << WriteSweepFigures(dir, m, agg, o.objective) << "\n";
  if (o.cv_leave_one_out) {
    const std::string cv = CrossValidate(dir, m, rows, o, rank);
    summary << cv;
    result["cv"] = "cv.csv";
  }
  WriteFileAtomic((dir / "summary.txt").string(), summary.str());
  WriteFileAtomic((dir / "result.json").string(), result.dump(2) + "\n");  // last
  if (!o.quiet) std::cout << summary.str() << "report: " << (dir / "result.json").string() << "\n";
}

// The sweep folder's sweep.json: written on the first run; a rerun must be the same sweep.
void ClaimFolder(const fs::path& dir, const SweepMeta& meta) {
  const fs::path f = dir / "sweep.json";
  std::error_code ec;
  if (fs::exists(f, ec)) {
    json j;
    try {
      j = json::parse(ReadTextFile(f.string()));
    } catch (const std::exception&) {
      throw InputError(f.string() + ": unreadable; this folder is not a sweep of this version (use another --out)");
    }
    const SweepMeta old = MetaFromJson(j, f.string());
    if (old.hash != meta.hash || old.shard != meta.shard || old.shards != meta.shards)
      throw InputError(dir.string() + ": holds another sweep (" + old.hash + ", shard " + std::to_string(old.shard) +
                       "/" + std::to_string(old.shards) + "); use another --out or remove it");
    return;
  }
  WriteFileAtomic(f.string(), MetaJson(meta).dump(2) + "\n");
}

}  // namespace

// --- Running ------------------------------------------------------------------------------

void ValidateSweepOptions(const SweepOptions& o) {
  if (o.shards < 1 || o.shard < 1 || o.shard > o.shards)
    throw InputError("--shard " + std::to_string(o.shard) + "/" + std::to_string(o.shards) + ": must be K/N with 1 <= K <= N");
  if (!o.match.empty() && o.objective != "match_chi2")
    throw InputError("--objective " + o.objective + ": with --match the objective is match_chi2");
  if (o.match.empty() && o.objective == "match_chi2")
    throw InputError("--objective match_chi2: needs at least one --match METRIC=VALUE/SCALE");
  bool known = false;
  for (const auto& [name, h] : SweepObjectives()) known |= name == o.objective;
  if (!known) {
    std::string names;
    for (const auto& [name, h] : SweepObjectives()) names += (names.empty() ? "" : " | ") + name;
    throw InputError("--objective " + o.objective + ": must be one of " + names);
  }
}

namespace {

// A row of a sweep whose keys all lie in the pipeline and scoring sections and are read by no
// stage before the erosion trees (DownstreamOnly): the member's scenario with those two
// sections read again from its file (`root`, read under `yaml_mutex`) and the row's overrides,
// and the member's stage keys with those from the erosion trees on computed again.
void DownstreamRow(const Scenario& base, const StageKeys& base_keys, const YAML::Node& root, const std::string& file,
                   const std::vector<std::string>& overrides, std::mutex* yaml_mutex, Scenario* s, StageKeys* keys) {
  *s = base;
  YAML::Node mini(YAML::NodeType::Map);
  {
    std::lock_guard<std::mutex> lock(*yaml_mutex);
    for (const char* section : {"pipeline", "scoring"})
      if (root.IsMap() && root[section]) mini[section] = YAML::Clone(root[section]);
  }
  YamlSource source{file, {}, {}};
  for (const std::string& a : overrides) {
    const std::string section = a.substr(0, a.find('.'));
    if (section == "pipeline" || section == "scoring") ApplyOverride(&mini, a, &source);
  }
  s->pipeline = ReadPipelineConfig(mini["pipeline"], "pipeline", "pigs", &source);
  ReadConfig(mini["scoring"], "scoring", &source, &s->scoring);
  *keys = KeysFrom(*s, RunOptions{}, base_keys, Stage::kErosion);
}

// Whether every swept key lies in the pipeline or scoring section (the two DownstreamRow reads
// again) and no stage before the erosion trees may read it (stage_keys.h).
bool DownstreamOnly(const std::vector<ParamSpec>& params) {
  for (const ParamSpec& p : params) {
    const std::string section = p.key.substr(0, p.key.find('.'));
    if (section != "pipeline" && section != "scoring") return false;
    for (Stage st : StagesThatMayRead(p.key))
      if (st < Stage::kErosion) return false;
  }
  return true;
}

// The rows of this shard not yet done (the journal's), anatomy by anatomy so that a member's
// stages are shared by its rows; `*shard_rows` gets how many rows the shard has in all.
std::vector<size_t> RowsToDo(const SweepPlan& plan, const SweepOptions& o, const std::map<size_t, std::string>& done,
                             size_t* shard_rows) {
  const size_t nm = plan.population.size(), nc = plan.configs.size();
  std::vector<size_t> todo;
  *shard_rows = 0;
  for (size_t m = 0; m < nm; ++m)
    for (size_t c = 0; c < nc; ++c) {
      const size_t row = c * nm + m;
      if (ShardOf(row, nm, o.shards) != o.shard) continue;
      ++*shard_rows;
      if (!done.count(row)) todo.push_back(row);
    }
  return todo;
}

// The scenario and stage keys of each row: each scenario file parsed once; when the swept keys
// are read only by stages from the erosion trees on (thresholds: DownstreamOnly), each member's
// scenario and keys are made once and a row re-reads only its pipeline and scoring sections.
class RowScenarios {
 public:
  explicit RowScenarios(const SweepPlan& plan) : plan_(plan), downstream_only_(DownstreamOnly(plan.config_params)) {
    for (const PopulationMember& m : plan.population)
      if (!files_.count(m.file)) files_[m.file] = ParseYamlFile(m.file);
    if (!downstream_only_) return;
    bases_.resize(plan.population.size());
    for (size_t mi = 0; mi < plan.population.size(); ++mi) {
      bases_[mi].scenario = ScenarioFromYaml(files_.at(plan.population[mi].file), plan.population[mi].file,
                                             MemberOverrides(mi));
      bases_[mi].keys = KeysOf(bases_[mi].scenario);
    }
  }

  // Row `row`'s scenario and keys for a run with `ro` (thread-safe).
  void Of(size_t row, const RunOptions& ro, Scenario* s, StageKeys* keys) {
    const size_t nm = plan_.population.size(), c = row / nm, mi = row % nm;
    const PopulationMember& m = plan_.population[mi];
    std::vector<std::string> ov = MemberOverrides(mi);
    for (size_t p = 0; p < plan_.config_params.size(); ++p)
      ov.push_back(plan_.config_params[p].key + "=" + plan_.configs[c][p]);
    if (downstream_only_) {
      DownstreamRow(bases_[mi].scenario, bases_[mi].keys, files_.at(m.file), m.file, ov, &yaml_mutex_, s, keys);
      return;
    }
    YAML::Node root;
    {
      std::lock_guard<std::mutex> lock(yaml_mutex_);
      root = YAML::Clone(files_.at(m.file));
    }
    *s = ScenarioFromYaml(root, m.file, ov);
    *keys = KeysOf(*s, ro);
  }

 private:
  std::vector<std::string> MemberOverrides(size_t mi) const {
    std::vector<std::string> ov = plan_.population[mi].overrides;
    ov.push_back("seed=" + std::to_string(plan_.population[mi].seed));
    return ov;
  }
  struct MemberBase {
    Scenario scenario;
    StageKeys keys;
  };
  const SweepPlan& plan_;
  const bool downstream_only_;
  std::map<std::string, YAML::Node> files_;
  std::vector<MemberBase> bases_;
  std::mutex yaml_mutex_;  // yaml-cpp nodes share state: one reader at a time
};

// Runs the rows `todo` on the sweep's threads, each appended to the journal `fd` as one write
// when it ends (a kill leaves at most one torn line, which the next run redoes). Throws the
// first row's error naming the row; RunCancelled when o.cancel was set (the journal holds the
// rows done: a rerun resumes).
void RunRows(const SweepPlan& plan, const SweepMeta& meta, const SweepOptions& o, const std::vector<size_t>& todo,
             int fd, const std::string& journal, Progress* progress) {
  RowScenarios scenarios(plan);
  const size_t nm = plan.population.size();
  std::mutex io_mutex;
  StageCache cache(256);
  const int hw = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int jobs = std::max(1, std::min<int>(o.jobs > 0 ? o.jobs : hw, static_cast<int>(std::max<size_t>(1, todo.size()))));
  std::atomic<size_t> next{0};
  std::atomic<bool> failed{false}, cancelled{false};
  std::string error;
  bool error_is_input = true;
  auto work = [&]() {
    while (!failed && !cancelled) {
      if (o.cancel != nullptr && o.cancel->load()) {
        cancelled = true;
        return;
      }
      const size_t i = next++;
      if (i >= todo.size()) return;
      const size_t row = todo[i];
      const PopulationMember& m = plan.population[row % nm];
      try {
        RunOptions ro;
        ro.jobs = jobs > 1 ? 1 : 0;
        ro.cache = &cache;
        ro.disk_cache_dir = o.cache_dir;
        ro.cancel = o.cancel;
        Scenario s;
        StageKeys keys;
        scenarios.Of(row, ro, &s, &keys);
        const RunResult r = RunScenario(s, ro, keys);
        const json metrics = RunMetricsJson(r.score, &r.segmentation->quality);
        const std::string body = std::to_string(row) + "\t" + RowLine(row, meta, m, metrics);
        const std::string line = body + "\t" + HashHex(HashText(body)) + "\n";
        std::lock_guard<std::mutex> lock(io_mutex);
        if (::write(fd, line.data(), line.size()) != static_cast<ssize_t>(line.size()))
          throw InputError(journal + ": write failed");
        progress->Add();
      } catch (const RunCancelled&) {
        cancelled = true;
      } catch (const std::exception& e) {
        std::lock_guard<std::mutex> lock(io_mutex);
        if (!failed) {
          error = "row " + std::to_string(row) + " (" + m.id + "): " + e.what();
          error_is_input = dynamic_cast<const InputError*>(&e) != nullptr;
        }
        failed = true;
      }
    }
  };
  std::vector<std::thread> threads;
  for (int j = 1; j < jobs; ++j) threads.emplace_back(work);
  work();
  for (auto& t : threads) t.join();
  if (failed) {
    if (error_is_input) throw InputError(error);
    throw std::runtime_error(error);
  }
  if (cancelled) throw RunCancelled();
}

// A shard's outputs: its rows and a completion marker (bifurc merge writes the rest).
void FinishShard(const fs::path& dir, const SweepMeta& meta, const std::map<size_t, std::string>& rows,
                 const SweepOptions& o) {
  std::string results = ResultsHeader(meta);
  for (const auto& [row, csv] : rows) results += csv + "\n";
  WriteFileAtomic((dir / "results.csv").string(), results);
  WriteFileAtomic((dir / "result.json").string(),
                  json{{"command", "sweep"}, {"hash", meta.hash}, {"shard", o.shard}, {"shards", o.shards},
                       {"rows", rows.size()}, {"complete", true}}
                          .dump(2) + "\n");
  if (!o.quiet)
    std::cout << "sweep shard " << o.shard << "/" << o.shards << ": " << rows.size() << " rows in "
              << (dir / "results.csv").string() << " (combine the shards with bifurc merge)\n";
}

}  // namespace

void RunSweep(const SweepPlan& plan, const std::string& dir_text, const SweepOptions& o) {
  ValidateSweepOptions(o);
  // The folder: claimed for this sweep, its journal of the rows done (a rerun resumes).
  const fs::path dir(dir_text);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) throw InputError("--out " + dir_text + ": cannot create directory");
  fs::remove(dir / "result.json", ec);
  const SweepMeta meta = MetaOf(plan, o);
  ClaimFolder(dir, meta);
  const std::string journal = (dir / "rows.journal").string();
  const std::map<size_t, std::string> done = ReadJournal(journal, meta);
  size_t shard_rows = 0;
  const std::vector<size_t> todo = RowsToDo(plan, o, done, &shard_rows);

  // The rows, with progress on a terminal (rows done before a resume count, not in the rate).
  const int fd = ::open(journal.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  if (fd < 0) throw InputError(journal + ": cannot open for appending");
  Progress progress("bifurc sweep:", shard_rows, "rows", Progress::Wanted(o.quiet));
  progress.SetOffset(done.size());
  if (o.shards > 1) progress.SetSuffix(" of shard " + std::to_string(o.shard) + "/" + std::to_string(o.shards));
  try {
    RunRows(plan, meta, o, todo, fd, journal, &progress);
  } catch (const RunCancelled&) {
    ::close(fd);
    progress.Finish(false);
    throw;
  } catch (...) {
    ::close(fd);
    throw;
  }
  ::close(fd);
  progress.Finish(true);

  // This shard's rows, from the journal: the whole sweep's outputs, or a shard's.
  std::map<size_t, std::string> mine;
  for (const auto& [row, csv] : ReadJournal(journal, meta))
    if (ShardOf(row, plan.population.size(), o.shards) == o.shard) mine.emplace(row, csv);
  BIFURC_CHECK_MSG(mine.size() == shard_rows, "sweep: " << mine.size() << " of " << shard_rows << " rows done");
  if (o.shards == 1) Finish(dir, meta, mine, o);
  else FinishShard(dir, meta, mine, o);
}

void MergeSweeps(const std::vector<std::string>& dirs, const std::string& out, const SweepOptions& o) {
  if (dirs.empty()) throw InputError("bifurc merge: needs the shard folders");
  std::optional<SweepMeta> first;
  std::map<int, std::string> shard_dirs;
  std::map<size_t, std::string> rows;
  for (const std::string& d : dirs) {
    const fs::path dir(d);
    const std::string meta_file = (dir / "sweep.json").string();
    std::error_code ec;
    if (!fs::exists(meta_file, ec)) throw InputError(d + ": not a sweep folder (no sweep.json)");
    json mj;
    try {
      mj = json::parse(ReadTextFile(meta_file));
    } catch (const std::exception&) {
      throw InputError(meta_file + ": not valid JSON");
    }
    const SweepMeta m = MetaFromJson(mj, meta_file);
    if (!first) first = m;
    if (m.hash != first->hash || m.shards != first->shards)
      throw InputError(d + ": is a shard of another sweep (" + m.hash + " of " + std::to_string(m.shards) +
                       " shards; the first folder's is " + first->hash + " of " + std::to_string(first->shards) + ")");
    if (shard_dirs.count(m.shard))
      throw InputError(d + ": shard " + std::to_string(m.shard) + "/" + std::to_string(m.shards) +
                       " overlaps " + shard_dirs[m.shard] + " (the same shard twice)");
    shard_dirs[m.shard] = d;
    if (!fs::exists(dir / "result.json", ec))
      throw InputError(d + ": shard " + std::to_string(m.shard) + "/" + std::to_string(m.shards) +
                       " is incomplete (no result.json: rerun it to finish)");
    const size_t nm = m.member_ids.size(), total = m.configs.size() * nm;
    size_t expected = 0;
    for (size_t r = 0; r < total; ++r) expected += ShardOf(r, nm, m.shards) == m.shard;
    std::istringstream in(ReadTextFile((dir / "results.csv").string()));
    std::string line;
    std::getline(in, line);
    if (line + "\n" != ResultsHeader(m)) throw InputError(d + "/results.csv: not this sweep's results (header)");
    size_t count = 0;
    while (std::getline(in, line)) {
      size_t row = 0;
      try {
        row = ParseRowLine(line, m).first;
      } catch (const std::exception&) {
        throw InputError(d + "/results.csv: row " + std::to_string(count + 1) + ": malformed");
      }
      if (row >= total || ShardOf(row, nm, m.shards) != m.shard || !rows.emplace(row, line).second)
        throw InputError(d + "/results.csv: row " + std::to_string(row) + " does not belong to shard " +
                         std::to_string(m.shard) + " or appears twice");
      ++count;
    }
    if (count != expected)
      throw InputError(d + ": shard " + std::to_string(m.shard) + " has " + std::to_string(count) + " of its " +
                       std::to_string(expected) + " rows");
  }
  std::string missing;
  for (int k = 1; k <= first->shards; ++k)
    if (!shard_dirs.count(k)) missing += (missing.empty() ? "" : ", ") + std::to_string(k);
  if (!missing.empty())
    throw InputError("bifurc merge: shards " + missing + " of " + std::to_string(first->shards) + " are missing");
  const fs::path dir(out);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw InputError("--out " + out + ": cannot create directory");
  fs::remove(dir / "result.json", ec);
  SweepMeta whole = *first;
  whole.shard = whole.shards = 1;
  WriteFileAtomic((dir / "sweep.json").string(), MetaJson(whole).dump(2) + "\n");
  Finish(dir, whole, rows, o);
}

}  // namespace bifurc
