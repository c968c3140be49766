#include "core/capture/velodyne_calibration.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <sstream>

#include "core/common/error.hpp"

namespace wl::capture {
namespace {

// VLP-16 user manual (rev. E, Table 9-1): elevation and vertical correction (mm) per laser id.
constexpr double kVlp16Elevation[16] = {-15, 1, -13, 3,  -11, 5,  -9, 7,
                                        -7,  9, -5,  11, -3,  13, -1, 15};
constexpr double kVlp16VertOffsetMm[16] = {11.2, -0.7, 9.7, -2.2, 8.1, -3.7, 6.6, -5.1,
                                           5.1,  -6.6, 3.7, -8.1, 2.2, -9.7, 0.7, -11.2};
// HDL-32E user manual (Appendix: laser firing order and vertical angles), laser 0..31.
constexpr double kHdl32Elevation[32] = {-30.67, -9.33, -29.33, -8.00, -28.00, -6.67, -26.67, -5.33,
                                        -25.33, -4.00, -24.00, -2.67, -22.67, -1.33, -21.33, 0.00,
                                        -20.00, 1.33,  -18.67, 2.67,  -17.33, 4.00,  -16.00, 5.33,
                                        -14.67, 6.67,  -13.33, 8.00,  -12.00, 9.33,  -10.67, 10.67};

// A tiny reader for the element layout of db.xml (boost::serialization XML): finds
// <tag>value</tag> pairs by name inside a byte range; no attributes or entities are
// needed there.
struct Xml {
  const std::string& s;
  const std::filesystem::path& file;

  // Byte range [begin, end) of the content of the first <tag ...>...</tag> at or after
  // `from` and before `limit`, or nullopt.
  std::optional<std::pair<std::size_t, std::size_t>> element(const std::string& tag,
                                                             std::size_t from,
                                                             std::size_t limit) const {
    for (std::size_t at = s.find("<" + tag, from); at != std::string::npos && at < limit;
         at = s.find("<" + tag, at + 1)) {
      const char after = at + 1 + tag.size() < s.size() ? s[at + 1 + tag.size()] : '\0';
      if (after != '>' && after != ' ' && after != '\t' && after != '\n' && after != '\r')
        continue;  // <px...> must not match <pxy>
      const std::size_t open_end = s.find('>', at);
      const std::size_t close = s.find("</" + tag + ">", open_end);
      if (open_end == std::string::npos || close == std::string::npos || close > limit)
        throw InputError(file, "<" + tag + "> is not closed", at);
      return std::make_pair(open_end + 1, close);
    }
    return std::nullopt;
  }

  double number(std::pair<std::size_t, std::size_t> r, const std::string& tag) const {
    const std::string text = s.substr(r.first, r.second - r.first);
    errno = 0;
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    while (end && (*end == ' ' || *end == '\n' || *end == '\r' || *end == '\t')) ++end;
    if (text.empty() || end == text.c_str() || *end != '\0' || errno != 0 || !std::isfinite(v))
      throw InputError(file, "<" + tag + "> is not a finite number: \"" + text + "\"", r.first);
    return v;
  }

  double child(std::pair<std::size_t, std::size_t> r, const std::string& tag,
               std::size_t entry) const {
    const auto c = element(tag, r.first, r.second);
    if (!c)
      throw InputError(file, "laser entry " + std::to_string(entry) + " has no <" + tag + ">",
                       r.first);
    return number(*c, tag);
  }

