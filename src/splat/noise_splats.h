// Noise Splats (thesis chapter 8): the scene's scalar volume-rendered with
// footprint-textured splats whose textures carry noise (white noise in the
// opacity, MODULATE env) or dots (an intensity mask, BLEND env with the dot
// colour). A second scalar picks the texture's row, how much noise; the
// column is drawn from the splat's own random stream, once (a pattern fixed
// in space) or every frame (the "sparkle" of 8.3, repeating after the loop
// length). A third field may colour the dots (8.4). With icons, the
// textures also carry the Textured Splats' vector icons (8.4, figure 8-23).
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "raster/drawlist.h"
#include "scene/technique_params.h"
#include "splat/noise_table.h"
#include "splat/technique.h"
#include "splat/vector_icons.h"
#include "volume/colormap.h"
#include "volume/field.h"
#include "volume/splat_points.h"

namespace refsplat {

// The row of a noise value: (v - lo) / (hi - lo) clamped to [0, 1] and
// rounded to the nearest of rows 0 .. rows - 1 (a constant range: row 0).
int noise_row(float value, float lo, float hi, int rows);
// The column of a splat at a frame: a uniform pick from its random stream,
// the (frame mod loop)-th draw when sparkling, else the first.
int noise_column(uint64_t seed, uint64_t node_id, int frame, int columns, bool sparkle, int loop_length);

// The combined table of 8.4: foreshortening x noise row x phase, the
// intensity the larger of the icons' and the dots' (the dots a row's
// pattern, column = phase mod columns), alpha the footprint. Dot generators
// only; the icon table sets the resolution and extent.
class CombinedNoiseTable {
 public:
  CombinedNoiseTable(const Kernel& kernel, const IconTableParams& icons, NoiseTableSpec noise);
  const IconTableParams& icon_spec() const { return icons_.spec(); }
  const NoiseTable& noise() const { return noise_; }
  const std::shared_ptr<const Texture>& shared_texture(int foreshortening, int row, int phase) const;

 private:
  IconTable icons_;
  NoiseTable noise_;
  std::vector<std::shared_ptr<const Texture>> textures_;
};

class NoiseSplatTechnique {
 public:
  static NoiseSplatTechnique prepare(const TechniqueInputs& in, Selection& selection);
  size_t emit(DrawList& dl, const FrameInputs& frame) const;

 private:
  const Field* density_ = nullptr;
  const TransferFunction* tf_ = nullptr;
  const Field* noise_field_ = nullptr;
  std::pair<float, float> noise_range_{0, 1};
  const Field* color_field_ = nullptr;
  std::shared_ptr<const TransferFunction> color_tf_;
  const Field* vectors_ = nullptr;  // icons only
  NoiseParams params_;
  double splat_size_ = 1, extent_ = 1;
  float opacity_scale_ = 1;
  std::shared_ptr<const NoiseTable> table_;
  std::shared_ptr<const CombinedNoiseTable> combined_;
};

}  // namespace refsplat
