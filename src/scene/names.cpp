#include "scene/names.h"

#include <stdexcept>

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

}  // namespace refsplat
