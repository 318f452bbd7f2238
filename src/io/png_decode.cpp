#include "io/png_decode.h"

#include <png.h>

#include <csetjmp>
#include <cstring>
#include <stdexcept>

#include "util/memory_limit.h"

namespace refsplat::detail {

namespace {

struct Source {
  const uint8_t* data;
  size_t size, at;
};

void read_bytes(png_structp png, png_bytep out, png_size_t length) {
  auto* s = static_cast<Source*>(png_get_io_ptr(png));
  if (length > s->size - s->at) png_error(png, "the file ends early");
  std::memcpy(out, s->data + s->at, length);
  s->at += length;
}

// The message buffer is plain storage: a std::string assigned in a callback
// that libpng leaves by longjmp is what OpenImageIO leaks.
struct Error {
  char message[256] = {};
};

void on_error(png_structp png, png_const_charp message) {
  auto* e = static_cast<Error*>(png_get_error_ptr(png));
  std::strncpy(e->message, message, sizeof e->message - 1);
  png_longjmp(png, 1);
}

void on_warning(png_structp, png_const_charp) {}

struct Header {
  png_uint_32 width = 0, height = 0;
  int channels = 0, bit_depth = 0;
};

// Everything under setjmp is free of C++ objects whose destructors a
// longjmp would skip: the header here, the rows below.
bool read_header(png_structp png, png_infop info, Header* h) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_read_info(png, info);
  // Palettes and low-bit grays to 8 bits, tRNS to an alpha channel; 16-bit
  // samples little-endian; no gamma (the values as stored, as OpenImageIO).
  png_set_expand(png);
  if (png_get_bit_depth(png, info) == 16) png_set_swap(png);
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  h->width = png_get_image_width(png, info);
  h->height = png_get_image_height(png, info);
  h->channels = png_get_channels(png, info);
  h->bit_depth = png_get_bit_depth(png, info);
  return true;
}

bool read_rows(png_structp png, png_bytepp rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_read_image(png, rows);
  return true;
}

}  // namespace

DecodedPng decode_png(const uint8_t* data, size_t size, const std::string& name) {
  auto fail = [&](const std::string& why) { throw std::runtime_error("cannot read " + name + ": " + why); };
  if (size < 8 || png_sig_cmp(data, 0, 8) != 0) fail("not a PNG file");
  Error error;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &error, on_error, on_warning);
  if (png == nullptr) fail("libpng could not start");
  png_infop info = png_create_info_struct(png);
  if (info == nullptr) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    fail("libpng could not start");
  }
  // The limits OpenImageIO leaves unset: image size, one chunk's
  // allocation (text, profiles, decompressed), the count of ancillary chunks.
  png_set_user_limits(png, 65536, 65536);
  png_set_chunk_malloc_max(png, 8u << 20);
  png_set_chunk_cache_max(png, 1000);
  // libpng reports a chunk over the limit as a "benign" error, which a
  // reader by default only warns about, and then allocates the chunk anyway
  // (1.7 GB, zeroed, for the fuzzer's file): make those errors.
  png_set_benign_errors(png, 0);
  Source src{data, size, 0};
  png_set_read_fn(png, &src, read_bytes);
  DecodedPng out;
  std::vector<uint8_t> pixels;
  std::vector<png_bytep> rows;
  Header h;
  bool ok = read_header(png, info, &h);
  std::string why = ok ? "" : error.message;
  if (ok) {
    const size_t bytes_per_sample = h.bit_depth == 16 ? 2 : 1;
    const size_t row = size_t(h.width) * size_t(h.channels) * bytes_per_sample;
    try {
      check_memory(double(h.width) * h.height * h.channels * (bytes_per_sample + 4),
                   "reading " + name + " (" + std::to_string(h.width) + "x" + std::to_string(h.height) + ", " +
                       std::to_string(h.channels) + " channels)");
      pixels.resize(row * h.height);
      rows.resize(h.height);
    } catch (...) {
      png_destroy_read_struct(&png, &info, nullptr);
      throw;
    }
    for (png_uint_32 y = 0; y < h.height; ++y) rows[y] = pixels.data() + y * row;
    ok = read_rows(png, rows.data());
    if (!ok) why = error.message;
  }
  png_destroy_read_struct(&png, &info, nullptr);
  if (!ok) fail(why.empty() ? "libpng failed" : why);
  out.width = int(h.width);
  out.height = int(h.height);
  out.channels = h.channels;
  out.values.resize(size_t(h.width) * h.height * h.channels);
  if (h.bit_depth == 16) {
    for (size_t i = 0; i < out.values.size(); ++i)
      out.values[i] = float(uint16_t(pixels[2 * i] | pixels[2 * i + 1] << 8)) / 65535.0f;
  } else {
    for (size_t i = 0; i < out.values.size(); ++i) out.values[i] = float(pixels[i]) / 255.0f;
  }
  return out;
}

}  // namespace refsplat::detail
