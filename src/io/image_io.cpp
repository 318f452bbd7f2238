#include "io/image_io.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "io/atomic_file.h"
#include "io/exr_header_check.h"
#include "io/image_channels_p.h"
#include "io/plugins/plugin_api_p.h"
#include "io/png_decode.h"
#include "io/png_encode.h"
#include "util/memory_limit.h"

namespace refsplat {

namespace {

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

// Writes interleaved top-down RGBA pixels (uint8, or float when is_float),
// as RGBA or (alpha false) RGB. PNG is encoded here with libpng; EXR and TIFF
// by the image plugin (OpenImageIO), loaded for them only.
void write_pixels(const std::string& path, int width, int height, bool is_float, const void* top_down, bool alpha) {
  const std::string ext = lower_extension(path);
  if (ext != ".png" && ext != ".exr" && ext != ".tif" && ext != ".tiff")
    throw std::runtime_error("cannot write " + path + ": unsupported image extension (use .png, .exr or .tif)");
  if (ext == ".png" && !is_float) {
    write_bytes_atomically(path, detail::encode_png(static_cast<const uint8_t*>(top_down), width, height, alpha, path));
    return;
  }
  write_bytes_atomically(path, detail::image_plugin().encode_pixels(path, width, height, is_float, top_down, alpha));
}

}  // namespace

std::vector<uint8_t> to_rgba8_top_down(const Framebuffer& fb) {
  const int w = fb.width(), h = fb.height();
  std::vector<uint8_t> out(size_t(w) * h * 4);
  for (int y = 0; y < h; ++y) {
    uint8_t* dst = out.data() + size_t(h - 1 - y) * w * 4;
    const size_t row = size_t(y) * w;
    for (int k = 0; k < 4; ++k) {
      if (fb.format() == ColorFormat::Unorm8) {
        const uint8_t* src = fb.plane_u8(k) + row;
        for (int x = 0; x < w; ++x) dst[x * 4 + k] = src[x];
      } else {
        const float* src = fb.plane_f32(k) + row;
        for (int x = 0; x < w; ++x) dst[x * 4 + k] = float_to_unorm8(src[x]);
      }
    }
  }
  return out;
}

void write_image(const Framebuffer& fb, const std::string& path, bool alpha) {
  const int w = fb.width(), h = fb.height();
  const std::string ext = lower_extension(path);
  const bool want_float = ext == ".exr" || ((ext == ".tif" || ext == ".tiff") && fb.format() == ColorFormat::Float32);
  if (!want_float) {
    const std::vector<uint8_t> px = to_rgba8_top_down(fb);
    write_pixels(path, w, h, false, px.data(), alpha);
    return;
  }
  std::vector<float> px(size_t(w) * h * 4);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const Rgba c = fb.color(x, y);
      std::copy(c.begin(), c.end(), px.begin() + (size_t(h - 1 - y) * w + x) * 4);
    }
  write_pixels(path, w, h, true, px.data(), alpha);
}

void write_rgba8_image(const std::vector<uint8_t>& rgba, int width, int height, const std::string& path, bool alpha) {
  if (rgba.size() != size_t(width) * height * 4) throw std::invalid_argument("write_rgba8_image: size mismatch");
  write_pixels(path, width, height, false, rgba.data(), alpha);
}

std::vector<uint8_t> encode_png_rgba8(const std::vector<uint8_t>& rgba, int width, int height, bool alpha) {
  if (rgba.size() != size_t(width) * height * 4) throw std::invalid_argument("encode_png_rgba8: size mismatch");
  return detail::encode_png(rgba.data(), width, height, alpha, "an inline PNG");
}

namespace {

// ".png" or ".exr" when the file's first bytes are that format's signature,
// whatever its name says; "" otherwise (or when it cannot be opened: the
// reader says why). OpenImageIO reads a PNG by its content under any name,
// and its PNG reader leaks on a damaged file (the fuzzer found it with a
// PNG named .ppm): such files take the checked readers here instead.
std::string sniffed_extension(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  unsigned char head[8] = {};
  if (!in.read(reinterpret_cast<char*>(head), sizeof head)) return "";
  static const unsigned char kPng[8] = {0x89, 'P', 'N', 'G', 0x0d, 0x0a, 0x1a, 0x0a};
  static const unsigned char kExr[4] = {0x76, 0x2f, 0x31, 0x01};
  if (std::memcmp(head, kPng, 8) == 0) return ".png";
  if (std::memcmp(head, kExr, 4) == 0) return ".exr";
  return "";
}

}  // namespace

ImageF read_image(const std::string& path) {
  std::string ext = lower_extension(path);
  if (ext != ".png" && ext != ".exr") ext = sniffed_extension(path);
  if (ext.empty()) return detail::image_plugin().read_image(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path + ": " + std::strerror(errno));
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) throw std::runtime_error("cannot read " + path + ": " + ec.message());
  check_memory(double(size), "reading " + path);
  std::vector<uint8_t> bytes(size);
  if (!in.read(reinterpret_cast<char*>(bytes.data()), std::streamsize(size)))
    throw std::runtime_error("cannot read " + path + ": the file could not be read whole");
  if (ext == ".exr") {
    // OpenEXR through the plugin, once its header is known to fit the file.
    detail::check_exr_header(bytes.data(), bytes.size(), path);
    return detail::image_plugin().read_image(path);
  }
  // PNG through libpng here, with its limits set (io/png_decode.h).
  const detail::DecodedPng png = detail::decode_png(bytes.data(), bytes.size(), path);
  ImageF img;
  img.width = png.width;
  img.height = png.height;
  img.rgba.resize(size_t(png.width) * png.height * 4);
  img.file_channels = png.channels;
  detail::expand_to_rgba(png.values.data(), png.channels, size_t(png.width) * png.height, img.rgba.data());
  return img;
}

}  // namespace refsplat
