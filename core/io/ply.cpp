#include "core/io/ply.hpp"

#include <cmath>
#include <cstring>

#include "core/common/error.hpp"
#include "core/io/mapped_file.hpp"
#include "core/io/ply_header.hpp"
#include "core/io/text_scan.hpp"

namespace wl {
namespace {

// Sequential reader of PLY element records, ascii or binary, with bounds checks that
// turn every overrun into an InputError naming the element, record and byte offset.
class RecordCursor {
 public:
  RecordCursor(const MappedFile& map, const PlyHeader& h)
      : map_(map),
        ascii_(h.format == PlyHeader::Format::Ascii),
        swap_(h.format == PlyHeader::Format::BinaryBigEndian),
        text_{map.data(), map.size(), h.data_offset} {}

  void setRecord(const PlyElement& e, std::uint64_t rec) {
    elem_ = &e;
    rec_ = rec;
  }
  std::size_t pos() const { return text_.pos; }
  void setPos(std::size_t p) { text_.pos = p; }
  bool ascii() const { return ascii_; }
  bool swap() const { return swap_; }

  float scalar(ScalarType t) {
    if (ascii_) {
      text_.skipWhitespace();
      float v = 0;
      if (!text_.number(v)) failAscii();
      return v;
    }
    const char* p = take(static_cast<std::size_t>(scalarSize(t)));
    return loadScalar(t, p, swap_);
  }
  std::int64_t integer(ScalarType t) {
    if (ascii_) {
      text_.skipWhitespace();
      long long v = 0;
      if (!text_.integer(v)) failAscii("an integer");
      return v;
    }
    const char* p = take(static_cast<std::size_t>(scalarSize(t)));
    return loadInteger(t, p, swap_);
  }
  // List length with a sanity bound (a corrupt count must not allocate gigabytes).
  std::int64_t listCount(const PlyProperty& prop) {
    const std::size_t at = text_.pos;
    const std::int64_t n = integer(prop.count_type);
    if (n < 0 || n > 1000000)
      fail(at, "list " + prop.name + " has an invalid length " + std::to_string(n));
    return n;
  }
  void skip(const PlyProperty& prop) {
    if (!prop.is_list) {
      if (ascii_) {
        text_.skipWhitespace();
        if (!text_.skipToken()) failAscii();
      } else {
        take(static_cast<std::size_t>(scalarSize(prop.type)));
      }
      return;
    }
    const std::int64_t n = listCount(prop);
    if (ascii_) {
      for (std::int64_t k = 0; k < n; ++k) {
        text_.skipWhitespace();
        if (!text_.skipToken()) failAscii();
      }
    } else {
      take(static_cast<std::size_t>(n) * static_cast<std::size_t>(scalarSize(prop.type)));
    }
  }
  // Before allocating e.count records: the rest of the file must be able to hold them
  // (ascii: at least a digit and a separator per value; binary: the scalar sizes).
  void checkPlausible(const PlyElement& e) {
    if (e.properties.empty()) return;
    std::size_t min_rec = 0;
    for (const auto& p : e.properties)
      min_rec +=
          ascii_ ? 2 : static_cast<std::size_t>(scalarSize(p.is_list ? p.count_type : p.type));
    const std::size_t left = map_.size() - text_.pos + (ascii_ ? 1 : 0);
    if (left / min_rec < e.count) truncated(e, left / min_rec);
  }
  void skipElement(const PlyElement& e) {
    // Records without properties are empty: nothing to skip, however many are declared
    // (looping over 10^14 of them is a hang).
    if (e.properties.empty()) return;
    const std::size_t rec = e.fixedRecordSize();
    if (!ascii_ && rec > 0) {
      setRecord(e, 0);
      if ((map_.size() - text_.pos) / rec < e.count) truncated(e, (map_.size() - text_.pos) / rec);
      text_.pos += rec * e.count;
      return;
    }
    for (std::uint64_t r = 0; r < e.count; ++r) {
      setRecord(e, r);
      for (const auto& p : e.properties) skip(p);
    }
  }
  [[noreturn]] void fail(std::size_t at, const std::string& what) const {
    throw InputError(map_.path(),
                     "element " + (elem_ ? elem_->name : std::string("?")) + ": " + what, at, rec_);
  }
  [[noreturn]] void truncated(const PlyElement& e, std::uint64_t whole) const {
    throw InputError(map_.path(),
                     "truncated: header says element " + e.name + " " + std::to_string(e.count) +
                         ", the data ends after " + std::to_string(whole) + " records",
                     map_.size(), whole);
  }

