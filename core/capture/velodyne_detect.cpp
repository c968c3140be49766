#include "core/capture/velodyne_detect.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>

#include "core/capture/bytes.hpp"

namespace wl::capture {
namespace {

constexpr std::uint16_t kLowerBlock = 0xDDFF;

std::string productName(int byte) {
  switch (byte) {
    case 0x21:
      return "HDL-32E";
    case 0x22:
      return "VLP-16";
    case 0x23:
      return "Puck LITE";
    case 0x24:
      return "Puck Hi-Res";
    case 0x28:
      return "VLP-32C";
    case 0x31:
      return "Velarray";
    case 0xA1:
      return "VLS-128";
  }
  return "";
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

bool near(double value, double expected) { return std::abs(value - expected) < 0.15 * expected; }

}  // namespace

VelodyneModel velodyneModelFromName(const std::string& name) {
  std::string n;
  for (char c : name) n += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  if (n == "HDL-64E" || n == "HDL-64E S2" || n == "HDL64" || n == "HDL-64")
    return VelodyneModel::Hdl64;
  if (n == "HDL-32E" || n == "HDL32" || n == "HDL-32") return VelodyneModel::Hdl32;
  if (n == "VLP-16" || n == "VLP16" || n == "PUCK") return VelodyneModel::Vlp16;
  return VelodyneModel::Unknown;
}

VelodyneDetection detectVelodyne(const std::vector<std::string>& payloads, VelodyneModel given) {
  VelodyneDetection d;
  if (payloads.empty()) {
    d.model = given;
    d.given = given != VelodyneModel::Unknown;
    d.how = d.given ? "given by the user (no data packets to check)" : "no data packets";
    return d;
  }
  const std::string& first = payloads.front();
  d.return_byte = static_cast<std::uint8_t>(first[1204]);
  d.product_byte = static_cast<std::uint8_t>(first[1205]);
  d.product_says = productName(d.product_byte);
  if (d.return_byte == 0x38) d.returns = ReturnMode::Last;
  if (d.return_byte == 0x39) d.returns = ReturnMode::Dual;

  std::size_t lower = 0, pairs = 0, same = 0;
  std::vector<double> steps;
  for (std::size_t k = 0; k < payloads.size(); ++k) {
    const char* p = payloads[k].data();
    for (int b = 0; b < kVelodyneBlocks; ++b) {
      const char* blk = p + b * 100;
      if (le16(blk) == kLowerBlock) ++lower;
      for (int j = 0; j < 16; ++j) {
        const double r0 = le16(blk + 4 + j * 3), r1 = le16(blk + 4 + (j + 16) * 3);
        if (r0 == 0 || r1 == 0) continue;
        ++pairs;
        if (std::abs(r0 - r1) < 0.05 * std::max(r0, r1)) ++same;
      }
    }
    if (k > 0) {
      const double step = static_cast<double>(le32(p + 1200)) - le32(payloads[k - 1].data() + 1200);
      if (step > 0 && step < 10000) steps.push_back(step);
    }
  }
  d.packet_period_us = median(steps);
  d.same_laser_pairs = pairs ? static_cast<double>(same) / static_cast<double>(pairs) : 0;
  // HDL-64E S2 packets carry status bytes where the others have return mode and product.
  if (lower > 0) d.returns = ReturnMode::Strongest;

  std::ostringstream how;
  how.setf(std::ios::fixed);
  how.precision(0);
  VelodyneModel found = VelodyneModel::Unknown;
  if (lower > 0) {
    found = VelodyneModel::Hdl64;
    how << lower << " lower-block (0xDDFF) ids in the first " << payloads.size()
        << " packets: 64 lasers";
  } else if (d.packet_period_us > 0) {
    for (VelodyneModel m : {VelodyneModel::Hdl32, VelodyneModel::Vlp16})
      if (near(d.packet_period_us, velodynePacketPeriodUs(m, d.returns))) found = m;
    how << d.packet_period_us << " us between packets (" << returnModeName(d.returns)
        << " return: HDL-32E " << velodynePacketPeriodUs(VelodyneModel::Hdl32, d.returns)
        << " us, VLP-16 " << velodynePacketPeriodUs(VelodyneModel::Vlp16, d.returns) << " us)";
  }
  how.precision(2);
  if (found == VelodyneModel::Unknown && pairs > 0 && lower == 0) {
    // No usable timing: the laser content alone (one packet suffices).
    found = d.same_laser_pairs > 0.6 ? VelodyneModel::Vlp16 : VelodyneModel::Hdl32;
    how << (how.tellp() > 0 ? "; " : "") << "channels j and j+16 agree in "
        << 100 * d.same_laser_pairs << " % of firings";
  } else if (lower == 0 && pairs > 0) {
    how << "; channels j and j+16 agree in " << 100 * d.same_laser_pairs << " % of firings";
  }
  if (!d.product_says.empty() && found != VelodyneModel::Hdl64)
    how << "; the product byte 0x" << std::hex << d.product_byte << std::dec << " says "
        << d.product_says
        << (found != VelodyneModel::Unknown && d.product_says == velodyneModelName(found)
                ? " (agrees)"
                : " (not trusted)");
  if (given != VelodyneModel::Unknown) {
    d.given = true;
    d.model = given;
    d.how = "given by the user";
    if (found != VelodyneModel::Unknown && found != given)
      d.how +=
          std::string("; the packets look like a ") + velodyneModelName(found) + ": " + how.str();
    return d;
  }
  d.model = found;
  d.how = how.str();
  return d;
}

}  // namespace wl::capture
