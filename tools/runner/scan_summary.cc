#include "tools/runner/scan_summary.h"

namespace bifurc {

nlohmann::json ScanStatsJson(const ScanResult& r) {
  int dropped = 0;
  for (const ScanFrame& f : r.frames) dropped += f.dropped;
  nlohmann::json j;
  j["frames_total"] = r.frames.size();
  j["frames_dropped"] = dropped;
  j["frames_recorded"] = static_cast<int>(r.frames.size()) - dropped;
  j["simulated_time_s"] = r.stats.simulated_time_s;
  j["physics_steps"] = r.stats.physics_steps;
  j["wall_time_s"] = r.stats.wall_time_s;
  j["real_time_factor"] = r.stats.simulated_time_s / std::max(1e-9, r.stats.wall_time_s);
  j["max_tracking_error_mm"] = r.stats.max_tracking_error_mm;
  j["max_orientation_error_deg"] = r.stats.max_orientation_error_deg;
  j["mean_contact_force_n"] = r.stats.mean_contact_force_n;
  j["mujoco_warnings"] = r.stats.warnings;
  return j;
}

}  // namespace bifurc
