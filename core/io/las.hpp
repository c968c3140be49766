#pragma once
// LAS 1.4 point clouds (ASPRS LAS Specification 1.4 R15), the format survey software
// reads. Written with point data record format 6 (30 bytes: X Y Z as int32 scaled and
// offset, intensity, return 1 of 1, classification 0, user data = PointSource, GPS time 0)
// and one VLR, the coordinate system as OGC WKT (record 2112 of "LASF_Projection"): a
// LOCAL_CS naming the frame the points are in (Waterline's map frame: metres, right-handed,
// no geodetic datum). Point formats 6-10 require the WKT global-encoding bit, which is set.
// docs/formats.md "LAS" has the field-by-field layout.
#include <cstdint>
#include <filesystem>
#include <string>

#include "core/geometry/point_cloud.hpp"

namespace wl {

struct LasWriteOptions {
  double scale_m = 0.001;  // coordinate resolution (1 mm); offsets are chosen per file
  std::string frame_name = "Waterline map frame";
  std::string system_identifier = "Waterline";
  std::string generating_software;  // empty: "waterline <version>"
  // File creation day of year (1-366) and year; 0: today's date (UTC).
  int creation_day = 0, creation_year = 0;
};

struct LasWriteStats {
  std::uint64_t points = 0;              // records written
  std::uint64_t skipped_non_finite = 0;  // points with a NaN or infinite coordinate
  double offset[3] = {0, 0, 0};
  double scale_m = 0;
};

// Writes `cloud` to `file` atomically (temporary file + rename). Intensity (0..1) is
// stored as 0..65535, clamped; without intensity 0. Throws UsageError when a coordinate
// does not fit the int32 range at the scale, Error on a write failure (naming the file).
LasWriteStats writeLas(const std::filesystem::path& file, const PointCloud& cloud,
                       const LasWriteOptions& options = {});

// The WKT of the LOCAL_CS the writer stores for `frame_name`.
std::string lasLocalFrameWkt(const std::string& frame_name);

}  // namespace wl
