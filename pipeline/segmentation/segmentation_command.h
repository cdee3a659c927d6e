#pragma once
/// @file
/// Segmentations from outside (docs/your-method.md): the `command` backend runs a program once
/// per sweep on the sweep's B-mode frames written in one of four layouts
/// (segmentation.command_layout) and reads its masks back; the `python` backend calls a function
/// the Python module was given. Both outputs are checked the same way (BinaryMasksFromOutside):
/// one mask per frame, of the frame's size, a single-channel 8- or 16-bit image whose non-zero
/// pixels are vessel (binary 0/1 or 0/255 masks, or label images).
///
/// Layouts (the folders are fresh per sweep; $IN and $OUT in the command name them):
///  - png:    $IN/NNNNN.png (8-bit B-mode, NNNNN the frame number) -> $OUT/NNNNN.png;
///  - nnunet: $IN/CASE_0000.png -> $OUT/CASE.png, CASE = NAME_fNNNNN as `bifurc dataset --layout
///            nnunet` names a frame (NnUnetCaseId), so that `nnUNetv2_predict -i $IN -o $OUT ...`
///            runs unchanged; files nnU-Net adds to $OUT (plans.json, ...) are ignored;
///  - plus:   $IN/bmode.mha, a PLUS sequence file with the frames' poses and times -> the one
///            .mha/.mhd file in $OUT, a sequence of as many masks;
///  - slicer: $IN/bmode.seq.nrrd, a 3D Slicer volume sequence -> the one .nrrd file in $OUT.
/// The folders are removed after a sweep that went well and kept after one that did not (the
/// message names the file that was wrong).

#include <functional>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "pipeline/segmentation/segmentation.h"

namespace bifurc {

/// The placeholders of segmentation.command: $IN, $OUT, $SPACING_X_MM, $SPACING_Y_MM (the grid's
/// lateral and axial pixel spacing, mm).
const std::vector<std::string>& SegmentationCommandPlaceholders();

/// The command backend's check before anything is simulated: the template (CheckCommandTemplate:
/// not empty, known placeholders, $IN and $OUT named, the program found). Throws InputError
/// naming segmentation.command.
void CheckSegmentationCommand(const SegmentationConfig& config);

/// What the segmentation stage's key reads of the command besides its keys: CommandInputsText
/// (the bytes of the files the command names).
std::string SegmentationCommandInputs(const SegmentationConfig& config);

/// Runs the command on `input.bmode` (CV_8UC1 per frame) and returns its masks as 0/255. Throws
/// InputError naming segmentation.command or the mask file that is wrong (missing, of another
/// size, type or count), CommandCancelled when input.cancel was set.
SegmentationOutput SegmentWithCommand(const SegmentationConfig& config, const SegmentationInput& input);

/// Backend python: input.external's masks (an InputError when there is no function: the
/// backend is the Python module's).
SegmentationOutput SegmentWithExternal(const SegmentationConfig& config, const SegmentationInput& input);

/// Masks from outside as the pipeline takes them: exactly `frames` of them, each `size`, a
/// single-channel 8- or 16-bit image; returned as CV_8UC1 0/255 (non-zero: vessel). `name_of(k)`
/// names mask k in messages (a file, "mask 3 of the function's"). Throws InputError
/// "NAME: must be 256x256 like its frame (got 128x128)", "... a single-channel 8- or 16-bit
/// image (got 3 channels of 8 bits)", "WHO returned 10 masks for 12 frames".
std::vector<cv::Mat> BinaryMasksFromOutside(const std::vector<cv::Mat>& masks, size_t frames, cv::Size size,
                                            const std::function<std::string(size_t)>& name_of, const std::string& who);

/// The file names the layouts give frame `frame_number` of a sweep named `name`: the input
/// image and the mask expected back (png and nnunet; the sequence layouts have one file each).
struct LayoutNames {
  std::string input, output;
};
LayoutNames CommandLayoutNames(CommandLayout layout, const std::string& name, int frame_number);

}  // namespace bifurc
