#pragma once
// Velodyne HDL-64E S2, HDL-32E and VLP-16 data packets to time-stamped frames
// (docs/formats.md "Velodyne packets"). A data packet is the 1206-byte UDP payload on
// port 2368: 12 blocks of 100 bytes (0xEEFF upper / 0xDDFF lower block id, azimuth in
// 0.01 degree, 32 x (distance u16, intensity u8)), a 4-byte time stamp (microseconds
// past the hour) and two factory bytes (return mode, product id). Every measurement
// gets its time from the firing sequence the manuals document, and frames are cut where
// the azimuth wraps; the first and last frame of a capture are marked incomplete.
#include <cstdint>
#include <string>
#include <vector>

#include "core/capture/lidar_frame.hpp"
#include "core/capture/velodyne_calibration.hpp"

namespace wl::capture {

inline constexpr std::uint16_t kVelodyneDataPort = 2368;
inline constexpr std::uint16_t kVelodynePositionPort = 8308;
inline constexpr std::size_t kVelodyneDataBytes = 1206;
inline constexpr std::size_t kVelodynePositionBytes = 512;
inline constexpr int kVelodyneBlocks = 12;

enum class ReturnMode { Strongest, Last, Dual };
const char* returnModeName(ReturnMode m);

// The time one data packet spans, by model and return mode (manuals: HDL-32E 12 firings
// of 46.08 us; VLP-16 12 blocks of two 55.296 us sequences; HDL-64E S2 6 firings of
// about 48 us; dual return packs half as many firings).
double velodynePacketPeriodUs(VelodyneModel m, ReturnMode r);

// The measurement time of block b, channel j after the packet's time stamp, us.
double velodyneFiringOffsetUs(VelodyneModel m, ReturnMode r, int block, int channel);

// A GPRMC sentence from a position packet (port 8308), kept as metadata.
struct PositionRecord {
  std::uint64_t packet = 0;
  double time_s = 0;       // capture clock
  std::string sentence;    // the NMEA text as sent ("" when the sensor had no GPS)
  bool valid_fix = false;  // status field 'A'
};
// The NMEA sentence of a position packet ("" when none), or nullopt when the payload
// is not 512 bytes.
bool parseVelodynePosition(const char* payload, std::size_t size, PositionRecord& out);

struct VelodyneCounts {
  std::uint64_t packets = 0;       // data packets decoded
  std::uint64_t out_of_order = 0;  // time stamp earlier than the packet before: skipped
  std::uint64_t dropped = 0;       // packets missing, from gaps in the time stamps
  std::uint64_t bad_blocks = 0;    // blocks with an unknown id: skipped
  std::uint64_t measurements = 0, returns = 0;
};

class VelodyneDecoder {
 public:
  VelodyneDecoder(VelodyneCalibration calibration, ReturnMode returns);
  // One 1206-byte data payload captured at capture_s (capture packet `packet`); frames it
  // completes are appended to `done`.
  void add(const char* payload, std::uint64_t packet, double capture_s,
           std::vector<LidarFrame>& done);
  // The frame still open (cut by the end of the capture), if it holds anything.
  void finish(std::vector<LidarFrame>& done);
  const VelodyneCounts& counts() const { return counts_; }
  const VelodyneCalibration& calibration() const { return cal_; }
  // A frame the caller no longer needs: its buffers hold the next frame (no page faults).
  void recycle(LidarFrame&& used);

 private:
  // The calibration of the 32 channels of one kind of block (upper, lower; a VLP-16
  // block's two firings), field by field, so that the arithmetic over a block's channels
  // is one branch-free loop the compiler can vectorize.
  struct Channels {
    float dist[32], cos_vert[32], sin_vert[32], cos_rot[32], sin_rot[32];
    float vert_sin[32], vert_cos[32], horiz[32];  // the offsets times the elevation's sine / cosine
    float slope_x[32], base_x[32], slope_y[32], base_y[32];  // two-point correction (0: none)
    float focal_offset[32], focal_slope[32], min_i[32], max_i[32];
    std::uint16_t laser[32];
    bool enabled[32];
  };
  void column(const char* block, int block_index, int laser_base, int next_azimuth_delta,
              double packet_s, std::uint64_t packet, std::vector<LidarFrame>& done);
  void closeFrame(bool at_wrap, std::vector<LidarFrame>& done);

  VelodyneCalibration cal_;
  VelodyneModel model_;
  ReturnMode returns_;
  struct Firing {
    float offset_s;       // after the packet's time stamp
    float azimuth_share;  // of the azimuth step to the next firing (VLP-16, HDL-32E)
  };
  Channels channels_[2];        // [0] upper (and VLP-16 / HDL-32E) blocks, [1] lower
  std::vector<Firing> firing_;  // per block x channel
  LidarFrame spare_;
  std::vector<float> cos_az_, sin_az_;  // per 0.01 degree
  VelodyneCounts counts_;
  LidarFrame frame_;
  bool frame_open_ = false, began_at_wrap_ = false;
  int last_azimuth_ = -1;
  std::uint64_t frames_ = 0;
  // Time line: the first packet's capture time plus the unwrapped device clock.
  bool have_time_ = false;
  double anchor_s_ = 0;
  std::int64_t device_us0_ = 0, last_device_us_ = 0, hours_ = 0;
};

}  // namespace wl::capture
