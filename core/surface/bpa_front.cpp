#include "core/surface/bpa_front.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace wl::surface::bpa {
namespace {

// A point counts as inside a ball when it is deeper than this share of r² (points on the
// sphere, e.g. four co-circular samples of a regular grid, do not block it).
constexpr double kInsideTolerance = 1e-3;
constexpr std::size_t kMaxPivotCandidates = 64;  // tried in angle order for an empty ball
constexpr std::size_t kMaxSeedNeighbours = 12;  // nearest free neighbours paired for a seed

Eigen::Vector3d d(const Eigen::Vector3f& v) { return v.cast<double>(); }

}  // namespace

MeshState::MeshState(const std::vector<Eigen::Vector3f>& p, const std::vector<Eigen::Vector3f>& n)
    : points(p), normals(n), edges(p.size()), used(p.size(), 0), open(p.size(), 0),
      locked(p.size(), 0), seed_tried(p.size(), 0) {}

Edge* MeshState::find(int u, int v) {
  const int lo = std::min(u, v), hi = std::max(u, v);
  for (Edge& e : edges[lo])
    if (e.other == hi) return &e;
  return nullptr;
}

FrontEngine::FrontEngine(MeshState& state, const PointGrid& grid, double radius_m, int block,
                         std::vector<Eigen::Vector3i>& out_faces, std::function<void(std::size_t)> tick)
    : s_(state), grid_(grid), r_(radius_m), r2_(radius_m * radius_m), block_(block),
      faces_(out_faces), tick_(std::move(tick)) {}

bool FrontEngine::allowed(int k) const {
  return block_ < 0 || (grid_.blockOf(k) == block_ && !s_.locked[k]);
}

// Centre of the ball of radius r touching a, b, c, on the side of the triangle normal
// (b - a) x (c - a): circumcentre plus the normal times sqrt(r² - circumradius²).
bool FrontEngine::ballCenter(int a, int b, int c, Eigen::Vector3d& centre) const {
  const Eigen::Vector3d pa = d(s_.points[a]);
  const Eigen::Vector3d u = d(s_.points[b]) - pa, v = d(s_.points[c]) - pa;
  const Eigen::Vector3d w = u.cross(v);
  const double w2 = w.squaredNorm();
  if (w2 <= 1e-20 * u.squaredNorm() * v.squaredNorm() || w2 == 0.0) return false;  // collinear
  const Eigen::Vector3d cc = (u.squaredNorm() * v.cross(w) + v.squaredNorm() * w.cross(u)) / (2.0 * w2);
  const double h2 = r2_ - cc.squaredNorm();
  if (h2 < 0) return false;  // circumradius larger than the ball
  centre = pa + cc + w / std::sqrt(w2) * std::sqrt(h2);
  return true;
}

bool FrontEngine::emptyBall(const Eigen::Vector3d& centre, int a, int b, int c) const {
  const double limit = r2_ * (1.0 - kInsideTolerance);
  for (std::size_t i = 0; i < near_.size(); ++i) {
    if ((near_p_[i] - centre).squaredNorm() >= limit) continue;
    const int q = near_[i];
    if (q != a && q != b && q != c) return false;
  }
  return true;
}

void FrontEngine::gatherNear(const Eigen::Vector3d& p) {
  near_.clear();
  near_p_.clear();
  const Eigen::Vector3f q = p.cast<float>();
  const float r2 = float(4.0 * r2_);
  grid_.forEachNear(q, [&](int i, const Eigen::Vector3f& x) {
    if ((x - q).squaredNorm() < r2) {
      near_.push_back(i);
      near_p_.push_back(d(x));
    }
  });
}

void FrontEngine::activate(const EdgeKey& key) {
  Edge* e = s_.find(key.a, key.b);
  if (!e || e->faces != 1) return;
  e->status = EdgeStatus::Front;
  queue_.push_back(key);
}

