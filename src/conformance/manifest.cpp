#include "conformance/manifest.h"

#include <nlohmann/json.hpp>

#include <stdexcept>

#include "conformance/suite_cases.h"

namespace refsplat::conformance {

using Json = nlohmann::ordered_json;  // keys in the order written: the file reads top-down

const ToleranceClass& Manifest::tolerance(const CaseEntry& c) const {
  for (const ToleranceClass& t : classes)
    if (t.name == c.tolerance) return t;
  throw std::runtime_error("case " + c.id + ": the manifest has no tolerance class '" + c.tolerance + "'");
}

std::string manifest_json(const Manifest& m) {
  Json j;
  j["refsplat_suite"] = m.version;
  j["refsplat_version"] = m.refsplat_version;
  j["set"] = m.set;
  j["reference"] = "refsplat's fixed-function raster: <id>.png from an 8-bit framebuffer (a GL read-back), "
                   "<id>.exr from a float one; compare a candidate with the one of its kind";
  Json classes = Json::object();
  for (const ToleranceClass& t : m.classes) {
    Json limits = Json::array();
    for (const Limit& l : t.limits)
      limits.push_back({{"over_lsb", l.over_lsb}, {"fail_percent", l.fail_percent}, {"warn_percent", l.warn_percent}});
    Json measured = Json::object();
    for (const Measured& d : t.measured)
      measured[d.driver] = {{"max_lsb", d.max_lsb}, {"over1_percent", d.over1_percent}, {"over3_percent", d.over3_percent}};
    classes[t.name] = {{"reason", t.reason}, {"limits", limits}, {"measured", measured}, {"source", t.source}};
  }
  j["tolerance_classes"] = classes;
  Json cases = Json::array();
  for (const CaseEntry& c : m.cases) {
    Json files = Json::object(), hashes = Json::object();
    for (const auto& [role, name] : c.files) files[role] = name;
    for (const auto& [name, h] : c.file_hashes) hashes[name] = h;
    cases.push_back({{"id", c.id},
                     {"set", c.set},
                     {"feature", c.feature},
                     {"tolerance", c.tolerance},
                     {"gl_state", c.gl_state},
                     {"size", {c.width, c.height}},
                     {"primitives", c.primitives},
                     {"files", files},
                     {"file_hashes", hashes},
                     {"image_hashes", {{"unorm8", c.unorm8_hash}, {"float", c.float_hash}}}});
  }
  j["cases"] = cases;
  return j.dump(2) + "\n";
}

namespace {

template <typename T>
T get(const Json& j, const char* key, const std::string& where) {
  if (!j.is_object() || !j.contains(key)) throw std::runtime_error(where + ": no \"" + key + "\"");
  try {
    return j.at(key).get<T>();
  } catch (const nlohmann::json::exception&) {
    throw std::runtime_error(where + ": \"" + key + "\" has the wrong type");
  }
}

}  // namespace

Manifest parse_manifest(const std::string& text) {
  Json j;
  try {
    j = Json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw std::runtime_error(std::string("manifest.json is not JSON (") + e.what() + ")");
  }
  Manifest m;
  m.version = get<int>(j, "refsplat_suite", "manifest.json");
  if (m.version != kSuiteVersion)
    throw std::runtime_error("manifest.json is of suite version " + std::to_string(m.version) + "; this refsplat reads version " +
                             std::to_string(kSuiteVersion) + " (export the suite again with this refsplat)");
  m.refsplat_version = get<std::string>(j, "refsplat_version", "manifest.json");
  m.set = get<std::string>(j, "set", "manifest.json");
  const Json classes = get<Json>(j, "tolerance_classes", "manifest.json");
  if (!classes.is_object()) throw std::runtime_error("manifest.json: \"tolerance_classes\" is not an object");
  for (const auto& [name, c] : classes.items()) {
    const std::string where = "manifest.json: tolerance class " + name;
    ToleranceClass t{name, get<std::string>(c, "reason", where), {}, {}, get<std::string>(c, "source", where)};
    const Json limits = get<Json>(c, "limits", where), measured = get<Json>(c, "measured", where);
    if (!limits.is_array() || !measured.is_object()) throw std::runtime_error(where + ": \"limits\" or \"measured\" is malformed");
    for (const Json& l : limits)
      t.limits.push_back({get<int>(l, "over_lsb", where), get<double>(l, "fail_percent", where),
                          get<double>(l, "warn_percent", where)});
    for (const auto& [driver, d] : measured.items())  // a named Json: items() refers into it
      t.measured.push_back({driver, get<int>(d, "max_lsb", where), get<double>(d, "over1_percent", where),
                            get<double>(d, "over3_percent", where)});
    m.classes.push_back(std::move(t));
  }
  const Json cases = get<Json>(j, "cases", "manifest.json");
  if (!cases.is_array()) throw std::runtime_error("manifest.json: \"cases\" is not an array");
  for (size_t i = 0; i < cases.size(); ++i) {
    const Json& c = cases[i];
    CaseEntry e;
    e.id = get<std::string>(c, "id", "manifest.json: case " + std::to_string(i));
    const std::string where = "manifest.json: case " + e.id;
    e.set = get<std::string>(c, "set", where);
    e.feature = get<std::string>(c, "feature", where);
    e.tolerance = get<std::string>(c, "tolerance", where);
    e.gl_state = get<std::vector<std::string>>(c, "gl_state", where);
    const auto size = get<std::vector<int>>(c, "size", where);
    if (size.size() != 2 || size[0] < 1 || size[1] < 1) throw std::runtime_error(where + ": \"size\" is not [width, height]");
    e.width = size[0], e.height = size[1];
    e.primitives = get<uint64_t>(c, "primitives", where);
    e.files = get<std::map<std::string, std::string>>(c, "files", where);
    e.file_hashes = get<std::map<std::string, std::string>>(c, "file_hashes", where);
    const Json ih = get<Json>(c, "image_hashes", where);
    e.unorm8_hash = get<std::string>(ih, "unorm8", where);
    e.float_hash = get<std::string>(ih, "float", where);
    for (const char* role : {"drawlist", "png", "exr"})
      if (!e.files.count(role)) throw std::runtime_error(where + ": no " + role + " file");
    for (const auto& [role, name] : e.files) {
      if (name.find('/') != std::string::npos || name.empty() || name[0] == '.')
        throw std::runtime_error(where + ": the " + role + " file '" + name + "' is not a plain file name");
      if (!e.file_hashes.count(name)) throw std::runtime_error(where + ": no hash for " + name);
    }
    m.tolerance(e);  // the class exists
    m.cases.push_back(std::move(e));
  }
  return m;
}

}  // namespace refsplat::conformance
