#include "core/surface/mesh_cleanup.hpp"

#include <tbb/parallel_sort.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <unordered_map>

namespace wl {
namespace {

std::uint64_t edgeKey(int u, int v) {
  const auto lo = std::uint32_t(std::min(u, v)), hi = std::uint32_t(std::max(u, v));
  return (std::uint64_t(lo) << 32) | hi;
}

struct EdgeUse {
  std::uint64_t key;
  int face;
  std::uint8_t local;  // edge i of the face: (f[i], f[(i+1)%3])
  bool forward;        // traversed from the smaller to the larger index
};

std::vector<EdgeUse> edgeUses(const TriangleMesh& m) {
  std::vector<EdgeUse> uses(m.faces.size() * 3);
  for (std::size_t f = 0; f < m.faces.size(); ++f)
    for (int i = 0; i < 3; ++i) {
      const int u = m.faces[f][i], v = m.faces[f][(i + 1) % 3];
      uses[f * 3 + std::size_t(i)] = {edgeKey(u, v), int(f), std::uint8_t(i), u < v};
    }
  tbb::parallel_sort(uses.begin(), uses.end(), [](const EdgeUse& a, const EdgeUse& b) {
    return a.key != b.key ? a.key < b.key : a.face < b.face;
  });
  return uses;
}

template <class F>
void forEachEdgeGroup(const std::vector<EdgeUse>& uses, F&& f) {
  for (std::size_t i = 0; i < uses.size();) {
    std::size_t j = i + 1;
    while (j < uses.size() && uses[j].key == uses[i].key) ++j;
    f(i, j);
    i = j;
  }
}

// Keeps the faces with keep[f] (and their channels).
std::size_t filterFaces(TriangleMesh& m, const std::vector<char>& keep) {
  std::size_t out = 0;
  const bool sub = !m.face_submerged.empty();
  for (std::size_t f = 0; f < m.faces.size(); ++f) {
    if (!keep[f]) continue;
    m.faces[out] = m.faces[f];
    if (sub) m.face_submerged[out] = m.face_submerged[f];
    ++out;
  }
  const std::size_t removed = m.faces.size() - out;
  m.faces.resize(out);
  if (sub) m.face_submerged.resize(out);
  return removed;
}

Eigen::Vector3d faceCross(const TriangleMesh& m, const Eigen::Vector3i& f) {
  const Eigen::Vector3d a = m.vertices[f[0]].cast<double>();
  return (m.vertices[f[1]].cast<double>() - a).cross(m.vertices[f[2]].cast<double>() - a);
}

std::size_t mergeVertices(TriangleMesh& m, double tol) {
  if (tol < 0) return 0;
  const std::size_t n = m.vertices.size();
  std::vector<int> rep(n);
  std::size_t merged = 0;
  if (tol <= 0) {
    struct Hash {
      std::size_t operator()(const Eigen::Vector3f& p) const {
        std::size_t h = 0;
        for (int i = 0; i < 3; ++i) h = h * 1000003u ^ std::hash<float>()(p[i]);
        return h;
      }
    };
    struct Eq {
      bool operator()(const Eigen::Vector3f& a, const Eigen::Vector3f& b) const { return a == b; }
    };
    std::unordered_map<Eigen::Vector3f, int, Hash, Eq> first;
    first.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
      auto [it, inserted] = first.emplace(m.vertices[i], int(i));
      rep[i] = it->second;
      merged += !inserted;
    }
  } else {
    // Grid of cell tol: a vertex merges into an earlier representative within tol in the
    // 27 cells around it.
    std::unordered_map<std::uint64_t, std::vector<int>> cells;
    auto cell = [&](const Eigen::Vector3f& p) {
      return Eigen::Vector3i((p.cast<double>() / tol).array().floor().cast<int>());
    };
    auto key = [](const Eigen::Vector3i& c) {
      return (std::uint64_t(std::uint32_t(c.x()) & 0x1fffff) << 42) |
             (std::uint64_t(std::uint32_t(c.y()) & 0x1fffff) << 21) |
             (std::uint32_t(c.z()) & 0x1fffff);
    };
    const double tol2 = tol * tol;
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Vector3i c = cell(m.vertices[i]);
      int found = -1;
      for (int dz = -1; dz <= 1 && found < 0; ++dz)
        for (int dy = -1; dy <= 1 && found < 0; ++dy)
          for (int dx = -1; dx <= 1 && found < 0; ++dx) {
            auto it = cells.find(key(c + Eigen::Vector3i(dx, dy, dz)));
            if (it == cells.end()) continue;
            for (int j : it->second)
              if ((m.vertices[j] - m.vertices[i]).cast<double>().squaredNorm() <= tol2) {
                found = j;
                break;
              }
          }
      if (found >= 0) {
        rep[i] = found;
        ++merged;
      } else {
        rep[i] = int(i);
        cells[key(c)].push_back(int(i));
      }
    }
  }
  if (merged)
    for (auto& f : m.faces)
      for (int i = 0; i < 3; ++i) f[i] = rep[std::size_t(f[i])];
  return merged;
}

