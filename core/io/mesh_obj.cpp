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

// The materials, indexed by a face's source class (0 LiDAR, 1 sonar, 2 both, 3 unknown).
struct Material {
  const char* name;
  const char* kd;  // diffuse colour in 0..1: widgets::sourceRgb / 255
};
constexpr Material kMaterials[4] = {{"lidar", "0.157 0.431 0.922"},
                                    {"sonar", "0.882 0.157 0.118"},
                                    {"lidar_sonar", "0.961 0.725 0.078"},
                                    {"structure", "0.627 0.627 0.627"}};

int faceClass(const TriangleMesh& mesh, const Eigen::Vector3i& f) {
  if (mesh.vertex_source.empty()) return 3;
  bool lidar = false, sonar = false;
  for (int k = 0; k < 3; ++k) {
    const std::uint8_t s = mesh.vertex_source[static_cast<std::size_t>(f[k])];
    lidar = lidar || s == 0;
    sonar = sonar || s != 0;
  }
  return lidar && sonar ? 2 : (sonar ? 1 : 0);
}

void writeMtl(const std::filesystem::path& file, const bool used[4]) {
  AtomicFile out(file);
  out.stream() << "# Waterline " << kVersion << ": materials of " << file.stem().string()
               << ".obj by the sensor that built each face\n";
  for (int c = 0; c < 4; ++c) {
    if (!used[c]) continue;
    out.stream() << "\nnewmtl " << kMaterials[c].name << "\nKa 0 0 0\nKd " << kMaterials[c].kd
                 << "\nKs 0 0 0\nd 1\nillum 1\n";
  }
  out.commit();
}

}  // namespace

std::filesystem::path writeObjMesh(const std::filesystem::path& file, const TriangleMesh& mesh) {
  mesh.checkConsistent();
  const bool normals = !mesh.vertex_normals.empty();
  bool used[4] = {false, false, false, false};
  for (const auto& f : mesh.faces) used[faceClass(mesh, f)] = true;
  std::filesystem::path mtl = file;
  mtl.replace_extension(".mtl");
  writeMtl(mtl, used);
  AtomicFile out(file);
  std::string buf;
  buf.reserve(1 << 20);
  buf += "# Waterline ";
  buf += kVersion;
  buf += "\n# vertices ";
  appendInt(buf, (long long)mesh.vertices.size());
  buf += " faces ";
  appendInt(buf, (long long)mesh.faces.size());
  buf += "\nmtllib ";
  buf += mtl.filename().string();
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
  int current = -1;  // faces keep their order; usemtl where the material changes
  for (const auto& f : mesh.faces) {
    const int c = faceClass(mesh, f);
    if (c != current) {
      buf += "usemtl ";
      buf += kMaterials[c].name;
      buf += '\n';
      current = c;
    }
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
  return mtl;
}

}  // namespace wl
