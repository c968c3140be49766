#pragma once
// Reads one scan file, choosing the reader from the extension (.pcd .ply .bin).
#include <filesystem>
#include <string>

#include "core/geometry/point_cloud.hpp"
#include "core/io/read_stats.hpp"

namespace wl {

enum class CloudFormat { Unknown, Pcd, Ply, KittiBin };

// The file's extension in lower case, with its dot (".pcd"); empty when it has none.
std::string lowercaseExtension(const std::filesystem::path& file);
// By extension, case-insensitive: .pcd, .ply, .bin.
CloudFormat cloudFormatOf(const std::filesystem::path& file);
const char* cloudFormatName(CloudFormat f);  // "pcd", "ply", "kitti bin", "unknown"

PointCloud readCloud(const std::filesystem::path& file);
PointCloud readCloud(const std::filesystem::path& file, ReadStats& stats);

}  // namespace wl