struct Adjacency {
  std::vector<int> nbr;        // 3 per face: the face across edge i, or -1
  std::vector<char> same_dir;  // both faces traverse that edge the same way
};

Adjacency manifoldAdjacency(const TriangleMesh& m) {
  Adjacency adj;
  adj.nbr.assign(m.faces.size() * 3, -1);
  adj.same_dir.assign(m.faces.size() * 3, 0);
  const auto uses = edgeUses(m);
  forEachEdgeGroup(uses, [&](std::size_t i, std::size_t j) {
    if (j - i != 2) return;
    const EdgeUse& a = uses[i];
    const EdgeUse& b = uses[i + 1];
    const std::size_t sa = std::size_t(a.face) * 3 + a.local,
                      sb = std::size_t(b.face) * 3 + b.local;
    adj.nbr[sa] = b.face;
    adj.nbr[sb] = a.face;
    adj.same_dir[sa] = adj.same_dir[sb] = a.forward == b.forward;
  });
  return adj;
}

void flipFace(Eigen::Vector3i& f) { std::swap(f[1], f[2]); }

// Faces with a repeated vertex or (numerically) zero area. Returns how many went.
std::size_t removeDegenerateFaces(TriangleMesh& m) {
  std::vector<char> keep(m.faces.size(), 1);
  for (std::size_t f = 0; f < m.faces.size(); ++f) {
    const auto& t = m.faces[f];
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) {
      keep[f] = 0;
      continue;
    }
    const double e = std::max({(m.vertices[t[0]] - m.vertices[t[1]]).squaredNorm(),
                               (m.vertices[t[1]] - m.vertices[t[2]]).squaredNorm(),
                               (m.vertices[t[2]] - m.vertices[t[0]]).squaredNorm()});
    if (faceCross(m, t).norm() <= 1e-12 * double(e)) keep[f] = 0;
  }
  return filterFaces(m, keep);
}

// Duplicate faces (same vertex set, either orientation): the first one stays.
std::size_t removeDuplicateFaces(TriangleMesh& m) {
  std::vector<std::pair<std::array<int, 3>, int>> sorted(m.faces.size());
  for (std::size_t f = 0; f < m.faces.size(); ++f) {
    std::array<int, 3> k{m.faces[f][0], m.faces[f][1], m.faces[f][2]};
    std::sort(k.begin(), k.end());
    sorted[f] = {k, int(f)};
  }
  tbb::parallel_sort(sorted.begin(), sorted.end());
  std::vector<char> keep(m.faces.size(), 1);
  for (std::size_t i = 1; i < sorted.size(); ++i)
    if (sorted[i].first == sorted[i - 1].first) keep[std::size_t(sorted[i].second)] = 0;
  return filterFaces(m, keep);
}

// Non-manifold edges: an edge keeps its first two faces.
std::size_t removeNonManifoldEdgeFaces(TriangleMesh& m) {
  const auto uses = edgeUses(m);
  std::vector<char> keep(m.faces.size(), 1);
  forEachEdgeGroup(uses, [&](std::size_t i, std::size_t j) {
    for (std::size_t k = i + 2; k < j; ++k) keep[std::size_t(uses[k].face)] = 0;
  });
  return filterFaces(m, keep);
}

