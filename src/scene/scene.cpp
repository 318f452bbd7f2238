#include "scene/scene.h"

#include "scene/hair_params.h"

namespace refsplat {

std::vector<std::string> scene_field_names(const Scene& s, const std::string& vector) {
  std::vector<std::string> out{s.scalar};
  if (!vector.empty()) out.push_back(vector);
  if (!s.icon_color_by.empty()) out.push_back(s.icon_color_by);
  if (const auto iso = scene_isosurface(s)) out.push_back(iso->field);
  if (s.technique == Technique::HairSplats) {
    out.push_back(hair_normal_field(s, vector));
    out.push_back(hair_vector_field(s, vector));
    if (s.hairs.contour) out.push_back(s.scalar + "_gradient");
  }
  return out;
}

std::optional<IsosurfaceParams> scene_isosurface(const Scene& s) {
  if (s.isosurface) return s.isosurface;
  if (s.technique == Technique::HairSplats && s.hairs.contour && s.hairs.draw_surface)
    return IsosurfaceParams{s.scalar, float(*s.hairs.contour), s.hairs.surface_color};
  return std::nullopt;
}

}  // namespace refsplat
