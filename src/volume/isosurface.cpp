#include "volume/isosurface.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <glm/geometric.hpp>

namespace refsplat {

TriangleMesh isosurface(const Grid& g, const Field& f, float iso) {
  if (f.kind != FieldKind::Scalar) throw std::invalid_argument("an isosurface needs a scalar field");
  TriangleMesh mesh;
  const auto& d = g.dims();
  if (d[0] < 2 || d[1] < 2 || d[2] < 2) return mesh;
  // Corner c of a cell: bit 0 x, bit 1 y, bit 2 z. Six tetrahedra around the
  // diagonal 0-7 (in this numbering), the same in every cell.
  static const int tets[6][4] = {{0, 1, 3, 7}, {0, 3, 2, 7}, {0, 2, 6, 7}, {0, 6, 4, 7}, {0, 4, 5, 7}, {0, 5, 1, 7}};
  auto value = [&](int i, int j, int k) { return f.data[g.index(i, j, k)]; };
  auto grad = [&](int i, int j, int k) {
    // Central differences in index space, scaled by the local spacing.
    glm::vec3 r;
    const int idx[3] = {i, j, k};
    for (int a = 0; a < 3; ++a) {
      int lo[3] = {i, j, k}, hi[3] = {i, j, k};
      const bool wraps = g.period(a) > 0;
      lo[a] = idx[a] > 0 ? idx[a] - 1 : wraps ? d[a] - 1 : 0;
      hi[a] = idx[a] < d[a] - 1 ? idx[a] + 1 : wraps ? 0 : d[a] - 1;
      const float fl = value(lo[0], lo[1], lo[2]), fh = value(hi[0], hi[1], hi[2]);
      const double xl = lo[a] == idx[a] ? g.coord(a, idx[a]) : g.coord_before(a, idx[a]);
      const double xh = hi[a] == idx[a] ? g.coord(a, idx[a]) : g.coord_after(a, idx[a]);
      const double dx = xh - xl;
      r[a] = (std::isnan(fl) || std::isnan(fh) || dx == 0) ? 0.0f : float((fh - fl) / dx);
    }
    return r;
  };
  // Cells per axis; a periodic axis has one more, across its seam.
  int cells[3];
  for (int a = 0; a < 3; ++a) cells[a] = g.period(a) > 0 ? d[a] : d[a] - 1;
  for (int k = 0; k < cells[2]; ++k)
    for (int j = 0; j < cells[1]; ++j)
      for (int i = 0; i < cells[0]; ++i) {
        glm::vec3 p[8], n[8];
        float v[8];
        bool skip = false;
        for (int c = 0; c < 8; ++c) {
          const int at[3] = {i + (c & 1), j + ((c >> 1) & 1), k + (c >> 2)};
          int idx[3];
          glm::dvec3 pos;
          for (int a = 0; a < 3; ++a) {
            const bool across = at[a] == d[a];  // the seam: the first node, one period on
            idx[a] = across ? 0 : at[a];
            pos[a] = across ? g.coord_after(a, d[a] - 1) : g.coord(a, at[a]);
          }
          v[c] = value(idx[0], idx[1], idx[2]);
          if (std::isnan(v[c])) skip = true;
          p[c] = glm::vec3(pos);
          n[c] = grad(idx[0], idx[1], idx[2]);
        }
        if (skip) continue;
        for (const auto& t : tets) {
          int in[4], out[4], ni = 0, no = 0;
          for (int q = 0; q < 4; ++q) (v[t[q]] < iso ? in[ni++] : out[no++]) = t[q];
          if (ni == 0 || no == 0) continue;
          auto cut = [&](int a, int b) {
            const float s = (iso - v[a]) / (v[b] - v[a]);
            glm::vec3 nn = n[a] * (1 - s) + n[b] * s;
            const float l = glm::length(nn);
            nn = l > 0 ? -nn / l : glm::vec3(0, 0, 1);
            mesh.positions.push_back(p[a] * (1 - s) + p[b] * s);
            mesh.normals.push_back(nn);
          };
          if (ni == 1 || no == 1) {
            const int lone = ni == 1 ? in[0] : out[0];
            const int* others = ni == 1 ? out : in;
            for (int q = 0; q < 3; ++q) cut(lone, others[q]);
          } else {
            // Two in, two out: the quad (i0o0, i0o1, i1o1, i1o0) as two triangles.
            cut(in[0], out[0]);
            cut(in[0], out[1]);
            cut(in[1], out[1]);
            cut(in[0], out[0]);
            cut(in[1], out[1]);
            cut(in[1], out[0]);
          }
        }
      }
  return mesh;
}

}  // namespace refsplat
