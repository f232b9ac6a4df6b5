#include "textures/cone_map.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <thread>
#include <vector>

namespace texbench {
namespace {

// Depth and its gradient (per UV unit, along columns and rows), sampled once.
struct DepthField {
  int w = 0, h = 0;
  std::vector<float> depth, gx, gy;

  explicit DepthField(const FloatImage& height) : w(height.width), h(height.height) {
    const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
    depth.resize(n);
    gx.resize(n);
    gy.resize(n);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) depth[index(x, y)] = 1.0f - height.at(x, y);
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        const auto d = [&](int xx, int yy) { return depth[index((xx + w) % w, (yy + h) % h)]; };
        gx[index(x, y)] = (d(x + 1, y) - d(x - 1, y)) * static_cast<float>(w) / 2.0f;
        gy[index(x, y)] = (d(x, y + 1) - d(x, y - 1)) * static_cast<float>(h) / 2.0f;
      }
    }
  }
  std::size_t index(int x, int y) const {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x);
  }
};

// The shortest signed offset from a to b on a ring of n texels.
int wrapOffset(int a, int b, int n) {
  int o = (b - a) % n;
  if (o < -n / 2) o += n;
  if (o >= (n + 1) / 2) o -= n;
  return o;
}

// The ratio texel q imposes on p, or 1 when q is not an exit for rays over p.
float candidate(const DepthField& f, int px, int py, float dp, int qx, int qy) {
  const std::size_t qi = f.index(qx, qy);
  const float dq = f.depth[qi];
  if (dq >= dp) return 1.0f;
  const float ox = static_cast<float>(wrapOffset(px, qx, f.w)) / static_cast<float>(f.w);
  const float oy = static_cast<float>(wrapOffset(py, qy, f.h)) / static_cast<float>(f.h);
  const float t = std::sqrt(ox * ox + oy * oy);
  if (t <= 0) return 1.0f;
  const float slope = (f.gx[qi] * ox + f.gy[qi] * oy) / t;  // depth rise along the ray's direction
  if (slope * t <= dq) return 1.0f;                         // slope <= dq / t: not an exit
  return std::min(1.0f, t / (dp - dq));
}

// How far a block may be summarised by its bound: its size and depth range as fractions of its
// distance and of p's depth below it.
constexpr float kTolerance = 1.0f / 16.0f;

struct Node {
  int x0, y0, x1, y1;  // texel rectangle [x0, x1) x [y0, y1)
  float min_depth;
  float max_depth;
  float max_gradient;                // largest |grad d|
  float gx_lo, gx_hi, gy_lo, gy_hi;  // bounding box of the gradients
  int first_child;                   // -1 for a leaf (one texel)
  int child_count;
};

class Quadtree {
 public:
  explicit Quadtree(const DepthField& f) : f_(f) {
    nodes_.reserve(static_cast<std::size_t>(f.w) * static_cast<std::size_t>(f.h) * 3 / 2 + 16);
    nodes_.push_back({});
    build(0, 0, 0, f.w, f.h);
  }

  // `tested` counts the leaves examined (per caller, so threads share no counter).
  float coneRatio(int px, int py, std::uint64_t& tested) const {
    const float dp = f_.depth[f_.index(px, py)];
    Search s{px, py, dp, 1.0f, tested};
    if (dp > 0) visit(0, s);
    return s.best;
  }

 private:
  void build(int node, int x0, int y0, int x1, int y1) {
    Node n{x0, y0, x1, y1, 2.0f, -1.0f, 0.0f, 1e30f, -1e30f, 1e30f, -1e30f, -1, 0};
    if (x1 - x0 == 1 && y1 - y0 == 1) {
      const std::size_t i = f_.index(x0, y0);
      n.min_depth = n.max_depth = f_.depth[i];
      n.max_gradient = std::sqrt(f_.gx[i] * f_.gx[i] + f_.gy[i] * f_.gy[i]);
      n.gx_lo = n.gx_hi = f_.gx[i];
      n.gy_lo = n.gy_hi = f_.gy[i];
      nodes_[static_cast<std::size_t>(node)] = n;
      return;
    }
    const int xm = x1 - x0 > 1 ? (x0 + x1) / 2 : x1;
    const int ym = y1 - y0 > 1 ? (y0 + y1) / 2 : y1;
    const std::array<std::array<int, 4>, 4> parts{
        {{x0, y0, xm, ym}, {xm, y0, x1, ym}, {x0, ym, xm, y1}, {xm, ym, x1, y1}}};
    n.first_child = static_cast<int>(nodes_.size());
    for (const auto& p : parts)
      if (p[2] > p[0] && p[3] > p[1]) ++n.child_count;
    nodes_.resize(nodes_.size() + static_cast<std::size_t>(n.child_count));
    int c = n.first_child;
    for (const auto& p : parts) {
      if (p[2] <= p[0] || p[3] <= p[1]) continue;
      build(c, p[0], p[1], p[2], p[3]);
      const Node& k = nodes_[static_cast<std::size_t>(c)];
      n.min_depth = std::min(n.min_depth, k.min_depth);
      n.max_depth = std::max(n.max_depth, k.max_depth);
      n.max_gradient = std::max(n.max_gradient, k.max_gradient);
      n.gx_lo = std::min(n.gx_lo, k.gx_lo);
      n.gx_hi = std::max(n.gx_hi, k.gx_hi);
      n.gy_lo = std::min(n.gy_lo, k.gy_lo);
      n.gy_hi = std::max(n.gy_hi, k.gy_hi);
      ++c;
    }
    nodes_[static_cast<std::size_t>(node)] = n;
  }

