#include "video/png.h"

#include <png.h>
#include <zlib.h>

#include <cstdio>
#include <new>

#include "core/error.h"

namespace vox::video {
namespace {

void AppendBytes(png_structp png, png_bytep data, png_size_t size) {
  auto* out = static_cast<std::vector<uint8_t>*>(png_get_io_ptr(png));
  try {
    out->insert(out->end(), data, data + size);
  } catch (const std::bad_alloc&) {
    png_error(png, "out of memory");  // longjmps to Write's setjmp: no exception crosses libpng
  }
}

void FlushNothing(png_structp) {}

// libpng reports errors by longjmp, so this frame holds nothing with a destructor; the caller
// owns the output and the row pointers. Returns libpng's message, or nullptr when it wrote.
const char* Write(const cv::Mat& image, png_bytep* rows, std::vector<uint8_t>* out, char (&message)[256]) {
  png_structp png = png_create_write_struct(
      PNG_LIBPNG_VER_STRING, &message,
      [](png_structp p, png_const_charp what) {
        auto* m = static_cast<char(*)[256]>(png_get_error_ptr(p));
        snprintf(*m, sizeof(*m), "%s", what);
        png_longjmp(p, 1);
      },
      nullptr);
  if (!png) return "libpng could not start";
  png_infop info = png_create_info_struct(png);
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return info ? message : "libpng could not start";
  }
  png_set_write_fn(png, out, AppendBytes, FlushNothing);
  // cv::imencode's defaults for a PNG without parameters (imgcodecs/src/grfmt_png.cpp).
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB);
  png_set_compression_level(png, Z_BEST_SPEED);
  png_set_compression_strategy(png, Z_RLE);
  const int channels = image.channels();
  const int type = channels == 1 ? PNG_COLOR_TYPE_GRAY : channels == 3 ? PNG_COLOR_TYPE_RGB : PNG_COLOR_TYPE_RGBA;
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.cols), static_cast<png_uint_32>(image.rows), 8, type,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_BASE, PNG_FILTER_TYPE_BASE);
  png_write_info(png, info);
  if (channels > 1) png_set_bgr(png);  // OpenCV's pixels are BGR(A)
  png_write_image(png, rows);
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  return nullptr;
}

}  // namespace

std::vector<uint8_t> EncodePng(const cv::Mat& image) {
  if (image.empty()) Fail("cannot write an empty image as PNG");
  if (image.depth() != CV_8U || (image.channels() != 1 && image.channels() != 3 && image.channels() != 4))
    Fail("PNG: cannot write an image of OpenCV type {} (8-bit grey, BGR or BGRA only)", image.type());
  std::vector<png_bytep> rows(static_cast<std::size_t>(image.rows));
  for (int r = 0; r < image.rows; ++r) rows[static_cast<std::size_t>(r)] = const_cast<png_bytep>(image.ptr(r));
  std::vector<uint8_t> out;
  out.reserve(image.total() * image.elemSize() / 2);
  char message[256] = {};
  if (const char* error = Write(image, rows.data(), &out, message)) Fail("PNG encoding failed: {}", error);
  return out;
}

cv::Mat DecodePng(std::span<const uint8_t> png) {
  // libpng's simplified API: no longjmp reaches this frame; errors come back in image.message.
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&image, png.data(), png.size()))
    Fail("not a PNG image ({})", image.message);
  image.format = PNG_FORMAT_BGR;
  // A header may claim any size; a frame or a plot is far below 2^14 pixels a side.
  if (image.width > 16384 || image.height > 16384) {
    png_image_free(&image);
    Fail("PNG image of {}x{} pixels is larger than 16384 a side", image.width, image.height);
  }
  cv::Mat bgr(static_cast<int>(image.height), static_cast<int>(image.width), CV_8UC3);
  if (!png_image_finish_read(&image, nullptr, bgr.data, static_cast<png_int_32>(bgr.step[0]), nullptr))
    Fail("PNG image does not decode ({})", image.message);
  return bgr;
}

}  // namespace vox::video
