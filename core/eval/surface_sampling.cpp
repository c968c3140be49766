#include "core/eval/surface_sampling.hpp"

#include <tbb/parallel_for.h>

#include <Eigen/Geometry>
#include <cmath>

#include "core/common/error.hpp"

namespace wl {
namespace {

// R2 sequence: alpha = (1/g, 1/g^2), g the plastic number (Roberts 2018, "The unreasonable
// effectiveness of quasirandom sequences"). Any contiguous run of it is low-discrepancy.
constexpr double kPlastic = 1.32471795724474602596;
constexpr double kA1 = 1.0 / kPlastic;
constexpr double kA2 = 1.0 / (kPlastic * kPlastic);

double frac(double x) { return x - std::floor(x); }

double faceArea(const TriangleMesh& m, const Eigen::Vector3i& f) {
  const Eigen::Vector3d p0 = m.vertices[f[0]].cast<double>();
  const Eigen::Vector3d p1 = m.vertices[f[1]].cast<double>();
  const Eigen::Vector3d p2 = m.vertices[f[2]].cast<double>();
  return 0.5 * (p1 - p0).cross(p2 - p0).norm();
}

}  // namespace

SurfaceSamples sampleSurface(const TriangleMesh& mesh, double spacing_m,
                             const std::vector<std::uint8_t>& face_mask) {
  if (!(spacing_m > 0)) throw UsageError("sampleSurface: spacing must be positive");
  mesh.checkConsistent();
  const std::size_t nf = mesh.faces.size();
  const bool masked = !face_mask.empty();
  if (masked && face_mask.size() != nf)
    throw UsageError("sampleSurface: face mask size differs from faces");

  SurfaceSamples out;
  out.spacing_m = spacing_m;
  const double density = 1.0 / (spacing_m * spacing_m);
  // Counts with the fractional part carried from face to face (error diffusion).
  std::vector<std::uint64_t> first(nf + 1, 0);
  double carry = 0.0;
  for (std::size_t f = 0; f < nf; ++f) {
    std::uint64_t n = 0;
    if (!masked || face_mask[f]) {
      const double a = faceArea(mesh, mesh.faces[f]);
      out.area_m2 += a;
      const double x = a * density + carry;
      n = static_cast<std::uint64_t>(std::floor(x));
      carry = x - static_cast<double>(n);
    }
    first[f + 1] = first[f] + n;
  }
  const std::uint64_t total = first[nf];
  out.points.resize(total);
  out.face.resize(total);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, nf, 1024), [&](const auto& range) {
    for (std::size_t f = range.begin(); f != range.end(); ++f) {
      const Eigen::Vector3i& ix = mesh.faces[f];
      const Eigen::Vector3d p0 = mesh.vertices[ix[0]].cast<double>();
      const Eigen::Vector3d e1 = mesh.vertices[ix[1]].cast<double>() - p0;
      const Eigen::Vector3d e2 = mesh.vertices[ix[2]].cast<double>() - p0;
      for (std::uint64_t k = first[f]; k < first[f + 1]; ++k) {
        // The global index continues the sequence across faces, so a face with a single
        // sample does not always get the same barycentric position.
        double u = frac(0.5 + static_cast<double>(k) * kA1);
        double v = frac(0.5 + static_cast<double>(k) * kA2);
        if (u + v > 1.0) {  // fold the upper triangle of the unit square onto the lower
          u = 1.0 - u;
          v = 1.0 - v;
        }
        out.points[k] = (p0 + u * e1 + v * e2).cast<float>();
        out.face[k] = static_cast<std::uint32_t>(f);
      }
    }
  });
  return out;
}

}  // namespace wl
