#pragma once
// How to read a LiDAR packet capture: the options info and reconstruct share (docs/cli.md
// "info" on captures), with one help text.
#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>
#include <vector>

namespace wl::cli {

struct CaptureOptions {
  std::string calibration, model;
  std::vector<std::uint16_t> ports;
  bool given() const { return !calibration.empty() || !model.empty() || !ports.empty(); }
};

inline void addCaptureOptions(CLI::App& sub, CaptureOptions& o) {
  sub.add_option("--calibration", o.calibration,
                 "Packet capture: the Velodyne db.xml (needed for an HDL-64E) or the Ouster "
                 "metadata JSON (default: a .json beside the capture whose name begins it)")
      ->check(CLI::ExistingFile);
  sub.add_option("--model", o.model,
                 "Packet capture: HDL-64E, HDL-32E, VLP-16 or Ouster (default: decided from "
                 "the packets' layout, timing and content)");
  sub.add_option("--port", o.ports,
                 "Packet capture: UDP port(s) of the LiDAR data (default 2368 Velodyne, "
                 "7502 Ouster)");
}

}  // namespace wl::cli
