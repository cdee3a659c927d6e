#include "tools/studies/comparison.h"

#include <algorithm>
#include <boost/math/distributions/binomial.hpp>
#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <iomanip>
#include <limits>
#include <map>
#include <sstream>

#include "pipeline/core/small_helpers.h"
#include "pipeline/scoring/metrics.h"

namespace bifurc {

namespace {

using json = nlohmann::json;
using internal::NumberOrNull;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double Mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? kNaN : s / static_cast<double>(v.size());
}

double SampleSd(const std::vector<double>& v, double mean) {
  if (v.size() < 2) return kNaN;
  double s = 0;
  for (double x : v) s += (x - mean) * (x - mean);
  return std::sqrt(s / static_cast<double>(v.size() - 1));
}

double TQuantile975(size_t df) {
  return boost::math::quantile(boost::math::students_t_distribution<double>(static_cast<double>(df)), 0.975);
}

json IntervalJson(const MeanInterval& m) {
  return {{"n", m.n}, {"mean", NumberOrNull(m.mean)}, {"lo", NumberOrNull(m.lo)}, {"hi", NumberOrNull(m.hi)}};
}

json PairedJson(const PairedTest& p) {
  json j{{"n", p.n},
         {"mean_difference", NumberOrNull(p.mean_difference)},
         {"lo", NumberOrNull(p.lo)},
         {"hi", NumberOrNull(p.hi)},
         {"p_value", NumberOrNull(p.p_value)},
         {"test", p.test}};
  if (p.test == "mcnemar_exact") {
    j["discordant_better"] = p.discordant_better;
    j["discordant_worse"] = p.discordant_worse;
  }
  return j;
}

// The metrics compared: run metrics with a direction and a table heading (the registry's).
std::vector<const RunMetric*> ComparedMetrics() {
  std::vector<const RunMetric*> out;
  for (const RunMetric& m : RunMetricList())
    if (m.better != Better::kNeither && !m.column.empty()) out.push_back(&m);
  return out;
}

// A scalar of a section as short text: numbers as JSON has them, lists flattened.
std::string ValueText(const json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_array()) {
    std::string t = "[";
    for (size_t i = 0; i < v.size(); ++i) t += (i ? " " : "") + ValueText(v[i]);
    return t + "]";
  }
  return v.dump();
}

// Each arm's name: the settings whose values differ between the arms.
std::vector<std::string> ArmNames(const std::vector<json>& settings) {
  std::vector<std::string> names(settings.size());
  if (settings.empty()) return names;
  for (auto it = settings[0].begin(); it != settings[0].end(); ++it) {
    bool differs = false;
    for (const json& s : settings) differs = differs || !s.contains(it.key()) || s[it.key()] != it.value();
    if (!differs) continue;
    for (size_t a = 0; a < settings.size(); ++a) {
      const std::string v = settings[a].contains(it.key()) ? ValueText(settings[a][it.key()]) : "-";
      names[a] += (names[a].empty() ? "" : ", ") + it.key() + "=" + v;
    }
  }
  for (std::string& n : names)
    if (n.size() > 90) n = n.substr(0, 87) + "...";
  return names;
}

std::string Fixed(const json& v, int digits) {
  return v.is_null() ? "-" : internal::Fixed(v.get<double>(), digits);
}

}  // namespace

MeanInterval TInterval(const std::vector<double>& values) {
  MeanInterval m;
  m.n = values.size();
  m.mean = Mean(values);
  m.lo = m.hi = kNaN;
  if (values.size() < 2) return m;
  const double half = TQuantile975(values.size() - 1) * SampleSd(values, m.mean) / std::sqrt(double(values.size()));
  m.lo = m.mean - half;
  m.hi = m.mean + half;
  return m;
}

MeanInterval WilsonInterval(size_t successes, size_t n) {
  MeanInterval m;
  m.n = n;
  if (n == 0) {
    m.mean = m.lo = m.hi = kNaN;
    return m;
  }
  const double z = boost::math::quantile(boost::math::normal_distribution<double>(), 0.975);
  const double p = double(successes) / double(n), nn = double(n);
  const double denominator = 1 + z * z / nn;
  const double centre = (p + z * z / (2 * nn)) / denominator;
  const double half = z * std::sqrt(p * (1 - p) / nn + z * z / (4 * nn * nn)) / denominator;
  m.mean = p;
  m.lo = std::max(0.0, centre - half);
  m.hi = std::min(1.0, centre + half);
  return m;
}

PairedTest PairedT(const std::vector<double>& d) {
  PairedTest t;
  t.test = "paired_t";
  t.n = d.size();
  t.mean_difference = Mean(d);
  if (d.size() < 2) {
    t.lo = t.hi = t.p_value = kNaN;
    return t;
  }
  const double sd = SampleSd(d, t.mean_difference);
  if (sd == 0) {  // every difference the same: no spread to test against
    t.lo = t.hi = t.mean_difference;
    t.p_value = t.mean_difference == 0 ? 1 : 0;
    return t;
  }
  const double se = sd / std::sqrt(double(d.size()));
  const boost::math::students_t_distribution<double> dist(static_cast<double>(d.size() - 1));
  const double half = boost::math::quantile(dist, 0.975) * se;
  t.lo = t.mean_difference - half;
  t.hi = t.mean_difference + half;
  t.p_value = std::min(1.0, 2 * boost::math::cdf(boost::math::complement(dist, std::abs(t.mean_difference / se))));
  return t;
}

