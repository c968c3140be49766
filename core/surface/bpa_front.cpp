#include "core/surface/bpa_front.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

namespace wl::surface::bpa {
namespace {

// A point counts as inside a ball when it is deeper than this share of r² (points on the
// sphere, e.g. four co-circular samples of a regular grid, do not block it).
constexpr double kInsideTolerance = 1e-3;
constexpr std::size_t kMaxPivotCandidates = 64;  // tried in angle order for an empty ball
constexpr std::size_t kMaxSeedNeighbours = 12;   // nearest free neighbours paired for a seed
// Rotations this close below a full turn count as touching at the start (about 1e-4 rad:
// near 0 the pseudo-angle below equals tan t / (1 + tan t)).
constexpr float kWrapPseudoAngle = 1e-4f;
// Pivots / seed attempts between two ticks. One attempt gathers the points within 2r
// (up to a few thousand on a dense cloud with a large ball) and costs ~5-300 us, so 32
// attempts stay well under the 0.1 s between progress reports the project asks for.
constexpr std::size_t kTickWork = 32;

Eigen::Vector3d d(const Eigen::Vector3f& v) { return v.cast<double>(); }

struct PivotFrame {
  Eigen::Vector3f e1, e2, axis, shift;
  float na1, na2, nb1, nb2, hh, hl, four_r2, inv_2rho, min_r2;
  int a, b, o;
};

// The candidate loop of FrontEngine::pivot (see there): for every gathered point, the
// pseudo-angle of its first contact (KEY, +inf when it cannot be the next vertex) and
// the contact direction (CS, SN). Free function with restrict pointers: it vectorises.
void pivotKeys(std::size_t n, const PivotFrame& f, const float* __restrict X,
               const float* __restrict Y, const float* __restrict Z, const float* __restrict NX,
               const float* __restrict NY, const float* __restrict NZ, const int* __restrict ID,
               float* __restrict KEY, float* __restrict CS, float* __restrict SN) {
  const float e1x = f.e1.x(), e1y = f.e1.y(), e1z = f.e1.z();
  const float e2x = f.e2.x(), e2y = f.e2.y(), e2z = f.e2.z();
  const float ax = f.axis.x(), ay = f.axis.y(), az = f.axis.z();
  const float na1 = f.na1, na2 = f.na2, nb1 = f.nb1, nb2 = f.nb2, hh = f.hh, hl = f.hl,
              four_r2 = f.four_r2;
  const float inv_2rho = f.inv_2rho, min_r2 = f.min_r2;
  const int a = f.a, b = f.b, o = f.o;
  const float sx = f.shift.x(), sy = f.shift.y(), sz = f.shift.z();
  const float inf = std::numeric_limits<float>::infinity();
  for (std::size_t i = 0; i < n; ++i) {
    const float px = X[i] - sx, py = Y[i] - sy, pz = Z[i] - sz;  // relative to the exact midpoint
    const float kx = px * e1x + py * e1y + pz * e1z;
    const float ky = px * e2x + py * e2y + pz * e2z;
    const float kz = px * ax + py * ay + pz * az;
    const float k2 = px * px + py * py + pz * pz;
    const float rr = kx * kx + ky * ky;
    const float n1 = NX[i] * e1x + NY[i] * e1y + NZ[i] * e1z;
    const float n2 = NX[i] * e2x + NY[i] * e2y + NZ[i] * e2z;
    const float q = (k2 - hh) * inv_2rho;
    const float disc = rr - q * q;
    const float w = std::sqrt(std::max(disc, 0.f));
    const float c = kx * q + ky * w, sn = ky * q - kx * w;
    const float den = std::max(std::abs(c) + std::abs(sn), std::numeric_limits<float>::min());
    const float x = sn / den;
    // Pseudo-angle in [0, 4), monotone in t; both arms are computed so the selects
    // stay branch-free.
    const float back = 2.f - x;
    float angle = c >= 0 ? x : back;  // [-1, 3): t in [-pi/2, 3 pi/2)
    const float up = angle + 4.f;
    angle = angle < 0 ? up : angle;
    const float wrapped = angle - 4.f;
    angle = angle > 4.f - kWrapPseudoAngle ? wrapped : angle;  // touching at the start
    // A ball of radius r touches only points within 2r of both edge ends; (Bernardini
    // Sec. 4.1) the new triangle's normal must agree with the three vertex normals.
    const bool ok = (k2 + hh + 2 * std::abs(kz) * hl <= four_r2) & (ky * na1 - kx * na2 > 0) &
                    (ky * nb1 - kx * nb2 > 0) & (ky * n1 - kx * n2 > 0) & (rr > min_r2) &
                    (disc >= 0) & (ID[i] != a) & (ID[i] != b) & (ID[i] != o);
    KEY[i] = ok ? angle : inf;
    CS[i] = c;
    SN[i] = sn;
  }
}

}  // namespace

MeshState::MeshState(const std::vector<Eigen::Vector3f>& p, const std::vector<Eigen::Vector3f>& n)
    : points(p),
      normals(n),
      edges(p.size()),
      used(p.size(), 0),
      open(p.size(), 0),
      locked(p.size(), 0),
      seed_tried(p.size(), 0) {}

void FrontEngine::Near::reserve(std::size_t n) {
  for (auto* v : {&x, &y, &z, &nx, &ny, &nz, &key, &c, &s}) v->resize(n);
  id.resize(n);
  slot.resize(n);
}

FrontEngine::FrontEngine(MeshState& state, const PointGrid& grid, double radius_m, int block,
                         std::vector<Eigen::Vector3i>& out_faces,
                         std::function<void(std::size_t)> tick)
    : s_(state),
      grid_(grid),
      r_(radius_m),
      r2_(radius_m * radius_m),
      block_(block),
      faces_(out_faces),
      tick_(std::move(tick)) {
  near_.reserve(1024);
}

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
  const Eigen::Vector3d cc =
      (u.squaredNorm() * v.cross(w) + v.squaredNorm() * w.cross(u)) / (2.0 * w2);
  const double h2 = r2_ - cc.squaredNorm();
  if (h2 < 0) return false;  // circumradius larger than the ball
  centre = pa + cc + w / std::sqrt(w2) * std::sqrt(h2);
  return true;
}

