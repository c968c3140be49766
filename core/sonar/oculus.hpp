#pragma once
// Blueprint Subsea Oculus captures: a file of concatenated Oculus network messages as
// the sonar sends them over TCP (e.g. liboculus's raw recordings), read into the ping
// model (docs/formats.md "Oculus captures", docs/sonar.md "Readers"). Every message is
// a 16-byte OculusMessageHeader (id 0x4F53 "SO", message id, version, payload size)
// and its payload; SimplePingResult messages (id 35, layout v1, or v2 when the header's
// version is 2) become pings, every other message is skipped and counted. Sizes are
// checked against the message and the file before anything is allocated, so a corrupt
// or truncated file gives an InputError naming the file, the message and the byte.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <vector>

#include "core/sonar/ping.hpp"

namespace wl {
class MappedFile;
}

namespace wl::sonar {

inline constexpr std::uint16_t kOculusMagic = 0x4F53;  // "SO" little-endian
inline constexpr std::uint16_t kOculusSimplePingResult = 35;
inline constexpr std::size_t kOculusHeaderBytes = 16;

// What a SimplePingResult says beyond the ping model.
struct OculusPingInfo {
  std::size_t message = 0;   // index of the message in the file (all message types)
  std::uint64_t offset = 0;  // byte offset of its header in the file
  int version = 1;           // SimplePingResult layout, 1 or 2
  std::uint16_t src_device = 0;
  std::uint8_t master_mode = 0;  // 1 low frequency, 2 high frequency
  std::uint8_t flags = 0;        // the fire message's flags byte
  bool gain_sent = false;        // flags bit 2: each image row starts with a 4-byte gain
  double range_setting = 0;      // metres when flags bit 0 is set, else percent
  double gain_percent = 0;
  double frequency_hz = 0;
  double ping_start_time = 0;  // v1: the uint32 as sent (units undocumented); v2: seconds
  std::uint32_t image_offset = 0, image_size = 0;
};

struct OculusPing {
  Ping ping;
  OculusPingInfo info;
};

// Streams the pings of one capture, one message at a time, from a memory map.
class OculusReader {
 public:
  explicit OculusReader(const std::filesystem::path& file);  // InputError if unreadable
  explicit OculusReader(std::unique_ptr<MappedFile> bytes);  // a file or bytes in memory
  OculusReader(OculusReader&&) noexcept;
  OculusReader& operator=(OculusReader&&) noexcept;
  ~OculusReader();

  // The next SimplePingResult; false at the end of the file.
  bool next(OculusPing& out);
  std::size_t messages() const { return messages_; }  // read so far, every type
  std::size_t skipped() const { return skipped_; }    // of those, not SimplePingResult
  std::uint64_t offset() const { return pos_; }
  const std::filesystem::path& path() const;

 private:
  std::unique_ptr<MappedFile> map_;
  std::uint64_t pos_ = 0;
  std::size_t messages_ = 0, skipped_ = 0;
};

// Every ping of the file, in file order. skipped (optional): messages of other types.
std::vector<OculusPing> readOculusFile(const std::filesystem::path& file,
                                       std::size_t* skipped = nullptr);

// True when the bytes begin like an Oculus message: a whole header with the "SO" id.
bool looksLikeOculus(const char* data, std::size_t size);

// Elevation aperture for an operating frequency (liboculus Constants.h: 20 degrees at
// 1.2 and 3.0 MHz, 12 degrees at 2.1 MHz; 20 degrees for any other frequency).
double oculusBeamWidthDeg(double frequency_hz);

}  // namespace wl::sonar
