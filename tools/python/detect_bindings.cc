/// @file
/// bifurc.detect and bifurc.read_sweep (docs/python.md): BIFURC on a recorded sweep, from a
/// folder or sequence file as `bifurc detect` reads it, or from arrays in memory; both go through
/// the same calls (tools/runner/recorded_detect.h) after the frames are in memory.

#include <chrono>
#include <cmath>
#include <limits>

#include "pipeline/core/check.h"
#include "pipeline/formats/sequence_input.h"
#include "pipeline/method/result_io.h"
#include "tools/runner/recorded_detect.h"
#include "tools/python/binding.h"

namespace bifurc::python {

namespace {

// A finished detection as Python holds it.
struct PyDetectResult {
  RecordedSweep sweep;
  PipelineConfig config;
  PipelineResult result;
  RunInfo info;
  std::string warning;  ///< what reading the input warned about (empty: nothing)
};

// What detect takes besides the sweep (the options of `bifurc detect`).
struct DetectRequest {
  std::string preset = "pigs";
  std::string config_file;
  std::vector<std::string> sets;
  std::string truth_file;  ///< a ground_truth.json, or
  std::string truth_text;  ///< its text (a dict from Python); both empty: no score
  double match_mm = 20;
  std::string matching = "hungarian";
};

void CheckRequest(const DetectRequest& q) {
  if (q.preset != "pigs" && q.preset != "phantom" && q.preset != "pig4")
    throw InputError("preset " + q.preset + ": must be one of pigs | phantom | pig4");
  if (!(q.match_mm > 0) || !std::isfinite(q.match_mm))
    throw InputError("match_mm: must be a positive number of millimetres (got " + ValidationError::ToText(q.match_mm) + ")");
  if (q.matching != "hungarian" && q.matching != "nearest_first")
    throw InputError("matching " + q.matching + ": must be one of hungarian | nearest_first");
}

// The frames loaded (masks, or B-mode when the request segments): the pipeline and the score,
// as RunDetect (tools/cli/cmd_detect.cc) does.
void DetectInMemory(const DetectRequest& q, std::vector<cv::Mat> frames, const std::string& source,
                    std::chrono::steady_clock::time_point t0, PyDetectResult* out) {
  const std::optional<SegmentationConfig> segmentation = DetectSegmentationOf(q.sets);
  std::vector<cv::Mat> masks =
      segmentation ? SegmentSweepImages(out->sweep, std::move(frames), *segmentation, source) : std::move(frames);
  SweepTruth truth;
  const bool scored = !q.truth_file.empty() || !q.truth_text.empty();
  if (!q.truth_file.empty()) truth = ReadTruth(q.truth_file);
  else if (!q.truth_text.empty()) truth = ParseTruth(q.truth_text, "truth");
  out->info.sweep_dir = source;
  out->info.load_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  out->result = DetectRecordedSweep(out->sweep, masks, out->config, source);
  if (scored)
    out->info.score_json =
        ScoreRecordedSweep(out->sweep, out->result.bifurcations.bifurcations, truth, q.match_mm, q.matching).dump();
}

DetectRequest RequestOf(const std::string& preset, const std::string& config_file, const std::vector<std::string>& sets,
                        const std::string& truth_file, const std::string& truth_text, double match_mm,
                        const std::string& matching) {
  DetectRequest q{preset, config_file, sets, truth_file, truth_text, match_mm, matching};
  CheckRequest(q);
  return q;
}

// The recorded sweep of arrays: the checks ParseFramesCsv makes of frames.csv rows.
RecordedSweep SweepOfArrays(int width, int height, size_t n, const std::vector<Eigen::Isometry3d>& X_WP,
                            const std::vector<double>& times_s, const std::vector<int>& frame_numbers,
                            const std::array<double, 2>& spacing_mm, const Eigen::Isometry3d& X_PI,
                            double pose_time_offset_s) {
  if (X_WP.size() != n)
    throw InputError("poses: must hold one pose per frame (got " + std::to_string(X_WP.size()) + " for " +
                     std::to_string(n) + " frames)");
  if (times_s.size() != n)
    throw InputError("times_s: must hold one time per frame (got " + std::to_string(times_s.size()) + " for " +
                     std::to_string(n) + " frames)");
  if (!frame_numbers.empty() && frame_numbers.size() != n)
    throw InputError("frame_numbers: must hold one number per frame (got " + std::to_string(frame_numbers.size()) +
                     " for " + std::to_string(n) + " frames)");
  for (int i = 0; i < 2; ++i)
    if (!(spacing_mm[i] > 0) || !std::isfinite(spacing_mm[i]))
      throw InputError("pixel_spacing_mm: must be two positive numbers, lateral and axial (got " +
                       ValidationError::ToText(spacing_mm[i]) + ")");
  if (!std::isfinite(pose_time_offset_s))
    throw InputError("pose_time_offset_s: must be finite (got " + ValidationError::ToText(pose_time_offset_s) + ")");
  RecordedSweep sweep;
  sweep.dir = "(arrays)";
  sweep.header.image_width_px = width;
  sweep.header.image_height_px = height;
  sweep.header.pixel_spacing_mm = spacing_mm;
  sweep.header.X_PI = CalibrationConfig::FromPose(X_PI);
  sweep.header.pose_time_offset_s = pose_time_offset_s;
  for (size_t i = 0; i < n; ++i) {
    SweepFrame f;
    f.frame = frame_numbers.empty() ? static_cast<int>(i) : frame_numbers[i];
    f.time_s = times_s[i];
    f.X_WP = X_WP[i];
    const std::string where = "frame " + std::to_string(i);
    if (f.frame < 0) throw InputError("frame_numbers[" + std::to_string(i) + "]: must be >= 0 (got " + std::to_string(f.frame) + ")");
    if (!std::isfinite(f.time_s))
      throw InputError("times_s[" + std::to_string(i) + "]: must be finite (got " + ValidationError::ToText(f.time_s) + ")");
    if (!sweep.frames.empty()) {
      const SweepFrame& prev = sweep.frames.back();
      if (!(f.time_s > prev.time_s))
        throw InputError("times_s[" + std::to_string(i) + "]: must increase (got " + ValidationError::ToText(f.time_s) +
                         " after " + ValidationError::ToText(prev.time_s) + ")");
      if (f.frame <= prev.frame)
        throw InputError("frame_numbers[" + std::to_string(i) + "]: must increase (got " + std::to_string(f.frame) +
                         " after " + std::to_string(prev.frame) + ")");
    }
    sweep.frames.push_back(f);
  }
  return sweep;
}

py::object PipelineJson(const PyDetectResult& d) {
  return JsonToPython(PipelineResultJsonObject(d.sweep, d.config, d.result, d.info));
}

// A PLUS or Slicer sequence file as a sweep, with the pose and calibration options of `detect`
// (an empty string keeps the reader's default).
formats::ImportedSweep ReadSequence(const std::string& path, const std::string& probe_to_world,
                                    const std::string& image_to_probe, const std::string& calibration) {
  formats::SequenceInputOptions so;
  if (!probe_to_world.empty()) so.probe_to_world = probe_to_world;
  if (!image_to_probe.empty()) so.image_to_probe = image_to_probe;
  so.calibration_file = calibration;
  return formats::ReadSequenceSweep(path, so);
}

}  // namespace

void BindDetect(py::module_& m) {
  py::class_<PyDetectResult>(m, "DetectResult", "BIFURC on one sweep (use bifurc.detect)")
      .def("result_json", &PipelineJson)
      .def("tracks", [](const PyDetectResult& d) { return TracksTable(d.sweep, d.result); })
      .def("frame_detections", [](const PyDetectResult& d) { return DetectionsTable(d.sweep, d.result); })
      .def("poses", [](py::object self) { return ReportedPoses(self.cast<PyDetectResult&>().sweep, self); })
      .def("sweep", [](const PyDetectResult& d) { return SweepArrays(d.sweep); })
      .def("config", [](const PyDetectResult& d) { return PyWriter::Write(d.config); })
      .def("config_yaml",
           [](const PyDetectResult& d) {
             YAML::Node resolved;
             resolved["pipeline"] = YamlWriter::Write(d.config);
             return EmitYaml(resolved) + "\n";
           })
      .def_property_readonly("warning", [](const PyDetectResult& d) { return d.warning; });

  m.def(
      "detect_file",
      [](const std::string& path, const std::string& preset, const std::string& config_file,
         const std::vector<std::string>& sets, const std::string& truth_file, const std::string& truth_text,
         double match_mm, const std::string& matching, const std::string& probe_to_world,
         const std::string& image_to_probe, const std::string& calibration, py::object progress) {
        const DetectRequest q = RequestOf(preset, config_file, sets, truth_file, truth_text, match_mm, matching);
        return RunJob(progress, [&](Job&) {
          const auto t0 = std::chrono::steady_clock::now();
          PyDetectResult d;
          d.config = ResolveDetectConfig(q.preset, q.config_file, q.sets);
          const bool segmenting = DetectSegmentationOf(q.sets).has_value();
          std::vector<cv::Mat> frames;
          if (formats::IsSequenceFile(path)) {
            formats::ImportedSweep imported = ReadSequence(path, probe_to_world, image_to_probe, calibration);
            d.sweep = imported.sweep;
            d.warning = imported.warning;
            frames = std::move(imported.images);
          } else {
            d.sweep = ReadSweep(path);
            frames = segmenting ? LoadSweepImages(d.sweep) : LoadSweepMasks(d.sweep);
          }
          DetectInMemory(q, std::move(frames), path, t0, &d);
          return d;
        });
      },
      py::arg("path"), py::arg("preset"), py::arg("config_file"), py::arg("sets"), py::arg("truth_file"),
      py::arg("truth_text"), py::arg("match_mm"), py::arg("matching"), py::arg("probe_to_world"),
      py::arg("image_to_probe"), py::arg("calibration"), py::arg("progress"));

  m.def(
      "detect_arrays",
      [](py::array frames, py::handle poses, std::vector<double> times_s, std::array<double, 2> pixel_spacing_mm,
         py::handle image_to_probe, double pose_time_offset_s, std::vector<int> frame_numbers,
         const std::string& preset, const std::string& config_file, const std::vector<std::string>& sets,
         const std::string& truth_file, const std::string& truth_text, double match_mm, const std::string& matching,
         py::object progress) {
        const auto t0 = std::chrono::steady_clock::now();
        const DetectRequest q = RequestOf(preset, config_file, sets, truth_file, truth_text, match_mm, matching);
        // With the GIL: the arrays' memory as frames (no copy), the poses and the sweep.
        std::vector<cv::Mat> mats = FramesFromArray(frames, "frames");
        const std::vector<Eigen::Isometry3d> X_WP = PosesFromPython(poses, "poses");
        Eigen::Isometry3d X_PI = Eigen::Isometry3d::Identity();
        if (!image_to_probe.is_none()) {
          py::array_t<double, py::array::c_style | py::array::forcecast> a =
              py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(image_to_probe);
          if (!a || a.ndim() != 2 || a.shape(0) != 4 || a.shape(1) != 4)
            throw InputError("image_to_probe: must be a 4 x 4 pose X_PI (metres)");
          X_PI = PosesFromPython(a.reshape({1, 4, 4}), "image_to_probe").front();
        }
        PyDetectResult d;
        d.sweep = SweepOfArrays(static_cast<int>(frames.shape(2)), static_cast<int>(frames.shape(1)), mats.size(), X_WP,
                                times_s, frame_numbers, pixel_spacing_mm, X_PI, pose_time_offset_s);
        return RunJob(progress, [&](Job&) {
          d.config = ResolveDetectConfig(q.preset, q.config_file, q.sets);
          DetectInMemory(q, std::move(mats), "(arrays)", t0, &d);
          return std::move(d);
        });
      },
      py::arg("frames"), py::arg("poses"), py::arg("times_s"), py::arg("pixel_spacing_mm"),
      py::arg("image_to_probe"), py::arg("pose_time_offset_s"), py::arg("frame_numbers"), py::arg("preset"),
      py::arg("config_file"), py::arg("sets"), py::arg("truth_file"), py::arg("truth_text"), py::arg("match_mm"),
      py::arg("matching"), py::arg("progress"));

  // A recorded sweep (folder or sequence file) as arrays: what detect_arrays takes.
  m.def(
      "read_sweep",
      [](const std::string& path, bool images, const std::string& probe_to_world, const std::string& image_to_probe,
         const std::string& calibration) {
        RecordedSweep sweep;
        std::vector<cv::Mat> masks, bmode;
        std::string warning;
        {
          py::gil_scoped_release release;
          if (formats::IsSequenceFile(path)) {
            formats::ImportedSweep imported = ReadSequence(path, probe_to_world, image_to_probe, calibration);
            sweep = imported.sweep;
            warning = imported.warning;
            (imported.images.empty() || imported.images.front().type() == CV_8UC1 ? bmode : masks) =
                std::move(imported.images);
          } else {
            sweep = ReadSweep(path);
            masks = LoadSweepMasks(sweep);
            if (images && !sweep.frames.empty() && !sweep.frames.front().image.empty()) bmode = LoadSweepImages(sweep);
          }
        }
        py::dict d = SweepArrays(sweep);
        py::array_t<double> poses({static_cast<py::ssize_t>(sweep.frames.size()), py::ssize_t(4), py::ssize_t(4)});
        for (size_t i = 0; i < sweep.frames.size(); ++i)
          for (int r = 0; r < 4; ++r)
            for (int c = 0; c < 4; ++c) poses.mutable_at(i, r, c) = sweep.frames[i].X_WP.matrix()(r, c);
        d["poses"] = poses;
        d["masks"] = masks.empty() ? py::object(py::none()) : py::object(StackFrames(masks, CV_16UC1));
        d["images"] = bmode.empty() ? py::object(py::none()) : py::object(StackFrames(bmode, CV_8UC1));
        d["warning"] = warning;
        return d;
      },
      py::arg("path"), py::arg("images") = true, py::arg("probe_to_world") = "", py::arg("image_to_probe") = "",
      py::arg("calibration") = "");
}

}  // namespace bifurc::python