// centre relative to the exact gather origin. The ball's own three points lie on its
// sphere (float error ~1e-7 r²), far from the
// tolerance, so no identity test is needed and the loop is branch-free.
bool FrontEngine::emptyBall(const Eigen::Vector3f& centre) const {
  const float limit = float(r2_ * (1.0 - kInsideTolerance));
  const float cx = centre.x() + shift_.x(), cy = centre.y() + shift_.y(),
              cz = centre.z() + shift_.z();
  const float *X = near_.x.data(), *Y = near_.y.data(), *Z = near_.z.data();
  int inside = 0;
  for (std::size_t i = 0; i < near_.size; ++i) {
    const float dx = X[i] - cx, dy = Y[i] - cy, dz = Z[i] - cz;
    inside += dx * dx + dy * dy + dz * dz < limit;
  }
  return inside == 0;
}

// Local coordinates are float differences from the float-rounded origin: the difference
// of two floats is correctly rounded, so they are exact to float precision of r whatever
// the cloud's coordinates; the rounding of the origin itself (shift_) is removed where
// the pivot needs coordinates relative to the exact origin.
void FrontEngine::gatherNear(const Eigen::Vector3d& origin) {
  const Eigen::Vector3f* P = grid_.sortedPoints().data();
  const Eigen::Vector3f* N = grid_.sortedNormals().data();
  const int* order = grid_.order().data();
  const float limit = float(4.0 * r2_);
  const Eigen::Vector3f of = origin.cast<float>();
  shift_ = (origin - of.cast<double>()).cast<float>();
  const float ox = of.x(), oy = of.y(), oz = of.z();
  std::size_t n = 0;
  grid_.forEachRunNear(of, [&](std::uint32_t begin, std::uint32_t end) {
    if (near_.x.size() < n + (end - begin)) near_.reserve(2 * (n + (end - begin)));
    float *X = near_.x.data(), *Y = near_.y.data(), *Z = near_.z.data();
    std::uint32_t* SLOT = near_.slot.data();
    for (std::uint32_t i = begin; i < end; ++i) {  // written always, kept when within 2r
      const float x = P[i].x() - ox, y = P[i].y() - oy, z = P[i].z() - oz;
      X[n] = x, Y[n] = y, Z[n] = z;
      SLOT[n] = i;
      n += x * x + y * y + z * z < limit;
    }
  });
  near_.size = n;
  float *NX = near_.nx.data(), *NY = near_.ny.data(), *NZ = near_.nz.data();
  int* ID = near_.id.data();
  for (std::size_t j = 0; j < n; ++j) {  // normals and indices of the kept points only
    const std::uint32_t slot = near_.slot[j];
    NX[j] = N[slot].x(), NY[j] = N[slot].y(), NZ[j] = N[slot].z();
    ID[j] = order[slot];
  }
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
    const int lo = std::min(u, v), hi = std::max(u, v);
    if (Edge* e = s_.edges.find(lo, hi)) {
      // Glue (Bernardini Sec. 4.3): the edge already bounds one triangle traversing
      // v -> u (checked by the caller); it is now interior.
      e->faces = 2;
      e->status = EdgeStatus::Inner;
      --s_.open[u];
      --s_.open[v];
    } else {
      s_.edges.add(lo, Edge{hi, w, 1, EdgeStatus::Front, u == lo});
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

void FrontEngine::workDone() {
  if (++work_since_tick_ < kTickWork) return;
  work_since_tick_ = 0;
  tick_(since_tick_);
  since_tick_ = 0;
}

// Join onto a used vertex only if it is on the front and both new edges of triangle
// (b, a, k) either do not exist yet or bound exactly one triangle of the opposite
// direction (glue); anything else would make an edge non-manifold or flip orientation.
bool FrontEngine::joinable(int a, int b, int k) {
  if (!s_.used[k]) return true;
  if (s_.open[k] == 0) return false;
  const Edge* ak = s_.find(a, k);
  const Edge* kb = s_.find(k, b);
  return !(ak && (ak->faces != 1 || ak->from(std::min(a, k)) != k)) &&
         !(kb && (kb->faces != 1 || kb->from(std::min(k, b)) != b));
}

// Pivots the ball resting on triangle (a, b, o) around edge a -> b (Bernardini Sec. 4.2).
// The ball centre moves on the circle of radius rho = sqrt(r² - |ab|²/4) around the edge
// midpoint m, in the plane normal to the edge; the first point it touches is the
// candidate with the smallest rotation angle about the edge axis.
//
// Frame: origin m, axis e = (b - a)/|b - a|, e1 towards the start centre, e2 = e x e1.
// A point K = (kx, ky, kz) is touched by the ball centred at rho (cos t, sin t, 0) when
// rho (kx cos t + ky sin t) = (|K|² - |ab|²/4) / 2 =: rho q. Of the two solutions, the
// centre on the side of the new triangle (b, a, k)'s normal (proportional to
// ky e1 - kx e2) is t = phi - alpha with phi = atan2(ky, kx), alpha = acos(q / R),
// R² = kx² + ky²; hence R² (cos t, sin t) = (kx q + ky w, ky q - kx w), w = sqrt(R² - q²).
// Candidates are ordered by a pseudo-angle of that vector (monotone in t, one division,
// no trigonometry), all in one branch-free loop over the gathered points.
void FrontEngine::pivot(Edge& e, int a, int b) {
  const int o = e.opp;
  Eigen::Vector3d c0;
  if (!ballCenter(a, b, o, c0)) {
    e.status = EdgeStatus::Boundary;
    return;
  }
  const Eigen::Vector3d pa = d(s_.points[a]), pb = d(s_.points[b]);
  const Eigen::Vector3d m = 0.5 * (pa + pb);
  const Eigen::Vector3d half = 0.5 * (pb - pa);
  const double h2 = half.squaredNorm();
  const double rho2 = r2_ - h2;
  const Eigen::Vector3d axis = half / std::sqrt(h2);  // h2 > 0: (a, b, o) has a ball
  Eigen::Vector3d e1 = c0 - m;
  e1 -= axis * axis.dot(e1);
  const double e1_norm = e1.norm();
  if (!(rho2 > 0) || !(e1_norm > 0)) {
    e.status = EdgeStatus::Boundary;
    return;
  }
  e1 /= e1_norm;
  const Eigen::Vector3d e2 = axis.cross(e1);
  const float rho = float(std::sqrt(rho2));
  gatherNear(m);  // every point the ball can touch is within 2r of m

  const Eigen::Vector3d na = d(s_.normals[a]), nb = d(s_.normals[b]);
  PivotFrame f;
  f.e1 = e1.cast<float>();
  f.e2 = e2.cast<float>();
  f.axis = axis.cast<float>();
  f.na1 = float(na.dot(e1)), f.na2 = float(na.dot(e2)), f.nb1 = float(nb.dot(e1)),
  f.nb2 = float(nb.dot(e2));
  f.hh = float(h2), f.hl = float(std::sqrt(h2)), f.four_r2 = float(4 * r2_);
  f.inv_2rho = 0.5f / rho, f.min_r2 = float(1e-10 * r2_);
  f.a = a, f.b = b, f.o = o;
  f.shift = shift_;
  const std::size_t n = near_.size;
  pivotKeys(n, f, near_.x.data(), near_.y.data(), near_.z.data(), near_.nx.data(), near_.ny.data(),
            near_.nz.data(), near_.id.data(), near_.key.data(), near_.c.data(), near_.s.data());
  const float inf = std::numeric_limits<float>::infinity();
  const float e1x = f.e1.x(), e1y = f.e1.y(), e1z = f.e1.z(), e2x = f.e2.x(), e2y = f.e2.y(),
              e2z = f.e2.z();
  const int* ID = near_.id.data();
  float* KEY = near_.key.data();
  const float *CS = near_.c.data(), *SN = near_.s.data();
  // Candidates in angle order (at most kMaxPivotCandidates): the first whose ball is
  // empty and that can be joined wins. Bernardini stops at the first contact; going on
  // to the next empty ball when that contact cannot be joined (inner vertex, or it would
  // make an edge non-manifold) keeps the empty-ball property and closes more of the
  // small holes.
  int k = -1;
  for (std::size_t tries = 0; tries < kMaxPivotCandidates && k < 0; ++tries) {
    std::size_t best = 0;
    float best_key = inf;
    for (std::size_t i = 0; i < n; ++i)
      if (KEY[i] < best_key) best_key = KEY[i], best = i;
    if (best_key == inf) break;
    KEY[best] = inf;
    const int cand = ID[best];
    const float norm = std::sqrt(CS[best] * CS[best] + SN[best] * SN[best]);
    const float u = rho * CS[best] / norm, v = rho * SN[best] / norm;
    if (!emptyBall(Eigen::Vector3f(u * e1x + v * e2x, u * e1y + v * e2y, u * e1z + v * e2z)))
      continue;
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
    Edge* e = s_.edges.find(key.a, key.b);
    if (!e || e->faces != 1 || e->status != EdgeStatus::Front) continue;
    const int from = e->from(key.a), to = from == key.a ? key.b : key.a;
    if (block_ >= 0 && (s_.locked[from] || s_.locked[to])) {
      e->status = EdgeStatus::Deferred;
      deferred_.push_back(key);
      continue;
    }
    pivot(*e, from, to);
    workDone();
  }
}

// Seed triangle (Bernardini Sec. 4.4): a free point, two free neighbours, normals that
// agree with the triangle normal, and an empty ball of radius r on the normal side.
bool FrontEngine::trySeed(int v) {
  const Eigen::Vector3d pv = d(s_.points[v]);
  const Eigen::Vector3d nv = d(s_.normals[v]);
  gatherNear(pv);
  free_.clear();
  for (std::size_t i = 0; i < near_.size; ++i) {
    const int k = near_.id[i];
    if (k == v || s_.used[k] || !allowed(k)) continue;
    const float d2 = near_.x[i] * near_.x[i] + near_.y[i] * near_.y[i] + near_.z[i] * near_.z[i];
    if (d2 > 0) free_.emplace_back(d2, k);
  }
  const std::size_t m = std::min(free_.size(), kMaxSeedNeighbours);
  std::partial_sort(free_.begin(), free_.begin() + std::ptrdiff_t(m), free_.end());
  for (std::size_t i = 0; i < m; ++i)
    for (std::size_t j = i + 1; j < m; ++j) {
      int p = free_[i].second, q = free_[j].second;
      Eigen::Vector3d n = (d(s_.points[p]) - pv).cross(d(s_.points[q]) - pv);
      if (n.squaredNorm() <= 0) continue;
      n.normalize();
      if (n.dot(nv) < 0) {
        std::swap(p, q);
        n = -n;
      }
      if (n.dot(nv) <= 0 || n.dot(d(s_.normals[p])) <= 0 || n.dot(d(s_.normals[q])) <= 0) continue;
      Eigen::Vector3d c;
      if (!ballCenter(v, p, q, c) || !emptyBall((c - pv).cast<float>())) continue;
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
    workDone();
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
