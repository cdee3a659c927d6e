#include "pipeline/scoring/truth.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "pipeline/core/check.h"
#include "pipeline/core/file_io.h"
#include "pipeline/core/small_helpers.h"
#include "pipeline/core/pose.h"
#include "pipeline/core/strict_json.h"

namespace bifurc {

namespace {
using json = nlohmann::json;

using internal::PointMmJson;

json RangeToJson(const InsertionRange& r) {
  json j;
  j["vessel"] = r.vessel;
  j["reference"] = r.reference;
  j["range_mm"] = {r.requested_m[0] * 1e3, r.requested_m[1] * 1e3};
  j["far_mm"] = r.far_m * 1e3;
  j["clip"] = EnumName(r.clip);
  j["clipped"] = r.clipped;
  if (r.clipped) j["clipped_by"] = r.clipped_by;
  j["available"] = r.available;
  j["samples"] = json::array();
  for (const RangeSample& s : r.samples)
    j["samples"].push_back({{"cranial_distance_mm", s.cranial_distance_m * 1e3},
                            {"point_mm", PointMmJson(s.p_W)},
                            {"radius_mm", s.radius_m * 1e3}});
  return j;
}

// Reads JSON values with messages that name the file and the dotted key.
class Reader {
 public:
  explicit Reader(std::string name) : name_(std::move(name)) {}

  [[noreturn]] void Fail(const std::string& key, const std::string& what) const {
    throw InputError(name_ + ": " + key + ": " + what);
  }
  double Number(const json& j, const std::string& key) const {
    if (!j.is_number()) Fail(key, "must be a number (got " + Short(j) + ")");
    const double v = j.get<double>();
    if (!std::isfinite(v)) Fail(key, "must be finite (got " + Short(j) + ")");
    return v;
  }
  Eigen::Vector3d PointMm(const json& obj, const std::string& field, const std::string& key) const {
    const std::string k = key + "." + field;
    if (!obj.contains(field)) Fail(k, "missing (expected a list of 3 numbers, mm)");
    const json& a = obj[field];
    if (!a.is_array() || a.size() != 3) Fail(k, "must be a list of 3 numbers (mm) (got " + Short(a) + ")");
    return Eigen::Vector3d(Number(a[0], k + "[0]"), Number(a[1], k + "[1]"), Number(a[2], k + "[2]")) * 1e-3;
  }
  std::string String(const json& obj, const std::string& field, const std::string& key,
                     const std::string& fallback) const {
    if (!obj.contains(field)) return fallback;
    if (!obj[field].is_string()) Fail(key + "." + field, "must be a string (got " + Short(obj[field]) + ")");
    return obj[field].get<std::string>();
  }
  bool Bool(const json& obj, const std::string& field, const std::string& key, bool fallback) const {
    if (!obj.contains(field)) return fallback;
    if (!obj[field].is_boolean()) Fail(key + "." + field, "must be true or false (got " + Short(obj[field]) + ")");
    return obj[field].get<bool>();
  }
  static std::string Short(const json& j) {
    // dump() throws on invalid UTF-8 in strings; the replacement keeps the message one line.
    return Printable(j.dump(-1, ' ', false, json::error_handler_t::replace), 40);
  }

