// The tolerance model: how far a conforming GL implementation may differ
// from refsplat's reference on a case, by feature class, with the reason
// and the numbers measured on Mesa's llvmpipe and softpipe that set it
// (docs/conformance.md, docs/gpu-validation.md).
#pragma once

#include <string>
#include <vector>

namespace refsplat::conformance {

// The share of pixels whose largest channel error exceeds over_lsb 8-bit
// steps fails the case above fail_percent and warns above warn_percent.
struct Limit {
  int over_lsb = 0;
  double fail_percent = 0;
  double warn_percent = 0;
};

// What one driver did on a class's cases: the worst case's largest error
// and shares of pixels over 1 and 3 steps.
struct Measured {
  std::string driver;  // "llvmpipe", "softpipe"
  int max_lsb = 0;
  double over1_percent = 0;
  double over3_percent = 0;
};

struct ToleranceClass {
  std::string name;
  std::string reason;  // what a conforming implementation may do differently
  std::vector<Limit> limits;
  std::vector<Measured> measured;
  std::string source;  // where the measured numbers come from
};

// Every class, in a fixed order.
const std::vector<ToleranceClass>& tolerance_classes();
// Throws std::invalid_argument for an unknown name.
const ToleranceClass& tolerance_class(const std::string& name);

}  // namespace refsplat::conformance
