/// @file
/// bifurc.run (docs/python.md): one scenario through the runner (tools/runner/runner.h), and its
/// result with the same documents `bifurc run` writes (tools/report/run_report.h) and the arrays.

#include "pipeline/core/check.h"
#include "tools/python/binding.h"
#include "tools/report/run_report.h"
#include "sim/ultrasound/needle_scene.h"
#include "tools/runner/needle_frames.h"
#include "tools/runner/runner.h"

namespace bifurc::python {

namespace {
// A finished run as Python holds it.
struct PyRunResult {
  std::shared_ptr<const RunResult> r;
  std::string scenario_file;
};

PyRunResult& Self(py::handle self) { return self.cast<PyRunResult&>(); }

const SegmentationStage& SegmentationOf(const PyRunResult& p) {
  BIFURC_CHECK(p.r->segmentation != nullptr);
  return *p.r->segmentation;
}
}  // namespace

py::dict TracksTable(const RecordedSweep& sweep, const PipelineResult& r) {
  std::vector<int> track, source, frame;
  std::vector<double> time_s, x, y, z, depth;
  std::vector<uint8_t> interpolated;
  for (const MergedTrack& m : r.merging.merged)
    for (const TrackPoint& p : m.points) {
      track.push_back(m.id);
      source.push_back(p.source_track);
      frame.push_back(sweep.frames[p.frame_index].frame);
      time_s.push_back(p.time_s);
      x.push_back(p.p_W.x() * 1e3);
      y.push_back(p.p_W.y() * 1e3);
      z.push_back(p.p_W.z() * 1e3);
      depth.push_back(p.depth_mm);
      interpolated.push_back(p.interpolated);
    }
  py::dict t;
  t["track"] = ArrayOf(track);
  t["source_track"] = ArrayOf(source);
  t["frame"] = ArrayOf(frame);
  t["time_s"] = ArrayOf(time_s);
  t["x_mm"] = ArrayOf(x);
  t["y_mm"] = ArrayOf(y);
  t["z_mm"] = ArrayOf(z);
  t["depth_mm"] = ArrayOf(depth);
  t["interpolated"] = BoolArrayOf(interpolated);
  return t;
}

py::dict DetectionsTable(const RecordedSweep& sweep, const PipelineResult& r) {
  std::vector<int> frame, label, iterations;
  std::vector<double> time_s, u, v, radius, x, y, z;
  std::vector<uint8_t> converged;
  for (size_t i = 0; i < r.detections.size(); ++i) {
    const auto& dets = r.detections[i].detections;
    for (size_t k = 0; k < dets.size(); ++k) {
      const Detection& d = dets[k];
      const Eigen::Vector3d p = r.lifted[i][k].p_W * 1e3;
      frame.push_back(sweep.frames[i].frame);
      time_s.push_back(sweep.frames[i].time_s);
      u.push_back(d.u_px);
      v.push_back(d.v_px);
      radius.push_back(d.radius_px);
      label.push_back(d.label);
      iterations.push_back(d.erosion_iterations);
      converged.push_back(d.converged);
      x.push_back(p.x());
      y.push_back(p.y());
      z.push_back(p.z());
    }
  }
  py::dict t;
  t["frame"] = ArrayOf(frame);
  t["time_s"] = ArrayOf(time_s);
  t["u_px"] = ArrayOf(u);
  t["v_px"] = ArrayOf(v);
  t["radius_px"] = ArrayOf(radius);
  t["label"] = ArrayOf(label);
  t["erosion_iterations"] = ArrayOf(iterations);
  t["converged"] = BoolArrayOf(converged);
  t["x_mm"] = ArrayOf(x);
  t["y_mm"] = ArrayOf(y);
  t["z_mm"] = ArrayOf(z);
  return t;
}

py::array ReportedPoses(const RecordedSweep& sweep, py::handle owner) {
  if (sweep.frames.empty()) return PosesView(nullptr, 0, sizeof(SweepFrame), owner);
  return PosesView(&sweep.frames.front().X_WP, sweep.frames.size(), sizeof(SweepFrame), owner);
}

py::array PoseVectorView(const std::vector<Eigen::Isometry3d>& poses, py::handle owner) {
  return PosesView(poses.empty() ? nullptr : poses.data(), poses.size(), sizeof(Eigen::Isometry3d), owner);
}

py::array Matrix4(const Eigen::Isometry3d& X) {
  py::array_t<double> a({4, 4});
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) a.mutable_at(r, c) = X.matrix()(r, c);
  return std::move(a);
}

