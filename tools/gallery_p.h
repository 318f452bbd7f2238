// What the gallery's technique files share (tools/gallery*.cpp).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "cluster/shard.h"
#include "io/contact_sheet.h"
#include "scene/scene.h"

namespace refsplat {

// A gallery's sheets, in the order its code comes to them: sheet i is
// shard i mod N's (--shard K/N, or mpirun's ranks), and a shard draws only
// its own. Each sheet's code asks take() first and, when it says yes, draws
// its panels and writes the sheet.
class Sheets {
 public:
  Sheets(std::string dir, Shard shard);
  bool take();
  // Writes the sheet take() gave: file name (without .png), title, panels, columns.
  void operator()(const std::string& name, const std::string& title, const std::vector<Panel>& panels, int cols);
  std::vector<std::string> files;  // written so far

 private:
  std::string dir_;
  Shard shard_;
  int next_ = 0;
  bool taken_ = false;
};

// The scene rendered at a frame, labelled.
Panel render_panel(const std::string& label, const Scene& s, int frame = 0);

// A texture channel (n x n floats) as a grey image of size x size pixels,
// enlarged with nearest-neighbour.
Framebuffer channel_image(const std::vector<float>& v, int n, int size);

// The Noise Splats sheets (figures 8-2 to 8-23).
void noise_gallery(int size, int threads, Sheets& sheet);

// The Hair Splats sheets (figures 7-1 to 7-5 and parameter sweeps).
void hair_gallery(int size, int threads, Sheets& sheet);

}  // namespace refsplat
