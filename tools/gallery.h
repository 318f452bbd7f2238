// `refsplat gallery TECHNIQUE -o DIR`: contact sheets of the thesis's
// parameter sweeps, one labelled panel per setting.
#pragma once

#include "cluster/shard.h"

#include <string>
#include <vector>

namespace refsplat {

std::vector<std::string> gallery_names();
// Writes the sheets into dir (created if missing); returns the files written.
// A shard writes only its sheets: sheet i, in the gallery's order, is shard
// i mod N's.
std::vector<std::string> write_gallery(const std::string& technique, const std::string& dir, int panel_size, int threads,
                                       Shard shard = {});

}  // namespace refsplat
