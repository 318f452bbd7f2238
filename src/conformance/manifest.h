// The suite's manifest.json (docs/conformance.md): the suite's version, its
// tolerance classes with what was measured, and per case its files, their
// hashes, the image hashes and the GL state it uses.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "conformance/tolerance.h"

namespace refsplat::conformance {

struct CaseEntry {
  std::string id, set, feature, tolerance;
  std::vector<std::string> gl_state;
  int width = 0, height = 0;
  uint64_t primitives = 0;
  std::map<std::string, std::string> files;        // role ("drawlist", "scene", "png", "exr") -> file name
  std::map<std::string, std::string> file_hashes;  // file name -> FNV-1a 64 of its bytes, 16 hex digits
  std::string unorm8_hash, float_hash;             // the rendered framebuffers' hashes (refsplat render's)
};

struct Manifest {
  int version = 0;
  std::string refsplat_version, set;
  std::vector<ToleranceClass> classes;
  std::vector<CaseEntry> cases;
  const ToleranceClass& tolerance(const CaseEntry& c) const;  // throws std::runtime_error if absent
};

std::string manifest_json(const Manifest& m);
// Throws std::runtime_error naming what is wrong (and the case, where one
// is): not JSON, another suite version, a missing key.
Manifest parse_manifest(const std::string& text);

}  // namespace refsplat::conformance
