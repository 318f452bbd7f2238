// The names scene files use for the scene's enumerations, both ways. The
// *_from_string functions throw std::invalid_argument listing the known names.
#pragma once

#include <string>
#include <vector>

#include "scene/technique_params.h"

namespace refsplat {

KernelKind kernel_from_string(const std::string& name);  // "crawfis-max", "gaussian", "max-quadratic"
SplatKind splat_kind_from_string(const std::string& s);
OpticalModel optical_model_from_string(const std::string& s);
const char* to_string(KernelKind k);
const char* to_string(SplatKind k);
const char* to_string(OpticalModel m);
// "white-noise", "random-dots", "poisson", "weighted-poisson",
// "dither-threshold", "dither-increment", "stretched".
NoiseGenerator noise_generator_from_string(const std::string& s);
const char* to_string(NoiseGenerator g);
std::vector<std::string> noise_generator_names();

}  // namespace refsplat
