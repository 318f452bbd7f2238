// The image plugin (plugin_api_p.h): everything refsplat does through
// OpenImageIO. Images are encoded into memory (an IOVecOutput proxy); the
// host writes the bytes, checking every write.
#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <functional>
#include <stdexcept>

#include "io/image_channels_p.h"
#include "io/plugins/plugin_api_p.h"
#include "util/memory_limit.h"

namespace refsplat::detail {

namespace {

// Creates the ImageOutput for path's extension with its I/O going to a
// buffer and calls encode(out) to open, write and close it.
std::vector<uint8_t> encode(const std::string& path, const std::function<void(OIIO::ImageOutput& out)>& body) {
  auto out = OIIO::ImageOutput::create(path);
  if (!out) throw std::runtime_error("cannot write " + path + ": " + OIIO::geterror());
  if (!out->supports("ioproxy")) throw std::runtime_error("cannot write " + path + ": this OpenImageIO cannot encode it in memory");
  std::vector<unsigned char> encoded;
  OIIO::Filesystem::IOVecOutput proxy(encoded);
  if (!out->set_ioproxy(&proxy)) throw std::runtime_error("cannot write " + path + ": " + out->geterror());
  body(*out);
  out.reset();
  return std::vector<uint8_t>(encoded.begin(), encoded.end());
}

std::vector<uint8_t> encode_pixels(const std::string& path, int width, int height, bool is_float, const void* pixels,
                                   bool alpha) {
  const OIIO::TypeDesc type = is_float ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8;
  return encode(path, [&](OIIO::ImageOutput& out) {
    OIIO::ImageSpec spec(width, height, alpha ? 4 : 3, type);
    spec.attribute("Software", "refsplat");
    // No date: OpenImageIO stamps an EXR (capDate) with the time of the
    // write when none is given, and the same frame must be the same bytes.
    spec.attribute("DateTime", "");
    // The framebuffer holds GL colours with straight (unassociated) alpha;
    // without this OpenImageIO would un-premultiply them on the way out.
    spec.attribute("oiio:UnassociatedAlpha", 1);
    if (!out.open(path, spec)) throw std::runtime_error("cannot write " + path + ": " + out.geterror());
    // Strides of the RGBA source let the writer skip alpha for RGB files.
    const OIIO::stride_t px = OIIO::stride_t(4 * type.size());
    if (!out.write_image(type, pixels, px, px * width))
      throw std::runtime_error("cannot write " + path + ": " + out.geterror());
    if (!out.close()) throw std::runtime_error("cannot write " + path + ": " + out.geterror());
  });
}

ImageF read_image(const std::string& path) {
  // Keep straight alpha as stored (no premultiplication on read).
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  // The reader the extension names, opened as that format only: a file that
  // is not what its name says is refused rather than tried against every
  // format OpenImageIO knows (which took 30 ms a file; a name with no
  // known extension still gets the probe).
  auto in = OIIO::ImageInput::create(path, false, &config);
  OIIO::ImageSpec opened;
  if (in ? !in->open(path, opened, config) : !(in = OIIO::ImageInput::open(path, &config))) {
    const std::string why = in ? in->geterror() : OIIO::geterror();
    throw std::runtime_error("cannot read " + path + ": " + (why.empty() ? std::string("unreadable") : why));
  }
  const OIIO::ImageSpec& spec = in->spec();
  if (spec.width < 1 || spec.height < 1 || spec.nchannels < 1 || spec.width > 65536 || spec.height > 65536)
    throw std::runtime_error("cannot read " + path + ": bad image size");
  check_memory(double(spec.width) * spec.height * (double(spec.nchannels) + 4) * 4,
               "reading " + path + " (" + std::to_string(spec.width) + "x" + std::to_string(spec.height) + ", " +
                   std::to_string(spec.nchannels) + " channels)");
  std::vector<float> raw(size_t(spec.width) * spec.height * spec.nchannels);
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, raw.data()))
    throw std::runtime_error("cannot read " + path + ": " + in->geterror());
  ImageF img;
  img.width = spec.width;
  img.height = spec.height;
  img.rgba.resize(size_t(spec.width) * spec.height * 4);
  img.file_channels = std::min(spec.nchannels, 4);
  detail::expand_to_rgba(raw.data(), spec.nchannels, size_t(spec.width) * spec.height, img.rgba.data());
  return img;
}

