// Image comparison for validation: metrics through OpenImageIO's compare,
// the share of pixels over a threshold, a heat map of the differences, and
// idiff-like verdicts.
#pragma once

#include <string>

#include "io/image_io.h"

namespace refsplat {

struct CompareResult {
  double mean_error = 0;  // mean absolute difference over all channels
  double rms_error = 0;
  double psnr = 0;        // dB; infinite for identical images
  double max_error = 0;
  int max_x = 0, max_y = 0, max_channel = 0;  // where (top-down pixel coordinates)
  size_t pixels = 0, pixels_over = 0;         // pixels with any channel error above the threshold
  bool size_mismatch = false;
};

// Compares colour channels (RGB, and alpha when both images have it).
CompareResult compare_images(const ImageF& a, const ImageF& b, double threshold);

// A heat map of the per-pixel maximum channel error, scaled so that `scale`
// is full red; written as an RGB PNG.
std::vector<uint8_t> heat_map_rgba8(const ImageF& a, const ImageF& b, double scale);  // top-down RGBA8
void write_heat_map(const ImageF& a, const ImageF& b, double scale, const std::string& path);

}  // namespace refsplat
