#pragma once
// Internal to ball_pivoting.cpp: the advancing front of Bernardini et al. 1999 for one
// ball radius, over the whole cloud or restricted to one block of a PointGrid.
//
// Mesh state is shared by all engines of a pass and indexed by vertex: every edge is
// stored once, in the list of its smaller endpoint. A restricted engine only creates
// triangles, edges and vertex states of vertices of its own (unlocked) block, so engines
// of different blocks never touch the same element and can run concurrently without
// locks. Whatever a restricted engine cannot decide alone (the ball's first contact is
// outside the block or on a locked vertex) is deferred to the serial seam pass.
#include <Eigen/Core>
#include <atomic>
#include <cstdint>
#include <deque>
#include <functional>
#include <span>
#include <vector>

#include "core/surface/point_grid.hpp"

namespace wl::surface::bpa {

enum class EdgeStatus : std::uint8_t { Front, Boundary, Deferred, Inner };

struct Edge {
  int other;  // the larger endpoint (the list holding the edge is the smaller one's)
  int from;   // while faces == 1: the single triangle traverses from -> to
  int opp;    // that triangle's third vertex
  std::uint8_t faces;
  EdgeStatus status;
};

struct MeshState {
  MeshState(const std::vector<Eigen::Vector3f>& p, const std::vector<Eigen::Vector3f>& n);
  const std::vector<Eigen::Vector3f>& points;
  const std::vector<Eigen::Vector3f>& normals;
  std::vector<std::vector<Edge>> edges;  // by smaller endpoint
  std::vector<std::uint8_t> used;        // vertex has a triangle
  std::vector<std::uint16_t> open;       // incident edges with one triangle
  std::vector<std::uint8_t> locked;      // per pass: excluded from restricted engines
  std::vector<std::uint8_t> seed_tried;  // per radius: seed search already failed here

  Edge* find(int u, int v);
};

struct EdgeKey {
  int a, b;  // a < b
};

class FrontEngine {
 public:
  // block < 0: unrestricted (seam pass). tick() is called every few hundred triangles
  // (progress and cancellation; it may throw).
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
  bool emptyBall(const Eigen::Vector3d& centre, int a, int b, int c) const;
  void gatherNear(const Eigen::Vector3d& p);

  MeshState& s_;
  const PointGrid& grid_;
  double r_, r2_;
  int block_;
  std::vector<Eigen::Vector3i>& faces_;
  std::function<void(std::size_t)> tick_;
  std::deque<EdgeKey> queue_;
  std::vector<EdgeKey> deferred_;
  std::vector<int> near_;  // scratch: points within 2r of the query
  std::vector<Eigen::Vector3d> near_p_;  // and their positions
  struct Candidate {
    double angle;
    int k;
    Eigen::Vector3d centre;
  };
  std::vector<Candidate> cand_;
  std::size_t seeds_ = 0, since_tick_ = 0;
};

}  // namespace wl::surface::bpa