std::vector<uint8_t> encode_gif(const std::vector<std::vector<uint8_t>>& frames, int w, int h, double fps,
                                const std::string& path) {
  return encode(path, [&](OIIO::ImageOutput& out) {
    if (!out.supports("multiimage")) throw std::runtime_error("cannot write " + path + ": no animated GIF support");
    OIIO::ImageSpec spec(w, h, 3, OIIO::TypeDesc::UINT8);
    spec.attribute("FramesPerSecond", OIIO::TypeRational, std::vector<int>{int(fps * 1000), 1000}.data());
    spec.attribute("oiio:LoopCount", 0);
    std::vector<OIIO::ImageSpec> specs(frames.size(), spec);
    if (!out.open(path, int(specs.size()), specs.data())) throw std::runtime_error("cannot write " + path + ": " + out.geterror());
    for (size_t f = 0; f < frames.size(); ++f) {
      if (f > 0 && !out.open(path, spec, OIIO::ImageOutput::AppendSubimage))
        throw std::runtime_error("cannot write " + path + ": " + out.geterror());
      const OIIO::stride_t px = 4;
      if (!out.write_image(OIIO::TypeDesc::UINT8, frames[f].data(), px, px * w))
        throw std::runtime_error("cannot write " + path + ": " + out.geterror());
    }
    if (!out.close()) throw std::runtime_error("cannot write " + path + ": " + out.geterror());
  });
}

std::vector<uint8_t> encode_contact_sheet(const std::vector<std::pair<std::string, std::vector<uint8_t>>>& panels,
                                          int w, int h, int columns, const std::string& title, const std::string& path) {
  const int rows = int((panels.size() + size_t(columns) - 1) / size_t(columns));
  const int gap = 4, header = 28;
  const int W = columns * w + (columns + 1) * gap, H = header + rows * h + (rows + 1) * gap;
  OIIO::ImageBuf sheet(OIIO::ImageSpec(W, H, 3, OIIO::TypeDesc::UINT8));
  const float grey[3] = {0.12f, 0.12f, 0.12f};
  OIIO::ImageBufAlgo::fill(sheet, grey);
  const float white[3] = {1, 1, 1};
  // A title that fits the sheet's width (about 0.55 em per character).
  const int title_size = std::max(9, std::min(18, int(double(W - 2 * gap) / (0.55 * double(title.size() + 1)))));
  OIIO::ImageBufAlgo::render_text(sheet, gap, header - 8, title, title_size, "DejaVuSans", white);
  for (size_t n = 0; n < panels.size(); ++n) {
    OIIO::ImageBuf panel(OIIO::ImageSpec(w, h, 4, OIIO::TypeDesc::UINT8), const_cast<uint8_t*>(panels[n].second.data()));
    const int x = gap + int(n % size_t(columns)) * (w + gap), y = header + gap + int(n / size_t(columns)) * (h + gap);
    OIIO::ImageBuf rgb = OIIO::ImageBufAlgo::channels(panel, 3, {});
    OIIO::ImageBufAlgo::paste(sheet, x, y, 0, 0, rgb);
    // The label in a dark band at the panel's top.
    if (!panels[n].first.empty()) {
      OIIO::ImageBufAlgo::fill(sheet, grey, OIIO::ROI(x, x + w, y, y + 20));
      OIIO::ImageBufAlgo::render_text(sheet, x + 4, y + 15, panels[n].first, 13, "DejaVuSans", white);
    }
  }
  return encode(path, [&](OIIO::ImageOutput& out) {
    if (!out.open(path, sheet.spec()) || !sheet.write(&out) || !out.close())
      throw std::runtime_error("cannot write " + path + ": " + (sheet.has_error() ? sheet.geterror() : out.geterror()));
  });
}

OIIO::ImageBuf to_buf(const ImageF& img) {
  OIIO::ImageBuf b(OIIO::ImageSpec(img.width, img.height, 4, OIIO::TypeDesc::FLOAT));
  b.set_pixels(OIIO::ROI(0, img.width, 0, img.height, 0, 1, 0, 4), OIIO::TypeDesc::FLOAT, img.rgba.data());
  return b;
}

CompareResult compare_images(const ImageF& a, const ImageF& b, double threshold) {
  CompareResult r;
  if (a.width != b.width || a.height != b.height) {
    r.size_mismatch = true;
    return r;
  }
  const OIIO::ImageBuf ba = to_buf(a), bb = to_buf(b);
  const auto cr = OIIO::ImageBufAlgo::compare(ba, bb, float(threshold), float(threshold));
  r.mean_error = cr.meanerror;
  r.rms_error = cr.rms_error;
  r.psnr = cr.PSNR;
  r.max_error = cr.maxerror;
  r.max_x = cr.maxx;
  r.max_y = cr.maxy;
  r.max_channel = cr.maxc;
  r.pixels = size_t(a.width) * size_t(a.height);
  r.pixels_over = size_t(cr.nfail);
  return r;
}

}  // namespace

}  // namespace refsplat::detail

extern "C" __attribute__((visibility("default"))) const refsplat::detail::ImagePluginApi* refsplat_image_plugin() {
  using namespace refsplat::detail;
  static const ImagePluginApi api{kPluginApiVersion, &encode_pixels, &read_image, &encode_gif, &encode_contact_sheet,
                                  &compare_images};
  return &api;
}
