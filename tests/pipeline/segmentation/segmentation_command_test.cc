// The command backend (pipeline/segmentation/segmentation_command.h): each layout's files go out
// and come back (a command that copies its input frames as masks gives the frames' non-zero
// pixels), nnU-Net's names, and every way a command's masks can be wrong.
#include "pipeline/segmentation/segmentation_command.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "pipeline/core/check.h"
#include "pipeline/formats/dataset_layouts.h"

namespace bifurc {
namespace {

// Frames with a few dark and bright blocks; zeros where the mask should be empty.
SegmentationInput CommandFrames(int n, int w = 40, int h = 32) {
  SegmentationInput in;
  for (int k = 0; k < n; ++k) {
    cv::Mat f(h, w, CV_8UC1, cv::Scalar(0));
    cv::rectangle(f, cv::Rect(3 + k, 4, 10, 8), cv::Scalar(200), cv::FILLED);
    cv::circle(f, cv::Point(28, 20 - k), 4, cv::Scalar(17 + k), cv::FILLED);
    in.bmode.push_back(f);
    in.frame_numbers.push_back(10 + 3 * k);
  }
  in.name = "default-seed3";
  in.pixel_x_m = 0.15e-3;
  in.pixel_y_m = 0.2e-3;
  return in;
}

std::string SegCommandErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

SegmentationConfig CommandConfig(CommandLayout layout, std::vector<std::string> command) {
  SegmentationConfig c;
  c.backend = SegmentationBackendKind::kCommand;
  c.command_layout = layout;
  c.command = std::move(command);
  c.command_timeout_s = 60;
  return c;
}

// A command that copies every input file to the output name the layout expects.
std::vector<std::string> CopyCommand(CommandLayout layout) {
  switch (layout) {
    case CommandLayout::kPng: return {"/bin/sh", "-c", "cp \"$$0\"/*.png \"$$1\"/", "$IN", "$OUT"};
    case CommandLayout::kNnunet:
      return {"/bin/sh", "-c", "for f in \"$$0\"/*_0000.png; do b=$$(basename \"$$f\" _0000.png); cp \"$$f\" \"$$1/$$b.png\"; done",
              "$IN", "$OUT"};
    case CommandLayout::kPlus: return {"/bin/sh", "-c", "cp \"$$0\"/bmode.mha \"$$1\"/masks.mha", "$IN", "$OUT"};
    case CommandLayout::kSlicer: return {"/bin/sh", "-c", "cp \"$$0\"/bmode.seq.nrrd \"$$1\"/masks.seq.nrrd", "$IN", "$OUT"};
  }
  return {};
}

TEST(SegmentationCommand, EveryLayoutHandsTheFramesOutAndReadsMasksBack) {
  const SegmentationInput in = CommandFrames(4);
  for (CommandLayout layout : {CommandLayout::kPng, CommandLayout::kNnunet, CommandLayout::kPlus, CommandLayout::kSlicer}) {
    SCOPED_TRACE(EnumName(layout));
    const SegmentationOutput out = SegmentWithCommand(CommandConfig(layout, CopyCommand(layout)), in);
    ASSERT_EQ(out.masks.size(), in.bmode.size());
    for (size_t k = 0; k < in.bmode.size(); ++k) {
      cv::Mat expected;
      cv::compare(in.bmode[k], 0, expected, cv::CMP_NE);  // the frame's non-zero pixels, as 255
      ASSERT_EQ(out.masks[k].type(), CV_8UC1);
      EXPECT_EQ(cv::countNonZero(out.masks[k] != expected), 0) << "frame " << k;
    }
  }
}

TEST(SegmentationCommand, TheNnunetNamesAreThoseOfTheDatasetLayout) {
  const LayoutNames n = CommandLayoutNames(CommandLayout::kNnunet, "default-seed3", 12);
  EXPECT_EQ(n.input, "default-seed3_f00012_0000.png");
  EXPECT_EQ(n.output, "default-seed3_f00012.png");
  EXPECT_EQ(n.output, formats::NnUnetCaseId("default-seed3", 12) + ".png");
  const LayoutNames p = CommandLayoutNames(CommandLayout::kPng, "x", 7);
  EXPECT_EQ(p.input, "00007.png");
  EXPECT_EQ(p.output, "00007.png");
}

TEST(SegmentationCommand, ThePlaceholdersGetTheFoldersAndTheSpacing) {
  SegmentationInput in = CommandFrames(2);
  // The command fails on purpose to show what it was given, in its stderr.
  const std::string e = SegCommandErrorOf([&] {
    SegmentWithCommand(CommandConfig(CommandLayout::kPng, {"/bin/sh", "-c", "echo \"$$2 $$3 $$(ls $$0)\" >&2; exit 1", "$IN",
                                                    "$OUT", "$SPACING_X_MM", "$SPACING_Y_MM"}),
                       in);
  });
  EXPECT_NE(e.find("(stderr ends: 0.15 0.2 00010.png | 00013.png)"), std::string::npos) << e;
}

TEST(SegmentationCommand, MasksOfTheWrongCountSizeOrTypeAreOneLineEach) {
  const SegmentationInput in = CommandFrames(3);
  const std::string key = "segmentation.command: ";
  // Nothing written.
  EXPECT_EQ(SegCommandErrorOf([&] { SegmentWithCommand(CommandConfig(CommandLayout::kPng, {"/bin/sh", "-c", "true", "$IN", "$OUT"}), in); }),
            key + "$OUT/00010.png: file missing (the command wrote 0 of the 3 masks of the png layout)");
  // One frame's mask missing.
  EXPECT_EQ(SegCommandErrorOf([&] {
              SegmentWithCommand(CommandConfig(CommandLayout::kPng, {"/bin/sh", "-c", "cp \"$$0\"/*.png \"$$1\"/; rm \"$$1\"/00013.png",
                                                              "$IN", "$OUT"}),
                                 in);
            }),
            key + "$OUT/00013.png: file missing (the command wrote 2 of the 3 masks of the png layout)");
  // A sequence of fewer masks than frames.
  SegmentationInput two = CommandFrames(2);
  const std::vector<std::string> copy_two = {"/bin/sh", "-c", "cp \"$$0\"/bmode.mha \"$$1\"/m.mha", "$IN", "$OUT"};
  EXPECT_EQ(SegCommandErrorOf([&] {
              // The masks of a two-frame sweep handed back for three frames.
              SegmentationOutput o = SegmentWithCommand(CommandConfig(CommandLayout::kPlus, copy_two), two);
              BinaryMasksFromOutside(o.masks, 3, two.bmode[0].size(), [](size_t k) { return std::to_string(k); }, "cmd");
            }),
            "cmd returned 2 masks for 3 frames (one mask per frame, in frame order)");
  // Two sequence files: which one?
  EXPECT_EQ(SegCommandErrorOf([&] {
              SegmentWithCommand(CommandConfig(CommandLayout::kPlus, {"/bin/sh", "-c",
                                                               "cp \"$$0\"/bmode.mha \"$$1\"/a.mha; cp \"$$0\"/bmode.mha \"$$1\"/b.mha",
                                                               "$IN", "$OUT"}),
                                 in);
            }),
            key + "$OUT: the command wrote 2 .mha or .mhd files; the plus layout reads exactly one, its masks");
  // Wrong size and type, through the check every mask from outside passes.
  const auto name = [](size_t k) { return "mask " + std::to_string(k); };
  EXPECT_EQ(SegCommandErrorOf([&] { BinaryMasksFromOutside({cv::Mat(10, 12, CV_8UC1, cv::Scalar(0))}, 1, {40, 32}, name, "f"); }),
            "mask 0: must be 40x32 like its frame (got 12x10)");
  EXPECT_EQ(SegCommandErrorOf([&] { BinaryMasksFromOutside({cv::Mat(32, 40, CV_8UC3, cv::Scalar(0))}, 1, {40, 32}, name, "f"); }),
            "mask 0: must be a single-channel 8- or 16-bit image, non-zero = vessel (got 3 channels of 8-bit)");
  EXPECT_EQ(SegCommandErrorOf([&] { BinaryMasksFromOutside({cv::Mat(32, 40, CV_32FC1, cv::Scalar(0))}, 1, {40, 32}, name, "f"); }),
            "mask 0: must be a single-channel 8- or 16-bit image, non-zero = vessel (got 1 channel of 32-bit float)");
  // Labels and 0/1 masks are vessel where non-zero.
  cv::Mat labels(32, 40, CV_16UC1, cv::Scalar(0));
  labels.at<uint16_t>(3, 4) = 7;
  labels.at<uint16_t>(5, 6) = 1;
  const std::vector<cv::Mat> b = BinaryMasksFromOutside({labels}, 1, {40, 32}, name, "f");
  EXPECT_EQ(cv::countNonZero(b[0]), 2);
  EXPECT_EQ(b[0].at<uint8_t>(3, 4), 255);
}

TEST(SegmentationCommand, ThePythonBackendWithoutAFunctionSaysWhereItComesFrom) {
  SegmentationConfig c;
  c.backend = SegmentationBackendKind::kPython;
  EXPECT_EQ(SegCommandErrorOf([&] { SegmentWithExternal(c, CommandFrames(1)); }),
            "segmentation.backend: python segments with a Python function: bifurc.run(..., segmenter=fn), "
            "bifurc.suite(..., segmenter=fn) or bifurc.detect_arrays(..., segmenter=fn); on the command line use "
            "segmentation.backend: command");
  ExternalSegmenter fn;
  fn.name = "mine";
  fn.segment = [](const SegmentationInput& in) { return std::vector<cv::Mat>(in.bmode.size(), cv::Mat(32, 40, CV_8UC1, cv::Scalar(1))); };
  SegmentationInput in = CommandFrames(2);
  in.external = &fn;
  const SegmentationOutput out = SegmentWithExternal(c, in);
  EXPECT_EQ(out.external_name, "mine");
  EXPECT_EQ(cv::countNonZero(out.masks[1]), 32 * 40);
}

}  // namespace
}  // namespace bifurc
