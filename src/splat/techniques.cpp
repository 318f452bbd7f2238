#include "splat/techniques.h"

#include <stdexcept>
#include <string>

namespace refsplat {

const Field& scene_vector_field(const TechniqueInputs& in) {
  const Field& f = in.volume.field(in.scene.vector);
  if (f.kind != FieldKind::Vector) throw std::invalid_argument("'" + in.scene.vector + "' is not a vector field");
  return f;
}

std::optional<std::pair<float, float>> whole_value_range(const TechniqueInputs& in, const Field& scalar) {
  return in.whole ? summary_of(*in.whole, scalar).range : value_range(scalar);
}

double whole_largest_magnitude(const TechniqueInputs& in, const Field& vectors) {
  return in.whole ? summary_of(*in.whole, vectors).largest_magnitude : largest_magnitude(vectors);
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
