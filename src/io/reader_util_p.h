// Helpers shared by the volume readers (private header).
#pragma once

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>

#include "util/memory_limit.h"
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

// Grid dims checked before anything is allocated.
inline void check_dims(const std::string& name, int64_t nx, int64_t ny, int64_t nz, int64_t components) {
  if (nx < 1 || ny < 1 || nz < 1) fail(name, "dimensions must be positive");
  if (nx > 65536 || ny > 65536 || nz > 65536) fail(name, "a dimension is larger than 65536");
  if (double(nx) * double(ny) * double(nz) * double(components) > max_volume_values())
    fail(name, "the grid is too large (" + std::to_string(nx) + " x " + std::to_string(ny) + " x " + std::to_string(nz) +
                   " x " + std::to_string(components) + " values; REFSPLAT_MAX_VOLUME_VALUES raises the limit)");
  check_memory(4.0 * double(nx) * double(ny) * double(nz) * double(components), name + ": the grid's values");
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
