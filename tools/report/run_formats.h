#pragma once
/// @file
/// A run's frames in the field's file formats (docs/file-formats.md), beside its recorded-sweep
/// folder: `bifurc export --format plus,slicer` and `bifurc run --save ...,plus,slicer`.
///
///  - `plus/`: PLUS sequence files `bmode.mha` (8-bit B-mode), `labels.mha` (16-bit exact
///    labels), `segmentation.mha` (the backend's 0/255 masks, when saved), each frame with its
///    Timestamp, ImageToProbe (the sweep's calibration X_PI with the pixel spacing) and
///    ProbeToReference (the reported robot pose).
///  - `slicer/`: the same as 3D Slicer volume sequences (`bmode.seq.nrrd`, `labels.seq.nrrd` as
///    label maps, `segmentation.seq.nrrd`), `ground_truth.mrk.json` (carinas, junctions, the
///    insertion ranges' end points), `detections.mrk.json` (a run's detected bifurcations and
///    insertion points), and the vessel meshes `TREE.stl` in frame W; every file in W's
///    millimetres, declared LPS.

#include <string>
#include <vector>

#include "tools/runner/runner.h"

namespace bifurc {

/// Which formats beside the folder.
struct SequenceFormats {
  bool plus = false;
  bool slicer = false;
  bool any() const { return plus || slicer; }
};

/// Parses `plus`, `slicer` (and `folder`, always written) from a list; `option` names the
/// option in the error ("--format x: must be a list of folder | plus | slicer").
SequenceFormats ParseSequenceFormats(const std::vector<std::string>& names, const std::string& option);

/// Which sequences to write: B-mode, exact labels, the backend's masks.
struct SequenceContent {
  bool bmode = true;
  bool labels = true;
  bool segmentation = false;
};

/// Writes DIR/plus and DIR/slicer as chosen. Needs `r.frames` (and `r.segmentation` for
/// `content.segmentation`). Throws InputError naming a file that cannot be written.
void WriteRunFormats(const std::string& dir, const RunResult& r, const SequenceContent& content,
                     const SequenceFormats& formats);

}  // namespace bifurc
