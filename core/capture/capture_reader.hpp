#pragma once
// LiDAR frames streamed out of a packet capture (docs/formats.md "Packet captures"):
// the pcap reader, the UDP layer, the data-port filter, the model decision and the
// vendor's decoder in one pass over the file. Frames come out one at a time in capture
// order, the partial first and last ones included and marked; every packet that gives
// no measurement is counted under its reason in stats().
#include <cstdint>
#include <deque>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/capture/lidar_frame.hpp"
#include "core/capture/pcap.hpp"
#include "core/capture/udp.hpp"
#include "core/capture/velodyne.hpp"
#include "core/capture/velodyne_detect.hpp"

namespace wl::capture {

class OusterDecoder;
struct OusterMetadata;

struct CaptureOptions {
  std::filesystem::path
      calibration;    // Velodyne db.xml or Ouster metadata .json ("" : none / beside)
  std::string model;  // "" decide; HDL-64E, HDL-32E, VLP-16, Ouster
  std::vector<std::uint16_t> ports;  // data ports; empty: 2368 (Velodyne), 7502 (Ouster)
  bool metadata_beside = true;       // look for an Ouster .json beside the capture (not in memory)
  // Begin at this record (a LidarFrame's resume_offset / resume_packet) instead of the
  // start: random access to a frame. Give the model and calibration the full read decided,
  // so the probe of the first packets from there decides nothing differently.
  std::uint64_t resume_offset = 0, resume_packet = 0;
};

struct CaptureStats {
  std::uint64_t capture_packets = 0;   // records in the file
  std::uint64_t data_packets = 0;      // decoded LiDAR packets
  std::uint64_t position_packets = 0;  // Velodyne 8308 / Ouster IMU
  std::uint64_t other_ports = 0;       // datagrams to ports that are not the sensor's
  std::uint64_t wrong_size = 0;        // on a data port, not a data packet's size: skipped
  std::uint16_t most_common_other_port = 0;
  UdpCounts udp;
  std::uint64_t truncated_at_end = 0, time_backwards = 0;  // from the pcap reader
  std::uint64_t out_of_order = 0, dropped = 0;             // from the sensor's own packet counters
  std::uint64_t measurements = 0, returns = 0;
  double first_s = 0, last_s = 0;  // capture clock of the first and last record
};

class CaptureReader {
 public:
  // InputError (naming the capture, or the calibration file) when the capture holds no
  // data packets of a known sensor, or when the model needs a calibration not given.
  CaptureReader(const std::filesystem::path& file, CaptureOptions options);
  CaptureReader(std::unique_ptr<MappedFile> bytes, CaptureOptions options);
  CaptureReader(CaptureReader&&) noexcept;
  ~CaptureReader();

  // The next frame; false when the capture is done.
  bool next(LidarFrame& out);

  std::string sensor() const;  // "Velodyne VLP-16 (strongest return)", "Ouster OS-1-128 ..."
  const std::string& how() const { return how_; }      // how the model was decided
  const std::string& model() const { return model_; }  // "VLP-16", "HDL-64E S2", "OS-1-128"
  const std::string& returnMode() const { return return_mode_; }  // strongest, last, dual
  int lasers() const { return lasers_; }  // lasers (Velodyne) or beams (Ouster)
  std::string calibrationSource() const;
  double packetRateHz() const { return nominal_rate_hz_; }  // the sensor's own, for its mode
  const CaptureStats& stats() const { return stats_; }
  const std::vector<PositionRecord>& positions() const { return positions_; }
  const PcapReader& pcap() const { return pcap_; }
  const std::filesystem::path& path() const { return pcap_.path(); }

 private:
  enum class Vendor { Velodyne, Ouster };
  bool nextDatagram(UdpDatagram& out);
  void start();
  bool isDataPort(std::uint16_t port) const;
  void route(const UdpDatagram& d);
  void pump();

  PcapReader pcap_;
  UdpExtractor udp_;
  CaptureOptions opt_;
  Vendor vendor_ = Vendor::Velodyne;
  std::string how_, model_name_, model_, return_mode_;
  int lasers_ = 0;
  double nominal_rate_hz_ = 0;
  std::optional<VelodyneDecoder> velodyne_;
  std::unique_ptr<OusterDecoder> ouster_;
  std::vector<std::pair<std::uint64_t, std::string>> pending_;  // probed, not yet decoded
  std::vector<std::int64_t> pending_time_ns_;
  void noteDataPacket(std::uint64_t packet);
  void setResume(LidarFrame& frame);

  std::deque<LidarFrame> ready_;
  // (packet, record offset) of the recent data packets, for the frames' resume points.
  std::deque<std::pair<std::uint64_t, std::uint64_t>> data_offsets_;
  std::uint64_t last_record_offset_ = 0;
  std::vector<LidarFrame> done_;
  std::vector<PositionRecord> positions_;
  std::vector<std::uint64_t> other_port_counts_;
  CaptureStats stats_;
  bool finished_ = false;
};

}  // namespace wl::capture
