// NetCDF through its plugin (io/plugins/plugin_api_p.h): libnetcdf and
// HDF5 are loaded the first time a NetCDF file is read or written.
#include "io/plugins/plugin_api_p.h"
#include "io/volume_file.h"

namespace refsplat {

TimeSeries read_netcdf_file(const std::string& path, const VolumeReadOptions& options) {
  return detail::netcdf_plugin().read_file(path, options);
}

TimeSeries read_netcdf_memory(const uint8_t* data, size_t size, const std::string& name,
                              const VolumeReadOptions& options) {
  return detail::netcdf_plugin().read_memory(data, size, name, options);
}

void write_netcdf(const TimeSeries& ts, const std::string& path) { detail::netcdf_plugin().write_file(ts, path); }

}  // namespace refsplat
