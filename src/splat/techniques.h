// The closed set of techniques (splat/technique.h describes the seam). A
// new technique is one new file with its type, one alternative here, and
// one case in prepare_technique().
#pragma once

#include <cstddef>
#include <variant>

#include "splat/hair_splats.h"
#include "splat/line_bundles.h"
#include "splat/noise_splats.h"
#include "splat/scalar_splats.h"
#include "splat/technique.h"
#include "splat/textured_splats.h"

namespace refsplat {

using AnyTechnique =
    std::variant<ScalarSplatTechnique, LineBundleTechnique, TexturedSplatTechnique, HairSplatTechnique, NoiseSplatTechnique>;

// The technique the scene names, prepared.
AnyTechnique prepare_technique(const TechniqueInputs& in, Selection& selection);

inline size_t emit(const AnyTechnique& t, DrawList& dl, const FrameInputs& frame) {
  return std::visit([&](const auto& technique) { return technique.emit(dl, frame); }, t);
}

}  // namespace refsplat
