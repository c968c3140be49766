#include "core/io/mesh_obj.hpp"

#include <charconv>
#include <string>

#include "core/common/error.hpp"
#include "core/common/version.hpp"
#include "core/io/atomic_file.hpp"

namespace wl {
namespace {

void appendFloat(std::string& out, float v) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);  // shortest round-trip form
  out.append(buf, res.ptr);
}

void appendInt(std::string& out, long long v) {
  char buf[24];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, res.ptr);
}

}  // namespace

void writeObjMesh(const std::filesystem::path& file, const TriangleMesh& mesh) {
  mesh.checkConsistent();
  const bool normals = !mesh.vertex_normals.empty();
  AtomicFile out(file);
  std::string buf;
  buf.reserve(1 << 20);
  buf += "# Waterline ";
  buf += kVersion;
  buf += "\n# vertices ";
  appendInt(buf, (long long)mesh.vertices.size());
  buf += " faces ";
  appendInt(buf, (long long)mesh.faces.size());
  buf += '\n';
  auto flush = [&] {
    if (buf.size() > (1 << 20) - 256) {
      out.stream().write(buf.data(), std::streamsize(buf.size()));
      buf.clear();
    }
  };
  auto vec3 = [&](const char* tag, const Eigen::Vector3f& v) {
    buf += tag;
    for (int i = 0; i < 3; ++i) {
      buf += ' ';
      appendFloat(buf, v[i]);
    }
    buf += '\n';
    flush();
  };
  for (const auto& v : mesh.vertices) vec3("v", v);
  if (normals)
    for (const auto& n : mesh.vertex_normals) vec3("vn", n);
  for (const auto& f : mesh.faces) {
    buf += 'f';
    for (int i = 0; i < 3; ++i) {
      buf += ' ';
      appendInt(buf, (long long)f[i] + 1);
      if (normals) {
        buf += "//";
        appendInt(buf, (long long)f[i] + 1);
      }
    }
    buf += '\n';
    flush();
  }
  out.stream().write(buf.data(), std::streamsize(buf.size()));
  out.commit();
}

}  // namespace wl
