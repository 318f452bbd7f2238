// NetCDF through libnetcdf, with the CF conventions: coordinate variables
// (regular or rectilinear, decreasing axes such as pressure levels),
// _FillValue / missing_value / valid ranges as missing data, scale_factor and
// add_offset, the time dimension as time steps, and a wind vector from CF
// standard names or chosen variables. Dimensions (time, z, y, x) or
// (time, y, x): the last dimension varies fastest, as refsplat's i.
#include <netcdf.h>
#include <netcdf_mem.h>

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <map>
#include <mutex>

#include "io/reader_util_p.h"
#include "io/volume_file.h"

namespace refsplat {

using io_detail::fail;

namespace {

void check(const std::string& name, int status, const std::string& what) {
  if (status != NC_NOERR) fail(name, what + ": " + nc_strerror(status));
}

struct VarInfo {
  int id;
  std::string name;
  nc_type type;
  std::vector<int> dims;
};

std::string lower(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string text_attribute(int ncid, int var, const char* att);

// CF 4.3: a vertical coordinate grows downward when its positive attribute
// says "down" or, without one, when its units are pressure units.
bool cf_positive_down(int ncid, int var) {
  const std::string positive = lower(text_attribute(ncid, var, "positive"));
  if (positive == "down") return true;
  if (positive == "up") return false;
  const std::string u = lower(text_attribute(ncid, var, "units"));
  for (const char* p : {"pa", "hpa", "kpa", "mbar", "millibar", "millibars", "bar", "atm", "mb", "decibar", "dbar"})
    if (u == p) return true;
  return false;
}

// CF 4.2: a longitude coordinate, by its units or standard name.
bool cf_longitude(int ncid, int var) {
  const std::string u = lower(text_attribute(ncid, var, "units"));
  for (const char* l : {"degrees_east", "degree_east", "degree_e", "degrees_e", "degreee", "degreese"})
    if (u == l) return true;
  return lower(text_attribute(ncid, var, "standard_name")) == "longitude";
}

std::string text_attribute(int ncid, int var, const char* att) {
  nc_type t;
  size_t len;
  if (nc_inq_att(ncid, var, att, &t, &len) != NC_NOERR) return "";
  if (t == NC_CHAR) {
    std::string s(len, '\0');
    if (nc_get_att_text(ncid, var, att, s.data()) != NC_NOERR) return "";
    while (!s.empty() && s.back() == '\0') s.pop_back();
    return s;
  }
  if (t == NC_STRING && len == 1) {
    char* v = nullptr;
    if (nc_get_att_string(ncid, var, att, &v) != NC_NOERR || v == nullptr) return "";
    std::string s(v);
    nc_free_string(1, &v);
    return s;
  }
  return "";
}

std::vector<double> number_attribute(int ncid, int var, const char* att) {
  nc_type t;
  size_t len;
  if (nc_inq_att(ncid, var, att, &t, &len) != NC_NOERR || t == NC_CHAR || t == NC_STRING || len == 0 || len > 64) return {};
  std::vector<double> v(len);
  if (nc_get_att_double(ncid, var, att, v.data()) != NC_NOERR) return {};
  return v;
}

bool numeric(nc_type t) { return t != NC_CHAR && t != NC_STRING && t >= NC_BYTE && t <= NC_UINT64; }

TimeSeries read(int ncid, const std::string& name, const VolumeReadOptions& opt) {
  int ndims = 0, nvars = 0, ngatts = 0, unlim = -1;
  check(name, nc_inq(ncid, &ndims, &nvars, &ngatts, &unlim), "cannot read the file's structure");
  std::vector<std::string> dim_names(size_t(std::max(ndims, 0)));
  std::vector<size_t> dim_len(size_t(std::max(ndims, 0)));
  for (int d = 0; d < ndims; ++d) {
    char buf[NC_MAX_NAME + 1];
    check(name, nc_inq_dim(ncid, d, buf, &dim_len[size_t(d)]), "cannot read a dimension");
    dim_names[size_t(d)] = buf;
  }
  std::vector<VarInfo> vars;
  std::map<std::string, int> by_name;
  for (int v = 0; v < nvars; ++v) {
    char buf[NC_MAX_NAME + 1];
    VarInfo vi;
    int nd = 0;
    check(name, nc_inq_varname(ncid, v, buf), "cannot read a variable");
    check(name, nc_inq_vartype(ncid, v, &vi.type), "cannot read a variable");
    check(name, nc_inq_varndims(ncid, v, &nd), "cannot read a variable");
    if (nd < 0 || nd > NC_MAX_VAR_DIMS) fail(name, "a variable has an impossible number of dimensions");
    vi.dims.resize(size_t(nd));
    if (nd > 0) check(name, nc_inq_vardimid(ncid, v, vi.dims.data()), "cannot read a variable");
    vi.id = v;
    vi.name = buf;
    by_name[vi.name] = int(vars.size());
    vars.push_back(vi);
  }
  auto is_time_dim = [&](int d) {
    const std::string n = lower(dim_names[size_t(d)]);
    return d == unlim || n == "time" || n == "t";
  };
  // The data variables: numeric, 2 or 3 spatial dimensions after an optional
  // leading time dimension, all with the shape of the first one.
  std::vector<int> chosen;
  std::vector<int> spatial;  // dimension ids (z, y, x) or (y, x)
  int time_dim = -1;
  auto shape_of = [&](const VarInfo& v, std::vector<int>& sp, int& td) {
    sp = v.dims;
    td = -1;
    if (!sp.empty() && is_time_dim(sp[0])) {
      td = sp[0];
      sp.erase(sp.begin());
    }
    return numeric(v.type) && (sp.size() == 2 || sp.size() == 3);
  };
  std::vector<std::string> wanted = opt.variables;
  for (const std::string& c : opt.vector_components)
    if (std::find(wanted.begin(), wanted.end(), c) == wanted.end() && !opt.variables.empty()) wanted.push_back(c);
  if (!wanted.empty()) {
    for (const std::string& w : wanted) {
      const auto it = by_name.find(w);
      if (it == by_name.end()) fail(name, "no variable '" + w + "'");
      std::vector<int> sp;
      int td;
      if (!shape_of(vars[size_t(it->second)], sp, td)) fail(name, "'" + w + "' is not a 2D or 3D (+ time) numeric variable");
      if (chosen.empty()) spatial = sp, time_dim = td;
      if (sp != spatial || td != time_dim) fail(name, "'" + w + "' has a different shape than '" + vars[size_t(chosen[0])].name + "'");
      chosen.push_back(it->second);
    }
  } else {
    for (size_t v = 0; v < vars.size(); ++v) {
      std::vector<int> sp;
      int td;
      if (by_name.count(vars[v].name) && vars[v].dims.size() == 1) continue;  // coordinate variables
      if (!shape_of(vars[v], sp, td)) continue;
      if (chosen.empty()) spatial = sp, time_dim = td;
      if (sp == spatial && td == time_dim) chosen.push_back(int(v));
    }
  }
  if (chosen.empty()) fail(name, "no 2D or 3D numeric variables");

  // Coordinates per axis (x = last dimension).
  const int nsp = int(spatial.size());
  std::array<std::vector<double>, 3> coords;
  bool z_positive_down = false;
  bool x_longitude = false;  // CF 4.2: units degrees_east (or standard_name longitude)
  for (int a = 0; a < 3; ++a) {
    if (a >= nsp) {
      coords[size_t(a)] = {0.0};
      continue;
    }
    const int d = spatial[size_t(nsp - 1 - a)];
    const size_t n = dim_len[size_t(d)];
    io_detail::check_dims(name, int64_t(n), 1, 1, 1);
    std::vector<double>& c = coords[size_t(a)];
    c.resize(n);
    const auto it = by_name.find(dim_names[size_t(d)]);
    if (it != by_name.end() && vars[size_t(it->second)].dims.size() == 1 && vars[size_t(it->second)].dims[0] == d &&
        numeric(vars[size_t(it->second)].type)) {
      check(name, nc_get_var_double(ncid, vars[size_t(it->second)].id, c.data()), "cannot read coordinate " + dim_names[size_t(d)]);
      if (a == 2) z_positive_down = cf_positive_down(ncid, vars[size_t(it->second)].id);
      if (a == 0) x_longitude = cf_longitude(ncid, vars[size_t(it->second)].id);
    } else {
      for (size_t i = 0; i < n; ++i) c[i] = double(i);
    }
  }
  io_detail::check_dims(name, int64_t(coords[0].size()), int64_t(coords[1].size()), int64_t(coords[2].size()),
                        int64_t(chosen.size()));
  // Regular where the spacing is uniform.
  bool regular = true;
  for (int a = 0; a < 3 && regular; ++a) {
    const auto& c = coords[size_t(a)];
    if (c.size() < 3) continue;
    const double h = c[1] - c[0];
    for (size_t i = 2; i < c.size(); ++i)
      if (std::fabs((c[i] - c[i - 1]) - h) > 1e-6 * std::fabs(h)) regular = false;
  }
  std::shared_ptr<const Grid> grid;
  try {
    Grid grid_value;
    if (regular) {
      glm::dvec3 o, s;
      std::array<int, 3> dims;
      for (int a = 0; a < 3; ++a) {
        const auto& c = coords[size_t(a)];
        dims[size_t(a)] = int(c.size());
        o[a] = c[0];
        s[a] = c.size() > 1 ? c[1] - c[0] : 1.0;
      }
      grid_value = Grid::regular(dims, o, s);
    } else {
      grid_value = Grid::rectilinear(coords[0], coords[1], coords[2]);
    }
    // A longitude whose uniform steps go once round (0 .. 357.5 by 2.5) is
    // periodic: its last node's neighbour is its first.
    const auto& lon = coords[0];
    if (x_longitude && lon.size() >= 3) {
      const double h = std::fabs(lon[1] - lon[0]);
      if (std::fabs(h * double(lon.size()) - 360.0) < 1e-6 * 360.0) {
        try {
          grid_value.set_period(0, 360.0);
        } catch (const std::invalid_argument&) {
          // steps not uniform: not periodic
        }
      }
    }
    grid = std::make_shared<const Grid>(std::move(grid_value));
  } catch (const std::invalid_argument& e) {
    fail(name, e.what());
  }
  if (opt.grid_only) {
    TimeSeries ts = io_detail::grid_alone(grid);
    ts.z_positive_down = z_positive_down;
    return ts;
  }
  // A window: its grid, and its nodes' start and count per spatial axis.
  std::array<size_t, 3> axis_start{0, 0, 0};
  if (opt.window) {
    try {
      grid = std::make_shared<const Grid>(grid->window(opt.window->lo, opt.window->hi));
    } catch (const std::invalid_argument& e) {
      fail(name, e.what());
    }
    for (int a = 0; a < 3; ++a) axis_start[size_t(a)] = size_t(opt.window->lo[size_t(a)]);
  }
  const size_t steps_total = time_dim >= 0 ? dim_len[size_t(time_dim)] : 1;
  const size_t t0 = size_t(std::max(0, opt.time_begin));
  const size_t t1 = opt.time_end < 0 ? steps_total : std::min(steps_total, size_t(opt.time_end));
  if (t0 >= t1) {
    const std::string steps = std::to_string(steps_total) + (steps_total == 1 ? " time step" : " time steps");
    if (t0 >= steps_total)
      fail(name, "time step " + std::to_string(t0) + " is past the file's last (it has " + steps +
                     (steps_total == 1 ? std::string(", number 0")
                      : steps_total > 1 ? ", 0 to " + std::to_string(steps_total - 1)
                                        : std::string()) +
                     ")");
    fail(name, "the time range is empty (the file has " + steps + ")");
  }
  // Only the chosen steps' times are read: the record count of a file with no
  // record data is not bounded by its size (fuzzing found a 13 GB vector).
  io_detail::check_dims(name, int64_t(coords[0].size()), int64_t(coords[1].size()), int64_t(coords[2].size()),
                        int64_t(std::min(double(chosen.size()) * double(t1 - t0) + 1.0, 1e18)));
  std::vector<double> times(t1 - t0);
  std::string time_units, calendar;
  for (size_t i = 0; i < times.size(); ++i) times[i] = double(t0 + i);
  if (time_dim >= 0) {
    const auto it = by_name.find(dim_names[size_t(time_dim)]);
    if (it != by_name.end() && vars[size_t(it->second)].dims.size() == 1 && vars[size_t(it->second)].dims[0] == time_dim &&
        numeric(vars[size_t(it->second)].type)) {
      const size_t start = t0, count = t1 - t0;
      check(name, nc_get_vara_double(ncid, vars[size_t(it->second)].id, &start, &count, times.data()),
            "cannot read the time coordinate");
      time_units = text_attribute(ncid, vars[size_t(it->second)].id, "units");
      calendar = text_attribute(ncid, vars[size_t(it->second)].id, "calendar");
    }
  }

  TimeSeries ts;
  ts.grid = grid;
  ts.time_units = time_units;
  ts.calendar = calendar;
  ts.z_positive_down = z_positive_down;
  const size_t n = grid->point_count();
  for (size_t t = t0; t < t1; ++t) {
    Volume vol(grid);
    std::map<std::string, std::vector<float>> values;
    std::map<std::string, std::string> units;
    for (int vi : chosen) {
      const VarInfo& v = vars[size_t(vi)];
      std::vector<size_t> start(v.dims.size(), 0), count(v.dims.size());
      const size_t first_spatial = time_dim >= 0 ? 1 : 0;
      for (size_t k = first_spatial; k < v.dims.size(); ++k) {
        const int axis = nsp - 1 - int(k - first_spatial);  // x is the last dimension
        start[k] = axis_start[size_t(axis)];
        count[k] = size_t(grid->dim(axis));
      }
      if (time_dim >= 0) start[0] = t, count[0] = 1;
      std::vector<double> raw(n);
      check(name, nc_get_vara_double(ncid, v.id, start.data(), count.data(), raw.data()), "cannot read " + v.name);
      // CF: fill values and valid ranges on the packed values, then unpack.
      std::vector<double> fills = number_attribute(ncid, v.id, "_FillValue");
      for (double m : number_attribute(ncid, v.id, "missing_value")) fills.push_back(m);
      double lo = -INFINITY, hi = INFINITY;
      const auto vr = number_attribute(ncid, v.id, "valid_range");
      if (vr.size() == 2) lo = vr[0], hi = vr[1];
      if (const auto a = number_attribute(ncid, v.id, "valid_min"); !a.empty()) lo = a[0];
      if (const auto a = number_attribute(ncid, v.id, "valid_max"); !a.empty()) hi = a[0];
      const auto sf = number_attribute(ncid, v.id, "scale_factor"), ao = number_attribute(ncid, v.id, "add_offset");
      const double scale = sf.empty() ? 1.0 : sf[0], offset = ao.empty() ? 0.0 : ao[0];
      std::vector<float> out(n);
      for (size_t i = 0; i < n; ++i) {
        const double r = raw[i];
        bool missing = !(r >= lo && r <= hi);
        for (double fv : fills) missing = missing || r == fv;
        out[i] = missing ? NAN : float(r * scale + offset);
      }
      values[v.name] = std::move(out);
      units[v.name] = text_attribute(ncid, v.id, "units");
    }
    // The wind: chosen components, or CF standard names.
    std::vector<std::string> comp = opt.vector_components;
    if (comp.empty()) {
      // Earth-relative winds first, else grid-relative ones (x_wind, y_wind).
      std::string e, nn, gx, gy, u;
      for (int vi : chosen) {
        const std::string sn = text_attribute(ncid, vars[size_t(vi)].id, "standard_name");
        if (sn == "eastward_wind") e = vars[size_t(vi)].name;
        if (sn == "northward_wind") nn = vars[size_t(vi)].name;
        if (sn == "x_wind") gx = vars[size_t(vi)].name;
        if (sn == "y_wind") gy = vars[size_t(vi)].name;
        if (sn == "upward_air_velocity") u = vars[size_t(vi)].name;
      }
      if (!e.empty() && !nn.empty())
        comp = {e, nn, u};
      else if (!gx.empty() && !gy.empty())
        comp = {gx, gy, u};
    }
    if (!comp.empty()) {
      if (comp.size() < 2 || comp.size() > 3) fail(name, "a vector needs 2 or 3 component variables");
      if (t == t0) {
        // Components in different units (omega in Pa s-1 beside u, v in
        // m s-1) make a vector whose direction means nothing: say so.
        std::string units, first;
        bool differ = false;
        for (const std::string& c : comp) {
          if (c.empty()) continue;
          const auto it = by_name.find(c);
          const std::string u = it == by_name.end() ? "" : text_attribute(ncid, vars[size_t(it->second)].id, "units");
          if (first.empty() && !u.empty()) first = u;
          differ = differ || (!u.empty() && !first.empty() && lower(u) != lower(first));
          units += (units.empty() ? "" : ", ") + c + ": " + (u.empty() ? "no units" : u);
        }
        if (differ)
          ts.warnings.push_back(name + ": the components of '" + opt.vector_name + "' have different units (" + units +
                                "); data.vector_scale can scale or negate one");
      }
      std::vector<float> xyz(3 * n, 0.0f);
      for (size_t c = 0; c < comp.size(); ++c) {
        if (comp[c].empty()) continue;
        const auto it = values.find(comp[c]);
        if (it == values.end()) fail(name, "vector component '" + comp[c] + "' was not read");
        for (size_t i = 0; i < n; ++i) xyz[3 * i + c] = it->second[i];
      }
      try {
        std::string origin;
        for (const std::string& c : comp) origin += (origin.empty() ? "" : ", ") + (c.empty() ? "0" : c);
        vol.add_vector(opt.vector_name, std::move(xyz));
        // The vector's units are its components' where they agree.
        std::string vu = units[comp[0]];
        for (const std::string& c : comp)
          if (!c.empty() && units[c] != vu) vu.clear();
        vol.describe(opt.vector_name, "components " + origin, vu);
      } catch (const std::invalid_argument& e) {
        fail(name, e.what());
      }
    }
    for (int vi : chosen) {
      const std::string& vn = vars[size_t(vi)].name;
      try {
        if (!vol.has(vn)) {
          vol.add_scalar(vn, std::move(values[vn]));
          vol.describe(vn, "", units[vn]);
        }
      } catch (const std::invalid_argument& e) {
        fail(name, e.what());
      }
    }
    ts.times.push_back(times[t - t0]);
    ts.steps.push_back(std::move(vol));
  }
  return ts;
}

// A walk over a classic-format header (CDF-1, -2, -5) that checks every
// count against the file's size before libnetcdf sees the file: libnetcdf
// allocates from these counts unchecked (fuzzing found a 6 GB malloc from a
// 100-byte file) and divides by the size of a type it has not checked (a
// SIGFPE). `avail` bytes of a `total`-byte file are at hand; kNeedMore asks
// for more of it. HDF5-based NetCDF-4 files are left to libnetcdf.
enum class HeaderCheck { kOk, kBad, kNeedMore };

HeaderCheck check_classic_header(const uint8_t* d, size_t avail, uint64_t total, std::string& why) {
  if (avail < 4 || d[0] != 'C' || d[1] != 'D' || d[2] != 'F') return HeaderCheck::kOk;  // not classic: not ours
  const bool cdf5 = d[3] == 5;
  size_t at = 4;
  bool more = false;  // a read ran past `avail` but not past `total`
  auto have = [&](uint64_t bytes) {
    if (bytes <= avail - at) return true;
    if (bytes <= total - at) more = true;
    return false;
  };
  auto u32 = [&](uint64_t& v) {
    if (!have(4)) return false;
    v = (uint64_t(d[at]) << 24) | (uint64_t(d[at + 1]) << 16) | (uint64_t(d[at + 2]) << 8) | d[at + 3];
    at += 4;
    return true;
  };
  auto u64 = [&](uint64_t& v) {
    if (!have(8)) return false;
    v = 0;
    for (int i = 0; i < 8; ++i) v = (v << 8) | d[at + size_t(i)];
    at += 8;
    return true;
  };
  auto count = [&](uint64_t& v) { return cdf5 ? u64(v) : u32(v); };
  auto skip = [&](uint64_t bytes) {
    const uint64_t padded = (bytes + 3) & ~uint64_t(3);
    if (!have(padded)) return false;
    at += size_t(padded);
    return true;
  };
  const char* reason = nullptr;  // a specific complaint, where there is one
  // libnetcdf copies names into the caller's NC_MAX_NAME + 1 buffers
  // unchecked (a stack overflow found by fuzzing).
  std::string last_name;  // the name name() read last
  auto name = [&]() {
    uint64_t len;
    if (!count(len)) return false;
    if (len > NC_MAX_NAME) {
      reason = "a name is longer than NC_MAX_NAME (256 bytes)";
      return false;
    }
    if (!have(len)) return false;
    last_name.assign(reinterpret_cast<const char*>(d + at), size_t(len));
    return skip(len);
  };
  auto list = [&](uint64_t min_entry, uint64_t& entries) {
    uint64_t tag;
    if (!u32(tag) || !count(entries)) return false;
    if (tag == 0 && entries == 0) return true;  // ABSENT
    return entries <= (total - at) / min_entry;
  };
  auto attributes = [&]() {
    uint64_t k;
    if (!list(12, k)) return false;
    for (uint64_t a = 0; a < k; ++a) {
      uint64_t type, nelems;
      if (!name() || !u32(type) || !count(nelems)) return false;
      const uint64_t size = type == 1 || type == 2 || type == 7 ? 1 : type == 3 || type == 8 ? 2 : type == 10 || type == 11 || type == 6 ? 8 : 4;
      if (nelems > (total - at) / size || !skip(nelems * size)) return false;
    }
    return true;
  };
  auto bad = [&](const char* what) {
    if (more) return HeaderCheck::kNeedMore;
    why = reason ? reason : what;
    return HeaderCheck::kBad;
  };
  uint64_t numrecs, ndims, nvars;
  if (!count(numrecs)) return bad("truncated header");
  if (!list(8, ndims)) return bad("the dimension count does not fit the file");
  // Length 0 marks the record (unlimited) dimension; the format allows one.
  uint64_t record_dim = ~uint64_t(0);
  std::vector<uint64_t> dim_len;
  for (uint64_t i = 0; i < ndims; ++i) {
    uint64_t len;
    if (!name() || !count(len)) return bad("truncated dimension list");
    dim_len.push_back(len);
    if (len == 0) {
      if (record_dim != ~uint64_t(0)) return bad("more than one unlimited dimension");
      record_dim = i;
    }
  }
  if (!attributes()) return bad("the global attributes do not fit the file");
  if (!list(16, nvars)) return bad("the variable count does not fit the file");
  // Where each variable's data lies (NetCDF classic format specification):
  // a fixed-size variable at [begin, begin + slab); a record variable's
  // slab once per record, records recsize apart.
  struct Extent {
    std::string name;
    bool record;
    uint64_t begin, slab;  // slab: bytes per record (record) or in all (fixed); ~0 when it overflows
  };
  std::vector<Extent> extents;
  for (uint64_t v = 0; v < nvars; ++v) {
    uint64_t nd;
    if (!name() || !count(nd) || nd > 1024 || nd > (total - at) / 4) return bad("a variable does not fit the file");
    Extent e{last_name, false, 0, 1};
    for (uint64_t k = 0; k < nd; ++k) {
      uint64_t id;
      if (!count(id) || id >= ndims) return bad("a variable names a dimension that does not exist");
      // The format allows the record dimension first only.
      if (id == record_dim && k != 0) return bad("the unlimited dimension is not a variable's first");
      if (id == record_dim) {
        e.record = true;
      } else if (e.slab != ~uint64_t(0)) {
        const uint64_t n = dim_len[size_t(id)];
        e.slab = n != 0 && e.slab > ~uint64_t(0) / n ? ~uint64_t(0) : e.slab * n;
      }
    }
    uint64_t type, vsize, begin;
    if (!attributes() || !u32(type) || !count(vsize) || !(d[3] == 1 ? u32(begin) : u64(begin)))
      return bad("a variable does not fit the file");
    if (type < 1 || type > (cdf5 ? 11u : 6u)) return bad("a variable has an unknown type");
    const uint64_t size = type == 1 || type == 2 || type == 7 ? 1 : type == 3 || type == 8 ? 2 : type == 10 || type == 11 || type == 6 ? 8 : 4;
    e.slab = e.slab > ~uint64_t(0) / size ? ~uint64_t(0) : e.slab * size;
    e.begin = begin;
    extents.push_back(std::move(e));
  }
  // A file cut short is read by libnetcdf as fill values or as the next
  // variable's bytes without a word: refuse it, naming the variable.
  auto truncated = [&](const Extent& e, uint64_t end) {
    why = "truncated: variable '" + e.name + "' needs bytes " + std::to_string(e.begin) + ".." +
          (end == ~uint64_t(0) ? std::string("(beyond 2^64)") : std::to_string(end)) + " of the file, which has " +
          std::to_string(total) + " bytes";
    return HeaderCheck::kBad;
  };
  uint64_t recsize = 0, record_vars = 0;
  for (const Extent& e : extents) record_vars += e.record ? 1 : 0;
  for (const Extent& e : extents) {
    if (!e.record) continue;
    // Each record variable's slab is padded to 4 bytes, unless it is the only one.
    const uint64_t padded = record_vars == 1 || e.slab > ~uint64_t(0) - 3 ? e.slab : (e.slab + 3) & ~uint64_t(3);
    recsize = recsize > ~uint64_t(0) - padded ? ~uint64_t(0) : recsize + padded;
  }
  const bool streaming = numrecs == (cdf5 ? ~uint64_t(0) : uint64_t(0xffffffffu));  // count left to the file size
  for (const Extent& e : extents) {
    if (e.slab == 0) continue;  // no data, wherever begin points
    uint64_t end;
    if (!e.record) {
      end = e.slab > ~uint64_t(0) - e.begin ? ~uint64_t(0) : e.begin + e.slab;
    } else {
      if (streaming || numrecs == 0) continue;
      const uint64_t before = recsize != 0 && numrecs - 1 > ~uint64_t(0) / recsize ? ~uint64_t(0) : (numrecs - 1) * recsize;
      end = before > ~uint64_t(0) - e.begin - e.slab || e.slab > ~uint64_t(0) - e.begin ? ~uint64_t(0)
                                                                                       : e.begin + before + e.slab;
    }
    if (end > total) return truncated(e, end);
  }
  return HeaderCheck::kOk;
}

}  // namespace

// libnetcdf (and the HDF5 beneath NetCDF-4) is not thread-safe: threads
// that read files at once (ranks as threads in the tests, a program's own
// threads) take turns.
static std::mutex& netcdf_mutex() {
  static std::mutex m;
  return m;
}

TimeSeries read_netcdf_memory(const uint8_t* data, size_t size, const std::string& name, const VolumeReadOptions& options) {
  const std::lock_guard<std::mutex> lock(netcdf_mutex());
  int ncid;
  if (std::string why; check_classic_header(data, size, size, why) != HeaderCheck::kOk)
    fail(name, "not a readable NetCDF file: " + why);
  std::vector<uint8_t> copy(data, data + size);  // nc_open_mem may keep a pointer
  const int st = nc_open_mem(name.c_str(), NC_NOWRITE, copy.size(), copy.data(), &ncid);
  if (st != NC_NOERR) fail(name, std::string("not a readable NetCDF file: ") + nc_strerror(st));
  try {
    TimeSeries ts = read(ncid, name, options);
    nc_close(ncid);
    return ts;
  } catch (...) {
    nc_close(ncid);
    throw;
  }
}

TimeSeries read_netcdf_file(const std::string& path, const VolumeReadOptions& options) {
  // The same header check as for memory, on as much of the file as the
  // header takes (1 MB, doubled while the walk asks for more).
  if (std::FILE* f = std::fopen(path.c_str(), "rb")) {
    std::fseek(f, 0, SEEK_END);
    const long total = std::ftell(f);
    std::fseek(f, 0, SEEK_SET);
    std::vector<uint8_t> head;
    std::string why;
    HeaderCheck c = HeaderCheck::kNeedMore;
    for (size_t want = 1 << 20; total >= 0 && c == HeaderCheck::kNeedMore; want *= 2) {
      const size_t had = head.size();
      head.resize(std::min(want, size_t(total)));
      head.resize(had + std::fread(head.data() + had, 1, head.size() - had, f));
      c = check_classic_header(head.data(), head.size(), uint64_t(total), why);
      if (c == HeaderCheck::kNeedMore && head.size() < want) c = HeaderCheck::kOk;  // the file shrank: libnetcdf decides
    }
    std::fclose(f);
    if (c == HeaderCheck::kBad) fail(path, "not a readable NetCDF file: " + why);
  }
  const std::lock_guard<std::mutex> lock(netcdf_mutex());
  int ncid;
  const int st = nc_open(path.c_str(), NC_NOWRITE, &ncid);
  if (st != NC_NOERR) fail(path, std::string("not a readable NetCDF file: ") + nc_strerror(st));
  try {
    TimeSeries ts = read(ncid, path, options);
    nc_close(ncid);
    return ts;
  } catch (...) {
    nc_close(ncid);
    throw;
  }
}

void write_netcdf(const TimeSeries& ts, const std::string& path) {
  const std::lock_guard<std::mutex> lock(netcdf_mutex());
  const Grid& g = *ts.grid;
  int ncid;
  auto ck = [&](int s) {
    if (s != NC_NOERR) fail(path, std::string("cannot write NetCDF: ") + nc_strerror(s));
  };
  ck(nc_create(path.c_str(), NC_CLOBBER | NC_NETCDF4, &ncid));
  int dt, dz, dy, dx;
  ck(nc_def_dim(ncid, "time", NC_UNLIMITED, &dt));
  ck(nc_def_dim(ncid, "z", size_t(g.dim(2)), &dz));
  ck(nc_def_dim(ncid, "y", size_t(g.dim(1)), &dy));
  ck(nc_def_dim(ncid, "x", size_t(g.dim(0)), &dx));
  int vt, vz, vy, vx;
  ck(nc_def_var(ncid, "time", NC_DOUBLE, 1, &dt, &vt));
  ck(nc_def_var(ncid, "z", NC_DOUBLE, 1, &dz, &vz));
  const char* positive = ts.z_positive_down ? "down" : "up";
  ck(nc_put_att_text(ncid, vz, "positive", std::strlen(positive), positive));
  ck(nc_def_var(ncid, "y", NC_DOUBLE, 1, &dy, &vy));
  ck(nc_def_var(ncid, "x", NC_DOUBLE, 1, &dx, &vx));
  const int dims[4] = {dt, dz, dy, dx};
  std::vector<std::pair<std::string, int>> vars;
  const float fill = -999.0f;
  const char* std_names[3] = {"eastward_wind", "northward_wind", "upward_air_velocity"};
  for (const Field& f : ts.steps.at(0).fields()) {
    for (int c = 0; c < f.components(); ++c) {
      const std::string vn = f.kind == FieldKind::Scalar ? f.name : f.name + "_" + "uvw"[c];
      int id;
      ck(nc_def_var(ncid, vn.c_str(), NC_FLOAT, 4, dims, &id));
      ck(nc_put_att_float(ncid, id, "_FillValue", NC_FLOAT, 1, &fill));
      if (f.kind == FieldKind::Vector) ck(nc_put_att_text(ncid, id, "standard_name", std::strlen(std_names[c]), std_names[c]));
      vars.push_back({vn, id});
    }
  }
  ck(nc_enddef(ncid));
  for (int a = 0; a < 3; ++a) {
    std::vector<double> c(size_t(g.dim(a)));
    for (int n = 0; n < g.dim(a); ++n) c[size_t(n)] = g.coord(a, n);
    ck(nc_put_var_double(ncid, a == 0 ? vx : a == 1 ? vy : vz, c.data()));
  }
  for (size_t t = 0; t < ts.steps.size(); ++t) {
    const size_t ts_start = t, one = 1;
    ck(nc_put_vara_double(ncid, vt, &ts_start, &one, &ts.times[t]));
    size_t k = 0;
    for (const Field& f : ts.steps[t].fields()) {
      for (int c = 0; c < f.components(); ++c, ++k) {
        std::vector<float> v(g.point_count());
        for (size_t p = 0; p < v.size(); ++p) {
          const float x = f.data[p * size_t(f.components()) + size_t(c)];
          v[p] = std::isnan(x) ? fill : x;
        }
        const size_t start[4] = {t, 0, 0, 0}, count[4] = {1, size_t(g.dim(2)), size_t(g.dim(1)), size_t(g.dim(0))};
        ck(nc_put_vara_float(ncid, vars[k].second, start, count, v.data()));
      }
    }
  }
  ck(nc_close(ncid));
}

}  // namespace refsplat