py::dict SweepArrays(const RecordedSweep& sweep) {
  std::vector<int> frame;
  std::vector<double> time_s;
  for (const SweepFrame& f : sweep.frames) {
    frame.push_back(f.frame);
    time_s.push_back(f.time_s);
  }
  py::dict d;
  d["frame"] = ArrayOf(frame);
  d["time_s"] = ArrayOf(time_s);
  d["pixel_spacing_mm"] = py::make_tuple(sweep.header.pixel_spacing_mm[0], sweep.header.pixel_spacing_mm[1]);
  d["image_size_px"] = py::make_tuple(sweep.header.image_width_px, sweep.header.image_height_px);
  d["image_to_probe"] = Matrix4(sweep.header.X_PI.ToPose());
  d["pose_time_offset_s"] = sweep.header.pose_time_offset_s;
  return d;
}

// The needle frames of a run that kept them (run(..., needle_frames=True); docs/needle.md):
// B-mode and label stacks, the true tip per frame in W and in the image; None without them.
py::object NeedleFrames(const PyRunResult& p, py::handle owner) {
  if (!p.r->needle || p.r->needle->frames_bmode.empty()) return py::none();
  const NeedleStage& n = *p.r->needle;
  const ProbeGeometry g = MakeProbeGeometry(p.r->scenario.probe);
  std::vector<double> advance, tip, px, elevation;
  std::vector<uint8_t> in_plane;
  for (size_t k = 0; k < n.frames_bmode.size(); ++k) {
    const TipInImage t = TipInImageOf(n.frames_tip_W[k], n.X_WI_site_true, g);
    advance.push_back(n.frames_advance_m[k] * 1e3);
    for (int i = 0; i < 3; ++i) tip.push_back(n.frames_tip_W[k][i] * 1e3);
    px.push_back(t.u_px);
    px.push_back(t.v_px);
    elevation.push_back(t.elevation_m * 1e3);
    in_plane.push_back(t.in_plane);
  }
  const py::ssize_t count = static_cast<py::ssize_t>(advance.size());
  py::dict d;
  d["bmode"] = StackFrames(n.frames_bmode, CV_8UC1, 1, owner);
  d["labels"] = StackFrames(n.frames_labels, CV_16UC1, 1, owner);
  d["advance_mm"] = ArrayOf(advance);
  d["tip_W_mm"] = ArrayOf(tip).attr("reshape")(count, 3);
  d["tip_px"] = ArrayOf(px).attr("reshape")(count, 2);
  d["elevation_mm"] = ArrayOf(elevation);
  d["in_plane"] = BoolArrayOf(in_plane);
  d["needle_label"] = kNeedleLabel;
  d["image_pose_W"] = Matrix4(n.X_WI_site_true);
  return std::move(d);
}