void FrontEngine::addTriangle(int a, int b, int c) {
  const int tri[3] = {a, b, c};
  for (int i = 0; i < 3; ++i) {
    const int u = tri[i], v = tri[(i + 1) % 3], w = tri[(i + 2) % 3];
    if (Edge* e = s_.find(u, v)) {
      // Glue (Bernardini Sec. 4.3): the edge already bounds one triangle traversing
      // v -> u (checked by the caller); it is now interior.
      e->faces = 2;
      e->status = EdgeStatus::Inner;
      --s_.open[u];
      --s_.open[v];
    } else {
      const int lo = std::min(u, v), hi = std::max(u, v);
      s_.edges[lo].push_back(Edge{hi, u, w, 1, EdgeStatus::Front});
      ++s_.open[u];
      ++s_.open[v];
      queue_.push_back(EdgeKey{lo, hi});
    }
  }
  s_.used[a] = s_.used[b] = s_.used[c] = 1;
  faces_.emplace_back(a, b, c);
  if (++since_tick_ >= 512) {
    tick_(since_tick_);
    since_tick_ = 0;
  }
}

// Join onto a used vertex only if it is on the front and both new edges of triangle
// (b, a, k) either do not exist yet or bound exactly one triangle of the opposite
// direction (glue); anything else would make an edge non-manifold or flip orientation.
bool FrontEngine::joinable(int a, int b, int k) {
  if (!s_.used[k]) return true;
  if (s_.open[k] == 0) return false;
  const Edge* ak = s_.find(a, k);
  const Edge* kb = s_.find(k, b);
  return !(ak && (ak->faces != 1 || ak->from != k)) && !(kb && (kb->faces != 1 || kb->from != b));
}

// Pivots the ball resting on triangle (a, b, o) around edge a -> b (Bernardini Sec. 4.2).
// The ball centre moves on the circle around the edge midpoint m; the first point it
// touches is the candidate with the smallest rotation angle about the edge axis.
void FrontEngine::pivot(Edge& e, int a, int b) {
  const int o = e.opp;
  Eigen::Vector3d c0;
  if (!ballCenter(a, b, o, c0)) {
    e.status = EdgeStatus::Boundary;
    return;
  }
  const Eigen::Vector3d pa = d(s_.points[a]), pb = d(s_.points[b]);
  const Eigen::Vector3d m = 0.5 * (pa + pb);
  const Eigen::Vector3d axis = (pb - pa).normalized();
  const Eigen::Vector3d u0 = c0 - m;
  const Eigen::Vector3d na = d(s_.normals[a]), nb = d(s_.normals[b]);
  gatherNear(m);  // every point the ball can touch is within 2r of m
  cand_.clear();
  const double four_r2 = 4 * r2_;
  for (std::size_t i = 0; i < near_.size(); ++i) {
    const int k = near_[i];
    if (k == a || k == b || k == o) continue;
    const Eigen::Vector3d& pk = near_p_[i];
    // Cheap rejections first: a ball of radius r touches only points within 2r of both
    // edge ends, and (Bernardini Sec. 4.1) the new triangle's normal must agree with the
    // vertex normals (signs only, no normalisation needed).
    if ((pk - pa).squaredNorm() > four_r2 || (pk - pb).squaredNorm() > four_r2) continue;
    const Eigen::Vector3d nt = (pa - pb).cross(pk - pb);  // the new triangle is (b, a, k)
    if (nt.dot(d(s_.normals[k])) <= 0 || nt.dot(na) <= 0 || nt.dot(nb) <= 0) continue;
    Eigen::Vector3d ck;
    if (!ballCenter(b, a, k, ck)) continue;
    const Eigen::Vector3d uk = ck - m;
    double angle = std::atan2(axis.dot(u0.cross(uk)), u0.dot(uk));
    if (angle < 0) angle += 2 * std::numbers::pi;
    if (angle > 2 * std::numbers::pi - 1e-4) angle -= 2 * std::numbers::pi;  // touching at start
    cand_.push_back(Candidate{angle, k, ck});
  }
  const std::size_t tries = std::min(cand_.size(), kMaxPivotCandidates);
  std::partial_sort(cand_.begin(), cand_.begin() + std::ptrdiff_t(tries), cand_.end(),
                    [](const Candidate& x, const Candidate& y) { return x.angle < y.angle; });
  // The first candidate in angle order whose ball is empty and that can be joined wins.
  // Bernardini stops at the first contact; going on to the next empty ball when that
  // contact cannot be joined (inner vertex, or it would make an edge non-manifold) keeps
  // the empty-ball property and closes more of the small holes.
  int k = -1;
  for (std::size_t i = 0; i < tries && k < 0; ++i) {
    const int cand = cand_[i].k;
    if (!emptyBall(cand_[i].centre, a, b, cand)) continue;
    if (!allowed(cand)) {  // outside this block or locked: the seam pass decides
      e.status = EdgeStatus::Deferred;
      deferred_.push_back(EdgeKey{std::min(a, b), std::max(a, b)});
      return;
    }
    if (joinable(a, b, cand)) k = cand;
  }
  if (k < 0) {
    e.status = EdgeStatus::Boundary;
    return;
  }
  addTriangle(b, a, k);  // e may be invalidated (edge lists grow)
}

