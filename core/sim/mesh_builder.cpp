#include "core/sim/mesh_builder.hpp"

#include <cmath>
#include <map>
#include <utility>

namespace wl::sim {

int MeshBuilder::addVertex(const Eigen::Vector3d& p) {
  mesh_.vertices.push_back(p.cast<float>());
  return static_cast<int>(mesh_.vertices.size()) - 1;
}

void MeshBuilder::addFace(int a, int b, int c, float reflectivity) {
  mesh_.faces.emplace_back(a, b, c);
  reflectivity_.push_back(reflectivity);
}

void MeshBuilder::addBox(const Eigen::Isometry3d& pose, const Eigen::Vector3d& size_m,
                         float reflectivity) {
  const Eigen::Vector3d h = 0.5 * size_m;
  int v[8];
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d c((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(),
                            (i & 4) ? h.z() : -h.z());
    v[i] = addVertex(pose * c);
  }
  // Quads as (a, b, c, d) counter-clockwise seen from outside.
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    addFace(v[q[0]], v[q[1]], v[q[2]], reflectivity);
    addFace(v[q[0]], v[q[2]], v[q[3]], reflectivity);
  }
}

void MeshBuilder::addCylinder(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, double radius_m,
                              int segments, bool caps, float reflectivity) {
  const Eigen::Vector3d axis = (p1 - p0).normalized();
  const Eigen::Vector3d helper =
      std::abs(axis.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
  const Eigen::Vector3d u = axis.cross(helper).normalized();
  const Eigen::Vector3d w = axis.cross(u);
  std::vector<int> bottom(segments), top(segments);
  for (int i = 0; i < segments; ++i) {
    const double a = 2.0 * M_PI * i / segments;
    const Eigen::Vector3d off = radius_m * (std::cos(a) * u + std::sin(a) * w);
    bottom[i] = addVertex(p0 + off);
    top[i] = addVertex(p1 + off);
  }
  for (int i = 0; i < segments; ++i) {
    const int j = (i + 1) % segments;
    addFace(bottom[i], bottom[j], top[j], reflectivity);
    addFace(bottom[i], top[j], top[i], reflectivity);
  }
  if (!caps) return;
  const int c0 = addVertex(p0), c1 = addVertex(p1);
  for (int i = 0; i < segments; ++i) {
    const int j = (i + 1) % segments;
    addFace(c0, bottom[j], bottom[i], reflectivity);
    addFace(c1, top[i], top[j], reflectivity);
  }
}

void MeshBuilder::addEllipsoid(const Eigen::Isometry3d& pose, const Eigen::Vector3d& radii_m,
                               int rings, int segments, float reflectivity) {
  const int south = addVertex(pose * Eigen::Vector3d(0, 0, -radii_m.z()));
  std::vector<std::vector<int>> ring_ids;
  for (int r = 1; r < rings; ++r) {
    const double theta = -M_PI / 2 + M_PI * r / rings;
    std::vector<int> ids(segments);
    for (int s = 0; s < segments; ++s) {
      const double phi = 2.0 * M_PI * s / segments;
      const Eigen::Vector3d p(radii_m.x() * std::cos(theta) * std::cos(phi),
                              radii_m.y() * std::cos(theta) * std::sin(phi),
                              radii_m.z() * std::sin(theta));
      ids[s] = addVertex(pose * p);
    }
    ring_ids.push_back(std::move(ids));
  }
  const int north = addVertex(pose * Eigen::Vector3d(0, 0, radii_m.z()));
  for (int s = 0; s < segments; ++s) {
    const int t = (s + 1) % segments;
    addFace(south, ring_ids.front()[t], ring_ids.front()[s], reflectivity);
    addFace(north, ring_ids.back()[s], ring_ids.back()[t], reflectivity);
  }
  for (std::size_t r = 0; r + 1 < ring_ids.size(); ++r)
    for (int s = 0; s < segments; ++s) {
      const int t = (s + 1) % segments;
      addFace(ring_ids[r][s], ring_ids[r][t], ring_ids[r + 1][t], reflectivity);
      addFace(ring_ids[r][s], ring_ids[r + 1][t], ring_ids[r + 1][s], reflectivity);
    }
}

void MeshBuilder::addLoft(const std::vector<std::vector<Eigen::Vector3d>>& rings,
                          float reflectivity) {
  if (rings.size() < 2) return;
  const std::size_t n = rings.front().size();
  std::vector<std::vector<int>> ids;
  for (const auto& ring : rings) {
    std::vector<int> r;
    for (const auto& p : ring) r.push_back(addVertex(p));
    ids.push_back(std::move(r));
  }
  for (std::size_t k = 0; k + 1 < ids.size(); ++k)
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t j = (i + 1) % n;
      addFace(ids[k][i], ids[k + 1][i], ids[k + 1][j], reflectivity);
      addFace(ids[k][i], ids[k + 1][j], ids[k][j], reflectivity);
    }
  const std::size_t first_face = mesh_.faces.size() - 2 * n * (ids.size() - 1);
  // End caps: fans around the ring centroids, traversing the ring edges opposite to
  // the side faces so the surface is consistently oriented.
  for (int end = 0; end < 2; ++end) {
    const auto& ring = end == 0 ? rings.front() : rings.back();
    const auto& r = end == 0 ? ids.front() : ids.back();
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (const auto& p : ring) c += p;
    const int ci = addVertex(c / static_cast<double>(ring.size()));
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t j = (i + 1) % n;
      if (end == 0)
        addFace(ci, r[i], r[j], reflectivity);
      else
        addFace(ci, r[j], r[i], reflectivity);
    }
  }
  // Outward normals whatever the ring direction: flip when the signed volume
  // (divergence theorem, sum of a . (b x c) / 6) is negative.
  double volume = 0;
  for (std::size_t f = first_face; f < mesh_.faces.size(); ++f) {
    const auto& t = mesh_.faces[f];
    volume += mesh_.vertices[t[0]].cast<double>().dot(
        mesh_.vertices[t[1]].cast<double>().cross(mesh_.vertices[t[2]].cast<double>()));
  }
  if (volume < 0)
    for (std::size_t f = first_face; f < mesh_.faces.size(); ++f)
      std::swap(mesh_.faces[f][1], mesh_.faces[f][2]);
}

