#include "core/io/ply_vertex_stream.hpp"

#include <algorithm>
#include <string>
#include <utility>

#include "core/common/error.hpp"
#include "core/io/mapped_file.hpp"
#include "core/io/ply_header.hpp"
#include "core/io/scalar_type.hpp"

namespace wl {

struct PlyVertexStream::Impl {
  std::unique_ptr<MappedFile> bytes;
  const char* base = nullptr;  // first vertex record
  std::size_t record = 0;      // bytes per vertex
  std::uint64_t count = 0, read = 0;
  bool swap = false;
  std::size_t offset[4] = {0, 0, 0, 0};  // x, y, z, source
  ScalarType type[4] = {};
  bool source = false;

  explicit Impl(std::unique_ptr<MappedFile> b) : bytes(std::move(b)) {
    const MappedFile& map = *bytes;
    const std::filesystem::path& file = map.path();
    const PlyHeader h = parsePlyHeader(file, map.data(), map.size());
    if (h.format == PlyHeader::Format::Ascii)
      throw InputError(file, "an ascii PLY cannot be streamed (binary wanted)", 0);
    swap = h.format == PlyHeader::Format::BinaryBigEndian;
    const PlyElement* vertex = h.find("vertex");
    if (vertex == nullptr) throw InputError(file, "PLY has no element vertex", h.data_offset);
    const std::uint64_t skip = bytesBeforeElement(file, h, *vertex, map.size());
    record = vertex->fixedRecordSize();
    if (record == 0) throw InputError(file, "PLY vertex element has list properties", 0);
    const char* names[4] = {"x", "y", "z", "source"};
    for (int r = 0; r < 4; ++r) {
      const int idx = vertex->find(names[r]);
      if (idx < 0) {
        if (r < 3) throw InputError(file, "PLY element vertex has no property x, y or z", 0);
        continue;
      }
      for (int k = 0; k < idx; ++k)
        offset[r] += static_cast<std::size_t>(
            scalarSize(vertex->properties[static_cast<std::size_t>(k)].type));
      type[r] = vertex->properties[static_cast<std::size_t>(idx)].type;
      source = source || r == 3;
    }
    count = vertex->count;
    const std::uint64_t left = map.size() - h.data_offset;
    if (skip > left || (left - skip) / record < count)
      throw InputError(file, "file is truncated: " + std::to_string(count) + " vertices declared",
                       static_cast<std::uint64_t>(map.size()));
    base = map.data() + h.data_offset + skip;
  }
};

PlyVertexStream::PlyVertexStream(const std::filesystem::path& file)
    : PlyVertexStream(std::make_unique<MappedFile>(file)) {}

PlyVertexStream::PlyVertexStream(std::unique_ptr<MappedFile> bytes)
    : impl_(std::make_unique<Impl>(std::move(bytes))) {}

PlyVertexStream::~PlyVertexStream() = default;

std::uint64_t PlyVertexStream::size() const { return impl_->count; }

bool PlyVertexStream::hasSource() const { return impl_->source; }

bool PlyVertexStream::next(PointCloud& chunk, std::size_t max_points) {
  Impl& m = *impl_;
  chunk.clear();
  if (m.read >= m.count) return false;
  const auto n = static_cast<std::size_t>(std::min<std::uint64_t>(max_points, m.count - m.read));
  chunk.points.resize(n);
  if (m.source) chunk.source.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const char* r = m.base + (m.read + i) * m.record;
    chunk.points[i] = Eigen::Vector3f(loadScalar(m.type[0], r + m.offset[0], m.swap),
                                      loadScalar(m.type[1], r + m.offset[1], m.swap),
                                      loadScalar(m.type[2], r + m.offset[2], m.swap));
    if (m.source) {
      const float v = loadScalar(m.type[3], r + m.offset[3], m.swap);
      const auto s = byteValue(v);
      if (!s)
        throw InputError(m.bytes->path(),
                         "source " + std::to_string(v) + " is not an integer 0-255",
                         static_cast<std::uint64_t>(r + m.offset[3] - m.bytes->data()), m.read + i);
      chunk.source[i] = *s;
    }
  }
  m.read += n;
  return true;
}

}  // namespace wl
