// NRRD (teem's format) for the common cases: 3D scalars and 3-component
// vectors (the component axis first), raw, gzip and ascii encodings, either
// endianness, spacings or axis-aligned space directions, space origin,
// attached or detached data.
#include <zlib.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <sstream>

#include "io/atomic_file.h"
#include "io/mapped_file_p.h"
#include "io/reader_util_p.h"
#include "io/volume_file.h"

namespace refsplat {

using io_detail::decode;
using io_detail::fail;
using io_detail::Sample;
using io_detail::sample_size;

namespace {

Sample nrrd_type(const std::string& name, std::string t) {
  for (char& c : t) c = char(std::tolower(static_cast<unsigned char>(c)));
  if (t == "uchar" || t == "unsigned char" || t == "uint8" || t == "uint8_t") return Sample::U8;
  if (t == "signed char" || t == "int8" || t == "int8_t" || t == "char") return Sample::I8;
  if (t == "ushort" || t == "unsigned short" || t == "uint16" || t == "uint16_t" || t == "unsigned short int") return Sample::U16;
  if (t == "short" || t == "int16" || t == "int16_t" || t == "short int" || t == "signed short") return Sample::I16;
  if (t == "uint" || t == "unsigned int" || t == "uint32" || t == "uint32_t") return Sample::U32;
  if (t == "int" || t == "int32" || t == "int32_t" || t == "signed int") return Sample::I32;
  if (t == "ulonglong" || t == "uint64" || t == "uint64_t" || t == "unsigned long long") return Sample::U64;
  if (t == "longlong" || t == "int64" || t == "int64_t" || t == "long long") return Sample::I64;
  if (t == "float") return Sample::F32;
  if (t == "double") return Sample::F64;
  fail(name, "unsupported NRRD type '" + t + "'");
}

// Inflates gzip data of `expected` bytes, handing them to `take` in pieces
// of whole samples of `sample` bytes (a window keeps only its own: the
// whole volume is never held decompressed).
template <class Take>
void gunzip(const std::string& name, const uint8_t* p, size_t n, size_t expected, size_t sample, Take&& take) {
  constexpr size_t kPiece = size_t(1) << 20;
  std::vector<uint8_t> out(std::min(expected, kPiece) + sample);
  z_stream z{};
  if (inflateInit2(&z, 16 + MAX_WBITS) != Z_OK) fail(name, "cannot start gzip decompression");
  z.next_in = const_cast<uint8_t*>(p);
  z.avail_in = uInt(std::min<size_t>(n, 0xffffffffu));
  size_t got = 0, carried = 0;  // carried: a sample's first bytes, kept for the next piece
  int r = Z_OK;
  while (got < expected && r == Z_OK) {
    const size_t want = std::min(out.size() - carried, expected - got);
    z.next_out = out.data() + carried;
    z.avail_out = uInt(want);
    r = inflate(&z, Z_NO_FLUSH);
    const size_t piece = want - z.avail_out;
    if (piece == 0) break;  // no progress: the input ran out
    got += piece;
    const size_t whole = (carried + piece) / sample * sample;
    try {
      take(out.data(), whole);
    } catch (...) {
      inflateEnd(&z);
      throw;
    }
    carried = carried + piece - whole;
    std::memmove(out.data(), out.data() + whole, carried);
  }
  inflateEnd(&z);
  if ((r != Z_STREAM_END && r != Z_BUF_ERROR && r != Z_OK) || got != expected)
    fail(name, "gzip data is corrupt or shorter than the header says");
}

std::vector<double> numbers_in(const std::string& s) {
  std::vector<double> v;
  std::string t;
  for (char c : s) {
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '+' || c == 'e' || c == 'E')
      t += c;
    else if (!t.empty()) {
      v.push_back(std::strtod(t.c_str(), nullptr));
      t.clear();
    }
  }
  if (!t.empty()) v.push_back(std::strtod(t.c_str(), nullptr));
  return v;
}

}  // namespace

