#include "core/io/mesh_stl.hpp"

#include <Eigen/Geometry>
#include <bit>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>

#include "core/common/error.hpp"
#include "core/io/atomic_file.hpp"

namespace wl {
namespace {

static_assert(std::endian::native == std::endian::little,
              "STL writer assumes a little-endian host");

void put(char*& p, const Eigen::Vector3f& v) {
  std::memcpy(p, v.data(), 12);
  p += 12;
}

}  // namespace

void writeStlMesh(const std::filesystem::path& file, const TriangleMesh& mesh) {
  mesh.checkConsistent();
  if (mesh.faces.size() > std::numeric_limits<std::uint32_t>::max())
    throw Error("STL holds at most 2^32-1 triangles: " + file.string());
  AtomicFile out(file);
  char header[80] = {};
  const std::string title = "binary STL written by Waterline";
  std::memcpy(header, title.data(), title.size());
  out.stream().write(header, 80);
  const std::uint32_t count = std::uint32_t(mesh.faces.size());
  out.stream().write(reinterpret_cast<const char*>(&count), 4);
  constexpr std::size_t kRecord = 50;
  std::string buf(kRecord * 8192, '\0');
  std::size_t in_buf = 0;
  for (const auto& f : mesh.faces) {
    const Eigen::Vector3f& a = mesh.vertices[std::size_t(f[0])];
    const Eigen::Vector3f& b = mesh.vertices[std::size_t(f[1])];
    const Eigen::Vector3f& c = mesh.vertices[std::size_t(f[2])];
    Eigen::Vector3f n = (b - a).cross(c - a);
    const float len = n.norm();
    n = len > 0 ? Eigen::Vector3f(n / len) : Eigen::Vector3f::Zero();
    char* p = buf.data() + in_buf * kRecord;
    put(p, n);
    put(p, a);
    put(p, b);
    put(p, c);
    p[0] = p[1] = 0;  // attribute byte count
    if (++in_buf == 8192) {
      out.stream().write(buf.data(), std::streamsize(in_buf * kRecord));
      in_buf = 0;
    }
  }
  out.stream().write(buf.data(), std::streamsize(in_buf * kRecord));
  out.commit();
}

}  // namespace wl
