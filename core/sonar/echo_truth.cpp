#include "core/sonar/echo_truth.hpp"

#include <bit>
#include <cstdio>
#include <cstring>
#include <string>

#include "core/common/error.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/mapped_file.hpp"

namespace wl::sonar {

static_assert(std::endian::native == std::endian::little, "echo truth is little-endian");

void writeEchoTruth(const std::filesystem::path& file, const EchoTruth& t) {
  const std::size_t n = static_cast<std::size_t>(t.pings) * static_cast<std::size_t>(t.beams);
  if (t.pings < 0 || t.beams <= 0 || t.structure_m.size() != n || t.seabed_m.size() != n)
    throw UsageError("writeEchoTruth: sizes do not match pings x beams");
  AtomicFile out(file);
  out.stream() << "WLECHO 1 " << t.pings << " " << t.beams << "\n";
  out.stream().write(reinterpret_cast<const char*>(t.structure_m.data()),
                     static_cast<std::streamsize>(n * sizeof(float)));
  out.stream().write(reinterpret_cast<const char*>(t.seabed_m.data()),
                     static_cast<std::streamsize>(n * sizeof(float)));
  out.commit();
}

EchoTruth readEchoTruth(const std::filesystem::path& file) {
  MappedFile map(file);
  const char* d = map.data();
  const std::size_t eol = std::string_view(d, std::min<std::size_t>(map.size(), 64)).find('\n');
  if (eol == std::string_view::npos)
    throw InputError(file, "not a sonar echo truth file (no header line)", 0);
  const std::string header(d, eol);
  int version = 0;
  long pings = -1, beams = -1;
  if (std::sscanf(header.c_str(), "WLECHO %d %ld %ld", &version, &pings, &beams) != 3)
    throw InputError(file, "header is not \"WLECHO 1 <pings> <beams>\"", 0);
  if (version != 1)
    throw InputError(file, "echo truth version " + std::to_string(version) + " (1 is known)", 0);
  if (pings < 0 || beams <= 0 || pings > 10'000'000 || beams > 4096)
    throw InputError(
        file, "implausible size " + std::to_string(pings) + " x " + std::to_string(beams), 0);
  const std::size_t n = static_cast<std::size_t>(pings) * static_cast<std::size_t>(beams);
  const std::size_t need = eol + 1 + 2 * n * sizeof(float);
  if (map.size() != need)
    throw InputError(
        file, std::to_string(need) + " bytes expected, " + std::to_string(map.size()) + " present",
        map.size());
  EchoTruth t;
  t.pings = static_cast<int>(pings);
  t.beams = static_cast<int>(beams);
  t.structure_m.resize(n);
  t.seabed_m.resize(n);
  std::memcpy(t.structure_m.data(), d + eol + 1, n * sizeof(float));
  std::memcpy(t.seabed_m.data(), d + eol + 1 + n * sizeof(float), n * sizeof(float));
  return t;
}

}  // namespace wl::sonar