void MeshBuilder::splitAtWaterline(double level_m) {
  // Sutherland-Hodgman clipping of each face against both half spaces; a cut vertex
  // is shared by the faces on both sides of an edge (keyed by the ordered edge).
  constexpr double kOnPlane_m = 1e-5;
  std::vector<double> d(mesh_.vertices.size());
  for (std::size_t i = 0; i < d.size(); ++i) {
    d[i] = mesh_.vertices[i].z() - level_m;
    if (std::abs(d[i]) < kOnPlane_m) d[i] = 0;
  }
  std::map<std::pair<int, int>, int> cut;
  auto cutVertex = [&](int a, int b) {
    const auto k = std::minmax(a, b);
    auto it = cut.find(k);
    if (it != cut.end()) return it->second;
    const int lo = k.first, hi = k.second;
    const double s = d[lo] / (d[lo] - d[hi]);
    Eigen::Vector3d p = mesh_.vertices[lo].cast<double>() +
                        s * (mesh_.vertices[hi] - mesh_.vertices[lo]).cast<double>();
    p.z() = level_m;
    const int id = addVertex(p);
    d.push_back(0);
    cut.emplace(k, id);
    return id;
  };
  std::vector<Eigen::Vector3i> faces;
  std::vector<float> refl;
  std::vector<std::uint8_t> submerged;
  const std::size_t n_faces = mesh_.faces.size();
  for (std::size_t f = 0; f < n_faces; ++f) {
    const Eigen::Vector3i tri = mesh_.faces[f];
    bool has_below = false, has_above = false;
    for (int k = 0; k < 3; ++k) {
      has_below |= d[tri[k]] < 0;
      has_above |= d[tri[k]] > 0;
    }
    if (!(has_below && has_above)) {
      faces.push_back(tri);
      refl.push_back(reflectivity_[f]);
      submerged.push_back(has_below ? 1 : 0);
      continue;
    }
    for (int side = 0; side < 2; ++side) {  // 0: below, 1: above
      std::vector<int> poly;
      for (int k = 0; k < 3; ++k) {
        const int a = tri[k], b = tri[(k + 1) % 3];
        const bool in_a = side == 0 ? d[a] <= 0 : d[a] >= 0;
        if (in_a) poly.push_back(a);
        if ((d[a] < 0 && d[b] > 0) || (d[a] > 0 && d[b] < 0)) poly.push_back(cutVertex(a, b));
      }
      for (std::size_t k = 1; k + 1 < poly.size(); ++k) {
        faces.emplace_back(poly[0], poly[k], poly[k + 1]);
        refl.push_back(reflectivity_[f]);
        submerged.push_back(side == 0 ? 1 : 0);
      }
    }
  }
  mesh_.faces = std::move(faces);
  reflectivity_ = std::move(refl);
  mesh_.face_submerged = std::move(submerged);
}

}  // namespace wl::sim
