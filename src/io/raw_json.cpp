// Raw binary volumes described by a small JSON header:
//   {"data": "density.raw", "dims": [64, 64, 32], "spacing": [1, 1, 2], "origin": [0, 0, 0],
//    "type": "float32", "endianness": "little", "components": 1, "name": "density", "fill_value": -999}
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "io/atomic_file.h"
#include "io/mapped_file_p.h"
#include "io/reader_util_p.h"
#include "io/volume_file.h"

namespace refsplat {

using io_detail::decode;
using io_detail::fail;
using io_detail::Sample;
using io_detail::sample_size;

TimeSeries read_raw_json(const std::string& text, const std::string& name, const std::string& dir, const ReadPart& part) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    fail(name, std::string("not valid JSON: ") + e.what());
  }
  if (!j.is_object()) fail(name, "the header must be a JSON object");
  for (auto it = j.begin(); it != j.end(); ++it) {
    static const char* known[] = {"data", "dims", "spacing", "origin", "type", "endianness", "components", "name", "fill_value"};
    if (std::find_if(std::begin(known), std::end(known), [&](const char* k) { return it.key() == k; }) == std::end(known))
      fail(name, "unknown key '" + it.key() + "'");
  }
  auto vec3 = [&](const char* key, glm::dvec3 def) {
    if (!j.contains(key)) return def;
    const auto& v = j[key];
    if (!v.is_array() || v.size() != 3 || !v[0].is_number() || !v[1].is_number() || !v[2].is_number())
      fail(name, std::string(key) + " must be an array of 3 numbers");
    return glm::dvec3(v[0].get<double>(), v[1].get<double>(), v[2].get<double>());
  };
  if (!j.contains("data") || !j["data"].is_string()) fail(name, "'data' (the raw file) is required");
  if (!j.contains("dims") || !j["dims"].is_array() || j["dims"].size() != 3) fail(name, "'dims' must be [nx, ny, nz]");
  int64_t d[3];
  for (int a = 0; a < 3; ++a) {
    if (!j["dims"][size_t(a)].is_number_integer()) fail(name, "dims must be integers");
    d[a] = j["dims"][size_t(a)].get<int64_t>();
  }
  const int comps = j.value("components", 1);
  if (comps != 1 && comps != 3) fail(name, "components must be 1 or 3");
  io_detail::check_dims(name, d[0], d[1], d[2], comps, part);
  const std::string type = j.value("type", "float32");
  const std::pair<const char*, Sample> types[] = {{"uint8", Sample::U8},   {"int8", Sample::I8},   {"uint16", Sample::U16},
                                                  {"int16", Sample::I16},  {"uint32", Sample::U32}, {"int32", Sample::I32},
                                                  {"float32", Sample::F32}, {"float64", Sample::F64}};
  const auto t = std::find_if(std::begin(types), std::end(types), [&](const auto& p) { return type == p.first; });
  if (t == std::end(types)) fail(name, "type '" + type + "' is not one of uint8, int8, uint16, int16, uint32, int32, float32, float64");
  const std::string endian = j.value("endianness", "little");
  if (endian != "little" && endian != "big") fail(name, "endianness must be little or big");
  std::optional<float> fill;
  if (j.contains("fill_value")) {
    if (!j["fill_value"].is_number()) fail(name, "fill_value must be a number");
    fill = j["fill_value"].get<float>();
  }
  const std::shared_ptr<const Grid> grid =
      io_detail::regular_grid(name, {d[0], d[1], d[2]}, vec3("origin", glm::dvec3(0)), vec3("spacing", glm::dvec3(1)));
  if (part.grid_only) return io_detail::grid_alone(grid);
  const io_detail::PointWindow keep(name, {d[0], d[1], d[2]}, part.window);
  // A window's rows are read from the mapped data file; otherwise the
  // file is read whole.
  const std::filesystem::path file = std::filesystem::path(dir) / j["data"].get<std::string>();
  std::vector<uint8_t> raw;
  std::optional<io_detail::MappedFile> mapped;
  try {
    if (keep.windowed())
      mapped.emplace(file.string());
    else
      raw = read_file_bytes(file.string());
  } catch (const std::exception& e) {
    fail(name, e.what());
  }
  const size_t have = mapped ? mapped->size() : raw.size();
  const size_t count = size_t(d[0] * d[1] * d[2] * comps), bytes = count * sample_size(t->second);
  if (have != bytes)
    fail(name, "the data file has " + std::to_string(have) + " bytes, dims and type need " + std::to_string(bytes));
  std::vector<float> f = keep.decode_binary(mapped ? mapped->data() : raw.data(), t->second, endian == "big", comps);
  raw.clear();
  std::unique_ptr<Volume> vol;
  try {
    vol = std::make_unique<Volume>(keep.grid(*grid));
    const std::string field = j.value("name", "data");
    if (comps == 1)
      vol->add_scalar(field, std::move(f), fill);
    else
      vol->add_vector(field, std::move(f), fill);
  } catch (const std::invalid_argument& e) {
    fail(name, e.what());
  }
  return io_detail::single_step(std::move(*vol));
}

void write_raw_json(const Volume& v, const std::string& field, const std::string& path, bool big_endian) {
  const Field& f = v.field(field);
  const Grid& g = v.grid();
  if (!g.is_regular()) throw std::invalid_argument("raw output needs a regular grid");
  const std::filesystem::path p(path);
  const std::string raw_name = p.stem().string() + ".raw";
  std::vector<uint8_t> raw(f.data.size() * 4);
  for (size_t i = 0; i < f.data.size(); ++i) {
    uint8_t b[4];
    std::memcpy(b, &f.data[i], 4);
    for (int k = 0; k < 4; ++k) raw[i * 4 + size_t(k)] = big_endian ? b[3 - k] : b[k];
  }
  write_bytes_atomically((p.parent_path() / raw_name).string(), raw);
  nlohmann::json j;
  j["data"] = raw_name;
  j["dims"] = {g.dim(0), g.dim(1), g.dim(2)};
  j["spacing"] = {g.dim(0) > 1 ? g.coord(0, 1) - g.coord(0, 0) : 1.0, g.dim(1) > 1 ? g.coord(1, 1) - g.coord(1, 0) : 1.0,
                  g.dim(2) > 1 ? g.coord(2, 1) - g.coord(2, 0) : 1.0};
  j["origin"] = {g.coord(0, 0), g.coord(1, 0), g.coord(2, 0)};
  j["type"] = "float32";
  j["endianness"] = big_endian ? "big" : "little";
  j["components"] = f.components();
  j["name"] = f.name;
  const std::string s = j.dump(2) + "\n";
  write_bytes_atomically(path, {reinterpret_cast<const uint8_t*>(s.data()), s.size()});
}

}  // namespace refsplat
