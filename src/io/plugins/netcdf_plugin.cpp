// The NetCDF plugin's table (plugin_api_p.h); the reader and writer are
// netcdf.cpp's.
#include "io/plugins/plugin_api_p.h"

namespace refsplat {
TimeSeries read_netcdf_file(const std::string& path, const VolumeReadOptions& options);
}

extern "C" __attribute__((visibility("default"))) const refsplat::detail::NetcdfPluginApi* refsplat_netcdf_plugin() {
  static const refsplat::detail::NetcdfPluginApi api{refsplat::detail::kPluginApiVersion, &refsplat::read_netcdf_file,
                                                     &refsplat::read_netcdf_memory, &refsplat::write_netcdf};
  return &api;
}
