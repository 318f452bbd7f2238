// Bricked rendering (src/cluster/bricks.h, bricked_frame.h): the bricks,
// their visibility order, the assignment, and frames that are byte-identical
// for any rank count. The ranks here are threads of one process (ThreadComm),
// so the property is tested without MPI and under the sanitizers; ctest's
// bricks_mpi runs the same frames through mpirun.
#include <gtest/gtest.h>

#include <unistd.h>

#include <barrier>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <functional>
#include <set>
#include <thread>

#include "cluster/bricked_frame.h"
#include "cluster/bricks.h"
#include "cluster/comm.h"
#include "io/image_hash.h"
#include "io/scene_volume.h"
#include "io/volume_file.h"
#include "scene/examples.h"
#include "test_util.h"
#include "volume/procedural.h"

using namespace refsplat;

namespace {

// N ranks as N threads: every collective meets at a barrier, where each
// rank leaves its part in a shared table and takes what it is owed.
class ThreadComm final : public Comm {
 public:
  struct Shared {
    explicit Shared(int n) : ranks(n), sync(n), table(size_t(n) * size_t(n)), strings(size_t(n)) {}
    int ranks;
    std::barrier<> sync;
    std::vector<Bytes> table;  // [from * n + to]
    std::vector<std::string> strings;
  };
  ThreadComm(Shared& s, int rank) : s_(s), rank_(rank) {}
  int rank() const override { return rank_; }
  int size() const override { return s_.ranks; }
  std::string first_error(const std::string& mine) override {
    s_.strings[size_t(rank_)] = mine;
    s_.sync.arrive_and_wait();
    std::string out;
    for (int r = 0; r < s_.ranks && out.empty(); ++r)
      if (!s_.strings[size_t(r)].empty()) out = (s_.ranks > 1 ? "rank " + std::to_string(r) + ": " : "") + s_.strings[size_t(r)];
    s_.sync.arrive_and_wait();
    return out;
  }
  std::vector<Bytes> exchange(const std::vector<Bytes>& send) override {
    for (int r = 0; r < s_.ranks; ++r) s_.table[cell(rank_, r)] = send[size_t(r)];
    s_.sync.arrive_and_wait();
    std::vector<Bytes> in;
    for (int r = 0; r < s_.ranks; ++r) in.push_back(s_.table[cell(r, rank_)]);
    s_.sync.arrive_and_wait();
    return in;
  }
  std::vector<Bytes> gather(std::span<const uint8_t> mine) override {
    std::vector<Bytes> send(static_cast<size_t>(s_.ranks));
    send[0] = Bytes(mine.begin(), mine.end());
    std::vector<Bytes> in = exchange(send);
    return rank_ == 0 ? in : std::vector<Bytes>{};
  }
  void barrier() override { s_.sync.arrive_and_wait(); }