// Components over manifold edges, each oriented by breadth-first search (outward by the
// vertex normals' vote, else by signed volume) when p.orient; components below
// p.min_component_faces or p.min_component_area_m2 removed.
void orientAndFilterComponents(TriangleMesh& m, const CleanupParams& p, CleanupResult& r) {
  const Adjacency adj = manifoldAdjacency(m);
  const std::size_t nf = m.faces.size();
  std::vector<int> comp(nf, -1);
  std::vector<char> flip(nf, 0);
  std::vector<int> queue;
  std::vector<char> keep(nf, 1);
  const bool normals = m.vertex_normals.size() == m.vertices.size();
  int ncomp = 0;
  for (std::size_t seed = 0; seed < nf; ++seed) {
    if (comp[seed] >= 0) continue;
    queue.assign(1, int(seed));
    comp[seed] = ncomp;
    bool orientable = true;
    for (std::size_t qi = 0; qi < queue.size(); ++qi) {
      const int f = queue[qi];
      for (int e = 0; e < 3; ++e) {
        const int g = adj.nbr[std::size_t(f) * 3 + std::size_t(e)];
        if (g < 0) continue;
        // Consistent neighbours traverse the shared edge in opposite directions.
        const char want =
            char(flip[std::size_t(f)] ^ adj.same_dir[std::size_t(f) * 3 + std::size_t(e)]);
        if (comp[std::size_t(g)] < 0) {
          comp[std::size_t(g)] = ncomp;
          flip[std::size_t(g)] = want;
          queue.push_back(g);
        } else if (flip[std::size_t(g)] != want) {
          orientable = false;
        }
      }
    }
    double area = 0, vote = 0, volume = 0;
    for (int f : queue) {
      Eigen::Vector3d c = faceCross(m, m.faces[std::size_t(f)]);
      if (flip[std::size_t(f)]) c = -c;
      area += 0.5 * c.norm();
      const auto& t = m.faces[std::size_t(f)];
      if (normals)
        vote += c.dot((m.vertex_normals[t[0]] + m.vertex_normals[t[1]] + m.vertex_normals[t[2]])
                          .cast<double>());
      volume += c.dot(m.vertices[t[0]].cast<double>());  // 6 x signed volume
    }
    if (!orientable) ++r.non_orientable_components;
    const bool outward = normals ? vote >= 0 : volume >= 0;
    if (!p.orient) {
      for (int f : queue) flip[std::size_t(f)] = 0;
    } else if (!outward) {
      for (int f : queue) flip[std::size_t(f)] ^= 1;
    }
    const bool small = queue.size() < p.min_component_faces || area < p.min_component_area_m2;
    if (small) {
      ++r.removed_components;
      r.removed_component_faces += queue.size();
      for (int f : queue) keep[std::size_t(f)] = 0;
    }
    ++ncomp;
  }
  for (std::size_t f = 0; f < nf; ++f)
    if (flip[f] && keep[f]) {
      flipFace(m.faces[f]);
      ++r.flipped_faces;
    }
  filterFaces(m, keep);
  r.components = std::size_t(ncomp) - r.removed_components;
}

// Non-manifold vertices: the faces around a vertex, grouped by shared edges through it;
// every group beyond the first gets its own copy of the vertex. Returns the copies made.
std::size_t splitNonManifoldVertices(TriangleMesh& m) {
  std::size_t split = 0;
  const std::size_t nv = m.vertices.size();
  std::vector<std::vector<int>> around(nv);
  for (std::size_t f = 0; f < m.faces.size(); ++f)
    for (int i = 0; i < 3; ++i) around[std::size_t(m.faces[f][i])].push_back(int(f));
  std::vector<int> group;
  for (std::size_t v = 0; v < nv; ++v) {
    const auto& fs = around[v];
    if (fs.size() < 2) continue;
    // Union-find over the fan: faces sharing another vertex besides v share an edge.
    std::vector<int> parent(fs.size());
    std::iota(parent.begin(), parent.end(), 0);
    auto findRoot = [&](int x) {
      while (parent[std::size_t(x)] != x)
        x = parent[std::size_t(x)] = parent[std::size_t(parent[std::size_t(x)])];
      return x;
    };
    for (std::size_t a = 0; a < fs.size(); ++a)
      for (std::size_t b = a + 1; b < fs.size(); ++b) {
        int shared = 0;
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j)
            shared += m.faces[std::size_t(fs[a])][i] == m.faces[std::size_t(fs[b])][j];
        if (shared >= 2) parent[std::size_t(findRoot(int(a)))] = findRoot(int(b));
      }
    group.assign(fs.size(), -1);
    std::vector<int> roots;
    for (std::size_t a = 0; a < fs.size(); ++a) {
      const int root = findRoot(int(a));
      auto it = std::find(roots.begin(), roots.end(), root);
      if (it == roots.end()) {
        roots.push_back(root);
        it = roots.end() - 1;
      }
      group[a] = int(it - roots.begin());
    }
    for (std::size_t g = 1; g < roots.size(); ++g) {
      const int copy = int(m.vertices.size());
      m.vertices.push_back(m.vertices[v]);
      if (m.vertex_normals.size() + 1 == m.vertices.size())
        m.vertex_normals.push_back(m.vertex_normals[v]);
      ++split;
      for (std::size_t a = 0; a < fs.size(); ++a)
        if (group[a] == int(g))
          for (int i = 0; i < 3; ++i)
            if (m.faces[std::size_t(fs[a])][i] == int(v)) m.faces[std::size_t(fs[a])][i] = copy;
    }
  }
  return split;
}

