#include "io/contact_sheet.h"

#include <stdexcept>

#include "io/atomic_file.h"
#include "io/image_io.h"
#include "io/plugins/plugin_api_p.h"

namespace refsplat {

void write_contact_sheet(const std::vector<Panel>& panels, int columns, const std::string& title,
                         const std::string& path) {
  if (panels.empty() || columns < 1) throw std::runtime_error("a contact sheet needs panels");
  const int w = panels[0].image.width(), h = panels[0].image.height();
  std::vector<std::pair<std::string, std::vector<uint8_t>>> rgba;
  for (const Panel& p : panels) {
    if (p.image.width() != w || p.image.height() != h) throw std::runtime_error("contact sheet panels differ in size");
    rgba.emplace_back(p.label, to_rgba8_top_down(p.image));
  }
  write_bytes_atomically(path, detail::image_plugin().encode_contact_sheet(rgba, w, h, columns, title, path));
}

}  // namespace refsplat