 private:
  size_t cell(int from, int to) const { return size_t(from) * size_t(s_.ranks) + size_t(to); }
  Shared& s_;
  int rank_;
};

using DrawOnRank = std::function<std::optional<Framebuffer>(Comm&, const RasterOptions&)>;

// The frame `draw` gives on `ranks` thread ranks: rank 0's image.
Framebuffer on_ranks(int ranks, const DrawOnRank& draw) {
  ThreadComm::Shared shared(ranks);
  std::vector<std::optional<Framebuffer>> out(static_cast<size_t>(ranks));
  std::vector<std::string> errors(static_cast<size_t>(ranks));
  std::vector<std::thread> threads;
  for (int r = 0; r < ranks; ++r)
    threads.emplace_back([&, r] {
      ThreadComm comm(shared, r);
      RasterOptions opt;
      opt.threads = 1;
      try {
        out[size_t(r)] = draw(comm, opt);
      } catch (const std::exception& e) {
        errors[size_t(r)] = e.what();
      }
    });
  for (auto& t : threads) t.join();
  for (int r = 1; r < ranks; ++r) EXPECT_EQ(errors[size_t(r)], errors[0]) << "every rank fails with one message";
  if (!errors[0].empty()) throw std::runtime_error(errors[0]);
  for (int r = 1; r < ranks; ++r) EXPECT_FALSE(out[size_t(r)]) << "only rank 0 has the image";
  return std::move(*out[0]);
}

// The frame drawn in `bricks` bricks by `ranks` thread ranks, each holding
// the whole volume.
Framebuffer bricked(const SceneRenderer& sr, int bricks, int ranks, int frame = 0) {
  return on_ranks(ranks, [&](Comm& c, const RasterOptions& o) { return render_bricked(sr, frame, bricks, c, o); });
}

// The same, each rank holding only its bricks' windows.
Framebuffer bricked_windows(const Scene& s, int bricks, int ranks, int frame = 0) {
  return on_ranks(ranks, [&](Comm& c, const RasterOptions& o) { return render_bricked_windows(s, frame, bricks, c, o); });
}

Scene small(const char* example, int size = 24, int pixels = 96) {
  Scene s = example_scene(example);
  s.size = size;
  s.width = s.height = pixels;
  s.threads = 1;
  return s;
}

float max_difference(const Framebuffer& a, const Framebuffer& b) {
  float m = 0;
  for (int k = 0; k < 4; ++k)
    for (size_t i = 0; i < a.pixel_count(); ++i) m = std::max(m, std::fabs(a.plane_f32(k)[i] - b.plane_f32(k)[i]));
  return m;
}

}  // namespace

TEST(Bricks, AreTheOctreeNodesAtTheLevelBelowTheRoot) {
  const Grid g = Grid::regular({32, 32, 32}, {0, 0, 0}, {1, 1, 1});
  const Octree o(g);
  EXPECT_EQ(make_bricks(o, 1).nodes.size(), 1u);
  const BrickSet b8 = make_bricks(o, 8);
  EXPECT_EQ(b8.nodes.size(), 8u);
  EXPECT_EQ(b8.level, o.top_level() - 1);
  EXPECT_EQ(make_bricks(o, 64).nodes.size(), 64u);
  EXPECT_EQ(b8.brick_of(15, 16, 31), (1 * 2 + 1) * 2 + 0);  // x low, y high, z high: (z * 2 + y) * 2 + x
  // A flat grid has fewer nodes than 8^levels: only those with points.
  const Grid flat = Grid::regular({32, 32, 4}, {0, 0, 0}, {1, 1, 1});
  EXPECT_EQ(make_bricks(Octree(flat), 8).nodes.size(), 4u);
}

TEST(Bricks, RefuseCountsThatAreNoPowerOfEightOrTooDeep) {
  const Grid g = Grid::regular({16, 16, 16}, {0, 0, 0}, {1, 1, 1});
  const Octree o(g);  // 4 levels above the points
  for (int k : {0, 2, 7, 9, 16, 63, 65})
    EXPECT_THROW(
        {
          try {
            make_bricks(o, k);
          } catch (const std::invalid_argument& e) {
            EXPECT_NE(std::string(e.what()).find("power of eight"), std::string::npos) << e.what();
            throw;
          }
        },
        std::invalid_argument)
        << k;
  EXPECT_NO_THROW(make_bricks(o, 4096));
  EXPECT_THROW(make_bricks(o, 32768), std::invalid_argument);
}