void FrontEngine::grow() {
  while (!queue_.empty()) {
    const EdgeKey key = queue_.front();
    queue_.pop_front();
    Edge* e = s_.find(key.a, key.b);
    if (!e || e->faces != 1 || e->status != EdgeStatus::Front) continue;
    const int from = e->from, to = from == key.a ? key.b : key.a;
    if (block_ >= 0 && (s_.locked[from] || s_.locked[to])) {
      e->status = EdgeStatus::Deferred;
      deferred_.push_back(key);
      continue;
    }
    pivot(*e, from, to);
  }
}

// Seed triangle (Bernardini Sec. 4.4): a free point, two free neighbours, normals that
// agree with the triangle normal, and an empty ball of radius r on the normal side.
bool FrontEngine::trySeed(int v) {
  const Eigen::Vector3d pv = d(s_.points[v]);
  const Eigen::Vector3d nv = d(s_.normals[v]);
  gatherNear(pv);
  std::vector<std::pair<double, int>> free;
  for (int k : near_) {
    if (k == v || s_.used[k] || !allowed(k)) continue;
    const double d2 = (d(s_.points[k]) - pv).squaredNorm();
    if (d2 > 1e-24) free.emplace_back(d2, k);
  }
  const std::size_t m = std::min(free.size(), kMaxSeedNeighbours);
  std::partial_sort(free.begin(), free.begin() + std::ptrdiff_t(m), free.end());
  for (std::size_t i = 0; i < m; ++i)
    for (std::size_t j = i + 1; j < m; ++j) {
      int p = free[i].second, q = free[j].second;
      Eigen::Vector3d n = (d(s_.points[p]) - pv).cross(d(s_.points[q]) - pv);
      if (n.squaredNorm() <= 0) continue;
      n.normalize();
      if (n.dot(nv) < 0) {
        std::swap(p, q);
        n = -n;
      }
      if (n.dot(nv) <= 0 || n.dot(d(s_.normals[p])) <= 0 || n.dot(d(s_.normals[q])) <= 0) continue;
      Eigen::Vector3d c;
      if (!ballCenter(v, p, q, c) || !emptyBall(c, v, p, q)) continue;
      addTriangle(v, p, q);
      return true;
    }
  return false;
}

void FrontEngine::seedAndGrow(std::span<const int> candidates) {
  for (int v : candidates) {
    if (s_.used[v] || s_.seed_tried[v]) continue;
    if (block_ >= 0 && s_.locked[v]) continue;
    const bool seeded = trySeed(v);
    // A restricted engine saw the whole neighbourhood only away from its block's faces.
    if (block_ < 0 || grid_.neighbourhoodInsideBlock(v)) s_.seed_tried[v] = 1;
    if (seeded) {
      ++seeds_;
      grow();
    }
  }
  if (since_tick_ > 0) {
    tick_(since_tick_);
    since_tick_ = 0;
  }
}

}  // namespace wl::surface::bpa