  // The <item> values of a list element such as <enabled_>.
  std::vector<double> items(const std::string& tag) const {
    std::vector<double> v;
    const auto r = element(tag, 0, s.size());
    if (!r) return v;
    for (auto it = element("item", r->first, r->second); it;
         it = element("item", it->second, r->second))
      v.push_back(number(*it, "item"));
    return v;
  }
};

}  // namespace

const char* velodyneModelName(VelodyneModel m) {
  switch (m) {
    case VelodyneModel::Hdl64:
      return "HDL-64E S2";
    case VelodyneModel::Hdl32:
      return "HDL-32E";
    case VelodyneModel::Vlp16:
      return "VLP-16";
    case VelodyneModel::Unknown:
      break;
  }
  return "unknown";
}

int velodyneLasers(VelodyneModel m) {
  switch (m) {
    case VelodyneModel::Hdl64:
      return 64;
    case VelodyneModel::Hdl32:
      return 32;
    case VelodyneModel::Vlp16:
      return 16;
    case VelodyneModel::Unknown:
      break;
  }
  return 0;
}

VelodyneCalibration fixedVelodyneCalibration(VelodyneModel m) {
  VelodyneCalibration c;
  c.model = m;
  c.source = std::string(velodyneModelName(m)) + " fixed table (user manual)";
  if (m == VelodyneModel::Vlp16) {
    for (int i = 0; i < 16; ++i) {
      LaserCorrection l;
      l.vert_deg = kVlp16Elevation[i];
      l.vert_offset_m = kVlp16VertOffsetMm[i] * 1e-3;
      c.lasers.push_back(l);
    }
  } else if (m == VelodyneModel::Hdl32) {
    for (double e : kHdl32Elevation) {
      LaserCorrection l;
      l.vert_deg = e;
      c.lasers.push_back(l);
    }
  } else {
    throw UsageError(std::string("the ") + velodyneModelName(m) +
                     " has no published laser table: give its db.xml calibration");
  }
  return c;
}

VelodyneCalibration parseVelodyneDbXml(const std::string& text, const std::filesystem::path& name) {
  const Xml x{text, name};
  VelodyneCalibration c;
  c.source = name.string();
  const auto points = x.element("points_", 0, text.size());
  if (!points) throw InputError(name, "no <points_> element: not a Velodyne db.xml calibration", 0);
  if (const auto lsb = x.element("distLSB_", 0, text.size())) {
    c.dist_lsb_m = x.number(*lsb, "distLSB_") * 0.01;
    if (c.dist_lsb_m <= 0 || c.dist_lsb_m > 0.1)
      throw InputError(name, "distLSB_ must be above 0 and at most 10 cm", lsb->first);
  }
  for (auto px = x.element("px", points->first, points->second); px;
       px = x.element("px", px->second, points->second)) {
    const std::size_t k = c.lasers.size();
    const double id = x.child(*px, "id_", k);
    if (id != static_cast<double>(k))
      throw InputError(name,
                       "laser entries must be numbered 0, 1, 2, ...: entry " + std::to_string(k) +
                           " has id_ " + std::to_string(id),
                       px->first);
    LaserCorrection l;
    l.rot_deg = x.child(*px, "rotCorrection_", k);
    l.vert_deg = x.child(*px, "vertCorrection_", k);
    l.dist_m = x.child(*px, "distCorrection_", k) * 0.01;
    const auto dx = x.element("distCorrectionX_", px->first, px->second);
    const auto dy = x.element("distCorrectionY_", px->first, px->second);
    if (dx && dy) {
      l.dist_x_m = x.number(*dx, "distCorrectionX_") * 0.01;
      l.dist_y_m = x.number(*dy, "distCorrectionY_") * 0.01;
      l.two_point = true;
    }
    l.vert_offset_m = x.child(*px, "vertOffsetCorrection_", k) * 0.01;
    l.horiz_offset_m = x.child(*px, "horizOffsetCorrection_", k) * 0.01;
    if (const auto fd = x.element("focalDistance_", px->first, px->second))
      l.focal_distance_cm = x.number(*fd, "focalDistance_");
    if (const auto fs = x.element("focalSlope_", px->first, px->second))
      l.focal_slope = x.number(*fs, "focalSlope_");
    if (std::abs(l.vert_deg) > 90 || std::abs(l.rot_deg) > 180)
      throw InputError(name, "laser " + std::to_string(k) + ": correction angle out of range",
                       px->first);
    c.lasers.push_back(l);
  }
  const std::size_t n = c.lasers.size();
  if (n != 64 && n != 32 && n != 16)
    throw InputError(
        name, "<points_> holds " + std::to_string(n) + " laser entries (64, 32 or 16 expected)",
        points->first);
  c.model = n == 64 ? VelodyneModel::Hdl64 : n == 32 ? VelodyneModel::Hdl32 : VelodyneModel::Vlp16;
  const std::vector<double> enabled = x.items("enabled_"), lo = x.items("minIntensity_"),
                            hi = x.items("maxIntensity_");
  for (std::size_t k = 0; k < n; ++k) {
    if (k < enabled.size()) c.lasers[k].enabled = enabled[k] != 0;
    if (k < lo.size()) c.lasers[k].min_intensity = static_cast<int>(lo[k]);
    if (k < hi.size()) c.lasers[k].max_intensity = static_cast<int>(hi[k]);
    if (c.lasers[k].max_intensity <= c.lasers[k].min_intensity) {  // unset: no clamp
      c.lasers[k].min_intensity = 0;
      c.lasers[k].max_intensity = 255;
    }
  }
  return c;
}

VelodyneCalibration readVelodyneDbXml(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file, "cannot open the calibration file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return parseVelodyneDbXml(ss.str(), file);
}

}  // namespace wl::capture