PairedTest McNemarExact(const std::vector<bool>& reference, const std::vector<bool>& arm) {
  std::vector<double> d;
  size_t better = 0, worse = 0;
  for (size_t i = 0; i < reference.size() && i < arm.size(); ++i) {
    d.push_back(double(arm[i]) - double(reference[i]));
    better += arm[i] && !reference[i];
    worse += reference[i] && !arm[i];
  }
  PairedTest t = PairedT(d);
  t.test = "mcnemar_exact";
  t.discordant_better = better;
  t.discordant_worse = worse;
  const size_t discordant = better + worse;
  if (discordant == 0) {
    t.p_value = 1;
  } else {
    const boost::math::binomial_distribution<double> bin(static_cast<double>(discordant), 0.5);
    t.p_value = std::min(1.0, 2 * boost::math::cdf(bin, static_cast<double>(std::min(better, worse))));
  }
  return t;
}

json CompareMethods(const std::vector<SuiteRunResult>& runs) {
  // The arms in the order their first run appears; the anatomies each arm ran.
  std::vector<std::string> arm_keys;
  std::vector<json> settings;
  std::vector<std::vector<size_t>> members;
  for (size_t i = 0; i < runs.size(); ++i) {
    auto it = std::find(arm_keys.begin(), arm_keys.end(), runs[i].arm);
    if (it == arm_keys.end()) {
      arm_keys.push_back(runs[i].arm);
      settings.push_back(runs[i].arm_settings);
      members.emplace_back();
      it = arm_keys.end() - 1;
    }
    members[it - arm_keys.begin()].push_back(i);
  }
  if (arm_keys.size() < 2) return nullptr;
  const std::vector<std::string> names = ArmNames(settings);
  json j;
  j["reference"] = 0;
  j["arms"] = json::array();
  std::map<std::string, int> anatomies;
  for (size_t a = 0; a < arm_keys.size(); ++a) {
    json labels = json::array();
    for (size_t i : members[a]) {
      if (std::find(labels.begin(), labels.end(), runs[i].run.label) == labels.end()) labels.push_back(runs[i].run.label);
      ++anatomies[runs[i].anatomy];
    }
    j["arms"].push_back({{"name", names[a]}, {"settings", settings[a]}, {"labels", labels}, {"runs", members[a].size()}});
  }
  j["anatomies"] = anatomies.size();
  j["metrics"] = json::array();
  for (const RunMetric* m : ComparedMetrics()) {
    json row{{"name", m->name}, {"label", m->label.empty() ? m->name : m->label}, {"unit", m->unit},
             {"type", m->type == MetricType::kBool ? "flag" : m->type == MetricType::kInt ? "count" : "number"},
             {"better", m->better == Better::kHigher ? "higher" : "lower"},
             {"arms", json::array()}, {"paired", json::array()}};
    // Each arm's values by anatomy (the first run of an anatomy in an arm counts).
    std::vector<std::map<std::string, json>> by_anatomy(arm_keys.size());
    for (size_t a = 0; a < arm_keys.size(); ++a) {
      std::vector<double> values;
      size_t hits = 0;
      for (size_t i : members[a]) {
        const json& v = runs[i].metrics.value(m->name, json(nullptr));
        if (v.is_null()) continue;
        by_anatomy[a].emplace(runs[i].anatomy, v);
        if (v.is_boolean()) hits += v.get<bool>();
        values.push_back(v.is_boolean() ? double(v.get<bool>()) : v.get<double>());
      }
      row["arms"].push_back(IntervalJson(m->type == MetricType::kBool ? WilsonInterval(hits, values.size())
                                                                      : TInterval(values)));
    }
    // Paired differences from the reference arm on the anatomies both ran.
    row["paired"].push_back(nullptr);
    for (size_t a = 1; a < arm_keys.size(); ++a) {
      std::vector<double> d;
      std::vector<bool> ref, arm;
      for (const auto& [anatomy, v] : by_anatomy[a]) {
        auto r = by_anatomy[0].find(anatomy);
        if (r == by_anatomy[0].end()) continue;
        if (v.is_boolean()) {
          ref.push_back(r->second.get<bool>());
          arm.push_back(v.get<bool>());
        } else {
          d.push_back(v.get<double>() - r->second.get<double>());
        }
      }
      row["paired"].push_back(PairedJson(m->type == MetricType::kBool ? McNemarExact(ref, arm) : PairedT(d)));
    }
    j["metrics"].push_back(row);
  }
  return j;
}

std::string ComparisonText(const json& c) {
  if (c.is_null()) return "";
  std::ostringstream os;
  os << "  methods side by side (" << c["arms"].size() << " arms, " << c["anatomies"].get<size_t>()
     << " anatomies; 95 % intervals; paired differences from arm 1 on the anatomies both ran):\n";
  for (size_t a = 0; a < c["arms"].size(); ++a)
    os << "    arm " << a + 1 << ": " << c["arms"][a]["name"].get<std::string>() << " (" << c["arms"][a]["runs"].get<size_t>()
       << " runs)\n";
  for (const json& m : c["metrics"]) {
    const int digits = m["type"] == "number" ? 2 : 3;
    os << "    " << m["name"].get<std::string>() << ":";
    for (size_t a = 0; a < m["arms"].size(); ++a) {
      const json& x = m["arms"][a];
      os << " arm " << a + 1 << " " << Fixed(x["mean"], digits) << " [" << Fixed(x["lo"], digits) << ", "
         << Fixed(x["hi"], digits) << "]";
      if (a > 0) {
        const json& p = m["paired"][a];
        os << " (difference " << Fixed(p["mean_difference"], digits) << " [" << Fixed(p["lo"], digits) << ", "
           << Fixed(p["hi"], digits) << "], " << p["test"].get<std::string>() << " p " << Fixed(p["p_value"], 3)
           << ", " << p["n"].get<size_t>() << " pairs)";
      }
      os << (a + 1 < m["arms"].size() ? ";" : "");
    }
    os << "\n";
  }
  return os.str();
}

}  // namespace bifurc
