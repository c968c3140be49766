#include "core/io/sonar_ping.hpp"

#include <cctype>
#include <string>

#include "core/common/error.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/mapped_file.hpp"

namespace wl {
namespace {

// Reads the next whitespace-separated header integer of a PGM, skipping '#' comments.
long pgmHeaderInt(const MappedFile& map, std::size_t& pos, const char* what,
                  std::size_t* start_out = nullptr) {
  const char* d = map.data();
  while (pos < map.size()) {
    if (std::isspace(static_cast<unsigned char>(d[pos]))) {
      ++pos;
    } else if (d[pos] == '#') {
      while (pos < map.size() && d[pos] != '\n') ++pos;
    } else {
      break;
    }
  }
  const std::size_t start = pos;
  if (start_out) *start_out = start;
  long v = 0;
  while (pos < map.size() && std::isdigit(static_cast<unsigned char>(d[pos])) && v < 1000000)
    v = v * 10 + (d[pos++] - '0');
  if (pos == start)
    throw InputError(map.path(), std::string("PGM header: expected ") + what, start);
  return v;
}

}  // namespace

SonarPing readSonarPgm(const std::filesystem::path& file) {
  const MappedFile map(file);
  return readSonarPgm(map);
}

SonarPing readSonarPgm(const MappedFile& map) {
  const std::filesystem::path& file = map.path();
  if (map.size() < 2 || map.data()[0] != 'P' || map.data()[1] != '5')
    throw InputError(file, "not a binary PGM (magic \"P5\" missing)", 0);
  std::size_t pos = 2;
  const long width = pgmHeaderInt(map, pos, "width");
  const long height = pgmHeaderInt(map, pos, "height");
  std::size_t maxval_at = 0;
  const long maxval = pgmHeaderInt(map, pos, "maxval", &maxval_at);
  if (width <= 0 || height <= 0) throw InputError(file, "PGM header: zero width or height", 2);
  if (maxval != 255)
    throw InputError(file,
                     "PGM maxval " + std::to_string(maxval) + " (only 8-bit, 255, is supported)",
                     maxval_at);
  if (pos >= map.size() || !std::isspace(static_cast<unsigned char>(map.data()[pos])))
    throw InputError(file, "PGM header: missing whitespace before pixel data", pos);
  ++pos;
  const std::size_t need = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  if (map.size() - pos < need)
    throw InputError(file,
                     "truncated: " + std::to_string(need) + " pixel bytes expected, " +
                         std::to_string(map.size() - pos) + " present",
                     map.size());
  SonarPing p;
  p.beams = static_cast<int>(width);
  p.bins = static_cast<int>(height);
  p.intensity.assign(map.data() + pos, map.data() + pos + need);
  return p;
}

void writeSonarPgm(const std::filesystem::path& file, const SonarPing& p) {
  if (p.bins <= 0 || p.beams <= 0 ||
      p.intensity.size() != static_cast<std::size_t>(p.bins) * static_cast<std::size_t>(p.beams))
    throw UsageError("writeSonarPgm: intensity size does not match bins x beams");
  AtomicFile out(file);
  out.stream() << "P5\n# waterline sonar ping: rows = range bins, columns = beams\n"
               << p.beams << " " << p.bins << "\n255\n";
  out.stream().write(reinterpret_cast<const char*>(p.intensity.data()),
                     static_cast<std::streamsize>(p.intensity.size()));
  out.commit();
}

}  // namespace wl
