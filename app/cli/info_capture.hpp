#pragma once
// waterline-cli info on a packet capture (.pcap / .pcapng of Velodyne or Ouster
// packets): the text and --json reports of docs/cli.md "info", from
// wl::capture::summarizeCapture.
#include <cstdint>
#include <string>
#include <vector>

namespace wl::cli {

struct CaptureInfoOptions {
  std::string input;
  bool json = false;
  std::string calibration;  // db.xml or Ouster metadata JSON
  std::string model;        // "" decide
  std::vector<std::uint16_t> ports;
};

int runCaptureInfo(const CaptureInfoOptions& opt);

}  // namespace wl::cli
