#pragma once
/// @file
/// What a run's page shows that the run's other files do not hold (docs/outputs.md,
/// `report_data/`): the B-mode frames at viewer size, the outlines of the true lumens and of the
/// segmentation per frame, the image planes' positions, and the true centrelines in W. Written
/// by `bifurc run` (and for every run of a suite or a saved sweep run) from the in-memory
/// result; `bifurc report DIR` reads it back.

#include <filesystem>
#include <string>

#include "tools/runner/runner.h"

namespace bifurc::report {

/// Options of WriteRunViewerData.
struct ViewerDataOptions {
  int max_side_px = 256;  ///< frames larger than this are shrunk by an integer factor to fit
  int jpeg_quality = 80;  ///< of the frame images, in [1, 100]
};

/// Writes DIR/report_data/: frames.json (per frame: frame number, time, true image-plane
/// origin in W, image file, outline paths of each true vessel and of the segmentation, in
/// pixels of the segmentation grid), frames/NNNNN.jpg and, when the run holds its anatomy,
/// centrelines.json (every vessel's centreline and radius in W, mm). Needs `result.frames`
/// and `result.segmentation`.
/// @throws InputError naming the file when one cannot be written.
void WriteRunViewerData(const std::string& dir, const RunResult& result, const ViewerDataOptions& options = {});

/// Writes report_data/needle.json and report_data/needle/*.jpg under `data`: the site image
/// with the true lumens' and the segmentation's outlines, and the needle frames (when kept)
/// with the needle's outline and the true tip (the run page's needle section; implemented with
/// the needle's other files in needle_files.cc). Without a needle stage, removes them.
void WriteNeedleViewerData(const std::filesystem::path& data, const RunResult& result, int jpeg_quality);

/// The SVG path ("M x y L ... Z", one subpath per region, vertices on pixel centres: pixel
/// (u, v) covers [u, u+1] x [v, v+1]) outlining the non-zero pixels of `mask` (CV_8UC1),
/// simplified to within `tolerance_px`.
std::string OutlinePath(const cv::Mat& mask, double tolerance_px = 0.5);

}  // namespace bifurc::report
