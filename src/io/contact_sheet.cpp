#include "io/contact_sheet.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <algorithm>
#include <stdexcept>

#include "io/encoded_image_p.h"
#include "io/image_io.h"

namespace refsplat {

void write_contact_sheet(const std::vector<Panel>& panels, int columns, const std::string& title,
                         const std::string& path) {
  if (panels.empty() || columns < 1) throw std::runtime_error("a contact sheet needs panels");
  const int w = panels[0].image.width(), h = panels[0].image.height();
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
    const Framebuffer& fb = panels[n].image;
    if (fb.width() != w || fb.height() != h) throw std::runtime_error("contact sheet panels differ in size");
    const std::vector<uint8_t> rgba = to_rgba8_top_down(fb);
    OIIO::ImageBuf panel(OIIO::ImageSpec(w, h, 4, OIIO::TypeDesc::UINT8), const_cast<uint8_t*>(rgba.data()));
    const int x = gap + int(n % size_t(columns)) * (w + gap), y = header + gap + int(n / size_t(columns)) * (h + gap);
    OIIO::ImageBuf rgb = OIIO::ImageBufAlgo::channels(panel, 3, {});
    OIIO::ImageBufAlgo::paste(sheet, x, y, 0, 0, rgb);
    // The label in a dark band at the panel's top.
    if (!panels[n].label.empty()) {
      OIIO::ImageBufAlgo::fill(sheet, grey, OIIO::ROI(x, x + w, y, y + 20));
      OIIO::ImageBufAlgo::render_text(sheet, x + 4, y + 15, panels[n].label, 13, "DejaVuSans", white);
    }
  }
  detail::write_encoded_image(path, [&](OIIO::ImageOutput& out) {
    if (!out.open(path, sheet.spec()) || !sheet.write(&out) || !out.close())
      throw std::runtime_error("cannot write " + path + ": " + (sheet.has_error() ? sheet.geterror() : out.geterror()));
  });
}

}  // namespace refsplat
