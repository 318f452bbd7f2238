// Images are encoded in memory and written with write_bytes_atomically()
// (io/atomic_file.h), which checks every write, the sync and the close:
// OpenImageIO's encoders writing to a file themselves did not all report a
// full disk (libpng's did not: a cut PNG and exit 0). Private to src/io.
#pragma once

#include <OpenImageIO/imageio.h>

#include <functional>
#include <string>

namespace refsplat::detail {

// Creates the ImageOutput for path's extension with its I/O going to a
// buffer, calls encode(out, path) to open, write and close it, then writes
// the buffer to path. Throws std::runtime_error naming path.
void write_encoded_image(const std::string& path, const std::function<void(OIIO::ImageOutput& out)>& encode);

}  // namespace refsplat::detail
