#pragma once
/// @file
/// Image files without OpenCV's imgcodecs: PNG through libpng (and libdeflate), 32-bit float
/// TIFF through libtiff (loaded on first use), into and out of cv::Mat. `bifurc` links these
/// small libraries instead of opencv_imgcodecs, which pulls in about 140 shared libraries
/// (GDAL, HDF5, ...) and cost most of a short command's start-up (README "Benchmarks").
///
/// What is read is what cv::imread(path, cv::IMREAD_UNCHANGED) gives for the same file in the
/// cases this project writes and reads (8- and 16-bit grayscale PNG, 32-bit float grayscale
/// TIFF; tests/pipeline/core/image_io_test.cc compares both decoders on the same files):
///  - PNG: grayscale -> CV_8UC1 or CV_16UC1 (1-, 2- and 4-bit grayscale scaled to 0..255),
///    RGB -> 3 channels in BGR order, RGBA and grayscale + alpha -> BGRA, palette -> BGR (BGRA
///    with a tRNS chunk); interlaced files are supported. Gamma and colour-space chunks are
///    ignored: 8- and 16-bit samples are returned as stored.
///  - TIFF: single-channel 32-bit IEEE float, strips (any compression libtiff decodes) ->
///    CV_32FC1.
/// Every failure is an ImageFileError (an InputError) whose message names the file and the
/// reason, e.g. `masks/0001.png: not a PNG file`.

#include <opencv2/core.hpp>

#include <vector>
#include <string>

#include "pipeline/core/check.h"

namespace bifurc {

/// A file that cannot be read or written as the image asked for. what() is "PATH: REASON".
class ImageFileError : public InputError {
 public:
  ImageFileError(const std::string& path, const std::string& reason)
      : InputError(path + ": " + reason), path_(path), reason_(reason) {}
  const std::string& path() const { return path_; }
  /// Why, without the path (e.g. "not a PNG file").
  const std::string& reason() const { return reason_; }

 private:
  std::string path_;
  std::string reason_;
};

/// `n` images of `rows` x `cols` and `type` in one contiguous block, image k starting
/// k * rows * cols elements in: headers that share the block (it lives while any of them does).
/// `copyTo` into one of them fills the block in place, so a stack of frames needs no second
/// copy to become one n x rows x cols array (the Python module's zero-copy arrays). Each is a
/// whole image to OpenCV, not a region of the block: filters do not read the frames beside it
/// as its border (tests/pipeline/core/image_io_test.cc). A block of 4 MB or more asks for huge
/// pages (AdviseHugePages).
std::vector<cv::Mat> ImageSlab(size_t n, int rows, int cols, int type);

/// Whether `images` lie one after another in one block, as ImageSlab makes them: all
/// continuous, of one size and type, image k at images[0].data + k * its bytes. Empty: false.
bool IsImageSlab(const std::vector<cv::Mat>& images);

/// Asks Linux to back [data, data + bytes) with transparent huge pages where it can (a hint
/// that changes no byte; nothing elsewhere). For blocks of megabytes written once, frame by
/// frame: their first touch then costs a few page faults instead of one per 4 kB, which were a
/// third of `bifurc detect`'s time on 120 masks.
void AdviseHugePages(void* data, size_t bytes);

/// Decodes a PNG file (see the file comment for the channel and depth mapping).
/// @throws ImageFileError if the file is missing or unreadable ("cannot open (...)"), is not a
/// PNG ("not a PNG file"), or is corrupt or truncated ("corrupt PNG (libpng: ...)").
cv::Mat ReadPng(const std::string& path);

/// ReadPng into *image, reusing its buffer when its size and type are those of the file (for
/// example a row range of one larger Mat holding many frames); otherwise reallocated.
void ReadPngInto(const std::string& path, cv::Mat* image);

/// PNG encoder settings.
struct PngWriteOptions {
  /// zlib level 0 (none) .. 9 (smallest); 1 is OpenCV's default.
  int compression_level = 1;
  /// For large figures: only the "up" row filter (instead of libpng's adaptive choice among all
  /// five per row) and zlib's run-length strategy. The same pixels in less than half the
  /// encoding time (fig_frames.png, 3072 x 566 colour: 16.5 against 41 ms) and a file about 10 %
  /// smaller.
  bool fast_figure = false;
};

/// Writes `image` as PNG: CV_8U or CV_16U with 1 (grayscale), 3 (BGR) or 4 (BGRA) channels.
/// @throws ImageFileError if the file cannot be written; std::logic_error (BIFURC_CHECK) for an
/// empty image or an unsupported type.
void WritePng(const std::string& path, const cv::Mat& image, const PngWriteOptions& options = {});

/// Decodes a single-channel 32-bit float TIFF into CV_32FC1.
/// @throws ImageFileError if the file is missing, not a TIFF, tiled, of another sample type
/// or channel count, or corrupt, or if libtiff cannot be loaded.
cv::Mat ReadFloatTiff(const std::string& path);

/// Writes a CV_32FC1 image as a single-channel 32-bit float TIFF (deflate compression with
/// the floating-point predictor: lossless).
/// @throws ImageFileError if the file cannot be written; std::logic_error for another type.
void WriteFloatTiff(const std::string& path, const cv::Mat& image);

}  // namespace bifurc
