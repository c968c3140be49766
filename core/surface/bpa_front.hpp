#pragma once
// Internal to ball_pivoting.cpp: the advancing front of Bernardini et al. 1999 for one
// ball radius, over the whole cloud or restricted to one block of a PointGrid.
//
// Mesh state is shared by all engines of a pass and indexed by vertex: every edge is
// stored once, in the slots of its smaller endpoint. A restricted engine only creates
// triangles, edges and vertex states of vertices of its own (unlocked) block, so engines
// of different blocks never touch the same element and can run concurrently without
// locks. Whatever a restricted engine cannot decide alone (the ball's first contact is
// outside the block or on a locked vertex) is deferred to the serial seam pass.
#include <Eigen/Core>
#include <cstdint>
#include <deque>
#include <functional>
#include <span>
#include <vector>

#include "core/surface/point_grid.hpp"

namespace wl::surface::bpa {

enum class EdgeStatus : std::uint8_t { Front, Boundary, Deferred, Inner };

struct Edge {
  int other;  // the larger endpoint (the slots holding the edge are the smaller one's)
  int opp;    // while faces == 1: the single triangle's third vertex
  std::uint8_t faces;
  EdgeStatus status;
  bool from_lo;  // while faces == 1: the triangle traverses lo -> other (else other -> lo)
  int from(int lo) const { return from_lo ? lo : other; }
};

// Edges by smaller endpoint in flat storage: a few inline slots per vertex (a vertex of
// a triangle mesh has about 6 edges, half of them to larger indices), a per-vertex
// vector only for the rare rest. No allocation per vertex, one cache line per lookup.
// Pointers to inline edges stay valid; add() may move the overflow edges of that vertex.
class EdgeTable {
 public:
  explicit EdgeTable(std::size_t vertices)
      : slots_(vertices * kInline), count_(vertices, 0), overflow_(vertices) {}
  Edge* find(int lo, int hi) {
    Edge* s = &slots_[std::size_t(lo) * kInline];
    const int c = count_[std::size_t(lo)];
    for (int i = 0; i < std::min(c, kInline); ++i)
      if (s[i].other == hi) return &s[i];
    if (c > kInline)
      for (Edge& e : overflow_[std::size_t(lo)])
        if (e.other == hi) return &e;
    return nullptr;
  }
  void add(int lo, const Edge& e) {
    std::uint16_t& c = count_[std::size_t(lo)];
    if (c < kInline)
      slots_[std::size_t(lo) * kInline + c] = e;
    else
      overflow_[std::size_t(lo)].push_back(e);
    ++c;
  }
  template <class F>
  void forEach(int lo, F&& f) const {
    const Edge* s = &slots_[std::size_t(lo) * kInline];
    const int c = count_[std::size_t(lo)];
    for (int i = 0; i < std::min(c, kInline); ++i) f(s[i]);
    if (c > kInline)
      for (const Edge& e : overflow_[std::size_t(lo)]) f(e);
  }

 private:
  static constexpr int kInline = 5;
  std::vector<Edge> slots_;
  std::vector<std::uint16_t> count_;
  std::vector<std::vector<Edge>> overflow_;
};

struct MeshState {
  MeshState(const std::vector<Eigen::Vector3f>& p, const std::vector<Eigen::Vector3f>& n);
  const std::vector<Eigen::Vector3f>& points;
  const std::vector<Eigen::Vector3f>& normals;
  EdgeTable edges;                       // by smaller endpoint
  std::vector<std::uint8_t> used;        // vertex has a triangle
  std::vector<std::uint16_t> open;       // incident edges with one triangle
  std::vector<std::uint8_t> locked;      // per pass: excluded from restricted engines
  std::vector<std::uint8_t> seed_tried;  // per radius: seed search already failed here

  Edge* find(int u, int v) { return edges.find(std::min(u, v), std::max(u, v)); }
};

struct EdgeKey {
  int a, b;  // a < b
};

class FrontEngine {
 public:
  // block < 0: unrestricted (seam pass). The grid must hold the normals. tick(faces) is
  // called every few hundred triangles and at least every kTickWork pivots or seed
  // attempts (with the triangles made since the last call, possibly none), so that
  // progress and cancellation (tick may throw) are reached every few milliseconds even
  // where nothing is being built (failing seed searches on a dense, noisy cloud).
  FrontEngine(MeshState& state, const PointGrid& grid, double radius_m, int block,
              std::vector<Eigen::Vector3i>& out_faces, std::function<void(std::size_t)> tick);

  // Marks the edge active and queues it.
  void activate(const EdgeKey& e);
  // Tries a seed triangle at each free vertex in turn, growing the front after each seed.
  void seedAndGrow(std::span<const int> candidates);
  // Grows the queued front until it is empty.
  void grow();

  const std::vector<EdgeKey>& deferred() const { return deferred_; }
  std::size_t seeds() const { return seeds_; }

 private:
  bool allowed(int k) const;
  bool trySeed(int v);
  void pivot(Edge& e, int a, int b);
  bool joinable(int a, int b, int k);
  void addTriangle(int a, int b, int c);
  bool ballCenter(int a, int b, int c, Eigen::Vector3d& centre) const;
  // Whether no gathered point lies inside the ball of radius r at centre (local
  // coordinates of the last gather).
  bool emptyBall(const Eigen::Vector3f& centre) const;
  // Gathers the points within 2r of origin in local float coordinates (relative to
  // origin's float rounding; shift_ is the remainder), with their normals and indices.
  void gatherNear(const Eigen::Vector3d& origin);
  // One pivot or seed attempt done: calls tick_ when due.
  void workDone();

  MeshState& s_;
  const PointGrid& grid_;
  double r_, r2_;
  int block_;
  std::vector<Eigen::Vector3i>& faces_;
  std::function<void(std::size_t)> tick_;
  std::deque<EdgeKey> queue_;
  std::vector<EdgeKey> deferred_;
  // Scratch of the last gather, structure of arrays (the pivot loops vectorise).
  struct Near {
    std::vector<float> x, y, z, nx, ny, nz, key, c, s;
    std::vector<int> id;
    std::vector<std::uint32_t> slot;  // grid slot of each gathered point
    std::size_t size = 0;
    void reserve(std::size_t n);
  } near_;
  Eigen::Vector3f shift_ = Eigen::Vector3f::Zero();  // exact gather origin - its float rounding
  std::vector<std::pair<float, int>> free_;          // trySeed scratch
  std::size_t seeds_ = 0, since_tick_ = 0, work_since_tick_ = 0;
};

}  // namespace wl::surface::bpa
