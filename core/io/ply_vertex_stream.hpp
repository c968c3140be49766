#pragma once
// Reads the vertices of a binary PLY cloud chunk by chunk (x y z and the optional uchar
// `source`), straight from the memory-mapped file: a later stage reads dense.ply, which
// can hold tens of millions of points, without holding it whole on the heap.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>

#include "core/geometry/point_cloud.hpp"

namespace wl {

class MappedFile;

class PlyVertexStream {
 public:
  // Throws InputError (file, offset, what) when the file is not a binary PLY with an
  // element vertex of fixed-size records holding x, y and z, or is truncated.
  explicit PlyVertexStream(const std::filesystem::path& file);
  explicit PlyVertexStream(std::unique_ptr<MappedFile> bytes);  // a file or bytes in memory
  ~PlyVertexStream();
  PlyVertexStream(const PlyVertexStream&) = delete;
  PlyVertexStream& operator=(const PlyVertexStream&) = delete;

  std::uint64_t size() const;  // vertices in the file
  bool hasSource() const;
  // The next at most max_points vertices into chunk (points, and source when the file has
  // it; other channels cleared). False when every vertex has been read.
  bool next(PointCloud& chunk, std::size_t max_points = 1u << 20);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace wl