 private:
  const char* take(std::size_t n) {
    if (map_.size() - text_.pos < n) truncated(*elem_, rec_);
    const char* p = map_.data() + text_.pos;
    text_.pos += n;
    return p;
  }
  [[noreturn]] void failAscii(const char* what = "a number") {
    if (text_.atEnd()) truncated(*elem_, rec_);
    fail(text_.pos, std::string("expected ") + what);
  }

  const MappedFile& map_;
  bool ascii_, swap_;
  TextCursor text_;
  const PlyElement* elem_ = nullptr;
  std::uint64_t rec_ = 0;
};

// Indices of the vertex properties we use; -1 when absent.
struct VertexLayout {
  int xyz[3] = {-1, -1, -1};
  int intensity = -1;
  int normal[3] = {-1, -1, -1};
  int source = -1;

  explicit VertexLayout(const PlyElement& v) {
    xyz[0] = v.find("x"), xyz[1] = v.find("y"), xyz[2] = v.find("z");
    intensity = v.find("intensity") >= 0 ? v.find("intensity") : v.find("scalar_intensity");
    normal[0] = v.find("nx"), normal[1] = v.find("ny"), normal[2] = v.find("nz");
    if (normal[0] < 0)
      normal[0] = v.find("normal_x"), normal[1] = v.find("normal_y"),
      normal[2] = v.find("normal_z");
    if (normal[0] < 0 || normal[1] < 0 || normal[2] < 0) normal[0] = normal[1] = normal[2] = -1;
    source = v.find("source");
  }
  bool hasNormals() const { return normal[0] >= 0; }
};

// What each vertex property is read as: 0-2 xyz, 3 intensity, 4-6 normal, 7 source, -1
// skipped; and which optional channels the cloud gets.
struct VertexRoles {
  std::vector<int> role;
  bool intensity = false, normals = false, source = false;
};

VertexRoles vertexRoles(const MappedFile& map, const PlyElement& v, const VertexLayout& lay) {
  for (int k = 0; k < 3; ++k) {
    if (lay.xyz[k] < 0)
      throw InputError(map.path(), "PLY element vertex has no property x, y or z", 0);
    if (v.properties[static_cast<std::size_t>(lay.xyz[k])].is_list)
      throw InputError(map.path(), "PLY vertex x/y/z must not be list properties", 0);
  }
  VertexRoles r;
  r.role.assign(v.properties.size(), -1);
  for (int k = 0; k < 3; ++k) r.role[static_cast<std::size_t>(lay.xyz[k])] = k;
  if (lay.intensity >= 0) r.role[static_cast<std::size_t>(lay.intensity)] = 3;
  if (lay.hasNormals())
    for (int k = 0; k < 3; ++k) r.role[static_cast<std::size_t>(lay.normal[k])] = 4 + k;
  if (lay.source >= 0) r.role[static_cast<std::size_t>(lay.source)] = 7;
  for (std::size_t p = 0; p < r.role.size(); ++p)
    if (r.role[p] >= 0 && v.properties[p].is_list) r.role[p] = -1;  // list "intensity": ignore
  r.intensity = lay.intensity >= 0 && r.role[static_cast<std::size_t>(lay.intensity)] == 3;
  r.normals = lay.hasNormals() && r.role[static_cast<std::size_t>(lay.normal[0])] == 4;
  r.source = lay.source >= 0 && r.role[static_cast<std::size_t>(lay.source)] == 7;
  return r;
}

// Fixed-size binary records (no list property): each channel decoded with its stride,
// float32 xyz in the file's byte order copied directly.
void readBinaryVertexRecords(RecordCursor& cur, const MappedFile& map, const PlyElement& v,
                             const VertexLayout& lay, const VertexRoles& roles, PointCloud& cloud) {
  const std::size_t n = v.count, rec_size = v.fixedRecordSize();
  std::vector<std::size_t> off(v.properties.size());
  std::size_t o = 0;
  for (std::size_t p = 0; p < v.properties.size(); ++p)
    off[p] = o, o += scalarSize(v.properties[p].type);
  const char* base = map.data() + cur.pos();
  const bool swap = cur.swap();
  auto chan = [&](int prop) { return base + off[static_cast<std::size_t>(prop)]; };
  auto type = [&](int prop) { return v.properties[static_cast<std::size_t>(prop)].type; };
  const char* px = chan(lay.xyz[0]);
  const char* py = chan(lay.xyz[1]);
  const char* pz = chan(lay.xyz[2]);
  const bool f32 = !swap && type(lay.xyz[0]) == ScalarType::F32 &&
                   type(lay.xyz[1]) == ScalarType::F32 && type(lay.xyz[2]) == ScalarType::F32;
  Eigen::Vector3f* out = cloud.points.data();
  if (f32) {
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t a = i * rec_size;
      float x, y, z;
      std::memcpy(&x, px + a, 4);
      std::memcpy(&y, py + a, 4);
      std::memcpy(&z, pz + a, 4);
      out[i] = Eigen::Vector3f(x, y, z);
    }
  } else {
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t a = i * rec_size;
      out[i] = Eigen::Vector3f(loadScalar(type(lay.xyz[0]), px + a, swap),
                               loadScalar(type(lay.xyz[1]), py + a, swap),
                               loadScalar(type(lay.xyz[2]), pz + a, swap));
    }
  }
  if (roles.intensity) {
    const char* p = chan(lay.intensity);
    const ScalarType t = type(lay.intensity);
    for (std::size_t i = 0; i < n; ++i) cloud.intensity[i] = loadScalar(t, p + i * rec_size, swap);
  }
  if (roles.normals) {
    for (int k = 0; k < 3; ++k) {
      const char* p = chan(lay.normal[k]);
      const ScalarType t = type(lay.normal[k]);
      for (std::size_t i = 0; i < n; ++i)
        cloud.normals[i][k] = loadScalar(t, p + i * rec_size, swap);
    }
  }
  if (roles.source) {
    const char* p = chan(lay.source);
    const ScalarType t = type(lay.source);
    for (std::size_t i = 0; i < n; ++i) {
      const float value = loadScalar(t, p + i * rec_size, swap);
      const auto s = byteValue(value);
      if (!s) {
        cur.setRecord(v, i);
        cur.fail(static_cast<std::size_t>(p + i * rec_size - map.data()),
                 "source " + std::to_string(value) + " is not an integer 0-255");
      }
      cloud.source[i] = *s;
    }
  }
  cur.setPos(cur.pos() + n * rec_size);
}

