// VTK legacy files: STRUCTURED_POINTS, RECTILINEAR_GRID and STRUCTURED_GRID
// (demoted to its ijk lattice, thesis 2.1), ASCII and BINARY (big-endian),
// POINT_DATA with SCALARS (and LOOKUP_TABLE) and VECTORS, several arrays.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "io/atomic_file.h"
#include "io/reader_util_p.h"
#include "io/volume_file.h"

namespace refsplat {

using io_detail::decode;
using io_detail::fail;
using io_detail::Sample;
using io_detail::sample_size;

namespace {

class VtkParser {
 public:
  VtkParser(const uint8_t* d, size_t n, std::string name) : d_(d), n_(n), name_(std::move(name)) {}

  std::string line() {
    if (at_ >= n_) fail(name_, "unexpected end of file");
    std::string s;
    while (at_ < n_ && d_[at_] != '\n') s += char(d_[at_++]);
    if (at_ < n_) ++at_;
    if (!s.empty() && s.back() == '\r') s.pop_back();
    return s;
  }
  // The next whitespace-separated token (ASCII parts and keywords).
  std::string token() {
    while (at_ < n_ && std::isspace(d_[at_])) ++at_;
    if (at_ >= n_) return "";
    std::string s;
    while (at_ < n_ && !std::isspace(d_[at_])) s += char(d_[at_++]);
    return s;
  }
  int64_t integer(const char* what) {
    const std::string t = token();
    char* end = nullptr;
    const long long v = std::strtoll(t.c_str(), &end, 10);
    if (t.empty() || *end != '\0') fail(name_, std::string("expected an integer for ") + what + ", got '" + t + "'");
    return v;
  }
  double number(const char* what) {
    const std::string t = token();
    char* end = nullptr;
    const double v = std::strtod(t.c_str(), &end);
    if (t.empty() || *end != '\0') {
      const bool binary = std::any_of(t.begin(), t.end(), [](char c) { return static_cast<unsigned char>(c) >= 127 || (c < 32 && c != '\t'); });
      fail(name_, std::string("expected a number for ") + what + ", got '" + io_detail::printable(t) + "'" +
                      (binary ? " (binary data in a file whose header says ASCII?)" : ""));
    }
    return v;
  }
  Sample type(const std::string& t) {
    if (t == "unsigned_char") return Sample::U8;
    if (t == "char") return Sample::I8;
    if (t == "unsigned_short") return Sample::U16;
    if (t == "short") return Sample::I16;
    if (t == "unsigned_int") return Sample::U32;
    if (t == "int") return Sample::I32;
    if (t == "unsigned_long" || t == "vtkIdType") return Sample::U64;
    if (t == "long") return Sample::I64;
    if (t == "float") return Sample::F32;
    if (t == "double") return Sample::F64;
    fail(name_, "unknown data type '" + t + "'");
  }
  // n values of a type, ASCII or big-endian binary.
  std::vector<double> values(size_t n, Sample s) {
    if (binary_) {
      const uint8_t* b = binary_values(n, s);
      std::vector<double> out(n);
      for (size_t i = 0; i < n; ++i) out[i] = decode(b + i * sample_size(s), s, true);
      return out;
    }
    if (n > (n_ - at_) / 2 + 1) fail(name_, "truncated: fewer values than the header promises");
    std::vector<double> out(n);
    for (size_t i = 0; i < n; ++i) out[i] = number("a data value");
    return out;
  }

  // The kept points' values of an array of every point's, `comps` each.
  std::vector<float> point_values(size_t points, int comps, Sample s, const io_detail::PointWindow& keep) {
    const size_t n = points * size_t(comps);
    if (binary_) return keep.decode_binary(binary_values(n, s), s, true, comps);
    if (n > (n_ - at_) / 2 + 1) fail(name_, "truncated: fewer values than the header promises");
    io_detail::PointWindow::Sink sink(keep, comps);
    for (size_t i = 0; i < n; ++i) sink.keep(number("a data value"));
    return sink.take();
  }

  bool binary_ = false;

