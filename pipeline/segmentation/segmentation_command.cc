#include "pipeline/segmentation/segmentation_command.h"

#include <charconv>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <sstream>

#include "pipeline/core/check.h"
#include "pipeline/core/command.h"
#include "pipeline/core/file_io.h"
#include "pipeline/core/image_io.h"
#include "pipeline/formats/containers.h"
#include "pipeline/formats/dataset_layouts.h"
#include "pipeline/formats/plus_sequence.h"
#include "pipeline/formats/slicer_sequence.h"

namespace bifurc {

namespace {

namespace fs = std::filesystem;

constexpr const char* kKey = "segmentation.command";

// The shortest text that reads back as v (0.15, not 0.14999999999999999).
std::string Number(double v) {
  char buf[64];
  const std::to_chars_result r = std::to_chars(buf, buf + sizeof(buf), v);
  return std::string(buf, r.ptr);
}

std::string Frame5(int frame) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%05d", frame);
  return buf;
}

int FrameNumber(const SegmentationInput& in, size_t k) {
  return k < in.frame_numbers.size() ? in.frame_numbers[k] : static_cast<int>(k);
}

std::string TypeText(const cv::Mat& m) {
  const int depth = m.depth();
  const char* bits = depth == CV_8U ? "8-bit" : depth == CV_16U ? "16-bit" : depth == CV_32F ? "32-bit float"
                     : depth == CV_64F ? "64-bit float" : depth == CV_8S ? "signed 8-bit" : depth == CV_16S ? "signed 16-bit"
                     : "32-bit integer";
  return std::to_string(m.channels()) + (m.channels() == 1 ? " channel of " : " channels of ") + bits;
}

// The sweep the sequence layouts write: the input's, or identity poses at 30 frames a second.
RecordedSweep SweepFor(const SegmentationInput& in) {
  if (in.sweep != nullptr) return *in.sweep;
  RecordedSweep s;
  s.header.image_width_px = in.bmode.empty() ? 0 : in.bmode[0].cols;
  s.header.image_height_px = in.bmode.empty() ? 0 : in.bmode[0].rows;
  s.header.pixel_spacing_mm = {in.pixel_x_m * 1e3, in.pixel_y_m * 1e3};
  for (size_t k = 0; k < in.bmode.size(); ++k) {
    SweepFrame f;
    f.frame = FrameNumber(in, k);
    f.time_s = static_cast<double>(k) / 30;
    s.frames.push_back(f);
  }
  return s;
}

// The one sequence file in `dir` whose name ends in one of `endings`.
std::string OneSequenceFile(const std::string& dir, const std::vector<std::string>& endings, const std::string& what) {
  std::vector<std::string> found;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    for (const std::string& end : endings)
      if (name.size() > end.size() && name.compare(name.size() - end.size(), end.size(), end) == 0) {
        found.push_back(e.path().string());
        break;
      }
  }
  if (found.size() == 1) return found[0];
  std::string list;
  for (const std::string& e : endings) list += (list.empty() ? "" : " or ") + e;
  throw InputError(std::string(kKey) + ": $OUT: the command wrote " + std::to_string(found.size()) + " " + list +
                   " files; the " + what + " layout reads exactly one, its masks");
}

// A MetaImage sequence's frames (a PLUS file of masks), flipped to MF.
std::vector<cv::Mat> ReadPlusMasks(const std::string& path) {
  const formats::PlusSequence seq = formats::ReadPlusSequence(path);
  std::vector<cv::Mat> out;
  const bool flip_x = seq.orientation[0] == 'U', flip_y = seq.orientation[1] == 'N';
  for (const formats::PlusFrame& f : seq.frames) {
    cv::Mat m = f.image.clone();
    if (flip_x && flip_y) cv::flip(m, m, -1);
    else if (flip_x) cv::flip(m, m, 1);
    else if (flip_y) cv::flip(m, m, 0);
    out.push_back(m);
  }
  return out;
}

