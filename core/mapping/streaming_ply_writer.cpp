#include "core/mapping/streaming_ply_writer.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <system_error>

#include "core/common/error.hpp"
#include "core/io/atomic_file.hpp"
#include "core/mapping/project_scan.hpp"

namespace wl {
namespace {

constexpr int kCountWidth = 20;  // digits reserved for the vertex count (fits 2^64)
constexpr std::size_t kVertexBytes = 3 * 4 + 4 + 1 + 4;

std::filesystem::path tempName(const std::filesystem::path& target) {
  const auto dir = target.has_parent_path() ? target.parent_path() : std::filesystem::path(".");
  removeStaleTemps(dir, target.filename().string());  // what a killed run left
  return target.string() + tempSuffix();
}

template <typename T>
void put(char*& p, T v) {
  std::memcpy(p, &v, sizeof v);  // x86/ARM little endian, as the header says
  p += sizeof v;
}

// "element vertex N\ncomment ....\n" with a total length independent of N.
std::string countField(std::uint64_t n) {
  std::string digits = std::to_string(n);
  std::string s = "element vertex " + digits + "\ncomment ";
  s.append(static_cast<std::size_t>(kCountWidth) - digits.size(), '.');
  s += "\n";
  return s;
}

}  // namespace

StreamingPlyWriter::StreamingPlyWriter(std::filesystem::path target, std::string comment)
    : target_(std::move(target)), temp_(tempName(target_)) {
  f_ = std::fopen(temp_.c_str(), "wb");
  if (!f_)
    throw Error(target_.string() + ": cannot write: cannot create " + temp_.string() + ": " +
                std::strerror(errno));
  std::string head = "ply\nformat binary_little_endian 1.0\ncomment written by Waterline\n";
  if (!comment.empty()) head += "comment " + comment + "\n";
  count_offset_ = static_cast<long>(head.size());
  head += countField(0);
  head +=
      "property float x\nproperty float y\nproperty float z\nproperty float intensity\n"
      "property uchar source\nproperty uint scan\nend_header\n";
  if (std::fwrite(head.data(), 1, head.size(), f_) != head.size()) fail("write header");
}

StreamingPlyWriter::~StreamingPlyWriter() {
  if (f_) std::fclose(f_);
  if (!committed_) {
    std::error_code ec;
    std::filesystem::remove(temp_, ec);
  }
}

void StreamingPlyWriter::fail(const std::string& what) {
  const int err = errno;
  if (f_) std::fclose(f_);
  f_ = nullptr;
  std::error_code ec;
  std::filesystem::remove(temp_, ec);
  throw writeFailure(target_, what, err);
}

std::size_t StreamingPlyWriter::append(const PointCloud& cloud, const Pose& pose,
                                       std::uint32_t scan, PointSource source, double max_range_m) {
  if (!f_) throw Error("StreamingPlyWriter: append after commit");
  const bool inten = cloud.hasIntensity();
  buffer_.resize(cloud.size() * kVertexBytes);
  char* p = buffer_.data();
  const std::size_t n =
      projectScan(cloud, pose, max_range_m, [&](std::size_t i, const Eigen::Vector3f& m) {
        put(p, m.x());
        put(p, m.y());
        put(p, m.z());
        put(p, inten ? cloud.intensity[i] : 0.0f);
        put(p, static_cast<std::uint8_t>(source));
        put(p, scan);
      });
  const std::size_t bytes = static_cast<std::size_t>(p - buffer_.data());
  if (bytes && std::fwrite(buffer_.data(), 1, bytes, f_) != bytes) fail("write vertices");
  count_ += n;
  return n;
}

void StreamingPlyWriter::commit() {
  if (!f_) throw Error("StreamingPlyWriter: commit twice");
  const std::string field = countField(count_);
  if (std::fseek(f_, count_offset_, SEEK_SET) != 0) fail("seek");
  if (std::fwrite(field.data(), 1, field.size(), f_) != field.size()) fail("patch count");
  if (std::fflush(f_) != 0) fail("flush");
  if (::fsync(fileno(f_)) != 0) fail("fsync");
  std::FILE* f = f_;
  f_ = nullptr;
  if (std::fclose(f) != 0) fail("close");
  std::error_code ec;
  std::filesystem::rename(temp_, target_, ec);
  if (ec)
    throw Error(target_.string() + ": cannot rename the temporary file into place: " +
                ec.message() + "; the previous file, if any, is unchanged");
  committed_ = true;
}

}  // namespace wl