 private:
  // Where n binary values of a type start (after the end of the keyword
  // line), checked against the data; the parser moves past them.
  const uint8_t* binary_values(size_t n, Sample s) {
    while (at_ < n_ && d_[at_] != '\n') ++at_;
    if (at_ < n_) ++at_;
    const size_t bytes = n * sample_size(s);
    if (bytes / sample_size(s) != n || bytes > n_ - at_) fail(name_, "truncated binary data");
    const uint8_t* b = d_ + at_;
    at_ += bytes;
    return b;
  }

  const uint8_t* d_;
  size_t n_;
  std::string name_;
  size_t at_ = 0;
};

std::string upper(std::string s) {
  for (char& c : s) c = char(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

}  // namespace

TimeSeries read_vtk(const uint8_t* data, size_t size, const std::string& name, const ReadPart& part) {
  VtkParser p(data, size, name);
  const std::string magic = p.line();
  if (magic.rfind("# vtk DataFile Version", 0) != 0) fail(name, "not a VTK legacy file (no '# vtk DataFile Version' line)");
  p.line();  // title
  const std::string fmt = upper(p.token());
  if (fmt != "ASCII" && fmt != "BINARY") fail(name, "expected ASCII or BINARY, got '" + fmt + "'");
  p.binary_ = fmt == "BINARY";
  if (upper(p.token()) != "DATASET") fail(name, "expected DATASET");
  const std::string kind = upper(p.token());
  if (kind != "STRUCTURED_POINTS" && kind != "RECTILINEAR_GRID" && kind != "STRUCTURED_GRID")
    fail(name, "unsupported dataset '" + kind + "' (supported: STRUCTURED_POINTS, RECTILINEAR_GRID, STRUCTURED_GRID)");
  int64_t dims[3] = {0, 0, 0};
  glm::dvec3 origin(0), spacing(1);
  std::array<std::vector<double>, 3> coords;
  std::optional<Grid> grid;
  std::optional<io_detail::PointWindow> keep;
  std::unique_ptr<Volume> vol;
  int64_t npoints = -1;
  std::string tok;
  while (!(tok = upper(p.token())).empty()) {
    if (tok == "DIMENSIONS") {
      for (int a = 0; a < 3; ++a) dims[a] = p.integer("DIMENSIONS");
      io_detail::check_dims(name, dims[0], dims[1], dims[2], 1, part);
    } else if (tok == "ORIGIN") {
      for (int a = 0; a < 3; ++a) origin[a] = p.number("ORIGIN");
    } else if (tok == "SPACING" || tok == "ASPECT_RATIO") {
      for (int a = 0; a < 3; ++a) spacing[a] = p.number("SPACING");
    } else if (tok == "X_COORDINATES" || tok == "Y_COORDINATES" || tok == "Z_COORDINATES") {
      const int a = tok[0] - 'X';
      const int64_t n = p.integer("coordinate count");
      if (n != dims[a]) fail(name, tok + " has " + std::to_string(n) + " values, DIMENSIONS says " + std::to_string(dims[a]));
      coords[size_t(a)] = p.values(size_t(n), p.type(p.token()));
    } else if (tok == "POINTS") {
      const int64_t n = p.integer("point count");
      if (n != dims[0] * dims[1] * dims[2]) fail(name, "POINTS count does not match DIMENSIONS");
      p.values(size_t(n) * 3, p.type(p.token()));  // demoted to the ijk lattice: positions are not used
    } else if (tok == "POINT_DATA") {
      npoints = p.integer("POINT_DATA");
      if (dims[0] < 1) fail(name, "POINT_DATA before DIMENSIONS");
      if (npoints != dims[0] * dims[1] * dims[2])
        fail(name, "POINT_DATA " + std::to_string(npoints) + " does not match DIMENSIONS (" +
                       std::to_string(dims[0] * dims[1] * dims[2]) + " points)");
      if (kind == "RECTILINEAR_GRID") {
        for (int a = 0; a < 3; ++a)
          if (coords[size_t(a)].empty()) fail(name, std::string(1, char('X' + a)) + "_COORDINATES missing");
        try {
          grid = Grid::rectilinear(coords[0], coords[1], coords[2]);
        } catch (const std::invalid_argument& e) {
          fail(name, e.what());
        }
      } else {
        try {
          grid = Grid::regular({int(dims[0]), int(dims[1]), int(dims[2])}, origin,
                               kind == "STRUCTURED_GRID" ? glm::dvec3(1) : spacing);
        } catch (const std::invalid_argument& e) {
          fail(name, e.what());
        }
      }
      if (part.grid_only) return io_detail::grid_alone(std::make_shared<const Grid>(*grid));
      keep.emplace(name, std::array<int64_t, 3>{dims[0], dims[1], dims[2]}, part.window);
      vol = std::make_unique<Volume>(keep->grid(*grid));
    } else if (tok == "SCALARS" || tok == "VECTORS") {
      if (!vol) fail(name, tok + " before POINT_DATA");
      const std::string field = p.token();
      const Sample s = p.type(p.token());
      int comps = tok == "VECTORS" ? 3 : 1;
      if (tok == "SCALARS") {
        // Optional component count, then LOOKUP_TABLE.
        std::string next = p.token();
        if (upper(next) != "LOOKUP_TABLE") {
          comps = std::atoi(next.c_str());
          if (comps != 1 && comps != 3) fail(name, "SCALARS with " + next + " components (1 or 3 supported)");
          next = p.token();
        }
        if (upper(next) != "LOOKUP_TABLE") fail(name, "expected LOOKUP_TABLE after SCALARS " + field);
        p.token();  // the table's name
      }
      std::vector<float> f = p.point_values(size_t(npoints), comps, s, *keep);
      try {
        if (comps == 1)
          vol->add_scalar(field, std::move(f));
        else
          vol->add_vector(field, std::move(f));
      } catch (const std::invalid_argument& e) {
        fail(name, e.what());
      }
    } else if (tok == "CELL_DATA" || tok == "FIELD" || tok == "NORMALS" || tok == "TEXTURE_COORDINATES") {
      fail(name, tok + " is not supported (point data SCALARS and VECTORS are)");
    } else {
      fail(name, "unexpected keyword '" + tok + "'");
    }
  }
  if (!vol) fail(name, "no POINT_DATA");
  return io_detail::single_step(std::move(*vol));
}

void write_vtk(const Volume& v, const std::string& path, bool binary) {
  std::ostringstream o;
  const Grid& g = v.grid();
  o << "# vtk DataFile Version 3.0\nrefsplat volume\n" << (binary ? "BINARY" : "ASCII") << "\n";
  o.precision(9);
  auto put = [&](double x) {
    if (!binary) {
      o << x << '\n';
      return;
    }
    float f = float(x);
    uint8_t b[4];
    std::memcpy(b, &f, 4);
    for (int i = 3; i >= 0; --i) o.put(char(b[i]));
  };
  if (g.is_regular()) {
    o << "DATASET STRUCTURED_POINTS\nDIMENSIONS " << g.dim(0) << ' ' << g.dim(1) << ' ' << g.dim(2) << "\nORIGIN "
      << g.coord(0, 0) << ' ' << g.coord(1, 0) << ' ' << g.coord(2, 0) << "\nSPACING";
    for (int a = 0; a < 3; ++a) o << ' ' << (g.dim(a) > 1 ? g.coord(a, 1) - g.coord(a, 0) : 1.0);
    o << '\n';
  } else {
    o << "DATASET RECTILINEAR_GRID\nDIMENSIONS " << g.dim(0) << ' ' << g.dim(1) << ' ' << g.dim(2) << '\n';
    for (int a = 0; a < 3; ++a) {
      o << char('X' + a) << "_COORDINATES " << g.dim(a) << " float\n";
      for (int n = 0; n < g.dim(a); ++n) put(g.coord(a, n));
      if (binary) o << '\n';
    }
  }
  o << "POINT_DATA " << g.point_count() << '\n';
  for (const Field& f : v.fields()) {
    if (f.kind == FieldKind::Scalar)
      o << "SCALARS " << f.name << " float 1\nLOOKUP_TABLE default\n";
    else
      o << "VECTORS " << f.name << " float\n";
    for (float x : f.data) put(x);
    if (binary) o << '\n';
  }
  const std::string s = o.str();
  write_bytes_atomically(path, {reinterpret_cast<const uint8_t*>(s.data()), s.size()});
}

}  // namespace refsplat
