#pragma once
// Which Velodyne a capture holds, from what its packets show rather than from the
// product-id byte alone (docs/formats.md "Which Velodyne"): the block layout (0xDDFF
// lower blocks: the 64-laser HDL-64E), the time one packet spans (device time stamps:
// 553 us HDL-32E, 1327 us VLP-16, half that in dual-return mode) and the laser content
// (a VLP-16 block fires its 16 lasers twice, so channels j and j + 16 see nearly the
// same range). The product byte is reported beside, agreeing or not.
#include <string>
#include <vector>

#include "core/capture/velodyne.hpp"

namespace wl::capture {

struct VelodyneDetection {
  VelodyneModel model = VelodyneModel::Unknown;
  ReturnMode returns = ReturnMode::Strongest;
  std::string how;              // one sentence: the evidence
  double packet_period_us = 0;  // median step of the device time stamps (0: unknown)
  double same_laser_pairs = 0;  // share of channel pairs j, j + 16 within 5 % of range
  int return_byte = -1, product_byte = -1;
  std::string product_says;  // the model the product byte names ("" unknown)
  bool given = false;        // the user said
};

// From the first data payloads (1206 bytes each) in capture order; `given` is the
// user's model (Unknown: decide). The model stays Unknown when nothing decides it.
VelodyneDetection detectVelodyne(const std::vector<std::string>& payloads, VelodyneModel given);

// "HDL-64E", "HDL-64E S2", "HDL-32E", "VLP-16" (any case), else Unknown.
VelodyneModel velodyneModelFromName(const std::string& name);

}  // namespace wl::capture
