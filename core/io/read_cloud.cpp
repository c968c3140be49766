#include "core/io/read_cloud.hpp"

#include <algorithm>
#include <cctype>

#include "core/common/error.hpp"
#include "core/io/kitti_bin.hpp"
#include "core/io/pcd.hpp"
#include "core/io/ply.hpp"

namespace wl {

std::string lowercaseExtension(const std::filesystem::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
  return ext;
}

CloudFormat cloudFormatOf(const std::filesystem::path& file) {
  const std::string ext = lowercaseExtension(file);
  if (ext == ".pcd") return CloudFormat::Pcd;
  if (ext == ".ply") return CloudFormat::Ply;
  if (ext == ".bin") return CloudFormat::KittiBin;
  return CloudFormat::Unknown;
}

const char* cloudFormatName(CloudFormat f) {
  switch (f) {
    case CloudFormat::Pcd:
      return "pcd";
    case CloudFormat::Ply:
      return "ply";
    case CloudFormat::KittiBin:
      return "kitti bin";
    case CloudFormat::Unknown:
      break;
  }
  return "unknown";
}

PointCloud readCloud(const std::filesystem::path& file) {
  ReadStats stats;
  return readCloud(file, stats);
}

PointCloud readCloud(const std::filesystem::path& file, ReadStats& stats) {
  switch (cloudFormatOf(file)) {
    case CloudFormat::Pcd:
      return readPcd(file, stats);
    case CloudFormat::Ply:
      return readPlyCloud(file, stats);
    case CloudFormat::KittiBin:
      return readKittiBin(file, stats);
    case CloudFormat::Unknown:
      break;
  }
  throw InputError(file, "unknown point cloud format \"" + file.extension().string() +
                             "\" (expected .pcd, .ply or KITTI .bin)");
}

}  // namespace wl
