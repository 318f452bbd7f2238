// Vector-icon textures for Textured Splats (thesis 6.2, 6.4, 6.5): small
// smooth icons (a round head and a tapering tail) placed at random in the
// texture, all pointing along +u, wrapped around u as on a cylinder and
// windowed to fade out near the v edges. A table of them: icon length grows
// along the foreshortening axis, and each animation phase is the previous
// one cyclically shifted along u.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "raster/texture.h"
#include "scene/technique_params.h"
#include "splat/kernels.h"

namespace refsplat {


enum class IconTextureKind {
  IconsAndFootprint,  // opacity = max(footprint, icons), intensity = icons (VandS, VecCloud; BLEND env)
  IconsOnly,          // opacity = intensity = icons (Vectors; MODULATE env)
};

class IconTable {
 public:
  IconTable(const Kernel& kernel, const IconTableParams& spec, IconTextureKind kind);
  const IconTableParams& spec() const { return spec_; }
  // The texture of (foreshortening row, phase); phase is taken mod phases.
  const Texture& texture(int row, int phase) const { return *shared_texture(row, phase); }
  // The same texture as DrawLists share it (uploaded by pointer, every frame).
  const std::shared_ptr<const Texture>& shared_texture(int row, int phase) const;
  // Float images of the two channels before quantisation, for tests.
  const std::vector<float>& intensity(int row, int phase) const;
  const std::vector<float>& opacity(int row, int phase) const;
  // The footprint channel alone (F / F(0)) on the same texel grid.
  const std::vector<float>& footprint() const { return footprint_; }

 private:
  IconTableParams spec_;
  std::vector<std::shared_ptr<const Texture>> textures_;  // row-major: row * phases + phase
  std::vector<std::vector<float>> intensity_, opacity_;
  std::vector<float> footprint_;
};

}  // namespace refsplat
