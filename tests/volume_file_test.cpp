// Volume files: round trips through each format's writer, real NetCDF data
// from Debian's NCAR Graphics data package, and bad files.
#include <gtest/gtest.h>
#include <netcdf.h>

#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <tuple>

#include "io/cf_time.h"
#include "io/volume_file.h"
#include "io/scene_volume.h"
#include "scene/examples.h"
#include "splat/frame.h"
#include "volume/procedural.h"

using namespace refsplat;
namespace fs = std::filesystem;

namespace {

// A folder of this process's own: the sanitizer jobs run the suite twice at once.
fs::path temp_dir(const char* name) {
  const fs::path d = fs::temp_directory_path() / (std::string(name) + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

Volume sample_volume(bool rectilinear) {
  Grid g = rectilinear ? Grid::rectilinear({0, 0.5, 2, 2.25}, {10, 5, 0}, {1, 2, 4, 8, 9})
                       : Grid::regular({4, 3, 5}, {1, -2, 0.5}, {0.5, 2, 0.25});
  Volume v(g);
  std::vector<float> s(g.point_count()), w(3 * g.point_count());
  for (size_t p = 0; p < s.size(); ++p) {
    s[p] = float(p) * 0.37f - 3.0f;
    for (int c = 0; c < 3; ++c) w[3 * p + size_t(c)] = float(p % 7) - float(c) * 1.5f;
  }
  s[5] = NAN;
  v.add_scalar("density", s);
  v.add_vector("velocity", w);
  return v;
}

void expect_same(const Field& a, const Field& b) {
  ASSERT_EQ(a.data.size(), b.data.size()) << a.name;
  for (size_t i = 0; i < a.data.size(); ++i) {
    if (std::isnan(a.data[i]))
      EXPECT_TRUE(std::isnan(b.data[i])) << a.name << " " << i;
    else
      EXPECT_EQ(a.data[i], b.data[i]) << a.name << " " << i;
  }
}

void expect_same_grid(const Grid& a, const Grid& b) {
  ASSERT_EQ(a.dims(), b.dims());
  for (int ax = 0; ax < 3; ++ax)
    for (int n = 0; n < a.dim(ax); ++n) EXPECT_NEAR(a.coord(ax, n), b.coord(ax, n), 1e-6 * (1 + std::fabs(a.coord(ax, n))));
}

TEST(VolumeFiles, VtkRoundTripAsciiAndBinaryRegularAndRectilinear) {
  const fs::path d = temp_dir("refsplat_vtk");
  for (bool rect : {false, true})
    for (bool binary : {false, true}) {
      const Volume v = sample_volume(rect);
      const std::string path = (d / "v.vtk").string();
      write_vtk(v, path, binary);
      const TimeSeries ts = read_volume_file(path);
      ASSERT_EQ(ts.steps.size(), 1u);
      expect_same_grid(v.grid(), *ts.grid);
      EXPECT_EQ(ts.grid->is_regular(), !rect);
      expect_same(v.field("density"), ts.steps[0].field("density"));
      expect_same(v.field("velocity"), ts.steps[0].field("velocity"));
    }
  fs::remove_all(d);
}

TEST(VolumeFiles, VtkStructuredGridIsDemotedToItsLattice) {
  const fs::path d = temp_dir("refsplat_vtk_sg");
  std::ofstream(d / "sg.vtk") << "# vtk DataFile Version 2.0\ncurvy\nASCII\nDATASET STRUCTURED_GRID\nDIMENSIONS 2 2 1\n"
                                 "POINTS 4 float\n0 0 0  1.2 0.1 0  0.1 0.9 0  1.3 1.1 0\nPOINT_DATA 4\n"
                                 "SCALARS t double\nLOOKUP_TABLE default\n1 2 3 4\n";
  const TimeSeries ts = read_volume_file((d / "sg.vtk").string());
  EXPECT_EQ(ts.grid->position(1, 1, 0), glm::dvec3(1, 1, 0));  // the ijk lattice
  EXPECT_EQ(ts.steps[0].field("t").data[3], 4.0f);
  fs::remove_all(d);
}

TEST(VolumeFiles, NrrdRoundTripRawAndGzip) {
  const fs::path d = temp_dir("refsplat_nrrd");
  const Volume v = sample_volume(false);
  for (bool gz : {false, true})
    for (const char* field : {"density", "velocity"}) {
      const std::string path = (d / "v.nrrd").string();
      write_nrrd(v, field, path, gz);
      const TimeSeries ts = read_volume_file(path);
      expect_same_grid(v.grid(), *ts.grid);
      expect_same(v.field(field), ts.steps[0].field("data"));
    }
  fs::remove_all(d);
}

TEST(VolumeFiles, RawJsonRoundTripBothEndiannesses) {
  const fs::path d = temp_dir("refsplat_raw");
  const Volume v = sample_volume(false);
  for (bool big : {false, true}) {
    const std::string path = (d / "v.json").string();
    write_raw_json(v, "velocity", path, big);
    const TimeSeries ts = read_volume_file(path);
    expect_same_grid(v.grid(), *ts.grid);
    expect_same(v.field("velocity"), ts.steps[0].field("velocity"));
  }
  fs::remove_all(d);
}

TEST(VolumeFiles, NetcdfRoundTripWithTimeStepsAndStandardNames) {
  const fs::path d = temp_dir("refsplat_nc");
  const Volume a = sample_volume(true);
  Volume b(a.shared_grid());
  for (const Field& f : a.fields()) {
    Field g = f;
    for (float& x : g.data) x = x * 2 + 1;
    b.add(g);
  }
  TimeSeries ts;
  ts.grid = a.shared_grid();
  ts.times = {0.5, 1.5};
  ts.steps.push_back(Volume(a.shared_grid()));
  for (const Field& f : a.fields()) ts.steps[0].add(f);
  ts.steps.push_back(std::move(b));
  const std::string path = (d / "v.nc").string();
  write_netcdf(ts, path);
  const TimeSeries back = read_volume_file(path);
  ASSERT_EQ(back.steps.size(), 2u);
  EXPECT_EQ(back.times[1], 1.5);
  expect_same_grid(*ts.grid, *back.grid);
  for (size_t t = 0; t < 2; ++t) {
    expect_same(ts.steps[t].field("density"), back.steps[t].field("density"));
    // The vector comes back through the CF standard names as "wind".
    expect_same(ts.steps[t].field("velocity"), back.steps[t].field("wind"));
  }
  // A time range.
  VolumeReadOptions o;
  o.time_begin = 1;
  EXPECT_EQ(read_volume_file(path, o).steps.size(), 1u);
  fs::remove_all(d);
}

TEST(VolumeFiles, NetcdfCfPackingAndMissingValues) {
  const fs::path d = temp_dir("refsplat_cf");
  const std::string path = (d / "cf.nc").string();
  int nc, dx, dy, dz, v;
  ASSERT_EQ(nc_create(path.c_str(), NC_CLOBBER, &nc), NC_NOERR);
  nc_def_dim(nc, "z", 1, &dz);
  nc_def_dim(nc, "y", 1, &dy);
  nc_def_dim(nc, "x", 5, &dx);
  const int dims[3] = {dz, dy, dx};
  nc_def_var(nc, "p", NC_SHORT, 3, dims, &v);
  const short fill = -1;
  const double scale = 0.5, offset = 100, range[2] = {0, 1000};
  nc_put_att_short(nc, v, "_FillValue", NC_SHORT, 1, &fill);
  nc_put_att_double(nc, v, "scale_factor", NC_DOUBLE, 1, &scale);
  nc_put_att_double(nc, v, "add_offset", NC_DOUBLE, 1, &offset);
  nc_put_att_double(nc, v, "valid_range", NC_DOUBLE, 2, range);
  nc_enddef(nc);
  const short raw[5] = {10, -1, 2000, 0, 7};
  nc_put_var_short(nc, v, raw);
  nc_close(nc);
  const TimeSeries ts = read_volume_file(path);
  const Field& f = ts.steps[0].field("p");
  EXPECT_EQ(f.data[0], 105.0f);     // 10 * 0.5 + 100
  EXPECT_TRUE(std::isnan(f.data[1]));  // the fill value
  EXPECT_TRUE(std::isnan(f.data[2]));  // outside the valid range
  EXPECT_EQ(f.data[3], 100.0f);
  EXPECT_EQ(f.missing, 2u);
  fs::remove_all(d);
}

// Found by fuzzing: a classic file's record count is not bounded by its size
// when the records hold little or nothing; the reader must refuse a huge one
// before allocating per step (it once allocated 13 GB for the time axis).
// A classic-format file cut short must be refused, naming the variable whose
// data is missing, never read as fill values or as another variable's bytes.
TEST(VolumeFiles, NetcdfTruncatedClassicFilesAreRefused) {
  const fs::path d = temp_dir("refsplat_nc_cut");
  for (int format : {NC_CLOBBER, NC_CLOBBER | NC_64BIT_OFFSET}) {
    const std::string path = (d / "full.nc").string();
    int nc, dt, dz, dy, dx, a, u, v;
    ASSERT_EQ(nc_create(path.c_str(), format, &nc), NC_NOERR);
    nc_def_dim(nc, "time", NC_UNLIMITED, &dt);
    nc_def_dim(nc, "z", 3, &dz);
    nc_def_dim(nc, "y", 4, &dy);
    nc_def_dim(nc, "x", 5, &dx);
    const int fixed[3] = {dz, dy, dx}, rec[4] = {dt, dz, dy, dx};
    nc_def_var(nc, "a", NC_FLOAT, 3, fixed, &a);
    nc_def_var(nc, "u", NC_FLOAT, 4, rec, &u);
    nc_def_var(nc, "v", NC_SHORT, 4, rec, &v);
    nc_enddef(nc);
    std::vector<float> fa(60), fu(180);
    std::vector<short> sv(180);
    for (size_t i = 0; i < fu.size(); ++i) fu[i] = float(i), sv[i] = short(i);
    for (size_t i = 0; i < fa.size(); ++i) fa[i] = -float(i);
    nc_put_var_float(nc, a, fa.data());
    const size_t start[4] = {0, 0, 0, 0}, count[4] = {3, 3, 4, 5};
    nc_put_vara_float(nc, u, start, count, fu.data());
    nc_put_vara_short(nc, v, start, count, sv.data());
    nc_close(nc);
    VolumeReadOptions all;
    all.variables = {"u", "v"};  // a (no time axis) is checked by its extent, not read
    ASSERT_EQ(read_volume_file(path, all).steps.size(), 3u);
    std::string bytes;
    {
      std::ifstream in(path, std::ios::binary);
      bytes.assign(std::istreambuf_iterator<char>(in), {});
    }
    // One byte short (the last record's v), half the file, and just past the header (a's data).
    const std::pair<size_t, const char*> cuts[] = {
        {bytes.size() - 1, "'v'"}, {bytes.size() / 2 + 40, "'u'"}, {bytes.size() - 180 * 2 - 180 * 4 - 200, "'a'"}};
    for (const auto& [size, var] : cuts) {
      const std::string cut = (d / "cut.nc").string();
      std::ofstream(cut, std::ios::binary).write(bytes.data(), std::streamsize(size));
      try {
        read_volume_file(cut, all);
        ADD_FAILURE() << "a file cut to " << size << " of " << bytes.size() << " bytes was read";
      } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("truncated: variable " + std::string(var)), std::string::npos)
            << size << " of " << bytes.size() << ": " << e.what();
      }
    }
  }
  fs::remove_all(d);
}

// Errors a user of real data met, each naming the file and what to do.
TEST(VolumeFiles, SceneErrorsNameTheFile) {
  const fs::path d = temp_dir("refsplat_scene_errors");
  const std::string path = (d / "one.nc").string();
  int nc, dx, dy, v;
  ASSERT_EQ(nc_create(path.c_str(), NC_CLOBBER, &nc), NC_NOERR);
  nc_def_dim(nc, "y", 2, &dy);
  nc_def_dim(nc, "x", 2, &dx);
  const int dims[2] = {dy, dx};
  nc_def_var(nc, "empty", NC_FLOAT, 2, dims, &v);
  const float fill = -999;
  nc_put_att_float(nc, v, "_FillValue", NC_FLOAT, 1, &fill);
  nc_enddef(nc);
  const float q[4] = {-999, -999, -999, -999};
  nc_put_var_float(nc, v, q);
  nc_close(nc);
  auto error_of = [](const Scene& s) {
    try {
      SceneRenderer(s, load_scene_volume(s));
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  Scene s;
  s.file = path;
  s.scalar = "empty";
  s.time_step = 5;
  EXPECT_NE(error_of(s).find("one.nc: time step 5 is past the file's last (it has 1 time step, number 0)"),
            std::string::npos) << error_of(s);
  s.time_step = 0;
  EXPECT_NE(error_of(s).find("'empty' has no values (all missing) in " + path), std::string::npos) << error_of(s);
  fs::remove_all(d);
}

// CF time values as dates (checked against Python's datetime).
TEST(VolumeFiles, CfTimesAsDates) {
  EXPECT_EQ(cf_time_string(979800, "hours since 1900-01-01 00:00:0.0"), "2011-10-11 00:00");
  EXPECT_EQ(cf_time_string(1.5e9, "seconds since 1970-01-01"), "2017-07-14 02:40");
  EXPECT_EQ(cf_time_string(1.25, "days since 2000-02-28 12:00:00", "gregorian"), "2000-02-29 18:00");
  EXPECT_EQ(cf_time_string(-1, "minutes since 1600-03-01", "proleptic_gregorian"), "1600-02-29 23:59");
  EXPECT_EQ(cf_time_string(90, "seconds since 2020-01-01T00:00:30"), "2020-01-01 00:02");
  // Others stay numbers, with their units.
  EXPECT_EQ(cf_time_string(3, "Month"), "3 Month");
  EXPECT_EQ(cf_time_string(10, "days since 2000-01-01", "noleap"), "10 days since 2000-01-01");
  EXPECT_EQ(cf_time_string(5, ""), "5");
}

// CF 4.3: which way a vertical coordinate grows, from positive or its units.
TEST(VolumeFiles, NetcdfVerticalDirectionFromCf) {
  const fs::path d = temp_dir("refsplat_nc_positive");
  struct Case {
    const char* positive;
    const char* units;
    bool down;
  };
  const Case cases[] = {{nullptr, "hPa", true}, {nullptr, "Pa", true},  {nullptr, "millibar", true},
                        {nullptr, "m", false},  {"down", "m", true},    {"up", "hPa", false},
                        {nullptr, nullptr, false}};
  for (const Case& c : cases) {
    const std::string path = (d / "z.nc").string();
    int nc, dz, dx, vz, v;
    ASSERT_EQ(nc_create(path.c_str(), NC_CLOBBER, &nc), NC_NOERR);
    nc_def_dim(nc, "z", 2, &dz);
    nc_def_dim(nc, "x", 2, &dx);
    nc_def_var(nc, "z", NC_DOUBLE, 1, &dz, &vz);
    if (c.positive) nc_put_att_text(nc, vz, "positive", std::strlen(c.positive), c.positive);
    if (c.units) nc_put_att_text(nc, vz, "units", std::strlen(c.units), c.units);
    const int dims[3] = {dz, dx, dx};
    nc_def_var(nc, "q", NC_FLOAT, 3, dims, &v);
    nc_enddef(nc);
    const double z[2] = {1000, 500};
    const float q[8] = {1, 2, 3, 4, 5, 6, 7, 8};
    nc_put_var_double(nc, vz, z);
    nc_put_var_float(nc, v, q);
    nc_close(nc);
    EXPECT_EQ(read_volume_file(path).z_positive_down, c.down) << (c.positive ? c.positive : "-") << " "
                                                              << (c.units ? c.units : "-");
  }
  // The writer records the direction.
  TimeSeries ts = read_volume_file((d / "z.nc").string());
  ts.z_positive_down = true;
  write_netcdf(ts, (d / "w.nc").string());
  EXPECT_TRUE(read_volume_file((d / "w.nc").string()).z_positive_down);
  fs::remove_all(d);
}

// CF 4.2: a longitude whose uniform steps go once round is periodic.
TEST(VolumeFiles, NetcdfGlobalLongitudeIsPeriodic) {
  const fs::path d = temp_dir("refsplat_nc_lon");
  struct Case {
    int n;
    double step;
    const char* units;
    bool periodic;
  };
  const Case cases[] = {{144, 2.5, "degrees_east", true}, {143, 2.5, "degrees_east", false}, {144, 2.5, "m", false},
                        {36, 10, "degree_east", true}};
  for (const Case& c : cases) {
    const std::string path = (d / "lon.nc").string();
    int nc, dy, dx, vx, v;
    ASSERT_EQ(nc_create(path.c_str(), NC_CLOBBER, &nc), NC_NOERR);
    nc_def_dim(nc, "y", 2, &dy);
    nc_def_dim(nc, "x", size_t(c.n), &dx);
    nc_def_var(nc, "x", NC_DOUBLE, 1, &dx, &vx);
    nc_put_att_text(nc, vx, "units", std::strlen(c.units), c.units);
    const int dims[2] = {dy, dx};
    nc_def_var(nc, "q", NC_FLOAT, 2, dims, &v);
    nc_enddef(nc);
    std::vector<double> x(size_t(c.n));
    for (int i = 0; i < c.n; ++i) x[size_t(i)] = i * c.step;
    std::vector<float> q(2 * size_t(c.n), 1.0f);
    nc_put_var_double(nc, vx, x.data());
    nc_put_var_float(nc, v, q.data());
    nc_close(nc);
    EXPECT_EQ(read_volume_file(path).grid->period(0) == 360.0, c.periodic) << c.n << " x " << c.step << " " << c.units;
  }
  fs::remove_all(d);
}

// Grid-relative winds (CF x_wind, y_wind) make the wind when no
// earth-relative ones do; the vector says which variables it is made of.
TEST(VolumeFiles, NetcdfGridRelativeWind) {
  const fs::path d = temp_dir("refsplat_nc_xwind");
  const std::string path = (d / "w.nc").string();
  int nc, dy, dx, vu, vv;
  ASSERT_EQ(nc_create(path.c_str(), NC_CLOBBER, &nc), NC_NOERR);
  nc_def_dim(nc, "y", 2, &dy);
  nc_def_dim(nc, "x", 3, &dx);
  const int dims[2] = {dy, dx};
  nc_def_var(nc, "ugrd", NC_FLOAT, 2, dims, &vu);
  nc_def_var(nc, "vgrd", NC_FLOAT, 2, dims, &vv);
  nc_put_att_text(nc, vu, "standard_name", 6, "x_wind");
  nc_put_att_text(nc, vv, "standard_name", 6, "y_wind");
  nc_enddef(nc);
  const float u[6] = {1, 2, 3, 4, 5, 6}, v[6] = {-1, -2, -3, -4, -5, -6};
  nc_put_var_float(nc, vu, u);
  nc_put_var_float(nc, vv, v);
  nc_close(nc);
  const TimeSeries ts = read_volume_file(path);
  const Field& wind = ts.steps[0].field("wind");
  EXPECT_EQ(wind.vector(4), glm::vec3(5, -5, 0));
  EXPECT_EQ(wind.origin, "components ugrd, vgrd, 0");
  fs::remove_all(d);
}

// Omega (Pa s-1) as the w of a wind in m s-1 is pointed out, and the scene
// can scale or negate a component.
TEST(VolumeFiles, WindComponentsInDifferentUnitsAreFlagged) {
  const fs::path d = temp_dir("refsplat_nc_omega");
  const std::string path = (d / "w.nc").string();
  int nc, dy, dx, ids[3];
  ASSERT_EQ(nc_create(path.c_str(), NC_CLOBBER, &nc), NC_NOERR);
  nc_def_dim(nc, "y", 2, &dy);
  nc_def_dim(nc, "x", 3, &dx);
  const int dims[2] = {dy, dx};
  const char* names[3] = {"u", "v", "omega"};
  const char* units[3] = {"m s-1", "m s-1", "Pa s-1"};
  for (int c = 0; c < 3; ++c) {
    nc_def_var(nc, names[c], NC_FLOAT, 2, dims, &ids[c]);
    nc_put_att_text(nc, ids[c], "units", std::strlen(units[c]), units[c]);
  }
  nc_enddef(nc);
  const float val[6] = {1, 2, 3, 4, 5, 6};
  for (int c = 0; c < 3; ++c) nc_put_var_float(nc, ids[c], val);
  nc_close(nc);
  VolumeReadOptions o;
  o.vector_components = {"u", "v", "omega"};
  const TimeSeries ts = read_volume_file(path, o);
  ASSERT_EQ(ts.warnings.size(), 1u);
  EXPECT_NE(ts.warnings[0].find("different units (u: m s-1, v: m s-1, omega: Pa s-1)"), std::string::npos)
      << ts.warnings[0];
  o.vector_components = {"u", "v"};
  EXPECT_TRUE(read_volume_file(path, o).warnings.empty());
  // data.vector_scale: omega negated and scaled.
  Scene s;
  s.file = path;
  s.file_vector = {"u", "v", "omega"};
  s.vector_scale = {1, 1, -0.1};
  std::vector<std::string> warnings;
  const Volume v = load_scene_volume(s, &warnings);
  EXPECT_EQ(warnings.size(), 1u);
  EXPECT_EQ(v.field("wind").vector(2), glm::vec3(3, 3, -0.3f));
  fs::remove_all(d);
}

// A vector technique takes the volume's only vector field when the scene
// names none (a VTK file's "wind"), and asks when there are several.
TEST(VolumeFiles, VectorTechniquesDefaultToTheOnlyVector) {
  const fs::path d = temp_dir("refsplat_only_vector");
  Volume v(Grid::regular({4, 4, 4}));
  std::vector<float> w(3 * 64, 0.5f), s(64, 1.0f);
  v.add_scalar("t", s);
  v.add_vector("wind", w);
  write_vtk(v, (d / "w.vtk").string(), false);
  Scene sc;
  sc.technique = Technique::LineBundles;
  sc.file = (d / "w.vtk").string();
  sc.scalar = "t";
  sc.width = sc.height = 32;
  EXPECT_GT(SceneRenderer(sc, load_scene_volume(sc)).draw_list(0).primitive_count(), 0u);
  Volume two = load_scene_volume(sc);
  two.add_vector("gust", w);
  try {
    SceneRenderer(sc, std::move(two));
    ADD_FAILURE() << "two vectors, none named, were accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("several vector fields (wind, gust)"), std::string::npos) << e.what();
  }
  fs::remove_all(d);
}

TEST(VolumeFiles, NetcdfHugeRecordCountIsRefusedBeforeAllocating) {
  const fs::path d = temp_dir("refsplat_nc_records");
  const std::string path = (d / "rec.nc").string();
  int nc, dt, dx, dy, v, vt;
  ASSERT_EQ(nc_create(path.c_str(), NC_CLOBBER, &nc), NC_NOERR);
  nc_def_dim(nc, "time", NC_UNLIMITED, &dt);
  nc_def_dim(nc, "y", 1, &dy);
  nc_def_dim(nc, "x", 2, &dx);
  const int dims[3] = {dt, dy, dx};
  nc_def_var(nc, "p", NC_FLOAT, 3, dims, &v);
  nc_def_var(nc, "time", NC_DOUBLE, 1, &dt, &vt);
  nc_enddef(nc);
  const float raw[2] = {1, 2};
  const size_t start[3] = {0, 0, 0}, count[3] = {1, 1, 2};
  nc_put_vara_float(nc, v, start, count, raw);
  const double t = 3.0;
  const size_t t_start = 0, t_count = 1;
  nc_put_vara_double(nc, vt, &t_start, &t_count, &t);
  nc_close(nc);
  EXPECT_EQ(read_volume_file(path).times, std::vector<double>{3.0});
  // numrecs is the big-endian word after the magic.
  std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
  f.seekp(4);
  f.write("\x7f\xff\xff\xf0", 4);
  f.close();
  try {
    read_volume_file(path);
    ADD_FAILURE() << "a file claiming 2^31 records was read";
  } catch (const std::exception& e) {
    // The records it claims lie beyond its end: refused from the header,
    // before anything is allocated from the count.
    EXPECT_NE(std::string(e.what()).find("truncated: variable 'p'"), std::string::npos) << e.what();
  }
  // Its last step alone is refused too: those bytes are not in the file
  // (libnetcdf would return fill values for them).
  VolumeReadOptions o;
  o.time_begin = 0x7ffffff0 - 1;
  EXPECT_THROW(read_volume_file(path, o), std::runtime_error);
  fs::remove_all(d);
}

TEST(VolumeFiles, RealWindDataFromNcarGraphics) {
  const char* path = "/usr/share/ncarg/data/cdf/nc4uvt.nc";
  if (!fs::exists(path)) GTEST_SKIP() << "libncarg-data is not installed";
  VolumeReadOptions o;
  o.variables = {"T", "U", "V"};
  o.vector_components = {"U", "V"};
  const TimeSeries ts = read_volume_file(path, o);
  ASSERT_EQ(ts.steps.size(), 1u);
  const Grid& g = *ts.grid;
  EXPECT_EQ(g.dims(), (std::array<int, 3>{128, 64, 14}));
  EXPECT_FALSE(g.increasing(2));  // pressure levels: 1000 hPa down to 10
  EXPECT_EQ(g.coord(2, 0), 1000.0);
  EXPECT_TRUE(ts.z_positive_down);  // lev: units "hPa"
  {
    // Drawn upright in every mode: 10 hPa (the last level) highest.
    Scene up;
    up.file = path;
    for (VerticalAxis mode : {VerticalAxis::Coordinate, VerticalAxis::Index, VerticalAxis::Log}) {
      up.vertical = mode;
      const Volume drawn = scene_volume_of_step(up, ts, 0);
      EXPECT_GT(drawn.grid().coord(2, 13), drawn.grid().coord(2, 0)) << int(mode);
    }
    // The camera is in the data's coordinates too: 0 hPa is above the top.
    up.scalar = "T";
    up.vertical = VerticalAxis::Coordinate;
    const SceneRenderer r(up, scene_volume_of_step(up, ts, 0));
    EXPECT_GT(r.drawn_point({0, 0, 0}).z, r.volume().grid().coord(2, 13));
    EXPECT_NEAR(r.drawn_point({0, 0, 500}).z, -500, 1e-3);
    up.z_positive_down = false;  // the scene may overrule the file
    up.vertical = VerticalAxis::Coordinate;
    const Volume as_is = scene_volume_of_step(up, ts, 0);
    EXPECT_LT(as_is.grid().coord(2, 13), as_is.grid().coord(2, 0));
  }
  const auto t = value_range(ts.steps[0].field("T"));
  ASSERT_TRUE(t);
  EXPECT_GT(t->first, 150.0f);  // kelvin
  EXPECT_LT(t->second, 330.0f);
  // And it renders: line bundles of the wind, coloured by temperature.
  Scene s;
  s.file = path;
  s.file_variables = {"T", "U", "V"};
  s.file_vector = {"U", "V"};
  s.vector = "wind";
  s.scalar = "T";
  s.technique = Technique::LineBundles;
  s.color_by_scalar = true;
  s.width = s.height = 64;
  s.line_bundles.lines = 3;
  FrameInfo info;
  const SceneRenderer r(s, load_scene_volume(s));
  r.render(0, RasterOptions{}, &info);
  EXPECT_GT(info.splats, 100000u);
  // Drawn with the levels evenly spaced; "height" keeps the pressure.
  s.vertical = VerticalAxis::Index;
  s.z_scale = 3;
  const Volume v = load_scene_volume(s);
  EXPECT_EQ(v.grid().coord(2, 13), 39.0);
  EXPECT_EQ(v.grid().coord(0, 1), g.coord(0, 1));
  EXPECT_EQ(v.field("height").data[v.grid().index(0, 0, 13)], float(g.coord(2, 13)));
  EXPECT_EQ(v.field("T").data, ts.steps[0].field("T").data);
}

// A CDF-1 file byte by byte: dimensions (name, length; 0 = unlimited) and
// variables (name, dimension ids, type), no attributes, each variable's data
// starting right after the header (64 zero bytes follow it).
std::string classic_netcdf(const std::vector<std::pair<std::string, uint32_t>>& dims,
                           const std::vector<std::tuple<std::string, std::vector<uint32_t>, uint32_t>>& vars) {
  auto header = [&](uint32_t begin) {
    std::string out("CDF\x01", 4);
    auto u32 = [&](uint32_t v) {
      for (int s = 24; s >= 0; s -= 8) out.push_back(char((v >> s) & 0xff));
    };
    auto name = [&](const std::string& n) {
      u32(uint32_t(n.size()));
      out += n;
      out.append((4 - n.size() % 4) % 4, '\0');
    };
    u32(0);                                // numrecs
    u32(10), u32(uint32_t(dims.size()));  // NC_DIMENSION
    for (const auto& [n, len] : dims) name(n), u32(len);
    u32(0), u32(0);                        // no global attributes
    u32(11), u32(uint32_t(vars.size()));  // NC_VARIABLE
    for (const auto& [n, ids, type] : vars) {
      name(n);
      u32(uint32_t(ids.size()));
      for (uint32_t id : ids) u32(id);
      u32(0), u32(0), u32(type), u32(0), u32(begin);  // no attributes, type, vsize, begin
    }
    return out;
  };
  return header(uint32_t(header(0).size())) + std::string(64, '\0');
}

TEST(VolumeFiles, BadFilesHaveClearErrors) {
  const fs::path d = temp_dir("refsplat_bad");
  auto write = [&](const char* name, const std::string& text) {
    std::ofstream(d / name, std::ios::binary) << text;
    return (d / name).string();
  };
  auto error_of = [](const std::string& path) {
    try {
      read_volume_file(path);
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::string header = "# vtk DataFile Version 3.0\nt\nASCII\nDATASET STRUCTURED_POINTS\n";
  const std::pair<std::string, std::string> cases[] = {
      {write("a.vtk", "hello\n"), "not a VTK legacy file"},
      {write("b.vtk", header + "DIMENSIONS 2 2 2\nPOINT_DATA 9\n"), "POINT_DATA 9 does not match DIMENSIONS"},
      {write("c.vtk", header + "DIMENSIONS 2 2 2\nPOINT_DATA 8\nSCALARS s float\nLOOKUP_TABLE default\n1 2 3\n"),
       "truncated"},
      {write("c2.vtk", header + "DIMENSIONS 2 1 1\nPOINT_DATA 2\nSCALARS s float\nLOOKUP_TABLE default\n1 x 3\n"),
       "expected a number"},
      {write("d.vtk", header + "DIMENSIONS 100000 100000 100000\n"), "larger than 65536"},
      {write("e.vtk", header + "DIMENSIONS 60000 60000 60000\n"), "too large"},
      {write("f.vtk", header + "DIMENSIONS 2 2 2\nCELL_DATA 1\n"), "CELL_DATA is not supported"},
      {write("g.nrrd", "NRRD0004\ntype: float\ndimension: 3\nsizes: 4 4 4\nencoding: raw\n\n1234"), "truncated"},
      {write("h.nrrd", "NRRD0004\ntype: float\ndimension: 2\nsizes: 4 4\nencoding: raw\n\n"), "only 3D scalars"},
      {write("i.nrrd", "NRRD0004\ntype: float\ndimension: 3\nsizes: 2 2 2\nencoding: gzip\n\nnot gzip at all"),
       "gzip data is corrupt"},
      {write("j.nrrd", "PNG..."), "not a NRRD file"},
      {write("j2.nrrd", "NRRD0004\ntype: float\ndimension: 3\nsizes: 1 1 1\nencoding: raw\nline skip: 999999999999\n\n1234"),
       "line skip beyond the data"},
      {write("j3.nrrd", "NRRD0004\ntype: float\ndimension: 3\nsizes: 1 1 1\nencoding: raw\nbyte skip: -2\n\n1234"),
       "byte skip must be >= 0 or -1"},
      {write("k.json", R"({"data": "k.raw", "dims": [4, 4, 4], "type": "float32"})"), "cannot open"},
      {write("l.json", R"({"data": "l.raw", "dims": [2, 2, 2], "type": "float32"})"), "the data file has 3 bytes"},
      {write("m.json", R"({"data": "m.raw", "dims": [2, 2, 2], "type": "complex"})"), "type 'complex'"},
      {write("n.json", R"({"data": "m.raw", "dims": [2, 2], "type": "float32"})"), "'dims' must be [nx, ny, nz]"},
      {write("o.json", R"({"data": "m.raw", "dims": [2, 2, 2], "colour": 1})"), "unknown key 'colour'"},
      {write("p.nc", "hello, not netcdf"), "not a readable NetCDF file"},
      {write("p2.nc", std::string("CDF\x01", 4) + std::string(28, 0)), "no 2D or 3D numeric variables"},
      // libnetcdf dies of SIGFPE on an unknown type (found by fuzzing).
      {write("p3.nc", classic_netcdf({{"x", 2}}, {{"v", {0}, 12}})), "a variable has an unknown type"},
      {write("p4.nc", classic_netcdf({{"t", 0}, {"x", 2}}, {{"v", {1, 0}, 5}})),
       "the unlimited dimension is not a variable's first"},
      {write("p5.nc", classic_netcdf({{"t", 0}, {"u", 0}}, {})), "more than one unlimited dimension"},
      // A stack overflow inside nc_inq_dim (found by fuzzing).
      {write("p6.nc", classic_netcdf({{std::string(257, 'x'), 2}}, {})), "a name is longer than NC_MAX_NAME"},
      {write("q.xyz", ""), "unknown volume format"},
      {(d / "adir.nc").string(), "is a directory, not a data file"},
      {(d / "missing.vtk").string(), "missing.vtk: no such file"},
      // A BINARY section under an ASCII header: no raw bytes in the message.
      {write("r.vtk", header + "DIMENSIONS 2 1 1\nPOINT_DATA 2\nSCALARS s float\nLOOKUP_TABLE default\n" +
                          std::string("\x3f\xc0\x00\x00\x7f\x01", 6)),
       "got '?\\xc0\\x00\\x00\\x7f\\x01' (binary data in a file whose header says ASCII?)"},
  };
  fs::create_directories(d / "adir.nc");
  write("l.raw", "abc");
  for (const auto& [path, want] : cases) {
    const std::string got = error_of(path);
    EXPECT_NE(got.find(want), std::string::npos) << path << "\n  wanted: " << want << "\n  got:    " << got;
  }
  // byte skip -1: the data are the file's last bytes, whatever precedes them.
  {
    const float v = 2.5f;
    std::string bytes(reinterpret_cast<const char*>(&v), 4);
    std::ofstream(d / "tail.nrrd", std::ios::binary)
        << "NRRD0004\ntype: float\ndimension: 3\nsizes: 1 1 1\nendian: little\nencoding: raw\nbyte skip: -1\n\njunk" << bytes;
    EXPECT_EQ(read_volume_file((d / "tail.nrrd").string()).steps[0].fields()[0].data[0], 2.5f);
  }
  // NaN data in a file is missing data.
  std::ofstream(d / "nan.vtk") << header << "DIMENSIONS 2 1 1\nPOINT_DATA 2\nSCALARS s float\nLOOKUP_TABLE default\n1 nan\n";
  EXPECT_EQ(read_volume_file((d / "nan.vtk").string()).steps[0].field("s").missing, 1u);
  fs::remove_all(d);
}

}  // namespace

// Every reader reads a window (VolumeReadOptions::window) as the whole
// file's window_of(), bit for bit, on the window's grid; with grid_only,
// the whole grid and no values.
TEST(VolumeFiles, EveryFormatReadsAWindowAsTheWholeFilesWindow) {
  const fs::path d = temp_dir("refsplat_windows");
  const Volume v = sample_volume(true);
  const Volume reg = sample_volume(false);
  std::vector<std::string> files;
  auto add = [&](const std::string& name) { files.push_back((d / name).string()); return files.back(); };
  write_vtk(v, add("binary.vtk"), true);
  write_vtk(v, add("ascii.vtk"), false);
  write_nrrd(reg, "velocity", add("raw.nrrd"), false);
  write_nrrd(reg, "density", add("gzip.nrrd"), true);
  write_raw_json(reg, "velocity", add("little.json"), false);
  write_raw_json(reg, "density", add("big.json"), true);
  TimeSeries nc;
  nc.grid = v.shared_grid();
  nc.times = {0.0};
  nc.steps = {v};
  write_netcdf(nc, add("subarrays.nc"));
  {
    // ASCII NRRD, and a detached header, by hand.
    std::ofstream a(add("ascii.nrrd"));
    a << "NRRD0004\ntype: float\ndimension: 3\nsizes: 4 3 5\nencoding: ascii\n\n";
    for (int i = 0; i < 60; ++i) a << i * 0.25 << (i % 4 == 3 ? "\n" : " ");
    std::ofstream h(add("detached.nhdr"));
    h << "NRRD0004\ntype: float\ndimension: 3\nsizes: 4 3 5\nencoding: raw\nendian: little\ndata file: raw.bin\n";
    std::ofstream r(d / "raw.bin", std::ios::binary);
    for (int i = 0; i < 60; ++i) {
      const float f = float(i) * 1.5f - 7;
      r.write(reinterpret_cast<const char*>(&f), 4);
    }
  }
  const std::array<std::array<int, 3>, 2> boxes[] = {
      {{{0, 0, 0}, {4, 3, 5}}}, {{{1, 0, 2}, {3, 2, 5}}}, {{{3, 2, 4}, {4, 3, 5}}}, {{{0, 1, 0}, {2, 3, 1}}}};
  for (const std::string& f : files) {
    const TimeSeries whole = read_volume_file(f);
    VolumeReadOptions g;
    g.grid_only = true;
    const TimeSeries grid = read_volume_file(f, g);
    EXPECT_TRUE(grid.steps.empty()) << f;
    expect_same_grid(*grid.grid, *whole.grid);
    for (const auto& [lo, hi] : boxes) {
      VolumeReadOptions o;
      o.window = VolumeReadOptions::Window{lo, hi};
      const TimeSeries w = read_volume_file(f, o);
      const Volume ref = window_of(whole.steps[0], lo, hi);
      ASSERT_EQ(w.steps.size(), 1u) << f;
      EXPECT_EQ(w.grid->offset(), lo) << f;
      expect_same_grid(*w.grid, ref.grid());
      for (const Field& fd : ref.fields()) {
        expect_same(fd, w.steps[0].field(fd.name));
        EXPECT_EQ(w.steps[0].field(fd.name).missing, fd.missing) << f << " " << fd.name;
      }
    }
    VolumeReadOptions out;
    out.window = VolumeReadOptions::Window{{0, 0, 0}, {5, 3, 5}};
    try {
      read_volume_file(f, out);
      ADD_FAILURE() << f << ": a window beyond the grid was read";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("not within the grid"), std::string::npos) << e.what();
    }
  }
  fs::remove_all(d);
}