// A NRRD volume's slices along its last axis (W H N or W H 1 N).
std::vector<cv::Mat> ReadNrrdMasks(const std::string& path) {
  const formats::NrrdFile f = formats::ReadNrrd(path);
  const size_t dims = f.sizes.size();
  if (dims < 3 || dims > 4 || (dims == 4 && f.sizes[2] != 1))
    throw InputError(path + ": sizes: must be W H N or W H 1 N (a sequence of 2-D masks)");
  const int w = static_cast<int>(f.sizes[0]), h = static_cast<int>(f.sizes[1]);
  const size_t n = f.sizes[dims - 1];
  const int type = f.type == formats::ElementType::kUInt8 ? CV_8UC1 : CV_16UC1;
  const size_t bytes = static_cast<size_t>(w) * h * formats::ElementBytes(f.type);
  std::vector<cv::Mat> out;
  for (size_t k = 0; k < n; ++k) {
    cv::Mat m(h, w, type);
    std::memcpy(m.data, f.data.data() + k * bytes, bytes);
    out.push_back(m);
  }
  return out;
}

// Writes the frames into `in_dir` in the layout; returns how each mask is named in messages
// and, for png and nnunet, the files to read back.
std::vector<std::string> WriteInputs(const SegmentationConfig& c, const SegmentationInput& in, const std::string& in_dir,
                                     const std::string& out_dir) {
  std::vector<std::string> outputs;
  switch (c.command_layout) {
    case CommandLayout::kPng:
    case CommandLayout::kNnunet:
      for (size_t k = 0; k < in.bmode.size(); ++k) {
        const LayoutNames names = CommandLayoutNames(c.command_layout, in.name, FrameNumber(in, k));
        WritePng(in_dir + "/" + names.input, in.bmode[k]);
        outputs.push_back(out_dir + "/" + names.output);
      }
      break;
    case CommandLayout::kPlus:
      formats::WritePlusSequence(in_dir + "/bmode.mha", formats::PlusFromSweep(SweepFor(in), in.bmode));
      break;
    case CommandLayout::kSlicer:
      formats::WriteSlicerSequence(in_dir + "/bmode.seq.nrrd", SweepFor(in), in.bmode, false);
      break;
  }
  return outputs;
}

// The masks the command wrote, with each one's name for messages.
std::vector<cv::Mat> ReadOutputs(const SegmentationConfig& c, const std::vector<std::string>& files,
                                 const std::string& out_dir, std::vector<std::string>* names) {
  std::vector<cv::Mat> masks;
  if (c.command_layout == CommandLayout::kPng || c.command_layout == CommandLayout::kNnunet) {
    size_t written = 0;
    for (const std::string& f : files) written += !CheckRegularFile(f);
    for (const std::string& f : files) {
      if (const FileProblem p = CheckRegularFile(f))
        throw InputError(std::string(kKey) + ": $OUT" + f.substr(out_dir.size()) + ": " + p.reason +
                         " (the command wrote " + std::to_string(written) + " of the " + std::to_string(files.size()) +
                         " masks of the " + EnumName(c.command_layout) + " layout)");
      masks.push_back(ReadPng(f));
      names->push_back(f);
    }
    return masks;
  }
  const bool plus = c.command_layout == CommandLayout::kPlus;
  const std::string file = plus ? OneSequenceFile(out_dir, {".mha", ".mhd"}, "plus")
                                : OneSequenceFile(out_dir, {".nrrd"}, "slicer");
  masks = plus ? ReadPlusMasks(file) : ReadNrrdMasks(file);
  for (size_t k = 0; k < masks.size(); ++k) names->push_back(file + ": frame " + std::to_string(k));
  return masks;
}

}  // namespace

const std::vector<std::string>& SegmentationCommandPlaceholders() {
  static const std::vector<std::string> k = {"IN", "OUT", "SPACING_X_MM", "SPACING_Y_MM"};
  return k;
}

LayoutNames CommandLayoutNames(CommandLayout layout, const std::string& name, int frame_number) {
  switch (layout) {
    case CommandLayout::kPng: return {Frame5(frame_number) + ".png", Frame5(frame_number) + ".png"};
    case CommandLayout::kNnunet: {
      const std::string id = formats::NnUnetCaseId(name, frame_number);
      return {id + "_0000.png", id + ".png"};
    }
    case CommandLayout::kPlus: return {"bmode.mha", ""};
    case CommandLayout::kSlicer: return {"bmode.seq.nrrd", ""};
  }
  return {};
}

