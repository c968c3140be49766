#pragma once
// Writes a binary little-endian PLY point cloud whose size is not known in advance:
// points are appended in chunks straight to "<file>.tmp-XXXXXX", the vertex count in the
// header (a fixed-width field, padded by a comment line) is patched by commit(), which
// then renames the file over the target. Without commit() (exception, cancellation) the
// destructor removes the temporary: no half-written file is ever left behind.
// Vertex layout: float x y z, float intensity, uchar source, uint scan.
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "core/geometry/point_cloud.hpp"
#include "core/geometry/pose.hpp"

namespace wl {

class StreamingPlyWriter {
 public:
  explicit StreamingPlyWriter(std::filesystem::path target, std::string comment = {});
  StreamingPlyWriter(const StreamingPlyWriter&) = delete;
  StreamingPlyWriter& operator=(const StreamingPlyWriter&) = delete;
  ~StreamingPlyWriter();

  // Appends the cloud's points transformed by pose; `scan` is stored per vertex (the
  // row of the trajectory the points belong to, so later stages find the sensor origin).
  // Points farther than max_range_m from the sensor (0: no limit) and non-finite ones
  // are skipped. Returns the number written.
  std::size_t append(const PointCloud& cloud, const Pose& pose, std::uint32_t scan,
                     PointSource source = PointSource::Lidar, double max_range_m = 0);
  std::uint64_t count() const { return count_; }
  // Patches the count, flushes, closes and renames. Throws wl::Error on I/O failure.
  void commit();

 private:
  void fail(const std::string& what);

  std::filesystem::path target_, temp_;
  std::FILE* f_ = nullptr;
  long count_offset_ = 0;
  std::uint64_t count_ = 0;
  bool committed_ = false;
  std::vector<char> buffer_;
};

}  // namespace wl
