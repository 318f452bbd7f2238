#include "io/volume_file.h"

#include <algorithm>
#include <filesystem>

#include "io/atomic_file.h"
#include "io/mapped_file_p.h"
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
  // A window (or the grid alone) maps the file, so that only the window's
  // rows (or the header) are read from it; otherwise it is read whole.
  // (A file cut shorter while mapped would fault: a window's reader is a
  // rank of a job whose data do not change under it.)
  const ReadPart part{options.window, options.grid_only};
  std::optional<io_detail::MappedFile> mapped;
  std::vector<uint8_t> read;
  if (part.window || part.grid_only)
    mapped.emplace(path);
  else
    read = read_file_bytes(path);
  const uint8_t* bytes = mapped ? mapped->data() : read.data();
  const size_t size = mapped ? mapped->size() : read.size();
  TimeSeries ts;
  if (ext == ".vtk")
    ts = read_vtk(bytes, size, path, part);
  else if (ext == ".nrrd" || ext == ".nhdr")
    ts = read_nrrd(bytes, size, path, dir, part);
  else if (ext == ".json")
    ts = read_raw_json(std::string(reinterpret_cast<const char*>(bytes), size), path, dir, part);
  else
    io_detail::fail(path, "unknown volume format '" + ext + "' (.nc, .vtk, .nrrd, .nhdr, .json)");
  if (options.grid_only) return ts;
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