// ascii records, or binary ones with list properties: property by property.
void readVertexRecordsOneByOne(RecordCursor& cur, const PlyElement& v, const VertexRoles& roles,
                               PointCloud& cloud) {
  for (std::size_t i = 0; i < v.count; ++i) {
    cur.setRecord(v, i);
    float val[8] = {0, 0, 0, 0, 0, 0, 0, 0};
    std::size_t source_at = 0;
    for (std::size_t p = 0; p < v.properties.size(); ++p) {
      if (roles.role[p] == 7) source_at = cur.pos();
      if (roles.role[p] < 0)
        cur.skip(v.properties[p]);
      else
        val[roles.role[p]] = cur.scalar(v.properties[p].type);
    }
    cloud.points[i] = Eigen::Vector3f(val[0], val[1], val[2]);
    if (roles.intensity) cloud.intensity[i] = val[3];
    if (roles.normals) cloud.normals[i] = Eigen::Vector3f(val[4], val[5], val[6]);
    if (roles.source) {
      const auto s = byteValue(val[7]);
      if (!s) cur.fail(source_at, "source " + std::to_string(val[7]) + " is not an integer 0-255");
      cloud.source[i] = *s;
    }
  }
}

// Reads the vertex element into `cloud` (all records, finite or not, in file order). The
// record count is checked against the bytes left before anything is allocated.
void readVertices(RecordCursor& cur, const MappedFile& map, const PlyElement& v,
                  const VertexLayout& lay, PointCloud& cloud) {
  const std::size_t n = v.count;
  const VertexRoles roles = vertexRoles(map, v, lay);
  const std::size_t rec_size = v.fixedRecordSize();
  if (!cur.ascii() && rec_size > 0 && (map.size() - cur.pos()) / rec_size < n) {
    cur.setRecord(v, 0);
    cur.truncated(v, (map.size() - cur.pos()) / rec_size);
  }
  cur.checkPlausible(v);
  cloud.points.resize(n);
  if (roles.intensity) cloud.intensity.resize(n);
  if (roles.normals) cloud.normals.resize(n);
  if (roles.source) cloud.source.resize(n);
  if (!cur.ascii() && rec_size > 0)
    readBinaryVertexRecords(cur, map, v, lay, roles, cloud);
  else
    readVertexRecordsOneByOne(cur, v, roles, cloud);
}

// Removes points with a non-finite coordinate from every channel; returns how many.
std::size_t dropNonFinite(PointCloud& c) {
  std::size_t kept = 0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (!c.points[i].allFinite()) continue;
    if (kept != i) {
      c.points[kept] = c.points[i];
      if (c.hasIntensity()) c.intensity[kept] = c.intensity[i];
      if (c.hasNormals()) c.normals[kept] = c.normals[i];
      if (c.hasSource()) c.source[kept] = c.source[i];
    }
    ++kept;
  }
  const std::size_t dropped = c.size() - kept;
  c.points.resize(kept);
  if (c.hasIntensity()) c.intensity.resize(kept);
  if (c.hasNormals()) c.normals.resize(kept);
  if (c.hasSource()) c.source.resize(kept);
  return dropped;
}

}  // namespace

