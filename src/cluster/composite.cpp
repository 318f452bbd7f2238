#include "cluster/composite_p.h"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <stdexcept>

namespace refsplat::cluster_detail {

namespace {

template <class T>
void put(Bytes& b, const T* data, size_t n) {
  const auto* p = reinterpret_cast<const uint8_t*>(data);
  b.insert(b.end(), p, p + n * sizeof(T));
}

class Reader {
 public:
  explicit Reader(const Bytes& b) : b_(b) {}
  bool done() const { return at_ == b_.size(); }
  template <class T>
  void get(T* out, size_t n) {
    if (b_.size() - at_ < n * sizeof(T)) throw std::runtime_error("bricks: a truncated message from another rank");
    std::memcpy(out, b_.data() + at_, n * sizeof(T));
    at_ += n * sizeof(T);
  }

 private:
  const Bytes& b_;
  size_t at_ = 0;
};

// Band r of n: rows [h r / n, h (r + 1) / n).
int band_start(int h, int r, int n) { return int(int64_t(h) * r / n); }

// A layer's piece inside rows [y0, y1), appended to a message.
void put_piece(Bytes& out, const Layer& l, int y0, int y1) {
  const PixelRect r = intersect(l.rect, PixelRect{l.rect.x0, y0, l.rect.x1, y1});
  if (r.empty()) return;
  const int32_t head[5] = {l.brick, r.x0, r.y0, r.x1, r.y1};
  put(out, head, 5);
  const size_t lw = size_t(l.rect.width()), plane = l.rect.pixels();
  for (const std::vector<float>* v : {&l.add, &l.keep})
    for (int k = 0; k < 4; ++k)
      for (int y = r.y0; y < r.y1; ++y)
        put(out, v->data() + size_t(k) * plane + size_t(y - l.rect.y0) * lw, lw);
}

// A piece from another rank, checked against the image and the bricks
// before anything is folded with it.
Layer get_piece(Reader& in, int width, int y0, int y1, size_t bricks) {
  int32_t head[5];
  in.get(head, 5);
  Layer l;
  l.brick = head[0];
  l.rect = {head[1], head[2], head[3], head[4]};
  if (l.rect.empty() || l.rect.x0 < 0 || l.rect.x1 > width || l.rect.y0 < y0 || l.rect.y1 > y1 || l.brick < 0 ||
      size_t(l.brick) >= bricks)
    throw std::runtime_error("bricks: a piece from another rank that is not of this rank's band");
  l.add.resize(4 * l.rect.pixels());
  l.keep.resize(4 * l.rect.pixels());
  in.get(l.add.data(), l.add.size());
  in.get(l.keep.data(), l.keep.size());
  return l;
}

Framebuffer in_format(Framebuffer f32, ColorFormat format) {
  if (format == ColorFormat::Float32) return f32;
  Framebuffer out(f32.width(), f32.height(), format);
  const size_t n = f32.pixel_count();
  for (int k = 0; k < 4; ++k) {
    const float* src = f32.plane_f32(k);
    uint8_t* dst = out.plane_u8(k);
    for (size_t i = 0; i < n; ++i) dst[i] = float_to_unorm8(src[i]);
  }
  std::copy_n(f32.depth_data(), n, out.depth_data());
  return out;
}

}  // namespace

std::optional<Framebuffer> composite_bricks(DrawnBricks& drawn, ColorFormat format, Comm& comm, BrickedReport* report) {
  const int me = comm.rank(), ranks = comm.size();
  const int w = drawn.base.width(), h = drawn.base.height();
  RankReport& mine = drawn.report;
  const std::vector<Layer>& layers = drawn.layers;
  const std::vector<int>& position = drawn.position;
  Framebuffer* base = &drawn.base;
  std::string error;
  Clock::time_point t0;
  // Every stage that can fail (packing, unpacking and folding can run out
  // of memory) ends in an agreement, so a rank that fails never leaves the
  // others waiting in the next collective.

  // Direct-send: each layer's piece of band r goes to rank r; this rank's
  // own band is folded from its layers as they are.
  t0 = Clock::now();
  std::vector<Bytes> send(static_cast<size_t>(ranks));
  try {
    for (int r = 0; r < ranks; ++r)
      if (r != me)
        for (const Layer& l : layers) put_piece(send[size_t(r)], l, band_start(h, r, ranks), band_start(h, r + 1, ranks));
  } catch (const std::exception& e) {
    error = e.what();
  }
  agree(comm, error);
  for (const Bytes& b : send) mine.bytes_sent += b.size();
  const std::vector<Bytes> received = comm.exchange(send);
  send.clear();
  mine.exchange_seconds = seconds_since(t0);

  // The fold of this rank's band, in visibility order.
  t0 = Clock::now();
  const int y0 = band_start(h, me, ranks), y1 = band_start(h, me + 1, ranks);
  try {
    std::vector<Layer> pieces;
    for (int r = 0; r < ranks; ++r) {
      mine.bytes_received += received[size_t(r)].size();
      Reader in(received[size_t(r)]);
      while (!in.done()) pieces.push_back(get_piece(in, w, y0, y1, position.size()));
    }
    std::vector<const Layer*> folded;
    for (const Layer& l : pieces) folded.push_back(&l);
    for (const Layer& l : layers) folded.push_back(&l);
    std::sort(folded.begin(), folded.end(),
              [&](const Layer* a, const Layer* b) { return position[size_t(a->brick)] < position[size_t(b->brick)]; });
    fold_layers(*base, folded, y0, y1);
  } catch (const std::exception& e) {
    error = e.what();
  }
  agree(comm, error);
  mine.fold_seconds = seconds_since(t0);

  // Rank 0 gathers the bands (and the reports).
  Bytes band;
  const int32_t rows[2] = {y0, y1};
  put(band, rows, 2);
  for (int k = 0; k < 4; ++k) put(band, base->plane_f32(k) + size_t(y0) * size_t(w), size_t(y1 - y0) * size_t(w));
  const std::vector<Bytes> bands = comm.gather(band);
  Bytes rep;
  put(rep, &mine, 1);
  const std::vector<Bytes> reports = comm.gather(rep);
  if (me != 0) return std::nullopt;
  for (const Bytes& b : bands) {
    Reader in(b);
    int32_t r[2];
    in.get(r, 2);
    if (r[0] < 0 || r[1] < r[0] || r[1] > h) throw std::runtime_error("bricks: a band from another rank out of the image");
    for (int k = 0; k < 4; ++k) in.get(base->plane_f32(k) + size_t(r[0]) * size_t(w), size_t(r[1] - r[0]) * size_t(w));
  }
  if (report) {
    report->bricks = 0;
    report->ranks.clear();
    for (const Bytes& b : reports) {
      RankReport r;
      Reader in(b);
      in.get(&r, 1);
      report->ranks.push_back(r);
      report->bricks += r.bricks;
    }
  }
  return in_format(std::move(*base), format);
}

}  // namespace refsplat::cluster_detail
