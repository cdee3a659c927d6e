// Every numeric scenario key has a stated, finite range: for each key of the
// registry (KeyDocWriter over Scenario, the list `bifurc keys` prints), a value just past each
// bound is refused with the one-line error naming the key, the value and the bound, and a
// value just inside loads.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <set>
#include <string>
#include <vector>

#include "tools/runner/scenario.h"

namespace bifurc {
namespace {

std::vector<KeyDoc> NumericKeyRows() {
  std::vector<KeyDoc> rows;
  for (const KeyDoc& k : KeyDocWriter::List(Scenario{}, ""))
    if (k.numeric) rows.push_back(k);
  return rows;
}

// Shortest text that reads back to v (whole numbers plainly).
std::string NumberText(double v, bool integer) {
  char buf[64];
  if (integer || (v == std::floor(v) && std::abs(v) <= 9007199254740992.0)) {
    std::snprintf(buf, sizeof buf, "%.0f", v);
  } else {
    for (int digits = 6; digits <= 17; ++digits) {
      std::snprintf(buf, sizeof buf, "%.*g", digits, v);
      if (std::strtod(buf, nullptr) == v) break;
    }
  }
  return buf;
}

// The --set value putting `v` where the key's numbers are: a scalar, the first element of a
// fixed list (the others keep their defaults) or a one-element list.
std::string SetValue(const KeyDoc& k, const std::string& v) {
  if (k.type == "number" || k.type == "integer") return v;
  if (k.elements == 0) return "[" + v + "]";
  const YAML::Node def = YAML::Load(k.default_value);
  std::string out = "[" + v;
  for (size_t i = 1; i < def.size(); ++i) out += ", " + def[i].Scalar();
  return out + "]";
}

// A value just past a bound: the bound itself when open, else the next representable value
// outside (the next integer for integer keys).
double JustPast(double bound, bool open, bool integer, double direction) {
  if (open) return bound;
  return integer ? bound + direction : std::nextafter(bound, direction * INFINITY);
}

// A value just inside: the bound when closed, else a millionth of the range inside.
double JustInside(const Range& r, bool low, bool integer) {
  const double bound = low ? r.lo : r.hi;
  const bool open = low ? r.lo_open : r.hi_open;
  if (!open) return bound;
  const double step = integer ? 1 : (r.hi - r.lo) * 1e-6;
  return low ? bound + step : bound - step;
}

// The overrides that put `v` into a key; a Distribution's mean, min or max moves the other
// two along (sd 0) so that min <= mean <= max keeps holding.
std::vector<std::string> BoundSets(const KeyDoc& k, const std::string& v,
                              const std::set<std::string>& keys) {
  const size_t dot = k.key.rfind('.');
  const std::string parent = k.key.substr(0, dot), leaf = k.key.substr(dot + 1);
  const bool distribution = keys.count(parent + ".mean") && keys.count(parent + ".sd") &&
                            keys.count(parent + ".min") && keys.count(parent + ".max");
  if (distribution && leaf != "sd")
    return {parent + ".sd=0", parent + ".min=" + v, parent + ".max=" + v, parent + ".mean=" + v};
  return {k.key + "=" + SetValue(k, v)};
}

std::string BoundsErrorOf(const std::vector<std::string>& sets) {
  try {
    ParseScenario("{}", "s.yaml", sets);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(KeyBounds, EveryNumericKeyHasAFiniteRangeAndItsReason) {
  const std::vector<KeyDoc> rows = NumericKeyRows();
  ASSERT_GT(rows.size(), 300u);
  for (const KeyDoc& k : rows) {
    EXPECT_TRUE(k.range.IsBounded()) << k.key << ": " << k.allowed;
    EXPECT_NE(std::string(k.range.basis), "") << k.key << ": no reason for its bounds";
    EXPECT_LT(k.range.lo, k.range.hi) << k.key;
  }
}

TEST(KeyBounds, JustPastEachBoundIsRefusedNamingKeyValueAndBound) {
  const std::vector<KeyDoc> rows = NumericKeyRows();
  for (const KeyDoc& k : rows) {
    const Range& r = k.range;
    for (const bool low : {true, false}) {
      const double past = low ? JustPast(r.lo, r.lo_open, k.integer, -1)
                              : JustPast(r.hi, r.hi_open, k.integer, +1);
      // Integers one past, exactly (2^53 + 1 is no double).
      const std::string v = k.integer ? std::to_string(static_cast<long long>(low ? r.lo : r.hi) +
                                                       ((low ? r.lo_open : r.hi_open) ? 0 : low ? -1 : 1))
                                      : NumberText(past, false);
      const std::string assignment = k.key + "=" + SetValue(k, v);
      // The bound as text, independently of Range::Describe: "[lo, hi)" etc.
      const std::string bound = std::string(r.lo_open ? "(" : "[") + NumberText(r.lo, k.integer) +
                                ", " + NumberText(r.hi, k.integer) + (r.hi_open ? ")" : "]");
      const std::string error = BoundsErrorOf({assignment});
      EXPECT_EQ(error, "--set " + assignment + ": " + k.key + ": must be in " + bound + " (got " +
                           v + ")")
          << (low ? "below " : "above ") << k.key;
      EXPECT_EQ(error.find('\n'), std::string::npos) << k.key;
    }
  }
}

TEST(KeyBounds, JustInsideEachBoundLoads) {
  const std::vector<KeyDoc> rows = NumericKeyRows();
  std::set<std::string> keys;
  for (const KeyDoc& k : rows) keys.insert(k.key);
  // Keys whose extreme values a check across keys refuses (not their own range), with the
  // defaults of the others: a Validate() or the sweep's frame count and memory.
  const std::set<std::string> cross_field = {
      "scan.speed_mm_s", "scan.frame_rate_hz", "scan.length_mm",  // frames, memory (Scenario)
      "probe.image_width_px", "probe.image_height_px",            // >= num_scanlines, memory
      "probe.num_scanlines", "probe.samples_per_line",            // >= the image grid
      "pipeline.delta_s_px", "pipeline.delta_n_px",               // delta_n < delta_s
      "phantom.geometry.cranial_extent_mm",                       // the insertion range's reach
      "phantom.insertion_range_mm",                               // near end below far end
      "robot.probe.length_mm", "robot.probe.thickness_mm",        // lens radius
      "robot.probe.lens_radius_mm",
      "robot.leg.solimp",                                         // 0 < dmin <= dmax < 1
      "scan.approach_height_mm",                                  // above the contact depth
      "scan.press_depth_mm",                                      // with contact_depth_mm <= 20
      "segmentation.classical.min_area_mm2", "segmentation.classical.max_area_mm2",  // min < max
      "segmentation.classical.min_depth_mm", "segmentation.classical.max_depth_mm",
      "calibration.phantom.water_depth_mm",                       // below the wires
      // A component at +-1 with the other defaults is no unit quaternion (Validate).
      "calibration.freehand.image_in_marker.rotation_wxyz", "calibration.freehand.tracker_in_phantom.rotation_wxyz",
  };
  for (const KeyDoc& k : rows) {
    for (const bool low : {true, false}) {
      const std::string v = NumberText(JustInside(k.range, low, k.integer), k.integer);
      const std::string error = BoundsErrorOf(BoundSets(k, v, keys));
      if (error.empty()) continue;
      // Refused by another check, never by the key's own range.
      EXPECT_EQ(error.find(k.key + ": must be in"), std::string::npos) << error;
      EXPECT_TRUE(cross_field.count(k.key)) << (low ? "low " : "high ") << k.key << " = " << v
                                            << ": " << error;
    }
  }
}

TEST(KeyBounds, ALongSweepIsRefusedBeforeAnythingIsSimulated) {
  EXPECT_EQ(BoundsErrorOf({"scan.length_mm=100000"}),
            "--set scan.length_mm=100000: scan.length_mm: must be in (0, 1000] (got 100000)");
  // Within every key's range, the frame count and the frames' memory are checked together.
  EXPECT_EQ(BoundsErrorOf({"scan.speed_mm_s=0.1"}),
            "s.yaml: scan.length_mm: the sweep would record 36001 frames (length_mm / speed_mm_s "
            "* frame_rate_hz = 120 / 0.1 * 30), more than 30000; shorten it, scan faster or lower "
            "the frame rate (got 120)");
  // 15001 frames * 256 * 256 px * 4 bytes = 3.66 GiB.
  EXPECT_EQ(BoundsErrorOf({"scan.length_mm=1000", "scan.speed_mm_s=2"}),
            "--set scan.length_mm=1000: scan.length_mm: the sweep's 15001 frames of 256 x 256 px need 3.66 GiB in "
            "memory, more than 2 GiB; shorten the sweep, scan faster, or lower the frame rate or "
            "image size (got 1000)");
  // 73 frames of 4096 x 4096 px need 4.56 GiB; of 2048 x 1024 px, 0.57 GiB.
  EXPECT_EQ(BoundsErrorOf({"probe.image_width_px=4096", "probe.image_height_px=4096",
                           "probe.num_scanlines=4096", "probe.samples_per_line=4096"}),
            "s.yaml: scan.length_mm: the sweep's 73 frames of 4096 x 4096 px need 4.56 GiB in "
            "memory, more than 2 GiB; shorten the sweep, scan faster, or lower the frame rate or "
            "image size (got 120)");
  EXPECT_EQ(BoundsErrorOf({"probe.image_width_px=2048", "probe.image_height_px=1024",
                           "probe.num_scanlines=2048", "probe.samples_per_line=1024"}),
            "");
}

}  // namespace
}  // namespace bifurc
