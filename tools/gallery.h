// `refsplat gallery TECHNIQUE -o DIR`: contact sheets of the thesis's
// parameter sweeps, one labelled panel per setting.
#pragma once

#include <string>
#include <vector>

namespace refsplat {

std::vector<std::string> gallery_names();
// Writes the sheets into dir (created if missing); returns the files written.
std::vector<std::string> write_gallery(const std::string& technique, const std::string& dir, int panel_size, int threads);

}  // namespace refsplat
