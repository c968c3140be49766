#pragma once
// Deterministic, area-uniform sampling of a triangle mesh surface (docs/metrics.md).
// Each face gets the error-diffused count floor(area / spacing^2 + carry), so the
// total is area / spacing^2 within one sample and each face within one sample of its
// share; positions follow the R2 low-discrepancy sequence (Roberts 2018) in the unit
// square, folded into the triangle (a measure-preserving map), so a sample set is
// uniform without random numbers and identical on every run and thread count.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "core/geometry/mesh.hpp"

namespace wl {

struct SurfaceSamples {
  std::vector<Eigen::Vector3f> points;
  std::vector<std::uint32_t> face;  // index of the mesh face each sample lies on
  double area_m2 = 0;               // area of the faces that were sampled
  double spacing_m = 0;             // one sample per spacing_m^2 of surface
  std::size_t size() const { return points.size(); }
};

// face_mask: empty = every face, else sample only faces with face_mask[f] != 0.
// Throws UsageError when spacing_m <= 0.
SurfaceSamples sampleSurface(const TriangleMesh& mesh, double spacing_m,
                             const std::vector<std::uint8_t>& face_mask = {});

}  // namespace wl