 private:
  std::string name_;
};

InsertionRange ReadRange(const json& j, const std::string& key, const std::string& reference,
                         const Eigen::Isometry3d& X_WL, const Reader& rd) {
  if (!j.is_object()) rd.Fail(key, "must be an object {vessel, range_mm, samples} (got " + Reader::Short(j) + ")");
  InsertionRange r;
  r.reference = rd.String(j, "reference", key, reference);
  if (r.reference != "carina" && r.reference != "junction")
    rd.Fail(key + ".reference", "must be carina or junction (got " + Printable(r.reference, 40) + ")");
  r.vessel = rd.String(j, "vessel", key, "");
  if (!j.contains("range_mm") || !j["range_mm"].is_array() || j["range_mm"].size() != 2)
    rd.Fail(key + ".range_mm", "must be a list [near, far] (mm)");
  r.requested_m = {rd.Number(j["range_mm"][0], key + ".range_mm[0]") * 1e-3,
                   rd.Number(j["range_mm"][1], key + ".range_mm[1]") * 1e-3};
  if (!(r.requested_m[0] >= 0 && r.requested_m[0] < r.requested_m[1]))
    rd.Fail(key + ".range_mm", "must satisfy 0 <= near < far (got " + Reader::Short(j["range_mm"]) + ")");
  r.far_m = j.contains("far_mm") ? rd.Number(j["far_mm"], key + ".far_mm") * 1e-3 : r.requested_m[1];
  const std::string clip = rd.String(j, "clip", key, "vessel_end");
  bool known_clip = false;
  for (const auto& [value, text] : EnumNames<InsertionClip>::Get())
    if (clip == text) r.clip = value, known_clip = true;
  if (!known_clip)
    rd.Fail(key + ".clip", "must be ligament, vessel_end or scanned (got " + Printable(clip, 40) + ")");
  r.clipped = rd.Bool(j, "clipped", key, false);
  r.clipped_by = rd.String(j, "clipped_by", key, r.clipped ? "vessel_end" : "");
  r.available = rd.Bool(j, "available", key, true);
  if (!j.contains("samples")) rd.Fail(key + ".samples", "missing (expected [{point_mm, radius_mm}])");
  if (!j["samples"].is_array()) rd.Fail(key + ".samples", "must be a list (got " + Reader::Short(j["samples"]) + ")");
  for (size_t i = 0; i < j["samples"].size(); ++i) {
    const json& s = j["samples"][i];
    const std::string k = key + ".samples[" + std::to_string(i) + "]";
    if (!s.is_object()) rd.Fail(k, "must be an object {point_mm, radius_mm}");
    RangeSample x;
    x.p_W = X_WL * rd.PointMm(s, "point_mm", k);
    if (!s.contains("radius_mm")) rd.Fail(k + ".radius_mm", "missing");
    x.radius_m = rd.Number(s["radius_mm"], k + ".radius_mm") * 1e-3;
    if (!(x.radius_m > 0)) rd.Fail(k + ".radius_mm", "must be > 0 (got " + Reader::Short(s["radius_mm"]) + ")");
    x.cranial_distance_m = s.contains("cranial_distance_mm")
                               ? rd.Number(s["cranial_distance_mm"], k + ".cranial_distance_mm") * 1e-3
                               : 0;
    r.samples.push_back(x);
  }
  if (r.available && r.samples.size() < 2)
    rd.Fail(key + ".samples", "an available range needs at least 2 samples (got " +
                                  std::to_string(r.samples.size()) + ")");
  return r;
}
}  // namespace

InsertionRange ClipRange(const InsertionRange& range, const std::function<bool(const Eigen::Vector3d&)>& keep,
                         const std::string& why) {
  InsertionRange out = range;
  out.samples.clear();
  size_t k = 0;
  while (k < range.samples.size() && keep(range.samples[k].p_W)) out.samples.push_back(range.samples[k++]);
  if (k == range.samples.size()) return out;  // nothing clipped here
  out.clipped = true;
  out.clipped_by = why;
  if (!out.samples.empty()) {
    // Bisect between the last kept sample and the first dropped one.
    const RangeSample a = out.samples.back(), b = range.samples[k];
    double lo = 0, hi = 1;
    for (int it = 0; it < 40; ++it) {
      const double mid = 0.5 * (lo + hi);
      (keep(a.p_W + mid * (b.p_W - a.p_W)) ? lo : hi) = mid;
    }
    if (lo > 0) {
      RangeSample end;
      end.p_W = a.p_W + lo * (b.p_W - a.p_W);
      end.radius_m = a.radius_m + lo * (b.radius_m - a.radius_m);
      end.cranial_distance_m = a.cranial_distance_m + lo * (b.cranial_distance_m - a.cranial_distance_m);
      if (end.cranial_distance_m - a.cranial_distance_m > 1e-6) out.samples.push_back(end);
    }
  }
  out.far_m = out.samples.empty() ? range.requested_m[0] : out.samples.back().cranial_distance_m;
  out.available = range.available && out.samples.size() >= 2;
  if (out.samples.empty()) out.far_m = 0;
  return out;
}

json TruthToJson(const SweepTruth& t) {
  json j;
  j["frame"] = "W (the sweep's robot base frame); millimetres";
  j["target"] = t.target;
  j["bifurcations"] = json::array();
  for (const TrueBifurcation& b : t.bifurcations) {
    j["bifurcations"].push_back({{"name", b.name},
                                 {"tree", b.tree},
                                 {"carina_mm", PointMmJson(b.carina_W)},
                                 {"junction_mm", PointMmJson(b.junction_W)}});
    if (b.labelled) j["bifurcations"].back()["label_mm"] = PointMmJson(b.label_W);
  }
  j["insertion"] = RangeToJson(t.insertion);
  j["insertion_from_junction"] = RangeToJson(t.insertion_from_junction);
  return j;
}

SweepTruth ParseTruth(const std::string& text, const std::string& name) {
  json j = ParseJsonStrict(text, name);
  const Reader rd(name);
  if (!j.is_object()) rd.Fail("(top level)", "must be a JSON object");
  if (!j.contains("bifurcations") || !j["bifurcations"].is_array())
    rd.Fail("bifurcations", "missing (expected a list of {name, carina_mm, junction_mm})");
  // Truth written in the phantom frame L carries X_WL (older bifurc export --robot files).
  Eigen::Isometry3d X_WL = Eigen::Isometry3d::Identity();
  if (j.contains("X_WL")) {
    const json& x = j["X_WL"];
    if (!x.is_object() || !x.contains("rotation_wxyz") || !x["rotation_wxyz"].is_array() ||
        x["rotation_wxyz"].size() != 4)
      rd.Fail("X_WL", "must be {translation_mm: [x, y, z], rotation_wxyz: [w, x, y, z]}");
    const Eigen::Vector3d p = rd.PointMm(x, "translation_mm", "X_WL");
    const json& r = x["rotation_wxyz"];
    const Eigen::Quaterniond q(rd.Number(r[0], "X_WL.rotation_wxyz[0]"), rd.Number(r[1], "X_WL.rotation_wxyz[1]"),
                               rd.Number(r[2], "X_WL.rotation_wxyz[2]"), rd.Number(r[3], "X_WL.rotation_wxyz[3]"));
    if (std::abs(q.norm() - 1) > 1e-3)
      rd.Fail("X_WL.rotation_wxyz", "must be a unit quaternion (norm " + std::to_string(q.norm()) + ")");
    X_WL = MakePose(p, q);
  }
  SweepTruth t;
  for (size_t i = 0; i < j["bifurcations"].size(); ++i) {
    const json& b = j["bifurcations"][i];
    const std::string key = "bifurcations[" + std::to_string(i) + "]";
    if (!b.is_object()) rd.Fail(key, "must be an object {name, carina_mm, junction_mm}");
    TrueBifurcation x;
    x.name = rd.String(b, "name", key, "bifurcation " + std::to_string(i));
    x.tree = rd.String(b, "tree", key, "");
    x.carina_W = X_WL * rd.PointMm(b, "carina_mm", key);
    x.junction_W = X_WL * rd.PointMm(b, "junction_mm", key);
    if (b.contains("label_mm")) {
      x.labelled = true;
      x.label_W = X_WL * rd.PointMm(b, "label_mm", key);
    }
    t.bifurcations.push_back(x);
  }
  t.target = rd.String(j, "target", "", t.bifurcations.empty() ? "" : t.bifurcations[0].name);
  if (!t.bifurcations.empty()) {
    bool known = false;
    for (const auto& b : t.bifurcations) known |= b.name == t.target;
    if (!known) rd.Fail("target", "names no bifurcation of the file (got " + Printable(t.target, 40) + ")");
  }
  // A range the file does not give is unavailable, with its reference named, so that the truth
  // as TruthToJson writes it reads back.
  t.insertion.available = false;
  t.insertion.reference = "carina";
  t.insertion_from_junction.available = false;
  t.insertion_from_junction.reference = "junction";
  if (j.contains("insertion")) {
    // An "insertion" object without a "reference" is a junction-based range (the older layout,
    // still read).
    const bool has_reference = j["insertion"].is_object() && j["insertion"].contains("reference");
    const InsertionRange r = ReadRange(j["insertion"], "insertion", has_reference ? "carina" : "junction", X_WL, rd);
    (r.reference == "carina" ? t.insertion : t.insertion_from_junction) = r;
  }
  if (j.contains("insertion_from_junction"))
    t.insertion_from_junction =
        ReadRange(j["insertion_from_junction"], "insertion_from_junction", "junction", X_WL, rd);
  return t;
}

SweepTruth ReadTruth(const std::string& path) {
  const std::string text = ReadTextFile(path);
  if (text.find_first_not_of(" \t\r\n") == std::string::npos)
    throw InputError(path + ": empty file (expected ground-truth JSON)");
  return ParseTruth(text, path);
}

}  // namespace bifurc