// For every two bricks side by side, the one on the far side of their
// shared face (from the eye, or along the view direction) comes first.
TEST(Bricks, OrderIsAVisibilityOrderForEveryView) {
  const Grid g = Grid::regular({24, 20, 16}, {-1, -2, 0}, {0.5, 0.4, 0.7});
  const Octree o(g);
  const BrickSet b = make_bricks(o, 64);
  test::Rng rng{15};
  int pairs = 0;
  for (int view = 0; view < 40; ++view) {
    const glm::dvec3 eye{rng.range(-30, 30), rng.range(-30, 30), rng.range(-30, 30)};
    const Projection p = view % 2 ? Projection::Orthographic : Projection::Perspective;
    const Camera cam(eye, {2, 2, 4}, {0, 0, 1}, p, 64, 64);
    const std::vector<int> order = brick_order(b, o, cam);
    ASSERT_EQ(std::set<int>(order.begin(), order.end()).size(), b.nodes.size());
    std::vector<int> pos(b.nodes.size());
    for (size_t i = 0; i < order.size(); ++i) pos[size_t(order[i])] = int(i);
    for (size_t lo = 0; lo < b.nodes.size(); ++lo)
      for (int a = 0; a < 3; ++a) {
        std::array<int, 3> n = b.nodes[lo];
        ++n[size_t(a)];
        if (n[size_t(a)] >= b.dims[size_t(a)]) continue;
        const size_t hi = size_t((n[2] * b.dims[1] + n[1]) * b.dims[0] + n[0]);
        const int first = n[size_t(a)] << b.level;  // the high brick's first point
        const double face = 0.5 * (g.coord(a, first - 1) + g.coord(a, first));
        const bool high_nearer = p == Projection::Perspective ? eye[a] > face : cam.direction()[a] < 0;
        if (p == Projection::Orthographic && std::fabs(cam.direction()[a]) < 1e-9) continue;  // tied: either
        EXPECT_EQ(pos[hi] < pos[lo], !high_nearer) << "view " << view << " axis " << a;
        ++pairs;
      }
  }
  EXPECT_GT(pairs, 1000);
}

TEST(Bricks, SplitKeepsEveryPointOnceInItsOrder) {
  const Grid g = Grid::regular({20, 20, 20}, {0, 0, 0}, {1, 1, 1});
  const Octree o(g);
  const BrickSet b = make_bricks(o, 8);
  std::vector<uint32_t> order(g.point_count());
  for (size_t i = 0; i < order.size(); ++i) order[i] = uint32_t((i * 7919) % order.size());  // a permutation
  const auto parts = split_by_brick(b, g, order);
  size_t total = 0;
  for (size_t br = 0; br < parts.size(); ++br) {
    total += parts[br].size();
    for (size_t n = 0; n < parts[br].size(); ++n) {
      const uint32_t p = parts[br][n];
      EXPECT_EQ(b.brick_of(int(p % 20), int(p / 20 % 20), int(p / 400)), int(br));
    }
  }
  EXPECT_EQ(total, order.size());
  // Each brick's points in the order they came.
  std::vector<size_t> at(order.size());
  for (size_t i = 0; i < order.size(); ++i) at[order[i]] = i;
  for (const auto& part : parts)
    for (size_t n = 1; n < part.size(); ++n) EXPECT_LT(at[part[n - 1]], at[part[n]]);
}

TEST(Bricks, AssignmentBalancesCostAndIsDeterministic) {
  const std::vector<uint64_t> cost{5, 4, 3, 3, 1, 0};
  EXPECT_EQ(assign_bricks(cost, 2), (std::vector<int>{0, 1, 1, 0, 1, 0}));  // loads 8 and 8
  EXPECT_EQ(assign_bricks(cost, 1), std::vector<int>(6, 0));
  EXPECT_EQ(assign_bricks(cost, 8), (std::vector<int>{0, 1, 2, 3, 4, 5}));  // more ranks than bricks: some idle
}

// The bricked frame is byte-identical for 1 to 3 ranks, for each technique,
// and close to the unbricked one: the same sums, associated differently.
TEST(Bricks, FramesAreTheSameBytesForAnyRankCount) {
  for (const char* example : {"tornado", "tornado-vands", "tornado-line-bundles", "tornado-noise"}) {
    const Scene s = small(example);
    const SceneRenderer sr(s, load_scene_volume(s));
    RasterOptions one;
    one.threads = 1;
    const Framebuffer whole = sr.render(0, one);
    for (int k : {1, 8, 64}) {
      const Framebuffer ref = bricked(sr, k, 1);
      EXPECT_EQ(ref.format(), s.framebuffer);
      for (int ranks : {2, 3})  // and 4, through mpirun (bricks_mpi)
        EXPECT_EQ(hex64(hash_framebuffer(bricked(sr, k, ranks))), hex64(hash_framebuffer(ref)))
            << example << ", " << k << " bricks, " << ranks << " ranks";
      if (s.framebuffer == ColorFormat::Float32) {
        // Measured: at most 1.1e-6 (docs/clusters.md); the depth plane is the opaque part's, exactly.
        EXPECT_LE(max_difference(ref, whole), 4e-6f) << example << ", " << k << " bricks";
        EXPECT_TRUE(std::equal(ref.depth_data(), ref.depth_data() + ref.pixel_count(), whole.depth_data()));
      }
    }
  }
}

