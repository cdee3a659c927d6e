#include "tools/runner/scan_file.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "pipeline/core/check.h"
#include "pipeline/core/hash.h"
#include "pipeline/core/image_io.h"

namespace bifurc {

namespace {
using json = nlohmann::json;

constexpr char kMagic[] = "BIFURC-SCAN v1\n";

json Pose(const Eigen::Isometry3d& X) {
  json a = json::array();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) a.push_back(X.matrix()(r, c));
  return a;
}
Eigen::Isometry3d PoseFrom(const json& a) {
  if (!a.is_array() || a.size() != 12) throw std::runtime_error("pose");
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) X.matrix()(r, c) = a.at(r * 4 + c).get<double>();
  return X;
}
json Vec(const Eigen::Vector3d& p) { return {p.x(), p.y(), p.z()}; }
Eigen::Vector3d VecFrom(const json& a) { return {a.at(0).get<double>(), a.at(1).get<double>(), a.at(2).get<double>()}; }

json Rows(const std::vector<SweepFrame>& rows) {
  json a = json::array();
  for (const SweepFrame& f : rows) a.push_back({f.frame, f.time_s, Pose(f.X_WP)});
  return a;
}
std::vector<SweepFrame> RowsFrom(const json& a) {
  std::vector<SweepFrame> rows;
  for (const json& r : a) rows.push_back({r.at(0).get<int>(), r.at(1).get<double>(), PoseFrom(r.at(2)), "", "", ""});
  return rows;
}

json RangeJson(const InsertionRangeTruth& r) {
  json s = json::array();
  for (const InsertionSample& x : r.samples)
    s.push_back({x.cranial_distance_m, Vec(x.p_L), x.semi_width_m, x.semi_height_m, x.radius_m});
  return {{"reference", r.reference}, {"requested", {r.requested_m[0], r.requested_m[1]}}, {"far", r.far_m},
          {"clipped", r.clipped}, {"available", r.available}, {"samples", s}};
}
InsertionRangeTruth RangeFrom(const json& j) {
  InsertionRangeTruth r;
  r.reference = j.at("reference").get<std::string>();
  r.requested_m = {j.at("requested").at(0).get<double>(), j.at("requested").at(1).get<double>()};
  r.far_m = j.at("far").get<double>();
  r.clipped = j.at("clipped").get<bool>();
  r.available = j.at("available").get<bool>();
  for (const json& x : j.at("samples"))
    r.samples.push_back({x.at(0).get<double>(), VecFrom(x.at(1)), x.at(2).get<double>(), x.at(3).get<double>(),
                         x.at(4).get<double>()});
  return r;
}
}  // namespace

json TruthToJson(const GroundTruth& truth_L) {
  json bif = json::array();
  for (const BifurcationTruth& b : truth_L.bifurcations)
    bif.push_back({{"name", b.name}, {"tree", b.tree}, {"parent", b.parent}, {"branches", b.branches},
                   {"junction", Vec(b.junction_L)}, {"carina", Vec(b.carina_L)}, {"offset", b.carina_offset_m}});
  return {{"bifurcations", bif}, {"vessel", truth_L.insertion_vessel}, {"insertion", RangeJson(truth_L.insertion)},
          {"insertion_from_junction", RangeJson(truth_L.insertion_from_junction)}};
}

GroundTruth TruthFromJson(const json& t) {
  GroundTruth truth;
  for (const json& b : t.at("bifurcations"))
    truth.bifurcations.push_back({b.at("name").get<std::string>(), b.at("tree").get<std::string>(),
                                  b.at("parent").get<std::string>(), b.at("branches").get<std::array<std::string, 2>>(),
                                  VecFrom(b.at("junction")), VecFrom(b.at("carina")), b.at("offset").get<double>()});
  truth.insertion_vessel = t.at("vessel").get<std::string>();
  truth.insertion = RangeFrom(t.at("insertion"));
  truth.insertion_from_junction = RangeFrom(t.at("insertion_from_junction"));
  return truth;
}

