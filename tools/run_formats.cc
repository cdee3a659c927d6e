#include "tools/run_formats.h"

#include <filesystem>

#include "phantoms/triangle_mesh.h"
#include "pipeline/core/check.h"
#include "pipeline/core/file_io.h"
#include "pipeline/formats/markups.h"
#include "pipeline/formats/plus_sequence.h"
#include "pipeline/formats/slicer_sequence.h"
#include "pipeline/scoring/truth.h"
#include "tools/run_report.h"

namespace bifurc {

namespace fs = std::filesystem;
using formats::MarkupPoint;

SequenceFormats ParseSequenceFormats(const std::vector<std::string>& names, const std::string& option) {
  SequenceFormats f;
  for (const std::string& n : names) {
    if (n == "plus") f.plus = true;
    else if (n == "slicer") f.slicer = true;
    else if (n != "folder") throw InputError(option + " " + n + ": must be a list of folder | plus | slicer");
  }
  return f;
}

namespace {

// The truth's points: carinas, junctions, the insertion ranges' ends, in W (mm).
std::vector<MarkupPoint> TruthPoints(const SweepTruth& t) {
  std::vector<MarkupPoint> pts;
  for (const TrueBifurcation& b : t.bifurcations) {
    pts.push_back({b.name + " carina", "flow-divider apex of the " + b.tree + " tree" +
                                          (b.name == t.target ? " (the target)" : ""), b.carina_W * 1e3});
    pts.push_back({b.name + " junction", "centreline junction of the " + b.tree + " tree", b.junction_W * 1e3});
  }
  for (const auto* range : {&t.insertion, &t.insertion_from_junction}) {
    if (!range->available || range->samples.empty()) continue;
    const RangeSample& near = range->samples.front();
    const RangeSample& far = range->samples.back();
    const std::string what = "insertion range (" + range->vessel + ", from the " + range->reference + ")";
    pts.push_back({"insertion near (" + range->reference + ")",
                   what + ": near end, " + std::to_string(static_cast<int>(std::lround(near.cranial_distance_m * 1e3))) +
                       " mm cranial",
                   near.p_W * 1e3});
    pts.push_back({"insertion far (" + range->reference + ")",
                   what + ": far end, " + std::to_string(static_cast<int>(std::lround(far.cranial_distance_m * 1e3))) +
                       " mm cranial" + (range->clipped ? " (clipped by " + range->clipped_by + ")" : ""),
                   far.p_W * 1e3});
  }
  return pts;
}

}  // namespace

void WriteRunFormats(const std::string& dir, const RunResult& r, const SequenceContent& content,
                     const SequenceFormats& formats) {
  BIFURC_CHECK(r.frames != nullptr && r.poses != nullptr);
  BIFURC_CHECK(!content.segmentation || r.segmentation != nullptr);
  RecordedSweep sweep = r.poses->sweep;
  const fs::path d(dir);
  std::error_code ec;
  struct Sequence {
    const char* name;
    const std::vector<cv::Mat>* images;
    bool label_map;
  };
  std::vector<Sequence> sequences;
  if (content.bmode) sequences.push_back({"bmode", &r.frames->bmode, false});
  if (content.labels) sequences.push_back({"labels", &r.frames->labels, true});
  if (content.segmentation) sequences.push_back({"segmentation", &r.segmentation->output.masks, true});
  if (formats.plus) {
    fs::create_directories(d / "plus", ec);
    if (ec) throw InputError((d / "plus").string() + ": cannot create directory: " + ec.message());
    for (const Sequence& s : sequences) {
      formats::PlusSequence plus = formats::PlusFromSweep(sweep, *s.images);
      plus.compressed = true;  // zlib: label sequences shrink ~100x, B-mode ~2x
      formats::WritePlusSequence((d / "plus" / (std::string(s.name) + ".mha")).string(), plus);
    }
  }
  if (formats.slicer) {
    const fs::path sd = d / "slicer";
    fs::create_directories(sd, ec);
    if (ec) throw InputError(sd.string() + ": cannot create directory: " + ec.message());
    for (const Sequence& s : sequences)
      formats::WriteSlicerSequence((sd / (std::string(s.name) + ".seq.nrrd")).string(), sweep, *s.images, s.label_map);
    const SweepTruth truth = ParseTruth(RunGroundTruthJson(r).dump(), "ground_truth.json");
    formats::WriteMarkups((sd / "ground_truth.mrk.json").string(), "ground_truth", TruthPoints(truth));
    if (r.detection != nullptr) {
      std::vector<MarkupPoint> pts;
      const auto& found = r.pipeline.bifurcations.bifurcations;
      for (size_t i = 0; i < found.size(); ++i) {
        pts.push_back({"detection " + std::to_string(i), "BIFURC bifurcation at t = " + std::to_string(found[i].time_s) + " s",
                       found[i].position_W * 1e3});
        if (found[i].insertion)
          pts.push_back({"insertion point " + std::to_string(i),
                         "insertion point of detection " + std::to_string(i) + ", " +
                             std::to_string(found[i].insertion->distance_to_bifurcation_mm) + " mm cranial",
                         found[i].insertion->point.p_W * 1e3});
      }
      formats::WriteMarkups((sd / "detections.mrk.json").string(), "detections", pts);
    }
    // The vessel meshes in W (the leg pose of the first frame, as ground_truth.json).
    if (r.anatomy != nullptr && r.anatomy->phantom != nullptr) {
      const Phantom& phantom = *r.anatomy->phantom;
      for (int i = 0; i < phantom.num_trees(); ++i) {
        TriangleMesh mesh = phantom.tree_mesh(i);
        for (Eigen::Vector3d& v : mesh.vertices) v = r.poses->X_WL * v;
        const std::string name = r.anatomy->drawn.scene.trees[i].name;
        WriteFileAtomic((sd / (name + ".stl")).string(),
                        BinaryStl(mesh, "SPACE=LPS bifurc " + name + " (mm, frame W)", 1e3));
      }
    }
  }
}

}  // namespace bifurc
