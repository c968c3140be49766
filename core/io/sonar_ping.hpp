#pragma once
// One sonar ping as an 8-bit polar image: rows = range bins, columns = beams, stored as
// binary PGM (P5, maxval 255; docs/formats.md).
#include <cstdint>
#include <filesystem>
#include <vector>

namespace wl {

struct SonarPing {
  int bins = 0, beams = 0;
  std::vector<std::uint8_t> intensity;  // row-major, bins x beams
  double t = 0;                         // seconds (from the mission file list)
  std::uint8_t at(int bin, int beam) const {
    return intensity[static_cast<std::size_t>(bin) * static_cast<std::size_t>(beams) +
                     static_cast<std::size_t>(beam)];
  }
};

class MappedFile;

SonarPing readSonarPgm(const std::filesystem::path& file);
SonarPing readSonarPgm(const MappedFile& bytes);  // a file or bytes in memory
void writeSonarPgm(const std::filesystem::path& file, const SonarPing& p);  // atomic

}  // namespace wl
