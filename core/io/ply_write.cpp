// PLY writers (binary little endian by default, ascii on request), atomic.
#include <charconv>
#include <cstring>
#include <string>

#include "core/common/error.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/ply.hpp"

namespace wl {
namespace {

class RecordWriter {
 public:
  explicit RecordWriter(bool ascii) : ascii_(ascii) {}
  void f32(float v) {
    if (ascii_) {
      char b[32];
      auto r = std::to_chars(b, b + sizeof b, v);  // shortest exact round trip
      sep();
      buf_.append(b, r.ptr);
    } else {
      raw(&v, 4);
    }
  }
  void u8(std::uint8_t v) {
    if (ascii_) {
      sep();
      buf_ += std::to_string(v);
    } else {
      raw(&v, 1);
    }
  }
  void i32(std::int32_t v) {
    if (ascii_) {
      sep();
      buf_ += std::to_string(v);
    } else {
      raw(&v, 4);
    }
  }
  void endRecord() {
    if (ascii_) buf_ += '\n';
    first_ = true;
  }
  // Flushes the buffer when large, to bound memory for huge clouds.
  void maybeFlush(std::ostream& os, bool force = false) {
    if (force || buf_.size() > (8u << 20)) {
      os.write(buf_.data(), static_cast<std::streamsize>(buf_.size()));
      buf_.clear();
    }
  }

 private:
  void sep() {
    if (!first_) buf_ += ' ';
    first_ = false;
  }
  void raw(const void* p, std::size_t n) { buf_.append(static_cast<const char*>(p), n); }
  bool ascii_;
  bool first_ = true;
  std::string buf_;
};

const char* formatLine(PlyEncoding e) {
  return e == PlyEncoding::Ascii ? "format ascii 1.0\n" : "format binary_little_endian 1.0\n";
}

}  // namespace

void writePlyCloud(const std::filesystem::path& file, const PointCloud& c,
                   const PlyCloudExtras& extra) {
  writePlyCloud(file, c, extra, PlyEncoding::BinaryLittleEndian);
}

void writePlyCloud(const std::filesystem::path& file, const PointCloud& c,
                   const PlyCloudExtras& extra, PlyEncoding encoding) {
  c.checkConsistent();
  for (const auto& [name, values] : extra.float_props)
    if (!values || values->size() != c.size())
      throw UsageError("writePlyCloud: extra property \"" + name +
                       "\" does not have one value per point");
  AtomicFile out(file);
  auto& os = out.stream();
  os << "ply\n"
     << formatLine(encoding) << "comment written by Waterline\nelement vertex " << c.size()
     << "\nproperty float x\nproperty float y\nproperty float z\n";
  if (c.hasIntensity()) os << "property float intensity\n";
  if (c.hasNormals()) os << "property float nx\nproperty float ny\nproperty float nz\n";
  if (c.hasSource()) os << "property uchar source\n";
  for (const auto& [name, values] : extra.float_props) os << "property float " << name << "\n";
  os << "end_header\n";
  RecordWriter w(encoding == PlyEncoding::Ascii);
  for (std::size_t i = 0; i < c.size(); ++i) {
    for (int k = 0; k < 3; ++k) w.f32(c.points[i][k]);
    if (c.hasIntensity()) w.f32(c.intensity[i]);
    if (c.hasNormals())
      for (int k = 0; k < 3; ++k) w.f32(c.normals[i][k]);
    if (c.hasSource()) w.u8(c.source[i]);
    for (const auto& [name, values] : extra.float_props) w.f32((*values)[i]);
    w.endRecord();
    w.maybeFlush(os);
  }
  w.maybeFlush(os, true);
  out.commit();
}

void writePlyMesh(const std::filesystem::path& file, const TriangleMesh& m) {
  writePlyMesh(file, m, PlyEncoding::BinaryLittleEndian);
}

void writePlyMesh(const std::filesystem::path& file, const TriangleMesh& m, PlyEncoding encoding) {
  m.checkConsistent();
  const bool wn = m.vertex_normals.size() == m.vertices.size() && !m.vertex_normals.empty();
  const bool ws = m.face_submerged.size() == m.faces.size() && !m.face_submerged.empty();
  const bool wv = m.vertex_source.size() == m.vertices.size() && !m.vertex_source.empty();
  AtomicFile out(file);
  auto& os = out.stream();
  os << "ply\n"
     << formatLine(encoding) << "comment written by Waterline\nelement vertex " << m.vertices.size()
     << "\nproperty float x\nproperty float y\nproperty float z\n";
  if (wn) os << "property float nx\nproperty float ny\nproperty float nz\n";
  if (wv) os << "property uchar source\n";
  os << "element face " << m.faces.size() << "\nproperty list uchar int vertex_indices\n";
  if (ws) os << "property uchar submerged\n";
  os << "end_header\n";
  RecordWriter w(encoding == PlyEncoding::Ascii);
  for (std::size_t i = 0; i < m.vertices.size(); ++i) {
    for (int k = 0; k < 3; ++k) w.f32(m.vertices[i][k]);
    if (wn)
      for (int k = 0; k < 3; ++k) w.f32(m.vertex_normals[i][k]);
    if (wv) w.u8(m.vertex_source[i]);
    w.endRecord();
    w.maybeFlush(os);
  }
  for (std::size_t f = 0; f < m.faces.size(); ++f) {
    w.u8(3);
    for (int k = 0; k < 3; ++k) w.i32(m.faces[f][k]);
    if (ws) w.u8(m.face_submerged[f]);
    w.endRecord();
    w.maybeFlush(os);
  }
  w.maybeFlush(os, true);
  out.commit();
}

}  // namespace wl
