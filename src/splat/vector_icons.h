// Vector-icon textures for Textured Splats (thesis 6.2, 6.4, 6.5): small
// smooth icons (a round head and a tapering tail) placed at random in the
// texture, all pointing along +u, wrapped around u as on a cylinder and
// windowed to fade out near the v edges. A table of them: icon length grows
// along the foreshortening axis, and each animation phase is the previous
// one cyclically shifted along u.
#pragma once

#include <cstdint>
#include <vector>

#include "raster/texture.h"
#include "splat/kernels.h"

namespace refsplat {

struct IconTableSpec {
  int resolution = 32;          // texels per side
  double extent = 2.1;          // half-width of the texture in grid units (the footprint ends at 1.56)
  int foreshortening = 10;      // rows: icon lengths from short (vector towards the eye) to full
  int phases = 16;              // columns: cyclic shifts along u; resolution must be a multiple
  int icons = 7;                // icons per texture
  double head_radius = 0.035;   // in texture units (u, v in [0, 1])
  double min_length = 0.05, max_length = 0.3;  // tail length of the shortest and longest icons
  double window = 0.2;          // the fade-out band at the v edges
  TexelType type = TexelType::U8;
  uint64_t seed = 1;
};

enum class IconTextureKind {
  IconsAndFootprint,  // opacity = max(footprint, icons), intensity = icons (VandS, VecCloud; BLEND env)
  IconsOnly,          // opacity = intensity = icons (Vectors; MODULATE env)
};

class IconTable {
 public:
  IconTable(const Kernel& kernel, const IconTableSpec& spec, IconTextureKind kind);
  const IconTableSpec& spec() const { return spec_; }
  // The texture of (foreshortening row, phase); phase is taken mod phases.
  const Texture& texture(int row, int phase) const;
  // Float images of the two channels before quantisation, for tests.
  const std::vector<float>& intensity(int row, int phase) const;
  const std::vector<float>& opacity(int row, int phase) const;
  // The footprint channel alone (F / F(0)) on the same texel grid.
  const std::vector<float>& footprint() const { return footprint_; }

 private:
  IconTableSpec spec_;
  std::vector<Texture> textures_;  // row-major: row * phases + phase
  std::vector<std::vector<float>> intensity_, opacity_;
  std::vector<float> footprint_;
};

}  // namespace refsplat
