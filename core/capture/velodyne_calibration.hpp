#pragma once
// Per-laser geometry of a Velodyne sensor: the fixed tables Velodyne publishes for the
// HDL-32E and VLP-16 (user manuals), or the factory calibration of an HDL-64E read from
// its db.xml (the boost::serialization file Velodyne ships and VeloView / LidarView
// read; docs/formats.md "Velodyne db.xml"). Angles in degrees, lengths in metres.
#include <filesystem>
#include <string>
#include <vector>

namespace wl::capture {

enum class VelodyneModel { Unknown, Hdl64, Hdl32, Vlp16 };

struct LaserCorrection {
  double rot_deg = 0;   // rotCorrection_: added to the azimuth (clockwise)
  double vert_deg = 0;  // vertCorrection_: elevation
  double dist_m = 0;    // distCorrection_: added to every range
  double dist_x_m = 0;  // distCorrectionX_ / Y_: the two-point correction
  double dist_y_m = 0;
  double vert_offset_m = 0;      // vertOffsetCorrection_: height of the laser's origin
  double horiz_offset_m = 0;     // horizOffsetCorrection_: sideways offset of the origin
  double focal_distance_cm = 0;  // focalDistance_ / focalSlope_: the intensity correction
  double focal_slope = 0;
  int min_intensity = 0, max_intensity = 255;
  bool two_point = false;  // dist_x_m / dist_y_m given (not for the fixed tables)
  bool enabled = true;
};

struct VelodyneCalibration {
  VelodyneModel model = VelodyneModel::Unknown;
  std::string source;  // "VLP-16 fixed table", or the db.xml path
  double dist_lsb_m = 0.002;
  std::vector<LaserCorrection> lasers;
};

const char* velodyneModelName(VelodyneModel m);  // "HDL-64E S2", "HDL-32E", "VLP-16"
int velodyneLasers(VelodyneModel m);             // 64, 32, 16 (0 when unknown)

// The published tables: VLP-16 (elevations -15..15 deg in 2 degree steps, interleaved,
// with the manual's vertical offsets), HDL-32E (-30.67..10.67 deg). HDL-64E has none
// (each unit is calibrated): UsageError.
VelodyneCalibration fixedVelodyneCalibration(VelodyneModel m);

// A db.xml calibration: 64 (HDL-64E), 32 (HDL-32E) or 16 (VLP-16) <px> entries under <points_> with
// the corrections above in centimetres and degrees, plus enabled_, minIntensity_, maxIntensity_ and
// distLSB_ (cm) when present. InputError naming the file and byte offset when a value
// is missing, not a number, or the entries are not numbered 0..N-1.
VelodyneCalibration readVelodyneDbXml(const std::filesystem::path& file);
VelodyneCalibration parseVelodyneDbXml(const std::string& text, const std::filesystem::path& name);

}  // namespace wl::capture