TimeSeries read_nrrd(const uint8_t* data, size_t size, const std::string& name, const std::string& dir, const ReadPart& part) {
  size_t at = 0;
  auto line = [&](std::string& s) {
    if (at >= size) return false;
    s.clear();
    while (at < size && data[at] != '\n') s += char(data[at++]);
    if (at < size) ++at;
    if (!s.empty() && s.back() == '\r') s.pop_back();
    return true;
  };
  std::string s;
  if (!line(s) || s.rfind("NRRD000", 0) != 0) fail(name, "not a NRRD file (no NRRD000x magic)");
  std::string type, encoding = "raw", endian = "little", data_file;
  int dimension = 0;
  std::vector<int64_t> sizes;
  std::vector<double> spacings;
  std::vector<std::vector<double>> directions;
  std::vector<double> origin;
  int64_t line_skip = 0, byte_skip = 0;
  while (line(s)) {
    if (s.empty()) break;  // the header's end; attached data follows
    if (s[0] == '#') continue;
    if (s.find(":=") != std::string::npos) continue;  // key/value pairs
    const size_t colon = s.find(": ");
    if (colon == std::string::npos) fail(name, "malformed header line '" + s + "'");
    std::string key = s.substr(0, colon), val = s.substr(colon + 2);
    for (char& c : key) c = char(std::tolower(static_cast<unsigned char>(c)));
    if (key == "type") type = val;
    else if (key == "dimension") dimension = std::atoi(val.c_str());
    else if (key == "sizes") {
      std::istringstream is(val);
      int64_t v;
      while (is >> v) sizes.push_back(v);
    } else if (key == "encoding") encoding = val;
    else if (key == "endian") endian = val;
    else if (key == "spacings") {
      std::istringstream is(val);
      std::string w;
      while (is >> w) spacings.push_back(std::strtod(w.c_str(), nullptr));  // "nan" for the component axis
    }
    else if (key == "space directions") {
      std::istringstream is(val);
      std::string part;
      while (is >> part) directions.push_back(part == "none" ? std::vector<double>{} : numbers_in(part));
    } else if (key == "space origin") origin = numbers_in(val);
    else if (key == "data file" || key == "datafile") data_file = val;
    else if (key == "line skip" || key == "lineskip") line_skip = std::atoll(val.c_str());
    else if (key == "byte skip" || key == "byteskip") byte_skip = std::atoll(val.c_str());
  }
  if (type.empty()) fail(name, "no type field");
  const Sample st = nrrd_type(name, type);
  if (dimension != int(sizes.size())) fail(name, "dimension and sizes disagree");
  int comps = 1;
  std::array<int64_t, 3> d{1, 1, 1};
  if (dimension == 3) {
    d = {sizes[0], sizes[1], sizes[2]};
  } else if (dimension == 4 && sizes[0] == 3) {
    comps = 3;
    d = {sizes[1], sizes[2], sizes[3]};
  } else {
    fail(name, "only 3D scalars and 3-component vectors (sizes 3 X Y Z) are supported");
  }
  io_detail::check_dims(name, d[0], d[1], d[2], comps, part);
  const size_t count = size_t(d[0] * d[1] * d[2] * comps);
  const size_t bytes = count * sample_size(st);

  // Spacing: "spacings", or the norms of axis-aligned space directions.
  glm::dvec3 sp(1), org(0);
  const int first = comps == 3 ? 1 : 0;
  if (int(spacings.size()) == dimension)
    for (int a = 0; a < 3; ++a) sp[a] = std::isfinite(spacings[size_t(first + a)]) ? spacings[size_t(first + a)] : 1.0;
  if (int(directions.size()) == dimension)
    for (int a = 0; a < 3; ++a) {
      const auto& v = directions[size_t(first + a)];
      double l = 0;
      for (double x : v) l += x * x;
      if (l > 0) sp[a] = std::sqrt(l);
    }
  for (int a = 0; a < 3 && a < int(origin.size()); ++a) org[a] = origin[size_t(a)];
  const std::shared_ptr<const Grid> grid = io_detail::regular_grid(name, d, org, sp);
  if (part.grid_only) return io_detail::grid_alone(grid);
  const io_detail::PointWindow keep(name, {d[0], d[1], d[2]}, part.window);

  // The data: attached after the blank line, or in a detached file (mapped
  // for a window, whose rows alone are read).
  std::vector<uint8_t> detached;
  std::optional<io_detail::MappedFile> mapped;
  const uint8_t* p = data + at;
  size_t n = size - at;
  if (!data_file.empty()) {
    const std::filesystem::path f = std::filesystem::path(data_file).is_absolute() ? std::filesystem::path(data_file)
                                                                                   : std::filesystem::path(dir) / data_file;
    try {
      if (keep.windowed())
        mapped.emplace(f.string());
      else
        detached = read_file_bytes(f.string());
    } catch (const std::exception& e) {
      fail(name, std::string("detached data: ") + e.what());
    }
    p = mapped ? mapped->data() : detached.data();
    n = mapped ? mapped->size() : detached.size();
  }
  // Bounded by the data, not by the count: a huge "line skip" once hung the
  // reader (found by fuzzing).
  for (int64_t i = 0; i < line_skip; ++i) {
    if (n == 0) fail(name, "line skip beyond the data");
    while (n > 0 && *p != '\n') ++p, --n;
    if (n > 0) ++p, --n;
  }
  if (byte_skip == -1) {
    // teem's convention: the data are the last bytes of the file (raw only).
    if (encoding != "raw") fail(name, "byte skip -1 needs raw encoding");
    if (n < bytes) fail(name, "truncated: " + std::to_string(bytes) + " bytes of data needed, " + std::to_string(n) + " present");
    p += n - bytes;
    n = bytes;
  } else if (byte_skip < 0) {
    fail(name, "byte skip must be >= 0 or -1");
  } else if (byte_skip > 0) {
    if (size_t(byte_skip) > n) fail(name, "byte skip beyond the data");
    p += byte_skip;
    n -= size_t(byte_skip);
  }
  std::vector<float> values;
  const bool big = endian == "big";
  if (encoding == "raw") {
    if (n < bytes) fail(name, "truncated: " + std::to_string(bytes) + " bytes of data needed, " + std::to_string(n) + " present");
    values = keep.decode_binary(p, st, big, comps);
  } else if (encoding == "gzip" || encoding == "gz") {
    io_detail::PointWindow::Sink sink(keep, comps);
    gunzip(name, p, n, bytes, sample_size(st), [&](const uint8_t* b, size_t k) {
      for (size_t i = 0; i < k; i += sample_size(st)) sink.keep(decode(b + i, st, big));
    });
    values = sink.take();
  } else if (encoding == "ascii" || encoding == "text" || encoding == "txt") {
    std::string text(reinterpret_cast<const char*>(p), n);
    std::istringstream is(text);
    io_detail::PointWindow::Sink sink(keep, comps);
    for (size_t i = 0; i < count; ++i) {
      double v;
      if (!(is >> v)) fail(name, "fewer ascii values than the sizes say");
      sink.keep(v);
    }
    values = sink.take();
  } else {
    fail(name, "unsupported encoding '" + encoding + "' (raw, gzip, ascii)");
  }
  std::unique_ptr<Volume> vol;
  try {
    vol = std::make_unique<Volume>(keep.grid(*grid));
    std::vector<float> f = std::move(values);
    if (comps == 1)
      vol->add_scalar("data", std::move(f));
    else
      vol->add_vector("data", std::move(f));
  } catch (const std::invalid_argument& e) {
    fail(name, e.what());
  }
  return io_detail::single_step(std::move(*vol));
}