void SaveScanFile(const std::string& path, const PoseStage& poses, const FrameStage& frames) {
  if (!frames.envelope.empty() || !frames.native.empty() || frames.bmode.empty()) return;
  json h;
  h["poses_key"] = poses.key;
  h["frames_key"] = frames.key;
  const SweepHeader& sh = poses.sweep.header;
  h["header"] = {{"w", sh.image_width_px}, {"h", sh.image_height_px},
                 {"spacing", {sh.pixel_spacing_mm[0], sh.pixel_spacing_mm[1]}},
                 {"X_PI_t", sh.X_PI.translation_mm}, {"X_PI_q", sh.X_PI.rotation_wxyz},
                 {"offset", sh.pose_time_offset_s}};
  h["frames"] = Rows(poses.sweep.frames);
  json xli = json::array(), xwi = json::array();
  for (const auto& X : poses.X_LI) xli.push_back(Pose(X));
  for (const auto& X : poses.X_WI) xwi.push_back(Pose(X));
  h["X_LI"] = xli;
  h["X_WI"] = xwi;
  h["leg_rows"] = Rows(poses.leg_rows);
  h["X_WL"] = Pose(poses.X_WL);
  h["scan_stats"] = poses.scan_stats;
  h["truth"] = TruthToJson(frames.truth_L);
  h["artery_ids"] = frames.artery_ids;
  h["label_info"] = frames.label_info;
  json lookalikes = json::array();
  for (const LookalikeEllipsoid& e : frames.lookalikes)
    lookalikes.push_back({Vec(e.centre_L), Vec(e.semi_axes_m), static_cast<int>(e.tissue)});
  h["lookalikes"] = lookalikes;
  h["timings"] = {{"seconds", frames.timings.seconds}, {"frames", frames.timings.frames}};
  h["seconds"] = frames.seconds;
  h["rows"] = frames.bmode[0].rows;
  h["cols"] = frames.bmode[0].cols;
  h["n"] = frames.bmode.size();
  std::string body = h.dump();
  const uint64_t len = body.size();
  std::string blob(kMagic);
  blob.append(reinterpret_cast<const char*>(&len), sizeof(len));
  blob += body;
  for (size_t k = 0; k < frames.bmode.size(); ++k) {
    BIFURC_CHECK(frames.bmode[k].isContinuous() && frames.labels[k].isContinuous());
    blob.append(reinterpret_cast<const char*>(frames.bmode[k].data), frames.bmode[k].total());
    blob.append(reinterpret_cast<const char*>(frames.labels[k].data), frames.labels[k].total() * 2);
  }
  const uint64_t sum = HashText(blob);
  blob.append(reinterpret_cast<const char*>(&sum), sizeof(sum));
  std::error_code ec;
  std::filesystem::create_directories(std::filesystem::path(path).parent_path(), ec);
  // Unique temporary name: several processes (shards) may cache the same scan at once.
  const std::string tmp = path + ".tmp" + std::to_string(reinterpret_cast<uintptr_t>(&blob)) + "." +
                          std::to_string(static_cast<unsigned long>(::getpid()));
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(path + ": cannot write the scan cache file: " + std::strerror(errno));
    out.write(blob.data(), static_cast<std::streamsize>(blob.size()));
    out.flush();
    out.close();
    // A full disk shows at the write, the flush or the close: no partial file is left.
    if (!out) {
      const std::string reason = std::strerror(errno);
      std::filesystem::remove(tmp, ec);
      throw InputError(path + ": cannot write the scan cache file: " + reason);
    }
  }
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    throw InputError(path + ": cannot rename the scan cache file into place: " + ec.message());
  }
}

