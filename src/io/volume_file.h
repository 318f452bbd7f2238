// Reading volumes from files (src/io): NetCDF with the CF conventions, VTK
// legacy, NRRD, and raw binary with a small JSON header. Every reader checks
// sizes against the file before allocating and reports problems as one-line
// std::runtime_error messages naming the file and the problem.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "volume/field.h"

namespace refsplat {

struct VolumeReadOptions {
  // Variables to read; empty reads every variable that has the grid's shape.
  std::vector<std::string> variables;
  // Variables that form a vector field named `vector_name`. When empty, a
  // NetCDF file's wind is found from the CF standard names eastward_wind,
  // northward_wind (and upward_air_velocity, else 0).
  std::vector<std::string> vector_components;
  std::string vector_name = "wind";
  // Time steps [begin, end); end < 0 means to the last.
  int time_begin = 0, time_end = -1;
  // The nodes [lo, hi) of the file's grid alone: the series' grid is then
  // that window of the file's (Grid::window). Only the window's values are
  // read: NetCDF's subarrays, the rows of binary data (the file mapped,
  // the window's pages read); text and gzip data are scanned whole, keeping
  // the window's values (docs/clusters.md).
  struct Window {
    std::array<int, 3> lo, hi;
  };
  std::optional<Window> window;
  // The grid (and z_positive_down) alone, no time steps: no values are
  // read (the header alone, where the data are in a file of their own).
  bool grid_only = false;
};

// The file's format from its extension: .nc/.nc4/.cdf (NetCDF), .vtk, .nrrd
// or .nhdr, .json (raw + JSON header).
TimeSeries read_volume_file(const std::string& path, const VolumeReadOptions& options = {});

// The readers on bytes (for files already in memory and for the fuzzers);
// `dir` resolves detached data files, `name` labels messages. With a
// window, they decode only its points' values (binary data: only their
// rows are read; text and gzip data are scanned whole, keeping the
// window's), and the series' grid is the window's (Grid::window).
// With grid_only, they return the grid and no time steps.
struct ReadPart {
  std::optional<VolumeReadOptions::Window> window;
  bool grid_only = false;
};
TimeSeries read_vtk(const uint8_t* data, size_t size, const std::string& name, const ReadPart& part = {});
TimeSeries read_nrrd(const uint8_t* data, size_t size, const std::string& name, const std::string& dir,
                     const ReadPart& part = {});
TimeSeries read_raw_json(const std::string& header_text, const std::string& name, const std::string& dir,
                         const ReadPart& part = {});
TimeSeries read_netcdf_memory(const uint8_t* data, size_t size, const std::string& name,
                              const VolumeReadOptions& options = {});

// Writers, used by the round-trip tests and for exporting.
void write_vtk(const Volume& v, const std::string& path, bool binary);
void write_nrrd(const Volume& v, const std::string& field, const std::string& path, bool gzip);
void write_raw_json(const Volume& v, const std::string& field, const std::string& path, bool big_endian);
void write_netcdf(const TimeSeries& ts, const std::string& path);

}  // namespace refsplat
