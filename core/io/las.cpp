#include "core/io/las.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstring>
#include <ctime>
#include <limits>
#include <vector>

#include "core/common/error.hpp"
#include "core/common/version.hpp"
#include "core/io/atomic_file.hpp"

namespace wl {
namespace {

static_assert(std::endian::native == std::endian::little,
              "LAS writer assumes a little-endian host (LAS is little-endian)");

constexpr std::uint16_t kHeaderSize = 375;    // LAS 1.4 public header block
constexpr std::uint16_t kVlrHeaderSize = 54;  // variable length record header
constexpr std::uint16_t kRecordLength = 30;   // point data record format 6
constexpr std::uint16_t kWktRecordId = 2112;  // OGC coordinate system WKT
constexpr std::uint16_t kGlobalEncodingWkt = 1u << 4;

// A little-endian byte buffer written field by field at known offsets.
class Bytes {
 public:
  explicit Bytes(std::size_t n) : b_(n, 0) {}
  template <class T>
  void put(std::size_t at, T v) {
    std::memcpy(b_.data() + at, &v, sizeof(T));
  }
  void putText(std::size_t at, const std::string& s, std::size_t width) {
    std::memcpy(b_.data() + at, s.data(), std::min(s.size(), width));  // NUL-padded
  }
  const char* data() const { return b_.data(); }
  std::size_t size() const { return b_.size(); }