void write_nrrd(const Volume& v, const std::string& field, const std::string& path, bool gzip) {
  const Field& f = v.field(field);
  const Grid& g = v.grid();
  if (!g.is_regular()) throw std::invalid_argument("NRRD output needs a regular grid");
  std::ostringstream h;
  h.precision(17);
  h << "NRRD0004\n# written by refsplat\ntype: float\n";
  if (f.kind == FieldKind::Scalar)
    h << "dimension: 3\nsizes: " << g.dim(0) << ' ' << g.dim(1) << ' ' << g.dim(2) << "\nspacings:";
  else
    h << "dimension: 4\nsizes: 3 " << g.dim(0) << ' ' << g.dim(1) << ' ' << g.dim(2) << "\nspacings: nan";
  for (int a = 0; a < 3; ++a) h << ' ' << (g.dim(a) > 1 ? g.coord(a, 1) - g.coord(a, 0) : 1.0);
  h << "\nspace origin: (" << g.coord(0, 0) << ',' << g.coord(1, 0) << ',' << g.coord(2, 0) << ")\nendian: little\nencoding: "
    << (gzip ? "gzip" : "raw") << "\n\n";
  std::string out = h.str();
  std::vector<uint8_t> raw(f.data.size() * 4);
  std::memcpy(raw.data(), f.data.data(), raw.size());  // little-endian hosts
  if (gzip) {
    z_stream z{};
    deflateInit2(&z, 6, Z_DEFLATED, 16 + MAX_WBITS, 8, Z_DEFAULT_STRATEGY);
    std::vector<uint8_t> packed(deflateBound(&z, uLong(raw.size())) + 32);
    z.next_in = raw.data();
    z.avail_in = uInt(raw.size());
    z.next_out = packed.data();
    z.avail_out = uInt(packed.size());
    deflate(&z, Z_FINISH);
    packed.resize(packed.size() - z.avail_out);
    deflateEnd(&z);
    raw = std::move(packed);
  }
  std::vector<uint8_t> bytes(out.begin(), out.end());
  bytes.insert(bytes.end(), raw.begin(), raw.end());
  write_bytes_atomically(path, bytes);
}

}  // namespace refsplat
