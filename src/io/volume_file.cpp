#include "io/volume_file.h"

#include <algorithm>
#include <filesystem>

#include "io/atomic_file.h"
#include "io/reader_util_p.h"

namespace refsplat {

TimeSeries read_netcdf_file(const std::string& path, const VolumeReadOptions& options);

TimeSeries read_volume_file(const std::string& path, const VolumeReadOptions& options) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) io_detail::fail(path, "is a directory, not a data file");
  if (!std::filesystem::exists(path, ec)) io_detail::fail(path, "no such file");
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  const std::string dir = std::filesystem::path(path).parent_path().string();
  if (ext == ".nc" || ext == ".nc4" || ext == ".cdf" || ext == ".netcdf") return read_netcdf_file(path, options);
  const std::vector<uint8_t> bytes = read_file_bytes(path);
  TimeSeries ts;
  if (ext == ".vtk")
    ts = read_vtk(bytes.data(), bytes.size(), path);
  else if (ext == ".nrrd" || ext == ".nhdr")
    ts = read_nrrd(bytes.data(), bytes.size(), path, dir);
  else if (ext == ".json")
    ts = read_raw_json(std::string(bytes.begin(), bytes.end()), path, dir);
  else
    io_detail::fail(path, "unknown volume format '" + ext + "' (.nc, .vtk, .nrrd, .nhdr, .json)");
  if (options.grid_only) {
    ts.steps.clear();
    ts.times.clear();
    return ts;
  }
  if (options.window) {
    try {
      for (Volume& v : ts.steps) v = window_of(v, options.window->lo, options.window->hi);
    } catch (const std::invalid_argument& e) {
      io_detail::fail(path, e.what());
    }
    if (!ts.steps.empty()) ts.grid = ts.steps[0].shared_grid();
    for (Volume& v : ts.steps) {  // one grid for the steps, as the readers give it
      Volume shared(ts.grid);
      for (const Field& f : v.fields()) shared.add(f);
      v = std::move(shared);
    }
  }
  // Keep only the chosen variables.
  if (!options.variables.empty()) {
    for (Volume& v : ts.steps) {
      Volume kept(v.shared_grid());
      for (const std::string& name : options.variables) {
        if (!v.has(name)) io_detail::fail(path, "no variable '" + name + "'");
        kept.add(v.field(name));
      }
      v = std::move(kept);
    }
  }
  return ts;
}

}  // namespace refsplat
