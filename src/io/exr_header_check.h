// A walk of an OpenEXR file's header before OpenImageIO opens it (private
// to src/io). OpenEXR allocates every attribute at the size its header
// claims: a 200-byte file whose string attribute claimed 2 GB made the
// image fuzzer's reader allocate 2 GB. Here every attribute must fit in the
// bytes the file has, as the NetCDF reader checks its classic header.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace refsplat::detail {

// Throws std::runtime_error "cannot read NAME: ..." when the header (every
// part's, for a multi-part file) has an attribute that does not fit in the
// file, a name without its terminator, or no end. Other checks are left to
// OpenEXR.
void check_exr_header(const uint8_t* data, size_t size, const std::string& name);

}  // namespace refsplat::detail