PointCloud readPlyCloud(const std::filesystem::path& file) {
  ReadStats stats;
  return readPlyCloud(file, stats);
}

PointCloud readPlyCloud(const std::filesystem::path& file, ReadStats& stats) {
  const MappedFile map(file);
  return readPlyCloud(map, stats);
}

PointCloud readPlyCloud(const MappedFile& map, ReadStats& stats) {
  const std::filesystem::path& file = map.path();
  const PlyHeader h = parsePlyHeader(file, map.data(), map.size());
  stats = {};
  stats.format = std::string("ply ") + plyFormatName(h.format);
  RecordCursor cur(map, h);
  for (const auto& e : h.elements) {
    if (e.name != "vertex") {
      cur.skipElement(e);
      continue;
    }
    PointCloud cloud;
    readVertices(cur, map, e, VertexLayout(e), cloud);
    stats.points_in_file = e.count;
    stats.dropped_non_finite = dropNonFinite(cloud);
    return cloud;  // later elements (faces, range grids) are not needed for a cloud
  }
  throw InputError(file, "PLY has no element vertex", h.data_offset);
}

TriangleMesh readPlyMesh(const std::filesystem::path& file) {
  const MappedFile map(file);
  return readPlyMesh(map);
}

TriangleMesh readPlyMesh(const MappedFile& map) {
  const std::filesystem::path& file = map.path();
  const PlyHeader h = parsePlyHeader(file, map.data(), map.size());
  RecordCursor cur(map, h);
  TriangleMesh mesh;
  bool have_vertices = false;
  for (const auto& e : h.elements) {
    if (e.name == "vertex") {
      PointCloud v;
      readVertices(cur, map, e, VertexLayout(e), v);
      for (std::size_t i = 0; i < v.size(); ++i)
        if (!v.points[i].allFinite())
          throw InputError(file,
                           "mesh vertex " + std::to_string(i) + " has a non-finite coordinate",
                           std::nullopt, i);
      mesh.vertices = std::move(v.points);
      mesh.vertex_normals = std::move(v.normals);
      mesh.vertex_source = std::move(v.source);
      have_vertices = true;
    } else if (e.name == "face") {
      int idx = e.find("vertex_indices");
      if (idx < 0) idx = e.find("vertex_index");
      if (idx < 0 || !e.properties[static_cast<std::size_t>(idx)].is_list)
        throw InputError(file, "PLY element face has no list property vertex_indices",
                         h.data_offset);
      cur.checkPlausible(e);
      const int sub = e.find("submerged");
      if (sub >= 0) mesh.face_submerged.reserve(e.count);
      mesh.faces.reserve(e.count);
      const auto nv = static_cast<std::int64_t>(mesh.vertices.size());
      for (std::uint64_t f = 0; f < e.count; ++f) {
        cur.setRecord(e, f);
        const std::size_t tri_begin = mesh.faces.size();
        std::uint8_t submerged = 0;
        for (std::size_t p = 0; p < e.properties.size(); ++p) {
          const PlyProperty& prop = e.properties[p];
          if (static_cast<int>(p) == sub && !prop.is_list) {
            submerged = static_cast<std::uint8_t>(cur.integer(prop.type) != 0);
          } else if (static_cast<int>(p) == idx) {
            const std::size_t at = cur.pos();
            const std::int64_t k = cur.listCount(prop);
            if (k < 3)
              cur.fail(at, "face with " + std::to_string(k) + " vertices (at least 3 needed)");
            std::int64_t first = 0, prev = 0;
            for (std::int64_t j = 0; j < k;
                 ++j) {  // polygons: triangle fan around the first vertex
              const std::size_t vat = cur.pos();
              const std::int64_t vi = cur.integer(prop.type);
              if (!have_vertices || vi < 0 || vi >= nv)
                cur.fail(vat, "vertex index " + std::to_string(vi) + " out of range (" +
                                  std::to_string(nv) + " vertices before this face)");
              if (j == 0)
                first = vi;
              else if (j >= 2)
                mesh.faces.emplace_back(static_cast<int>(first), static_cast<int>(prev),
                                        static_cast<int>(vi));
              prev = vi;
            }
          } else {
            cur.skip(prop);
          }
        }
        if (sub >= 0) {
          mesh.face_submerged.resize(mesh.faces.size(), 0);
          for (std::size_t t = tri_begin; t < mesh.faces.size(); ++t)
            mesh.face_submerged[t] = submerged;
        }
      }
    } else {
      cur.skipElement(e);
    }
  }
  if (!have_vertices) throw InputError(file, "PLY has no element vertex", h.data_offset);
  return mesh;
}

}  // namespace wl