void BindRun(py::module_& m) {
  py::class_<PyRunResult>(m, "RunResult", "A finished run (use bifurc.run)")
      .def("result_json", [](const PyRunResult& p) { return JsonToPython(RunResultJson(*p.r, p.scenario_file)); })
      .def("ground_truth", [](const PyRunResult& p) { return JsonToPython(RunGroundTruthJson(*p.r)); })
      .def("summary", [](const PyRunResult& p) { return RunSummary(*p.r, p.scenario_file); })
      .def("scenario_yaml", [](const PyRunResult& p) { return ScenarioToYaml(p.r->scenario); })
      .def("frames", [](py::object self) { return StackFrames(Self(self).r->frames->bmode, CV_8UC1, 1, self); })
      .def("labels", [](py::object self) { return StackFrames(Self(self).r->frames->labels, CV_16UC1, 1, self); })
      .def("segmentation", [](const PyRunResult& p) { return StackFrames(SegmentationOf(p).output.masks, CV_8UC1); })
      .def("envelope", [](py::object self) { return StackFrames(Self(self).r->frames->envelope, CV_32FC1, 1, self); })
      .def("native", [](py::object self) { return StackFrames(Self(self).r->frames->native, CV_8UC1, 1, self); })
      .def("doppler",
           [](py::object self) -> py::object {
             const PyRunResult& p = Self(self);
             if (p.r->frames->doppler.empty()) return py::none();
             return StackFrames(p.r->frames->doppler, CV_32FC1, 1, self);
           })
      .def("needle_frames", [](py::object self) { return NeedleFrames(Self(self), self); })
      .def("iou", [](const PyRunResult& p) { return ArrayOf(SegmentationOf(p).quality.iou); })
      .def("dice", [](const PyRunResult& p) { return ArrayOf(SegmentationOf(p).quality.dice); })
      .def("poses_reported", [](py::object self) { return ReportedPoses(Self(self).r->poses->sweep, self); })
      .def("poses_true", [](py::object self) { return PoseVectorView(Self(self).r->poses->X_WI, self); })
      .def("poses_true_L", [](py::object self) { return PoseVectorView(Self(self).r->poses->X_LI, self); })
      .def("leg_poses",
           [](py::object self) {
             const auto& legs = Self(self).r->poses->leg_rows;
             if (legs.empty()) return PosesView(nullptr, 0, sizeof(SweepFrame), self);
             return PosesView(&legs.front().X_WP, legs.size(), sizeof(SweepFrame), self);
           })
      .def("contact_force_n", [](const PyRunResult& p) { return ArrayOf(p.r->poses->contact_force_n); })
      .def("sweep", [](const PyRunResult& p) { return SweepArrays(p.r->poses->sweep); })
      .def("tracks", [](const PyRunResult& p) { return TracksTable(p.r->poses->sweep, p.r->pipeline); })
      .def("frame_detections",
           [](const PyRunResult& p) { return DetectionsTable(p.r->poses->sweep, p.r->pipeline); })
      .def("labels_info", [](const PyRunResult& p) { return JsonToPython(p.r->frames->label_info); })
      .def("artery_ids", [](const PyRunResult& p) { return p.r->frames->artery_ids; })
      .def("predictions", [](const PyRunResult& p) {
        return JsonToPython(PredictionsJson(RunPredictions(*p.r), &p.r->poses->sweep));
      });

  m.def(
      "run",
      [](const PyScenario& s, StageCache* cache, int jobs, bool envelope, bool native, py::object progress,
         py::object segmenter, py::object method, const std::string& name, bool needle_frames) {
        // The functions of segmenter=fn and method=fn (the backends python), made with the GIL.
        const PyOutside outside = OutsideFunctions(segmenter, method);
        auto r = RunJob(progress, [&](Job& job) {
          RunOptions o;
          o.jobs = jobs;
          o.keep_envelope = envelope;
          o.keep_native = native;
          o.keep_needle_frames = needle_frames;
          o.cache = cache;
          o.cancel = &job.cancel;
          o.name = name;
          outside.ApplyTo(&o);
          const int total = static_cast<int>(StageNamesOf(s.value).size());
          int index = 0;
          o.on_stage = [&](const StageTime& t) {
            job.Post({{"stage", t.stage}, {"seconds", t.seconds}, {"cached", t.cached}, {"index", ++index},
                      {"total", total}});
          };
          return std::make_shared<const RunResult>(RunScenario(s.value, o));
        });
        return PyRunResult{std::move(r), s.name};
      },
      py::arg("scenario"), py::arg("cache") = nullptr, py::arg("jobs") = 0, py::arg("envelope") = false,
      py::arg("native") = false, py::arg("progress") = py::none(), py::arg("segmenter") = py::none(),
      py::arg("method") = py::none(), py::arg("name") = "", py::arg("needle_frames") = false);
}

}  // namespace bifurc::python