void CheckSegmentationCommand(const SegmentationConfig& c) {
  CheckCommandTemplate(c.command, kKey, SegmentationCommandPlaceholders(), {"IN", "OUT"});
}

std::string SegmentationCommandInputs(const SegmentationConfig& c) { return CommandInputsText(c.command); }

std::vector<cv::Mat> BinaryMasksFromOutside(const std::vector<cv::Mat>& masks, size_t frames, cv::Size size,
                                            const std::function<std::string(size_t)>& name_of, const std::string& who) {
  if (masks.size() != frames)
    throw InputError(who + " returned " + std::to_string(masks.size()) + " mask" + (masks.size() == 1 ? "" : "s") +
                     " for " + std::to_string(frames) + " frame" + (frames == 1 ? "" : "s") +
                     " (one mask per frame, in frame order)");
  std::vector<cv::Mat> out;
  out.reserve(frames);
  for (size_t k = 0; k < frames; ++k) {
    const cv::Mat& m = masks[k];
    if (m.channels() != 1 || (m.depth() != CV_8U && m.depth() != CV_16U))
      throw InputError(name_of(k) + ": must be a single-channel 8- or 16-bit image, non-zero = vessel (got " +
                       TypeText(m) + ")");
    if (m.size() != size)
      throw InputError(name_of(k) + ": must be " + std::to_string(size.width) + "x" + std::to_string(size.height) +
                       " like its frame (got " + std::to_string(m.cols) + "x" + std::to_string(m.rows) + ")");
    cv::Mat binary;
    cv::compare(m, 0, binary, cv::CMP_NE);  // 255 where non-zero
    out.push_back(binary);
  }
  return out;
}

SegmentationOutput SegmentWithCommand(const SegmentationConfig& c, const SegmentationInput& in) {
  CheckSegmentationCommand(c);
  // The folders go when the segmentation ends, however it ends: messages name the files as
  // $OUT/NAME (the folder differs at every run).
  const TempFolder temp("segmentation");
  const std::string& work = temp.path();
  const std::string in_dir = work + "/in", out_dir = work + "/out";
  std::error_code ec;
  fs::create_directories(in_dir, ec);
  fs::create_directories(out_dir, ec);
  if (ec) throw InputError(work + ": cannot make the command's folders: " + ec.message());
  const std::vector<std::string> files = WriteInputs(c, in, in_dir, out_dir);
  const std::map<std::string, std::string> values = {{"IN", in_dir},
                                                     {"OUT", out_dir},
                                                     {"SPACING_X_MM", Number(in.pixel_x_m * 1e3)},
                                                     {"SPACING_Y_MM", Number(in.pixel_y_m * 1e3)}};
  RunCommandOrThrow(c.command, values, c.command_timeout_s, work, kKey, in.cancel);
  std::vector<std::string> names;
  const std::vector<cv::Mat> raw = ReadOutputs(c, files, out_dir, &names);
  for (std::string& n : names) n = std::string(kKey) + ": $OUT" + n.substr(out_dir.size());
  const cv::Size size = in.bmode.empty() ? cv::Size() : in.bmode[0].size();
  SegmentationOutput out;
  out.masks = BinaryMasksFromOutside(raw, in.bmode.size(), size, [&](size_t k) { return names[k]; },
                                     std::string(kKey) + " " + CommandText(c.command));
  return out;
}

SegmentationOutput SegmentWithExternal(const SegmentationConfig&, const SegmentationInput& in) {
  if (in.external == nullptr || !in.external->segment)
    throw InputError("segmentation.backend: python segments with a Python function: bifurc.run(..., segmenter=fn), "
                     "bifurc.suite(..., segmenter=fn) or bifurc.detect_arrays(..., segmenter=fn); on the command "
                     "line use segmentation.backend: command");
  const std::vector<cv::Mat> raw = in.external->segment(in);
  const cv::Size size = in.bmode.empty() ? cv::Size() : in.bmode[0].size();
  SegmentationOutput out;
  out.external_name = in.external->name;
  out.masks = BinaryMasksFromOutside(
      raw, in.bmode.size(), size, [&](size_t k) { return "segmenter " + in.external->name + ": mask " + std::to_string(k); },
      "segmenter " + in.external->name);
  return out;
}

}  // namespace bifurc
