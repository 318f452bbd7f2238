#include "scene/scene.h"

#include "scene/hair_params.h"

namespace refsplat {

std::vector<SceneField> scene_field_names(const Scene& s, const std::string& vector) {
  std::vector<SceneField> out{{"scalar", s.scalar}};
  if (!vector.empty()) out.push_back({"vector", vector});
  if (!s.icon_color_by.empty()) out.push_back({"textured.icon_color_by", s.icon_color_by});
  if (const auto iso = scene_isosurface(s)) out.push_back({s.isosurface ? "opaque.isosurface.field" : "hairs.contour", iso->field});
  if (s.technique == Technique::HairSplats) {
    out.push_back({s.hairs.normal.empty() ? "hairs.normal (the default)" : "hairs.normal", hair_normal_field(s, vector)});
    out.push_back({s.hairs.vector.empty() ? "hairs.vector (the default)" : "hairs.vector", hair_vector_field(s, vector)});
    if (s.hairs.contour) out.push_back({"hairs.contour", s.scalar + "_gradient"});
  }
  if (s.technique == Technique::NoiseSplats) {
    if (!s.noise.field.empty()) out.push_back({"noise.field", s.noise.field});
    if (!s.noise.color_by.empty()) out.push_back({"noise.color_by", s.noise.color_by});
  }
  return out;
}

bool scene_uses_vector(const Scene& s) {
  switch (s.technique) {
    case Technique::Scalar:
      return false;
    case Technique::NoiseSplats:
      return s.noise.icons;
    case Technique::LineBundles:
    case Technique::TexturedSplats:
    case Technique::HairSplats:
      return true;
  }
  return false;
}

std::optional<IsosurfaceParams> scene_isosurface(const Scene& s) {
  if (s.isosurface) return s.isosurface;
  if (s.technique == Technique::HairSplats && s.hairs.contour && s.hairs.draw_surface)
    return IsosurfaceParams{s.scalar, float(*s.hairs.contour), s.hairs.surface_color};
  return std::nullopt;
}

}  // namespace refsplat
