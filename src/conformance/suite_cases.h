// The conformance suite's cases (docs/conformance.md): each a fixed DrawList
// that exercises one GL rule refsplat implements (set "core"), or one
// technique's typical frame made from a scene file (set "techniques").
// The list, every DrawList and every scene are part of the suite's version:
// a case never changes under its id; a changed case gets a new id.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "raster/drawlist.h"

namespace refsplat::conformance {

// Suite format version, in the manifest; a checker refuses another.
constexpr int kSuiteVersion = 1;

struct SuiteCase {
  std::string id;           // file names: <id>.rsdl, <id>.png, <id>.exr
  std::string set;          // "core" or "techniques"
  std::string feature;      // what it covers, in a sentence
  std::string tolerance;    // its tolerance class (conformance/tolerance.h)
  std::string scene_json;   // the scene file a technique case came from; "" for core cases
  int frame = 0;            // the scene's frame
  std::function<DrawList()> drawlist;  // core cases: builds the DrawList
};

// The cases of a set: "core", "techniques" or "all", in a fixed order.
// Throws std::invalid_argument for another set name.
std::vector<SuiteCase> suite_cases(const std::string& set);

// The GL rule cases (suite_gl_cases.cpp) and the technique frames
// (suite_technique_cases.cpp).
std::vector<SuiteCase> gl_rule_cases();
std::vector<SuiteCase> technique_cases();

// The DrawList a case draws: a core case's own, a technique case's scene
// rendered at its frame (threads: 0 = all cores; the DrawList does not
// depend on it).
DrawList case_drawlist(const SuiteCase& c, int threads = 0);

// The GL state a DrawList's primitives use, one phrase each, sorted:
// "blend SRC_ALPHA ONE_MINUS_SRC_ALPHA", "texture RGBA LINEAR/LINEAR
// REPEAT/REPEAT MODULATE", "depth LESS no write", "lines smooth width 1", ...
std::vector<std::string> gl_state_used(const DrawList& dl);

}  // namespace refsplat::conformance
