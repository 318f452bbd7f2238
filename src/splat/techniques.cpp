#include "splat/techniques.h"

#include <stdexcept>
#include <string>

namespace refsplat {

const Field& scene_vector_field(const TechniqueInputs& in) {
  const Field& f = in.volume.field(in.scene.vector);
  if (f.kind != FieldKind::Vector) throw std::invalid_argument("'" + in.scene.vector + "' is not a vector field");
  return f;
}

namespace {

const FieldSummary& whole_summary(const TechniqueInputs& in, const Field& f) {
  const auto it = in.whole->find(f.name);
  if (it == in.whole->end() || it->second.kind != f.kind)
    throw std::logic_error("no summary of the whole volume's '" + f.name + "'");
  return it->second;
}

}  // namespace

std::optional<std::pair<float, float>> whole_value_range(const TechniqueInputs& in, const Field& scalar) {
  return in.whole ? whole_summary(in, scalar).range : value_range(scalar);
}

double whole_largest_magnitude(const TechniqueInputs& in, const Field& vectors) {
  return in.whole ? whole_summary(in, vectors).largest_magnitude : largest_magnitude(vectors);
}

AnyTechnique prepare_technique(const TechniqueInputs& in, Selection& selection) {
  switch (in.scene.technique) {
    case Technique::Scalar:
      return ScalarSplatTechnique::prepare(in, selection);
    case Technique::LineBundles:
      return LineBundleTechnique::prepare(in, selection);
    case Technique::TexturedSplats:
      return TexturedSplatTechnique::prepare(in, selection);
    case Technique::HairSplats:
      return HairSplatTechnique::prepare(in, selection);
    case Technique::NoiseSplats:
      return NoiseSplatTechnique::prepare(in, selection);
  }
  throw std::invalid_argument("unknown technique");
}

}  // namespace refsplat