 private:
  std::vector<char> b_;
};

void today(int& day, int& year) {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm utc{};
  gmtime_r(&now, &utc);
  day = utc.tm_yday + 1;
  year = utc.tm_year + 1900;
}

}  // namespace

std::string lasLocalFrameWkt(const std::string& frame_name) {
  return "LOCAL_CS[\"" + frame_name + "\",LOCAL_DATUM[\"" + frame_name +
         "\",0],UNIT[\"metre\",1],AXIS[\"X\",OTHER],AXIS[\"Y\",OTHER],AXIS[\"Z\",UP]]";
}

LasWriteStats writeLas(const std::filesystem::path& file, const PointCloud& cloud,
                       const LasWriteOptions& o) {
  cloud.checkConsistent();
  if (!(o.scale_m > 0) || !std::isfinite(o.scale_m))
    throw UsageError("LAS scale must be a positive number of metres: " + file.string());
  LasWriteStats st;
  st.scale_m = o.scale_m;

  double lo[3] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                  std::numeric_limits<double>::infinity()};
  double hi[3] = {-lo[0], -lo[1], -lo[2]};
  std::vector<std::uint8_t> keep(cloud.size(), 1);
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const Eigen::Vector3f& p = cloud.points[i];
    if (!p.allFinite()) {
      keep[i] = 0;
      ++st.skipped_non_finite;
      continue;
    }
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], double(p[a]));
      hi[a] = std::max(hi[a], double(p[a]));
    }
  }
  st.points = cloud.size() - st.skipped_non_finite;
  if (st.points == 0)
    for (int a = 0; a < 3; ++a) lo[a] = hi[a] = 0;
  // Offsets: the minimum rounded down to a whole metre, so every stored integer is >= 0
  // and the offsets read as plain numbers in survey software.
  for (int a = 0; a < 3; ++a) {
    st.offset[a] = std::floor(lo[a]);
    if ((hi[a] - st.offset[a]) / o.scale_m > double(std::numeric_limits<std::int32_t>::max()))
      throw UsageError("LAS: the cloud spans " + std::to_string(hi[a] - lo[a]) +
                       " m on one axis, more than int32 holds at a scale of " +
                       std::to_string(o.scale_m) + " m: " + file.string());
  }

  const std::string wkt = lasLocalFrameWkt(o.frame_name);
  const std::size_t wkt_len = wkt.size() + 1;  // NUL-terminated, as the specification asks
  if (wkt_len > std::numeric_limits<std::uint16_t>::max())
    throw UsageError("LAS: frame name too long: " + file.string());
  const std::uint32_t point_offset = kHeaderSize + kVlrHeaderSize + std::uint32_t(wkt_len);

  int day = o.creation_day, year = o.creation_year;
  if (day <= 0 || year <= 0) today(day, year);

  Bytes h(kHeaderSize);
  h.putText(0, "LASF", 4);
  h.put<std::uint16_t>(4, 0);                   // file source ID
  h.put<std::uint16_t>(6, kGlobalEncodingWkt);  // WKT CRS; GPS time: week time (all 0)
  h.put<std::uint8_t>(24, 1);                   // version 1.4
  h.put<std::uint8_t>(25, 4);
  h.putText(26, o.system_identifier, 32);
  h.putText(
      58,
      o.generating_software.empty() ? std::string("waterline ") + kVersion : o.generating_software,
      32);
  h.put<std::uint16_t>(90, std::uint16_t(day));
  h.put<std::uint16_t>(92, std::uint16_t(year));
  h.put<std::uint16_t>(94, kHeaderSize);
  h.put<std::uint32_t>(96, point_offset);
  h.put<std::uint32_t>(100, 1);  // VLRs
  h.put<std::uint8_t>(104, 6);   // point data record format
  h.put<std::uint16_t>(105, kRecordLength);
  // 107: legacy point count, 111: legacy counts by return: 0 for formats 6-10.
  for (int a = 0; a < 3; ++a) {
    h.put<double>(131 + 8 * a, o.scale_m);
    h.put<double>(155 + 8 * a, st.offset[a]);
    h.put<double>(179 + 16 * a, hi[a]);  // max X, min X, max Y, min Y, max Z, min Z
    h.put<double>(187 + 16 * a, lo[a]);
  }
  // 227: waveform data start, 235: first EVLR, 243: EVLR count: none.
  h.put<std::uint64_t>(247, st.points);
  h.put<std::uint64_t>(255, st.points);  // all first (and only) returns

  Bytes v(kVlrHeaderSize + wkt_len);
  v.put<std::uint16_t>(0, 0);
  v.putText(2, "LASF_Projection", 16);
  v.put<std::uint16_t>(18, kWktRecordId);
  v.put<std::uint16_t>(20, std::uint16_t(wkt_len));
  v.putText(22, "OGC coordinate system WKT", 32);
  v.putText(kVlrHeaderSize, wkt, wkt.size());

  AtomicFile out(file);
  std::ostream& s = out.stream();
  s.write(h.data(), std::streamsize(h.size()));
  s.write(v.data(), std::streamsize(v.size()));
  constexpr std::size_t kChunk = 1u << 15;
  std::vector<char> buf;
  buf.reserve(kChunk * kRecordLength);
  const auto flush = [&] {
    s.write(buf.data(), std::streamsize(buf.size()));
    buf.clear();
  };
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (!keep[i]) continue;
    char r[kRecordLength] = {};
    for (int a = 0; a < 3; ++a) {
      const auto q = static_cast<std::int32_t>(
          std::llround((double(cloud.points[i][a]) - st.offset[a]) / o.scale_m));
      std::memcpy(r + 4 * a, &q, 4);
    }
    const float in = cloud.hasIntensity() ? cloud.intensity[i] : 0.0f;
    const auto i16 = static_cast<std::uint16_t>(
        std::lround(double(std::clamp(std::isfinite(in) ? in : 0.0f, 0.0f, 1.0f)) * 65535.0));
    std::memcpy(r + 12, &i16, 2);
    r[14] = 0x11;  // return 1 of 1
    // 15: classification flags, channel, scan direction, edge: 0; 16: class 0 (never
    // classified); 17: user data = PointSource; 18: scan angle 0; 20: point source ID 0;
    // 22: GPS time 0.
    r[17] = static_cast<char>(cloud.hasSource() ? cloud.source[i] : 0);
    buf.insert(buf.end(), r, r + kRecordLength);
    if (buf.size() >= kChunk * kRecordLength) flush();
  }
  flush();
  out.commit();
  return st;
}

}  // namespace wl
