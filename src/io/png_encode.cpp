#include "io/png_encode.h"

#include <png.h>

#include <csetjmp>
#include <stdexcept>

namespace refsplat::detail {

namespace {

void append(png_structp png, png_bytep data, png_size_t length) {
  auto* out = static_cast<std::vector<uint8_t>*>(png_get_io_ptr(png));
  out->insert(out->end(), data, data + length);
}

void flush(png_structp) {}

// libpng's errors unwind by longjmp (it is C); the message is kept for the
// exception thrown after setjmp returns.
void on_error(png_structp png, png_const_charp message) {
  static_cast<std::string*>(png_get_error_ptr(png))->assign(message);
  png_longjmp(png, 1);
}

void on_warning(png_structp, png_const_charp) {}

// Everything that runs under setjmp, free of C++ objects whose destructors
// a longjmp would skip.
bool write(png_structp png, png_infop info, const uint8_t* rgba, int width, int height, bool alpha) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_set_IHDR(png, info, png_uint_32(width), png_uint_32(height), 8, alpha ? PNG_COLOR_TYPE_RGBA : PNG_COLOR_TYPE_RGB,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_text text{};
  text.compression = PNG_TEXT_COMPRESSION_NONE;
  text.key = const_cast<char*>("Software");
  text.text = const_cast<char*>("refsplat");
  png_set_text(png, info, &text, 1);
  // Speed over the last few per cent of size. libpng's default (zlib level
  // 6, every filter tried on every row) made a 512^2 `refsplat render
  // --example tornado` take 0.190 s (median of 15) for a 91 KB file; level
  // 4 with the Paeth filter alone, 0.175 s for 98 KB.
  png_set_compression_level(png, 4);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_PAETH);
  png_write_info(png, info);
  if (!alpha) png_set_filler(png, 0, PNG_FILLER_AFTER);  // rows stay RGBA; libpng drops the 4th byte
  for (int y = 0; y < height; ++y) png_write_row(png, const_cast<png_bytep>(rgba + size_t(y) * size_t(width) * 4));
  png_write_end(png, info);
  return true;
}

}  // namespace

std::vector<uint8_t> encode_png(const uint8_t* rgba, int width, int height, bool alpha, const std::string& name) {
  std::vector<uint8_t> out;
  std::string error;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &error, on_error, on_warning);
  if (png == nullptr) throw std::runtime_error("cannot write " + name + ": libpng could not start");
  png_infop info = png_create_info_struct(png);
  bool ok = info != nullptr;
  if (ok) {
    png_set_write_fn(png, &out, append, flush);
    ok = write(png, info, rgba, width, height, alpha);
  }
  png_destroy_write_struct(&png, &info);
  if (!ok) throw std::runtime_error("cannot write " + name + ": " + (error.empty() ? "libpng failed" : error));
  return out;
}

}  // namespace refsplat::detail
