#include "io/image_io.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "io/atomic_file.h"
#include "io/encoded_image_p.h"

namespace refsplat {

namespace {

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

// Writes interleaved RGBA pixels, as RGBA or (alpha false) RGB.
void write_pixels(const std::string& path, int width, int height, OIIO::TypeDesc type, const void* top_down,
                  bool alpha) {
  const std::string ext = lower_extension(path);
  if (ext != ".png" && ext != ".exr" && ext != ".tif" && ext != ".tiff")
    throw std::runtime_error("cannot write " + path + ": unsupported image extension (use .png, .exr or .tif)");
  detail::write_encoded_image(path, [&](OIIO::ImageOutput& out) {
    OIIO::ImageSpec spec(width, height, alpha ? 4 : 3, type);
    spec.attribute("Software", "refsplat");
    // The framebuffer holds GL colours with straight (unassociated) alpha;
    // without this OpenImageIO would un-premultiply them on the way to PNG.
    spec.attribute("oiio:UnassociatedAlpha", 1);
    if (!out.open(path, spec)) throw std::runtime_error("cannot write " + path + ": " + out.geterror());
    // Strides of the RGBA source let the writer skip alpha for RGB files.
    const OIIO::stride_t px = OIIO::stride_t(4 * type.size());
    if (!out.write_image(type, top_down, px, px * width))
      throw std::runtime_error("cannot write " + path + ": " + out.geterror());
    if (!out.close()) throw std::runtime_error("cannot write " + path + ": " + out.geterror());
  });
}

}  // namespace

void detail::write_encoded_image(const std::string& path, const std::function<void(OIIO::ImageOutput& out)>& encode) {
  auto out = OIIO::ImageOutput::create(path);
  if (!out) throw std::runtime_error("cannot write " + path + ": " + OIIO::geterror());
  if (!out->supports("ioproxy")) throw std::runtime_error("cannot write " + path + ": this OpenImageIO cannot encode it in memory");
  std::vector<unsigned char> encoded;
  OIIO::Filesystem::IOVecOutput proxy(encoded);
  if (!out->set_ioproxy(&proxy)) throw std::runtime_error("cannot write " + path + ": " + out->geterror());
  encode(*out);
  out.reset();
  write_bytes_atomically(path, encoded);
}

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
    write_pixels(path, w, h, OIIO::TypeDesc::UINT8, px.data(), alpha);
    return;
  }
  std::vector<float> px(size_t(w) * h * 4);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const Rgba c = fb.color(x, y);
      std::copy(c.begin(), c.end(), px.begin() + (size_t(h - 1 - y) * w + x) * 4);
    }
  write_pixels(path, w, h, OIIO::TypeDesc::FLOAT, px.data(), alpha);
}

void write_rgba8_image(const std::vector<uint8_t>& rgba, int width, int height, const std::string& path, bool alpha) {
  if (rgba.size() != size_t(width) * height * 4) throw std::invalid_argument("write_rgba8_image: size mismatch");
  write_pixels(path, width, height, OIIO::TypeDesc::UINT8, rgba.data(), alpha);
}

ImageF read_image(const std::string& path) {
  // Keep straight alpha as stored (no premultiplication on read).
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  auto in = OIIO::ImageInput::open(path, &config);
  if (!in) throw std::runtime_error("cannot read " + path + ": " + OIIO::geterror());
  const OIIO::ImageSpec& spec = in->spec();
  if (spec.width < 1 || spec.height < 1 || spec.nchannels < 1 || spec.width > 65536 || spec.height > 65536)
    throw std::runtime_error("cannot read " + path + ": bad image size");
  std::vector<float> raw(size_t(spec.width) * spec.height * spec.nchannels);
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, raw.data()))
    throw std::runtime_error("cannot read " + path + ": " + in->geterror());
  ImageF img;
  img.width = spec.width;
  img.height = spec.height;
  img.rgba.resize(size_t(spec.width) * spec.height * 4);
  const int nc = spec.nchannels;
  for (size_t i = 0; i < size_t(spec.width) * spec.height; ++i) {
    const float* s = &raw[i * nc];
    float* d = &img.rgba[i * 4];
    d[0] = s[0];
    d[1] = nc >= 3 ? s[1] : s[0];
    d[2] = nc >= 3 ? s[2] : s[0];
    d[3] = nc == 4 ? s[3] : (nc == 2 ? s[1] : 1.0f);
  }
  return img;
}

}  // namespace refsplat