// Vertices no face uses, removed (faces renumbered). Returns how many went.
std::size_t removeUnreferencedVertices(TriangleMesh& m) {
  std::vector<int> remap(m.vertices.size(), -1);
  for (const auto& f : m.faces)
    for (int i = 0; i < 3; ++i) remap[std::size_t(f[i])] = 0;
  int next = 0;
  const bool normals = m.vertex_normals.size() == m.vertices.size();
  for (std::size_t v = 0; v < remap.size(); ++v) {
    if (remap[v] < 0) continue;
    remap[v] = next;
    m.vertices[std::size_t(next)] = m.vertices[v];
    if (normals) m.vertex_normals[std::size_t(next)] = m.vertex_normals[v];
    ++next;
  }
  const std::size_t removed = m.vertices.size() - std::size_t(next);
  m.vertices.resize(std::size_t(next));
  if (normals) m.vertex_normals.resize(std::size_t(next));
  for (auto& f : m.faces)
    for (int i = 0; i < 3; ++i) f[i] = remap[std::size_t(f[i])];
  return removed;
}

}  // namespace

void computeVertexNormals(TriangleMesh& m) {
  std::vector<Eigen::Vector3d> acc(m.vertices.size(), Eigen::Vector3d::Zero());
  for (const auto& f : m.faces) {
    const Eigen::Vector3d c = faceCross(m, f);  // |c| = 2 area: area weighting
    for (int i = 0; i < 3; ++i) acc[std::size_t(f[i])] += c;
  }
  m.vertex_normals.resize(m.vertices.size());
  for (std::size_t v = 0; v < acc.size(); ++v) {
    const double len = acc[v].norm();
    m.vertex_normals[v] =
        len > 0 ? Eigen::Vector3f((acc[v] / len).cast<float>()) : Eigen::Vector3f::UnitZ();
  }
}

CleanupResult cleanMesh(TriangleMesh& m, const CleanupParams& p) {
  m.checkConsistent();
  CleanupResult r;
  r.merged_vertices = mergeVertices(m, p.merge_distance_m);
  r.degenerate_faces = removeDegenerateFaces(m);
  r.duplicate_faces = removeDuplicateFaces(m);
  if (p.fix_non_manifold_edges) r.non_manifold_faces = removeNonManifoldEdgeFaces(m);
  orientAndFilterComponents(m, p, r);
  if (p.split_non_manifold_vertices) r.split_vertices = splitNonManifoldVertices(m);
  if (p.remove_unreferenced_vertices) r.unreferenced_vertices = removeUnreferencedVertices(m);
  return r;
}

MeshTopology meshTopology(const TriangleMesh& m) {
  MeshTopology t;
  const auto uses = edgeUses(m);
  std::vector<int> loop_of(m.vertices.size(), -1);  // union-find over boundary vertices
  auto root = [&](int v) {
    while (loop_of[std::size_t(v)] != v) {
      const int up = loop_of[std::size_t(v)];
      loop_of[std::size_t(v)] = loop_of[std::size_t(up)];  // path halving
      v = up;
    }
    return v;
  };
  forEachEdgeGroup(uses, [&](std::size_t i, std::size_t j) {
    ++t.edges;
    if (j - i == 1) {
      ++t.boundary_edges;
      const Eigen::Vector3i& f = m.faces[std::size_t(uses[i].face)];
      int a = f[uses[i].local], b = f[(uses[i].local + 1) % 3];
      for (int v : {a, b})
        if (loop_of[std::size_t(v)] < 0) {
          loop_of[std::size_t(v)] = v;
          ++t.boundary_loops;
        }
      a = root(a);
      b = root(b);
      if (a != b) {
        loop_of[std::size_t(a)] = b;
        --t.boundary_loops;
      }
    }
    if (j - i > 2) ++t.non_manifold_edges;
    if (j - i == 2 && uses[i].forward == uses[i + 1].forward) ++t.inconsistent_edges;
  });
  // Components and vertex manifoldness via a copy cleaned of nothing but the split step.
  TriangleMesh copy = m;
  CleanupParams only_split;
  only_split.fix_non_manifold_edges = false;
  only_split.orient = false;
  only_split.remove_unreferenced_vertices = false;
  only_split.merge_distance_m = -1;
  copy.vertex_normals.clear();
  const CleanupResult r = cleanMesh(copy, only_split);
  t.non_manifold_vertices = r.split_vertices;  // copies made (>= number of such vertices)
  t.components = r.components;
  return t;
}

nlohmann::json toJson(const CleanupResult& c) {
  return {{"merged_vertices", c.merged_vertices},
          {"degenerate_faces", c.degenerate_faces},
          {"duplicate_faces", c.duplicate_faces},
          {"non_manifold_faces", c.non_manifold_faces},
          {"removed_components", c.removed_components},
          {"removed_component_faces", c.removed_component_faces},
          {"split_vertices", c.split_vertices}};
}

}  // namespace wl
