// Helpers shared by the volume readers (private header).
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>

#include "util/memory_limit.h"
#include "io/volume_file.h"
#include "volume/field.h"

namespace refsplat::io_detail {

[[noreturn]] inline void fail(const std::string& name, const std::string& why) {
  throw std::runtime_error(name + ": " + why);
}

// A token from a file as it may stand in a message: bytes that are not
// printable ASCII as \xNN, at most 32 characters (a binary section read as
// text would otherwise print raw bytes to the terminal).
inline std::string printable(const std::string& token) {
  std::string out;
  for (size_t i = 0; i < token.size() && out.size() < 32; ++i) {
    const unsigned char c = static_cast<unsigned char>(token[i]);
    if (c >= 32 && c < 127) {
      out += char(c);
    } else {
      static const char* hex = "0123456789abcdef";
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  if (out.size() >= 32 && token.size() > out.size()) out += "...";
  return out;
}

enum class Sample { U8, I8, U16, I16, U32, I32, U64, I64, F32, F64 };

inline size_t sample_size(Sample s) {
  switch (s) {
    case Sample::U8:
    case Sample::I8:
      return 1;
    case Sample::U16:
    case Sample::I16:
      return 2;
    case Sample::U32:
    case Sample::I32:
    case Sample::F32:
      return 4;
    default:
      return 8;
  }
}

// The value of one sample at p, stored with the given byte order.
inline double decode(const uint8_t* p, Sample s, bool big_endian) {
  uint8_t b[8];
  const size_t n = sample_size(s);
  for (size_t i = 0; i < n; ++i) b[i] = big_endian ? p[n - 1 - i] : p[i];
  switch (s) {
    case Sample::U8:
      return b[0];
    case Sample::I8:
      return int8_t(b[0]);
    case Sample::U16: {
      uint16_t v;
      std::memcpy(&v, b, 2);
      return v;
    }
    case Sample::I16: {
      int16_t v;
      std::memcpy(&v, b, 2);
      return v;
    }
    case Sample::U32: {
      uint32_t v;
      std::memcpy(&v, b, 4);
      return v;
    }
    case Sample::I32: {
      int32_t v;
      std::memcpy(&v, b, 4);
      return v;
    }
    case Sample::U64: {
      uint64_t v;
      std::memcpy(&v, b, 8);
      return double(v);
    }
    case Sample::I64: {
      int64_t v;
      std::memcpy(&v, b, 8);
      return double(v);
    }
    case Sample::F32: {
      float v;
      std::memcpy(&v, b, 4);
      return v;
    }
    case Sample::F64: {
      double v;
      std::memcpy(&v, b, 8);
      return v;
    }
  }
  return 0;
}

// The most values a reader allocates for one volume: 2^31 by default, or
// REFSPLAT_MAX_VOLUME_VALUES (the fuzzers set it low).
inline double max_volume_values() {
  static const double limit = [] {
    const char* v = std::getenv("REFSPLAT_MAX_VOLUME_VALUES");
    const double x = v ? std::strtod(v, nullptr) : 0.0;
    return x > 0 ? x : 2147483648.0;
  }();
  return limit;
}

// Grid dims checked before anything is allocated; the memory is the part's
// to be read (a window's, none for the grid alone).
inline void check_dims(const std::string& name, int64_t nx, int64_t ny, int64_t nz, int64_t components,
                       const ReadPart& part = {}) {
  if (nx < 1 || ny < 1 || nz < 1) fail(name, "dimensions must be positive");
  if (nx > 65536 || ny > 65536 || nz > 65536) fail(name, "a dimension is larger than 65536");
  if (double(nx) * double(ny) * double(nz) * double(components) > max_volume_values())
    fail(name, "the grid is too large (" + std::to_string(nx) + " x " + std::to_string(ny) + " x " + std::to_string(nz) +
                   " x " + std::to_string(components) + " values; REFSPLAT_MAX_VOLUME_VALUES raises the limit)");
  if (part.grid_only) return;
  double points = double(nx) * double(ny) * double(nz);
  if (part.window) {
    points = 1;
    for (int a = 0; a < 3; ++a) points *= double(std::max(0, part.window->hi[size_t(a)] - part.window->lo[size_t(a)]));
  }
  check_memory(4.0 * points * double(components), name + ": the grid's values");
}

// The points a reader keeps of a grid's: all, or a window's
// (VolumeReadOptions::window), so that a rank reading its bricks decodes
// and holds only their values. Points come in the grid's index order, each
// with `comps` samples.
class PointWindow {
 public:
  PointWindow(const std::string& name, std::array<int64_t, 3> dims, const std::optional<VolumeReadOptions::Window>& w)
      : dims_(dims) {
    if (w) {
      for (int a = 0; a < 3; ++a)
        if (w->lo[size_t(a)] < 0 || w->hi[size_t(a)] > dims[size_t(a)] || w->lo[size_t(a)] >= w->hi[size_t(a)])
          fail(name, std::string("the window's nodes [") + std::to_string(w->lo[size_t(a)]) + ", " +
                         std::to_string(w->hi[size_t(a)]) + ") on axis " + "xyz"[a] + " are not within the grid's " +
                         std::to_string(dims[size_t(a)]));
      lo_ = {w->lo[0], w->lo[1], w->lo[2]};
      hi_ = {w->hi[0], w->hi[1], w->hi[2]};
      windowed_ = true;
    } else {
      hi_ = dims;
    }
  }
  bool windowed() const { return windowed_; }
  size_t points() const { return size_t((hi_[0] - lo_[0]) * (hi_[1] - lo_[1]) * (hi_[2] - lo_[2])); }
  // The grid of the kept points.
  Grid grid(const Grid& whole) const {
    return windowed_ ? whole.window({int(lo_[0]), int(lo_[1]), int(lo_[2])}, {int(hi_[0]), int(hi_[1]), int(hi_[2])}) : whole;
  }
  // The kept points' samples from binary data holding every point's: only
  // their rows are read (a mapped file's other pages stay on disk).
  std::vector<float> decode_binary(const uint8_t* p, Sample s, bool big, int comps) const {
    std::vector<float> out;
    out.reserve(points() * size_t(comps));
    const size_t step = sample_size(s) * size_t(comps);
    for (int64_t k = lo_[2]; k < hi_[2]; ++k)
      for (int64_t j = lo_[1]; j < hi_[1]; ++j) {
        const uint8_t* row = p + size_t((k * dims_[1] + j) * dims_[0] + lo_[0]) * step;
        for (size_t n = 0; n < size_t(hi_[0] - lo_[0]) * size_t(comps); ++n)
          out.push_back(float(decode(row + n * sample_size(s), s, big)));
      }
    return out;
  }
  // The kept points' samples from values that come one by one (text,
  // decompressed data): keep() each, in order.
  class Sink {
   public:
    Sink(const PointWindow& w, int comps) : w_(w), comps_(size_t(comps)) { out_.reserve(w.points() * comps_); }
    void keep(double v) {
      if (inside_) out_.push_back(float(v));
      if (++sample_ == comps_) {  // the next point
        sample_ = 0;
        if (++ijk_[0] == w_.dims_[0]) {
          ijk_[0] = 0;
          if (++ijk_[1] == w_.dims_[1]) ijk_[1] = 0, ++ijk_[2];
        }
        inside_ = true;
        for (int a = 0; a < 3; ++a) inside_ = inside_ && ijk_[size_t(a)] >= w_.lo_[size_t(a)] && ijk_[size_t(a)] < w_.hi_[size_t(a)];
      }
    }
    std::vector<float> take() { return std::move(out_); }

   private:
    const PointWindow& w_;
    size_t comps_, sample_ = 0;
    std::array<int64_t, 3> ijk_{0, 0, 0};
    bool inside_ = w_.lo_[0] == 0 && w_.lo_[1] == 0 && w_.lo_[2] == 0;
    std::vector<float> out_;
  };

 private:
  std::array<int64_t, 3> dims_, lo_{0, 0, 0}, hi_;
  bool windowed_ = false;
};

// A regular grid of a file's header; a bad one is the file's error.
inline std::shared_ptr<const Grid> regular_grid(const std::string& name, const std::array<int64_t, 3>& d,
                                                glm::dvec3 origin, glm::dvec3 spacing) {
  try {
    return std::make_shared<const Grid>(Grid::regular({int(d[0]), int(d[1]), int(d[2])}, origin, spacing));
  } catch (const std::invalid_argument& e) {
    fail(name, e.what());
  }
}

// A file's grid alone (VolumeReadOptions::grid_only): no time steps.
inline TimeSeries grid_alone(std::shared_ptr<const Grid> grid) {
  TimeSeries ts;
  ts.grid = std::move(grid);
  return ts;
}

// A file with one time step.
inline TimeSeries single_step(Volume&& v) {
  TimeSeries ts;
  ts.grid = v.shared_grid();
  ts.times = {0.0};
  ts.steps.push_back(std::move(v));
  return ts;
}

}  // namespace refsplat::io_detail