TEST(Bricks, GoldenFrame) {
  const Scene s = small("tornado-vands", 32, 128);
  const SceneRenderer sr(s, load_scene_volume(s));
  EXPECT_EQ(hex64(hash_framebuffer(bricked(sr, 8, 3))), "90d9270b8311e433");
}

TEST(Bricks, AFailureOnOneRankIsEveryRanksOneMessage) {
  const Scene s = small("tornado");
  const SceneRenderer sr(s, load_scene_volume(s));
  try {
    bricked(sr, 7, 3);
    ADD_FAILURE() << "7 bricks were accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("rank 0: bricks: 7 is not a power of eight"), std::string::npos) << e.what();
  }
}

TEST(Bricks, ALayerRefusesBlendsThatReadTheDestination) {
  DrawList dl(16, 16);
  PipelineState st;
  st.blend_enable = true;
  st.blend_src = BlendFactor::DstColor;
  st.blend_dst = BlendFactor::Zero;
  dl.set_state(st);
  dl.quad({1, 1, 0, 1, 1, 1, 1, 1, 0, 0}, {5, 1, 0, 1, 1, 1, 1, 1, 0, 0}, {5, 5, 0, 1, 1, 1, 1, 1, 0, 0},
          {1, 5, 0, 1, 1, 1, 1, 1, 0, 0});
  const Framebuffer base(16, 16);
  Framebuffer scratch(16, 16);
  EXPECT_THROW(render_layer(0, dl, base, scratch, {}), std::invalid_argument);
}

// Ranks that read only their bricks' windows of the volume draw the bytes
// of ranks that hold it whole: every technique, brick count and rank count,
// orthographic with tied axes and perspective, octree and depth order, a
// stride, a hair's reach beyond its brick.
TEST(Bricks, WindowsOfTheVolumeDrawTheWholeVolumesBytes) {
  struct Case {
    const char* example;
    void (*change)(Scene&);
    const char* what;
  };
  const Case cases[] = {
      {"tornado", [](Scene&) {}, "orthographic along z (tied axes)"},
      {"tornado", [](Scene& s) { s.order = DrawOrder::DepthSorted; s.stride = 3; }, "depth order, stride 3"},
      {"tornado-vands", [](Scene&) {}, ""},
      {"tornado-line-bundles", [](Scene& s) { s.projection = Projection::Perspective; s.orbit_frames = 7; }, "perspective, orbited"},
      {"tornado-noise", [](Scene&) {}, ""},
      {"tornado-hairs", [](Scene& s) { s.hairs.draw_surface = false; s.hairs.splat_size = 1.5; }, "contour hairs whose starts reach a node beyond the brick"},
      {"tornado-hairs-time", [](Scene&) {}, "the next time step"},
  };
  for (const Case& c : cases) {
    Scene s = small(c.example, 21);  // 21: partial bricks at the upper faces
    c.change(s);
    const SceneRenderer sr(s, load_scene_volume(s));
    for (int k : {8, 64}) {
      const std::string whole = hex64(hash_framebuffer(bricked(sr, k, 1, 1)));
      for (int ranks : {1, 3})
        EXPECT_EQ(hex64(hash_framebuffer(bricked_windows(s, k, ranks, 1))), whole)
            << c.example << " (" << c.what << "), " << k << " bricks, " << ranks << " ranks";
    }
  }
}

