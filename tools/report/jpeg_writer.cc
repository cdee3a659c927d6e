#include "tools/report/jpeg_writer.h"

#include <csetjmp>
#include <cstdio>
#include <cstdlib>
#include <memory>

// jpeglib.h needs FILE and size_t declared first.
#include <jpeglib.h>

#include "pipeline/core/check.h"
#include "pipeline/core/lazy_library.h"

namespace bifurc::report {

namespace {

// libjpeg's compression API, loaded on first use.
struct JpegApi {
  decltype(&::jpeg_std_error) std_error = nullptr;
  decltype(&::jpeg_CreateCompress) create_compress = nullptr;
  decltype(&::jpeg_mem_dest) mem_dest = nullptr;
  decltype(&::jpeg_set_defaults) set_defaults = nullptr;
  decltype(&::jpeg_set_quality) set_quality = nullptr;
  decltype(&::jpeg_start_compress) start_compress = nullptr;
  decltype(&::jpeg_write_scanlines) write_scanlines = nullptr;
  decltype(&::jpeg_finish_compress) finish_compress = nullptr;
  decltype(&::jpeg_destroy_compress) destroy_compress = nullptr;
  std::string error;  // why loading failed, empty if it worked
};

const JpegApi& Jpeg(const std::string& what) {
  static const LazyLibrary lib(BIFURC_LIBJPEG_SONAME);
  static const JpegApi api = [] {
    JpegApi a;
    lib.Bind(&a.std_error, "jpeg_std_error");
    lib.Bind(&a.create_compress, "jpeg_CreateCompress");
    lib.Bind(&a.mem_dest, "jpeg_mem_dest");
    lib.Bind(&a.set_defaults, "jpeg_set_defaults");
    lib.Bind(&a.set_quality, "jpeg_set_quality");
    lib.Bind(&a.start_compress, "jpeg_start_compress");
    lib.Bind(&a.write_scanlines, "jpeg_write_scanlines");
    lib.Bind(&a.finish_compress, "jpeg_finish_compress");
    lib.Bind(&a.destroy_compress, "jpeg_destroy_compress");
    a.error = lib.error();
    return a;
  }();
  if (!api.error.empty()) throw InputError(what + ": cannot load libjpeg (" BIFURC_LIBJPEG_SONAME "): " + api.error);
  return api;
}

// libjpeg reports errors through error_exit, which must not return: jump back to the encoder
// (no C++ object lives between setjmp and the jump), keeping the message.
struct ErrorManager {
  jpeg_error_mgr mgr;
  std::jmp_buf jump;
  char message[JMSG_LENGTH_MAX] = {};
};

void ErrorExit(j_common_ptr info) {
  auto* e = reinterpret_cast<ErrorManager*>(info->err);
  (*info->err->format_message)(info, e->message);
  std::longjmp(e->jump, 1);
}
void Silent(j_common_ptr, int) {}

// Encodes into the memory buffer libjpeg allocates; false with `e->message` on failure.
bool Encode(const JpegApi& api, const cv::Mat& gray, int quality, ErrorManager* e, unsigned char** out,
            unsigned long* size) {
  jpeg_compress_struct info;
  info.err = api.std_error(&e->mgr);
  e->mgr.error_exit = ErrorExit;
  e->mgr.emit_message = Silent;
  if (setjmp(e->jump)) {
    api.destroy_compress(&info);
    return false;
  }
  api.create_compress(&info, JPEG_LIB_VERSION, sizeof(info));
  api.mem_dest(&info, out, size);
  info.image_width = static_cast<JDIMENSION>(gray.cols);
  info.image_height = static_cast<JDIMENSION>(gray.rows);
  info.input_components = 1;
  info.in_color_space = JCS_GRAYSCALE;
  api.set_defaults(&info);
  api.set_quality(&info, quality, TRUE);
  api.start_compress(&info, TRUE);
  while (info.next_scanline < info.image_height) {
    JSAMPROW row = const_cast<JSAMPROW>(gray.ptr<unsigned char>(static_cast<int>(info.next_scanline)));
    api.write_scanlines(&info, &row, 1);
  }
  api.finish_compress(&info);
  api.destroy_compress(&info);
  return true;
}

}  // namespace

std::string EncodeJpegGray(const cv::Mat& gray, int quality, const std::string& what) {
  BIFURC_CHECK_MSG(gray.type() == CV_8UC1 && !gray.empty(), "EncodeJpegGray: needs a CV_8UC1 image (" << what << ")");
  BIFURC_CHECK(quality >= 1 && quality <= 100);
  const JpegApi& api = Jpeg(what);
  ErrorManager e;
  unsigned char* buffer = nullptr;
  unsigned long size = 0;
  const bool ok = Encode(api, gray, quality, &e, &buffer, &size);
  std::unique_ptr<unsigned char, decltype(&std::free)> owned(buffer, &std::free);
  if (!ok) throw InputError(what + ": JPEG encoding failed: " + e.message);
  return std::string(reinterpret_cast<const char*>(buffer), size);
}

}  // namespace bifurc::report