bool LoadScanFile(const std::string& path, uint64_t poses_key, uint64_t frames_key, PoseStage* poses,
                  FrameStage* frames) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::string blob((std::istreambuf_iterator<char>(in)), {});
  const size_t magic = std::strlen(kMagic);
  if (blob.size() < magic + 16 || blob.compare(0, magic, kMagic) != 0) return false;
  uint64_t sum = 0;
  std::memcpy(&sum, blob.data() + blob.size() - 8, 8);
  if (HashText(std::string_view(blob.data(), blob.size() - 8)) != sum) return false;
  uint64_t len = 0;
  std::memcpy(&len, blob.data() + magic, 8);
  if (magic + 8 + len > blob.size() - 8) return false;
  try {
    const json h = json::parse(blob.substr(magic + 8, len));
    if (h.at("poses_key").get<uint64_t>() != poses_key || h.at("frames_key").get<uint64_t>() != frames_key)
      return false;
    const int rows = h.at("rows").get<int>(), cols = h.at("cols").get<int>();
    const size_t n = h.at("n").get<size_t>();
    const size_t per = static_cast<size_t>(rows) * cols * 3;
    if (magic + 8 + len + n * per + 8 != blob.size()) return false;
    PoseStage p;
    p.key = poses_key;
    const json& hd = h.at("header");
    p.sweep.header.image_width_px = hd.at("w").get<int>();
    p.sweep.header.image_height_px = hd.at("h").get<int>();
    p.sweep.header.pixel_spacing_mm = {hd.at("spacing").at(0).get<double>(), hd.at("spacing").at(1).get<double>()};
    p.sweep.header.X_PI.translation_mm = hd.at("X_PI_t").get<std::array<double, 3>>();
    p.sweep.header.X_PI.rotation_wxyz = hd.at("X_PI_q").get<std::array<double, 4>>();
    p.sweep.header.pose_time_offset_s = hd.at("offset").get<double>();
    p.sweep.frames = RowsFrom(h.at("frames"));
    for (const json& x : h.at("X_LI")) p.X_LI.push_back(PoseFrom(x));
    for (const json& x : h.at("X_WI")) p.X_WI.push_back(PoseFrom(x));
    p.leg_rows = RowsFrom(h.at("leg_rows"));
    p.X_WL = PoseFrom(h.at("X_WL"));
    p.scan_stats = h.at("scan_stats");
    if (p.X_LI.size() != n || p.X_WI.size() != n || p.sweep.frames.size() != n) return false;
    FrameStage f;
    f.key = frames_key;
    f.truth_L = TruthFromJson(h.at("truth"));
    f.artery_ids = h.at("artery_ids").get<std::vector<int>>();
    f.label_info = h.at("label_info");
    // Files written before the look-alikes were kept have none (the diagnosis then names no
    // look-alike).
    if (h.contains("lookalikes"))
      for (const json& e : h.at("lookalikes")) {
        const int tissue = e.at(2).get<int>();
        if (tissue < 0 || tissue >= kNumTissues) return false;
        f.lookalikes.push_back({VecFrom(e.at(0)), VecFrom(e.at(1)), static_cast<Tissue>(tissue)});
      }
    f.timings.seconds = h.at("timings").at("seconds").get<std::array<double, BModeTimings::kNumStages>>();
    f.timings.frames = h.at("timings").at("frames").get<int>();
    f.seconds = h.at("seconds").get<double>();
    const char* data = blob.data() + magic + 8 + len;
    f.bmode = ImageSlab(n, rows, cols, CV_8UC1);
    f.labels = ImageSlab(n, rows, cols, CV_16UC1);
    for (size_t k = 0; k < n; ++k) {
      std::memcpy(f.bmode[k].data, data, static_cast<size_t>(rows) * cols);
      data += static_cast<size_t>(rows) * cols;
      std::memcpy(f.labels[k].data, data, static_cast<size_t>(rows) * cols * 2);
      data += static_cast<size_t>(rows) * cols * 2;
    }
    *poses = std::move(p);
    *frames = std::move(f);
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace bifurc