// A rectilinear tornado with pressure-like levels (decreasing unevenly).
Volume pressure_tornado(int n) {
  const Volume t = tornado_volume(n, 0.0);
  std::vector<double> x, y, z;
  for (int i = 0; i < n; ++i) {
    x.push_back(t.grid().coord(0, i));
    y.push_back(t.grid().coord(1, i));
    z.push_back(1000.0 - 40.0 * i - 0.5 * i * i);
  }
  Volume v(Grid::rectilinear(x, y, z));
  for (const Field& f : t.fields()) v.add(f);
  return v;
}

// The same from data files, drawn remapped (a pressure axis, a log axis).
// The ranks here are threads, so the file is VTK (its window's rows read
// from the mapped file): HDF5 prints diagnostics when NetCDF-4 is read from
// a thread other than the first. NetCDF's own subarrays are checked below
// and, through mpirun, by ctest's bricks_mpi.
TEST(Bricks, WindowsOfADataFileDrawTheWholeFilesBytes) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("refsplat_brick_windows-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string vtk = (dir / "tornado.vtk").string();
  write_vtk(pressure_tornado(19), vtk, true);
  for (const VerticalAxis axis : {VerticalAxis::Coordinate, VerticalAxis::Log}) {
    Scene s = small("tornado-vands");
    s.file = vtk;
    s.vertical = axis;
    s.z_positive_down = true;
    s.projection = Projection::Perspective;
    const SceneRenderer sr(s, load_scene_volume(s));
    for (int k : {8, 64}) {
      const std::string whole = hex64(hash_framebuffer(bricked(sr, k, 1)));
      for (int ranks : {1, 2})
        EXPECT_EQ(hex64(hash_framebuffer(bricked_windows(s, k, ranks))), whole)
            << "vertical " << int(axis) << ", " << k << " bricks, " << ranks << " ranks";
    }
  }
  fs::remove_all(dir);
}

// NetCDF reads a window's subarrays: every field of the window equals the
// whole volume's window_of(), bit for bit, for windows at the corners, in
// the middle and one node thin.
TEST(Bricks, NetcdfWindowsAreTheWholeFilesWindows) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("refsplat_brick_windows_nc-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  TimeSeries ts;
  const Volume v = pressure_tornado(13);
  ts.grid = v.shared_grid();
  ts.times = {0.0, 1.0};
  ts.steps = {v, v};
  Scene s = small("tornado-hairs-time");  // reads the next time step too
  s.file = (dir / "tornado.nc").string();
  s.file_vector = {};
  write_netcdf(ts, s.file);
  s.z_positive_down = true;
  const Volume whole = load_scene_volume(s);
  const SceneVolumeWindows source(s);
  EXPECT_EQ(source.drawn_grid()->dims(), whole.grid().dims());
  const std::array<std::array<int, 3>, 2> boxes[] = {
      {{{0, 0, 0}, {5, 6, 7}}}, {{{8, 7, 6}, {13, 13, 13}}}, {{{3, 4, 5}, {9, 10, 6}}}, {{{0, 0, 0}, {13, 13, 13}}}};
  for (const auto& [lo, hi] : boxes) {
    const Volume w = source.window(lo, hi);
    const Volume ref = window_of(whole, lo, hi);
    ASSERT_EQ(w.fields().size(), ref.fields().size());
    EXPECT_EQ(w.grid().offset(), lo);
    for (int a = 0; a < 3; ++a)
      for (int n = 0; n < w.grid().dim(a); ++n) EXPECT_EQ(w.grid().coord(a, n), ref.grid().coord(a, n));
    for (const Field& f : ref.fields()) {
      ASSERT_TRUE(w.has(f.name)) << f.name;
      const Field& g = w.field(f.name);
      EXPECT_EQ(g.missing, f.missing) << f.name;
      EXPECT_EQ(0, std::memcmp(g.data.data(), f.data.data(), f.data.size() * sizeof(float))) << f.name;
    }
  }
  fs::remove_all(dir);
}

TEST(Bricks, WindowsRefuseAnIsosurface) {
  Scene s = small("tornado-hairs");  // its contour surface is drawn opaque
  try {
    bricked_windows(s, 8, 2);
    ADD_FAILURE() << "an isosurface was drawn from windows";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("isosurface needs the whole volume"), std::string::npos) << e.what();
  }
}
