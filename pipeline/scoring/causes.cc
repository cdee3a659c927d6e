#include "pipeline/scoring/causes.h"

#include <algorithm>
#include <iomanip>
#include <sstream>

namespace bifurc {

using json = nlohmann::json;

const std::vector<std::string>& TargetStages() {
  static const std::vector<std::string> k = {"segmentation", "erosion", "tracking", "denoising", "typing", "merging",
                                             "pairing",      "grouping", "matching", "method", "unknown"};
  return k;
}

const std::vector<std::string>& FalsePositiveCauses() {
  static const std::vector<std::string> k = {"artery_vein", "split", "spurious", "lookalike", "parallel", "duplicate",
                                             "unknown"};
  return k;
}

std::string RunCauses::Failure(bool success) const {
  if (success) return "";
  if (!target.empty()) return "target:" + target;
  std::string best;
  int best_n = 0;
  for (const std::string& c : FalsePositiveCauses()) {
    const auto it = false_positives.find(c);
    if (it != false_positives.end() && it->second > best_n) best = c, best_n = it->second;
  }
  return best.empty() ? "unknown" : "fp:" + best;
}

namespace {

// One group's counts.
struct CauseCounts {
  int runs = 0, failed = 0, unknown = 0, not_diagnosed = 0;
  std::map<std::string, int> target, fps, failure;
  json Json(const std::string& group) const {
    json g{{"runs", runs}, {"failed", failed}, {"unknown", unknown}, {"not_diagnosed", not_diagnosed},
           {"unknown_share", failed > 0 ? json(double(unknown) / failed) : json(nullptr)}};
    if (!group.empty()) g["group"] = group;
    auto ordered = [](const std::map<std::string, int>& m, const std::vector<std::string>& order,
                      const std::string& prefix) {
      json o = json::object();
      for (const std::string& w : order)
        if (m.count(prefix + w)) o[prefix + w] = m.at(prefix + w);
      return o;
    };
    g["target"] = ordered(target, TargetStages(), "");
    g["false_positives"] = ordered(fps, FalsePositiveCauses(), "");
    json f = ordered(failure, TargetStages(), "target:");
    const json fp = ordered(failure, FalsePositiveCauses(), "fp:");
    for (auto it = fp.begin(); it != fp.end(); ++it) f[it.key()] = *it;
    if (failure.count("unknown")) f["unknown"] = failure.at("unknown");
    g["failure"] = f;
    return g;
  }
  void Add(const json& m) {
    ++runs;
    const bool success = m.value("success", false);
    if (!success) ++failed;
    if (!m.contains("failure_cause") || (m["failure_cause"].is_null() && !success)) {
      // A failed run without a diagnosis (no labels).
      if (!success) ++not_diagnosed, ++unknown, ++failure["not_diagnosed"];
      return;
    }
    if (m.contains("target_lost_at") && m["target_lost_at"].is_string()) ++target[m["target_lost_at"].get<std::string>()];
    for (const std::string& c : FalsePositiveCauses()) {
      const std::string key = "fp_" + c;
      if (m.contains(key) && m[key].is_number_integer() && m[key].get<int>() > 0) fps[c] += m[key].get<int>();
    }
    if (m["failure_cause"].is_string()) {
      const std::string f = m["failure_cause"].get<std::string>();
      ++failure[f];
      if (f.find("unknown") != std::string::npos) ++unknown;
    }
  }
};

}  // namespace

json CauseTable(const std::vector<json>& metrics, const std::vector<std::string>& group) {
  std::vector<std::string> order;
  std::map<std::string, CauseCounts> by;
  CauseCounts total;
  for (size_t i = 0; i < metrics.size(); ++i) {
    const std::string g = i < group.size() ? group[i] : "";
    if (!by.count(g)) order.push_back(g);
    by[g].Add(metrics[i]);
    total.Add(metrics[i]);
  }
  json groups = json::array();
  for (const std::string& g : order) groups.push_back(by[g].Json(g));
  return {{"groups", groups}, {"total", total.Json("")}};
}

std::string CauseTableText(const json& table, const std::string& title) {
  std::ostringstream os;
  auto line = [&os](const std::string& name, const json& g) {
    os << "  " << name << ": " << g["failed"].get<int>() << " failed of " << g["runs"].get<int>();
    std::string target, fps;
    for (auto& [k, v] : g["target"].items()) target += " " + k + " " + std::to_string(v.get<int>());
    for (auto& [k, v] : g["false_positives"].items()) fps += " " + k + " " + std::to_string(v.get<int>());
    if (!target.empty()) os << "; target lost at" << target;
    if (!fps.empty()) os << "; false positives" << fps;
    if (!g["unknown_share"].is_null())
      os << "; unknown " << std::fixed << std::setprecision(2) << g["unknown_share"].get<double>()
         << std::defaultfloat;
    os << "\n";
  };
  os << title << "\n";
  for (const json& g : table["groups"]) line(g.value("group", ""), g);
  if (table["groups"].size() > 1) line("all", table["total"]);
  return os.str();
}

}  // namespace bifurc
