// A data file mapped read-only (private header): a reader that decodes a
// window of a volume touches only the pages its rows are on, so a rank
// reading its bricks reads those bytes from disk and no others.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace refsplat::io_detail {

class MappedFile {
 public:
  // Throws std::runtime_error "cannot open PATH: why".
  explicit MappedFile(const std::string& path);
  ~MappedFile();
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;

  const uint8_t* data() const { return data_; }
  size_t size() const { return size_; }

 private:
  const uint8_t* data_ = nullptr;
  size_t size_ = 0;
};

}  // namespace refsplat::io_detail
