#include "scene/names.h"

#include <stdexcept>
#include <utility>

namespace refsplat {

KernelKind kernel_from_string(const std::string& n) {
  if (n == "crawfis-max") return KernelKind::CrawfisMax;
  if (n == "gaussian") return KernelKind::Gaussian;
  if (n == "max-quadratic") return KernelKind::MaxQuadratic;
  throw std::invalid_argument("unknown kernel '" + n + "' (known: crawfis-max, gaussian, max-quadratic)");
}

const char* to_string(KernelKind k) {
  switch (k) {
    case KernelKind::CrawfisMax:
      return "crawfis-max";
    case KernelKind::Gaussian:
      return "gaussian";
    case KernelKind::MaxQuadratic:
      return "max-quadratic";
  }
  return "?";
}

SplatKind splat_kind_from_string(const std::string& s) {
  if (s == "constant") return SplatKind::Constant;
  if (s == "polygon") return SplatKind::Polygon;
  if (s == "gaussian-mesh") return SplatKind::GaussianMesh;
  if (s == "texture") return SplatKind::Texture;
  throw std::invalid_argument("unknown splat kind '" + s + "' (known: constant, polygon, gaussian-mesh, texture)");
}

OpticalModel optical_model_from_string(const std::string& s) {
  if (s == "over") return OpticalModel::Over;
  if (s == "emission") return OpticalModel::Emission;
  if (s == "absorption") return OpticalModel::Absorption;
  throw std::invalid_argument("unknown optical model '" + s + "' (known: over, emission, absorption)");
}

const char* to_string(SplatKind k) {
  switch (k) {
    case SplatKind::Constant:
      return "constant";
    case SplatKind::Polygon:
      return "polygon";
    case SplatKind::GaussianMesh:
      return "gaussian-mesh";
    case SplatKind::Texture:
      return "texture";
  }
  return "?";
}

const char* to_string(OpticalModel m) {
  switch (m) {
    case OpticalModel::Over:
      return "over";
    case OpticalModel::Emission:
      return "emission";
    case OpticalModel::Absorption:
      return "absorption";
  }
  return "?";
}

namespace {

constexpr std::pair<NoiseGenerator, const char*> kGenerators[] = {
    {NoiseGenerator::WhiteNoise, "white-noise"},    {NoiseGenerator::RandomDots, "random-dots"},
    {NoiseGenerator::Poisson, "poisson"},           {NoiseGenerator::WeightedPoisson, "weighted-poisson"},
    {NoiseGenerator::DitherThreshold, "dither-threshold"}, {NoiseGenerator::DitherIncrement, "dither-increment"},
    {NoiseGenerator::Stretched, "stretched"}};

}  // namespace

NoiseGenerator noise_generator_from_string(const std::string& s) {
  for (const auto& [g, name] : kGenerators)
    if (s == name) return g;
  std::string all;
  for (const auto& [g, name] : kGenerators) all += (all.empty() ? "" : ", ") + std::string(name);
  throw std::invalid_argument("unknown noise generator '" + s + "' (known: " + all + ")");
}

const char* to_string(NoiseGenerator g) {
  for (const auto& [k, name] : kGenerators)
    if (k == g) return name;
  return "?";
}

std::vector<std::string> noise_generator_names() {
  std::vector<std::string> out;
  for (const auto& [g, name] : kGenerators) out.push_back(name);
  return out;
}

}  // namespace refsplat
