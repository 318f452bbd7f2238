// The interfaces of io's two plugins (private to src/io). OpenImageIO and
// libnetcdf bring some 250 shared libraries with them, whose loading and
// relocation took 0.19 s of every start (refsplat --help). They are linked
// into plugins that io loads the first time a command needs them
// (plugin_loader.cpp): a PNG render, info and --help load neither.
//
// The plugins are built from the same sources at the same time, so the
// tables are plain C++; each has a version that must match. Files are
// written by the host (write_bytes_atomically, so that a full disk and
// Ctrl-C are handled in one place): the plugins encode into memory.
#pragma once

#include <cstdint>
#include <span>
#include <utility>
#include <string>
#include <vector>

#include "io/image_compare.h"
#include "io/image_io.h"
#include "io/volume_file.h"

namespace refsplat::detail {

constexpr int kPluginApiVersion = 2;  // 2: ImageF::file_channels

using WriteBytesFn = void (*)(const std::string& path, std::span<const uint8_t> bytes);

struct ImagePluginApi {
  int version;
  // Interleaved top-down RGBA pixels (uint8, or float when is_float) as an
  // image file's bytes, RGB when !alpha; the format from path's extension.
  std::vector<uint8_t> (*encode_pixels)(const std::string& path, int width, int height, bool is_float,
                                        const void* pixels, bool alpha);
  ImageF (*read_image)(const std::string& path);
  std::vector<uint8_t> (*encode_gif)(const std::vector<std::vector<uint8_t>>& rgba_frames, int width, int height,
                                     double fps, const std::string& path);
  // Panels as top-down RGBA of one size, with their labels.
  std::vector<uint8_t> (*encode_contact_sheet)(const std::vector<std::pair<std::string, std::vector<uint8_t>>>& panels,
                                               int width, int height, int columns, const std::string& title,
                                               const std::string& path);
  CompareResult (*compare_images)(const ImageF& a, const ImageF& b, double threshold);
};

struct NetcdfPluginApi {
  int version;
  TimeSeries (*read_file)(const std::string& path, const VolumeReadOptions& options);
  TimeSeries (*read_memory)(const uint8_t* data, size_t size, const std::string& name, const VolumeReadOptions& options);
  void (*write_file)(const TimeSeries& ts, const std::string& path);
};

// Loaded on first use; throw std::runtime_error saying which plugin could
// not be found or loaded, where it was looked for, and why.
const ImagePluginApi& image_plugin();
const NetcdfPluginApi& netcdf_plugin();

}  // namespace refsplat::detail

// What each plugin exports (C linkage, so dlsym finds it by this name).
extern "C" const refsplat::detail::ImagePluginApi* refsplat_image_plugin();
extern "C" const refsplat::detail::NetcdfPluginApi* refsplat_netcdf_plugin();
