#include "test_util.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "io/image_io.h"

namespace refsplat::test {

Framebuffer render(const DrawList& dl, ColorFormat format, const RasterOptions& opt) {
  Framebuffer fb(dl.width(), dl.height(), format);
  rasterize(dl, fb, opt);
  return fb;
}

bool same_pixels(const Framebuffer& a, const Framebuffer& b) {
  return a.width() == b.width() && a.height() == b.height() && a.format() == b.format() &&
         std::memcmp(a.color_bytes(), b.color_bytes(), a.color_byte_count()) == 0 &&
         std::memcmp(a.depth_data(), b.depth_data(), size_t(a.width()) * a.height() * 4) == 0;
}

std::string first_difference(const Framebuffer& a, const Framebuffer& b) {
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x) {
      const Rgba ca = a.color(x, y), cb = b.color(x, y);
      if (std::memcmp(ca.data(), cb.data(), 16) != 0 || a.depth(x, y) != b.depth(x, y))
        return std::to_string(x) + "," + std::to_string(y) + ": (" + std::to_string(ca[0]) + " " +
               std::to_string(ca[1]) + " " + std::to_string(ca[2]) + " " + std::to_string(ca[3]) + ") vs (" +
               std::to_string(cb[0]) + " " + std::to_string(cb[1]) + " " + std::to_string(cb[2]) + " " +
               std::to_string(cb[3]) + ")";
    }
  return "";
}

namespace {

uint64_t units_of(const Command& c) {
  switch (c.op) {
    case Op::Triangles:
      return c.count / 3;
    case Op::Quads:
      return c.count / 4;
    case Op::Lines:
      return c.count / 2;
    case Op::Points:
      return c.count;
    default:
      return 0;
  }
}

uint32_t vertices_per_unit(Op op) { return op == Op::Triangles ? 3 : op == Op::Quads ? 4 : op == Op::Lines ? 2 : 1; }

uint64_t primitive_units(const DrawList& dl) {
  uint64_t n = 0;
  for (const Command& c : dl.commands()) n += units_of(c);
  return n;
}

std::string output_dir() {
  const char* d = std::getenv("REFSPLAT_TEST_OUTPUT");
  return d != nullptr && d[0] != '\0' ? std::string(d) : ::testing::TempDir();
}

Framebuffer difference_image(const Framebuffer& a, const Framebuffer& b) {
  Framebuffer d(a.width(), a.height());
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x) {
      const Rgba ca = a.color(x, y), cb = b.color(x, y);
      const bool differ = std::memcmp(ca.data(), cb.data(), 16) != 0 || a.depth(x, y) != b.depth(x, y);
      const size_t p = size_t(y) * size_t(a.width()) + size_t(x);
      const float grey = 0.3f * (ca[0] + ca[1] + ca[2]) / 3.0f;
      d.plane_f32(0)[p] = differ ? 1.0f : grey;
      d.plane_f32(1)[p] = differ ? 0.0f : grey;
      d.plane_f32(2)[p] = differ ? 0.0f : grey;
      d.plane_f32(3)[p] = 1.0f;
    }
  return d;
}

}  // namespace

DrawList drawlist_prefix(const DrawList& dl, uint64_t primitives) {
  DrawList out(dl.width(), dl.height());
  for (size_t i = 1; i < dl.states().size(); ++i) out.add_state_entry(dl.states()[i]);
  for (const ClearValues& c : dl.clears()) out.add_clear_entry(c);
  for (const auto& t : dl.textures()) out.add_texture_entry(t);
  out.mutable_vertices() = dl.vertices();
  out.mutable_line_vertices() = dl.line_vertices();
  uint64_t left = primitives;
  for (const Command& c : dl.commands()) {
    const uint64_t units = units_of(c);
    if (units == 0) {
      out.append_command(c);
      continue;
    }
    if (left == 0) break;
    const uint64_t take = std::min(units, left);
    out.append_command({c.op, c.index, uint32_t(take) * vertices_per_unit(c.op)});
    left -= take;
  }
  return out;
}

std::string compare_renders(const DrawList& dl, ColorFormat format, const RasterOptions& a, const RasterOptions& b,
                            const std::string& name) {
  return compare_renderers(
      dl, [&](const DrawList& d) { return render(d, format, a); }, [&](const DrawList& d) { return render(d, format, b); },
      name);
}

std::string compare_renderers(const DrawList& dl, const Renderer& ra, const Renderer& rb, const std::string& name) {
  if (same_pixels(ra(dl), rb(dl))) return "";
  // The shortest differing prefix: its last primitive is the first one
  // drawn differently (or the first whose difference stays visible).
  uint64_t good = 0, bad = primitive_units(dl);
  while (bad - good > 1) {
    const uint64_t mid = good + (bad - good) / 2;
    const DrawList p = drawlist_prefix(dl, mid);
    (same_pixels(ra(p), rb(p)) ? good : bad) = mid;
  }
  const DrawList p = drawlist_prefix(dl, bad);
  const Framebuffer fa = ra(p), fb = rb(p);
  // Locate primitive number bad - 1 (0-based) in the command stream.
  uint64_t seen = 0;
  size_t command = 0;
  uint64_t within = 0;
  for (size_t i = 0; i < dl.commands().size(); ++i) {
    const uint64_t u = units_of(dl.commands()[i]);
    if (seen + u >= bad) {
      command = i, within = bad - seen - 1;
      break;
    }
    seen += u;
  }
  const std::string base = output_dir() + "/" + name;
  write_image(fa, base + "-a.png", true);
  write_image(fb, base + "-b.png", true);
  write_image(difference_image(fa, fb), base + "-diff.png");
  const Command& c = dl.commands()[command];
  return "first difference at primitive " + std::to_string(bad - 1) + " (command " + std::to_string(command) + ", " +
         to_string(c.op) + " #" + std::to_string(within) + "), pixel " + first_difference(fa, fb) + "; images " + base +
         "-{a,b,diff}.png";
}

std::string compare_tiers(const DrawList& dl, ColorFormat format, const std::string& name, RasterOptions base) {
  RasterOptions ref = base;
  ref.path = RasterPath::Reference;
  std::string out;
  for (RasterPath p : {RasterPath::Scalar, RasterPath::Simd, RasterPath::Wide}) {
    RasterOptions o = base;
    o.path = p;
    const std::string r = compare_renders(dl, format, ref, o, name + "-" + to_string(p));
    if (!r.empty()) out += std::string(to_string(p)) + " vs reference: " + r + "\n";
  }
  return out;
}

}  // namespace refsplat::test
