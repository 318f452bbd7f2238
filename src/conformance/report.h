// A suite check's report: one self-contained HTML page (images inline,
// failures first) and a JUnit XML file for CI systems.
#pragma once

#include <string>

#include "conformance/suite.h"

namespace refsplat::conformance {

// `renderer` names what made the candidates ("refsplat-gl: llvmpipe (EGL)",
// "images from DIR"). Both written atomically; throw std::runtime_error on
// a failed write.
void write_report_html(const SuiteResult& r, const std::string& renderer, const std::string& path);
void write_junit_xml(const SuiteResult& r, const std::string& renderer, const std::string& path);

// The same results as data: per case the verdict, the problem, the largest
// error in steps and the shares of pixels over 1 and 3 steps.
void write_results_json(const SuiteResult& r, const std::string& renderer, const std::string& path);

// The order the report shows the cases in: failures, then warnings, then
// passes, each in the manifest's order. Indices into r.cases.
std::vector<size_t> report_order(const SuiteResult& r);

}  // namespace refsplat::conformance