  // Nearest and farthest UV distance from texel p to the rectangle, on the torus.
  static float axisGap(int p, int lo, int hi, int n) {
    if (p >= lo && p < hi) return 0.0f;
    const int a = ((lo - p) % n + n) % n;        // forward to the near edge
    const int b = ((p - (hi - 1)) % n + n) % n;  // backward to the far edge
    return static_cast<float>(std::min(a, b)) / static_cast<float>(n);
  }

  struct Search {
    int px, py;
    float dp;
    float best;
    std::uint64_t& tested;
  };

  void visit(int index, Search& s) const {
    const int px = s.px, py = s.py;
    const float dp = s.dp;
    const Node& n = nodes_[static_cast<std::size_t>(index)];
    if (n.min_depth >= dp) return;  // nothing in it is above p
    const float gx = axisGap(px, n.x0, n.x1, f_.w), gy = axisGap(py, n.y0, n.y1, f_.h);
    const float near = std::sqrt(gx * gx + gy * gy);
    if (near >= s.best * (dp - n.min_depth)) return;  // its best possible ratio is no better
    const float wx = static_cast<float>(n.x1 - n.x0) / static_cast<float>(f_.w);
    const float wy = static_cast<float>(n.y1 - n.y0) / static_cast<float>(f_.h);
    const float diagonal = std::sqrt(wx * wx + wy * wy);
    const float far = near + diagonal;
    // An exit needs grad . dir > d_q / t >= min_depth / far somewhere in the block. The
    // directions from p into the block lie within `spread` of the one to its centre.
    const float need = n.min_depth / far;
    if (n.max_gradient <= need) return;
    if (n.first_child < 0) {
      ++s.tested;
      s.best = std::min(s.best, candidate(f_, px, py, dp, n.x0, n.y0));
      return;
    }
    if (near > 0) {
      const float ox = static_cast<float>(wrapOffset(px, (n.x0 + n.x1) / 2, f_.w)) / static_cast<float>(f_.w);
      const float oy = static_cast<float>(wrapOffset(py, (n.y0 + n.y1) / 2, f_.h)) / static_cast<float>(f_.h);
      const float len = std::sqrt(ox * ox + oy * oy);
      const float dx = ox / len, dy = oy / len;
      const float spread = std::min(2.0f, diagonal / near);
      // A linear function's maximum over the gradient box is at a corner.
      const float along = std::max(dx * n.gx_lo, dx * n.gx_hi) + std::max(dy * n.gy_lo, dy * n.gy_hi);
      if (along + n.max_gradient * spread <= need) return;
      // Far and flat enough: the block's bound stands for its texels. It is never above their
      // own ratios, so the cone only narrows (safe); by about 2 * kTolerance when the block
      // holds an exit, more when its gradient bound merely allows one (tests measure it).
      if (diagonal <= kTolerance * near && n.max_depth - n.min_depth <= kTolerance * (dp - n.min_depth)) {
        s.best = std::min(s.best, near / (dp - n.min_depth));
        return;
      }
    }
    // Nearest child first, so that a good bound arrives early and prunes the rest.
    std::array<std::pair<float, int>, 4> order{};
    for (int i = 0; i < n.child_count; ++i) {
      const Node& c = nodes_[static_cast<std::size_t>(n.first_child + i)];
      const float cx = axisGap(px, c.x0, c.x1, f_.w), cy = axisGap(py, c.y0, c.y1, f_.h);
      order[static_cast<std::size_t>(i)] = {cx * cx + cy * cy, n.first_child + i};
    }
    // Insertion sort of at most four (std::sort trips GCC 12's array-bounds warning here).
    for (int i = 1; i < n.child_count; ++i)
      for (int j = i; j > 0 && order[static_cast<std::size_t>(j)] < order[static_cast<std::size_t>(j - 1)]; --j)
        std::swap(order[static_cast<std::size_t>(j)], order[static_cast<std::size_t>(j - 1)]);
    for (int i = 0; i < n.child_count; ++i) visit(order[static_cast<std::size_t>(i)].second, s);
  }

  const DepthField& f_;
  std::vector<Node> nodes_;
};

FloatImage withDepth(const DepthField& f) {
  FloatImage out(f.w, f.h, 2);
  for (int y = 0; y < f.h; ++y)
    for (int x = 0; x < f.w; ++x) out.at(x, y, 0) = f.depth[f.index(x, y)];
  return out;
}

}  // namespace

FloatImage relaxedConeMap(const FloatImage& height, int threads, ConeMapStats* stats) {
  const DepthField field(height);
  const Quadtree tree(field);
  FloatImage out = withDepth(field);
  const int n = threads > 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::atomic<int> next_row{0};
  std::atomic<std::uint64_t> tested{0};
  // Rows are handed out one at a time: their cost varies (flat tops are free, deep floors dear).
  const auto work = [&] {
    std::uint64_t mine = 0;
    for (int y = next_row++; y < field.h; y = next_row++)
      for (int x = 0; x < field.w; ++x) out.at(x, y, 1) = tree.coneRatio(x, y, mine);
    tested += mine;
  };
  std::vector<std::thread> pool;
  for (int i = 1; i < n; ++i) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  if (stats) stats->texels_tested = tested;
  return out;
}

FloatImage relaxedConeMapBruteForce(const FloatImage& height) {
  const DepthField field(height);
  FloatImage out = withDepth(field);
  for (int py = 0; py < field.h; ++py) {
    for (int px = 0; px < field.w; ++px) {
      const float dp = field.depth[field.index(px, py)];
      float best = 1.0f;
      for (int qy = 0; qy < field.h; ++qy)
        for (int qx = 0; qx < field.w; ++qx) best = std::min(best, candidate(field, px, py, dp, qx, qy));
      out.at(px, py, 1) = best;
    }
  }
  return out;
}

}  // namespace texbench
