#include "core/io/mission.hpp"

#include <climits>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <sstream>

#include "core/common/error.hpp"
#include "core/io/atomic_file.hpp"

namespace wl {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

constexpr const char* kFormatName = "waterline-mission";

// Schema checks, each error naming mission.json and the key path ("lidar.scans[3].t").
class Checker {
 public:
  explicit Checker(fs::path file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw InputError(file_, "key \"" + key + "\": " + what);
  }
  const json& member(const json& obj, const std::string& parent, const char* name,
                     bool required) const {
    static const json kNull;
    const std::string key = parent.empty() ? name : parent + "." + name;
    if (!obj.contains(name)) {
      if (required) fail(key, "missing");
      return kNull;
    }
    return obj.at(name);
  }
  std::string str(const json& obj, const std::string& parent, const char* name, bool required,
                  std::string def = {}) const {
    const json& v = member(obj, parent, name, required);
    if (v.is_null()) return def;
    if (!v.is_string()) fail(join(parent, name), "must be a string");
    return v.get<std::string>();
  }
  double num(const json& obj, const std::string& parent, const char* name, bool required,
             double def) const {
    const json& v = member(obj, parent, name, required);
    if (v.is_null()) return def;
    if (!v.is_number()) fail(join(parent, name), "must be a number");
    const double d = v.get<double>();
    if (!std::isfinite(d)) fail(join(parent, name), "must be finite");
    return d;
  }
  int integer(const json& obj, const std::string& parent, const char* name, bool required,
              int def) const {
    const json& v = member(obj, parent, name, required);
    if (v.is_null()) return def;
    if (!v.is_number_integer()) fail(join(parent, name), "must be an integer");
    // Checked before narrowing: 4294967297 must not become format_version 1.
    const bool fits = v.is_number_unsigned()
                          ? v.get<std::uint64_t>() <= std::uint64_t{INT_MAX}
                          : v.get<std::int64_t>() >= INT_MIN && v.get<std::int64_t>() <= INT_MAX;
    if (!fits) fail(join(parent, name), v.dump() + " is out of range");
    return v.get<int>();
  }
  double positive(const json& obj, const std::string& parent, const char* name, bool required,
                  double def) const {
    const double d = num(obj, parent, name, required, def);
    if (!(d > 0)) fail(join(parent, name), "must be positive, is " + std::to_string(d));
    return d;
  }
  fs::path relFile(const json& v, const std::string& key, const fs::path& root) const {
    if (!v.is_string()) fail(key, "must be a string (a path relative to the mission folder)");
    const fs::path rel = fs::path(v.get<std::string>()).lexically_normal();
    if (rel.empty() || rel.is_absolute() || *rel.begin() == "..")
      fail(key,
           "\"" + v.get<std::string>() + "\" must be a relative path inside the mission folder");
    std::error_code ec;
    if (!fs::is_regular_file(root / rel, ec))
      fail(key, "listed file " + (root / rel).string() + " does not exist");
    return rel;
  }
  // A list of {"file": ..., "t": ...} with finite, strictly increasing t.
  template <class Entry>
  std::vector<Entry> fileList(const json& arr, const std::string& key, const fs::path& root) const {
    if (!arr.is_array()) fail(key, "must be an array of {\"file\": ..., \"t\": ...}");
    std::vector<Entry> out;
    out.reserve(arr.size());
    for (std::size_t i = 0; i < arr.size(); ++i) {
      const std::string k = key + "[" + std::to_string(i) + "]";
      const json& e = arr[i];
      if (!e.is_object()) fail(k, "must be an object {\"file\": ..., \"t\": ...}");
      Entry entry;
      entry.file = relFile(member(e, k, "file", true), k + ".file", root);
      entry.t = num(e, k, "t", true, 0);
      if (!out.empty() && !(entry.t > out.back().t))
        fail(k + ".t", "timestamps must be strictly increasing (" + std::to_string(entry.t) +
                           " after " + std::to_string(out.back().t) + ")");
      out.push_back(std::move(entry));
    }
    return out;
  }
  static std::string join(const std::string& parent, const char* name) {
    return parent.empty() ? std::string(name) : parent + "." + name;
  }
  const fs::path& file() const { return file_; }

 private:
  fs::path file_;
};

json vec3(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }

Eigen::Vector3d vec3From(const json& j, const std::string& key, const Checker& c) {
  if (!j.is_array() || j.size() != 3) c.fail(key, "must be an array of 3 numbers");
  Eigen::Vector3d v;
  for (int k = 0; k < 3; ++k) {
    if (!j[k].is_number()) c.fail(key, "must be an array of 3 numbers");
    v[k] = j[k].get<double>();
    if (!std::isfinite(v[k])) c.fail(key, "values must be finite");
  }
  return v;
}

Pose extrinsicsWith(const json& j, const Checker& c, const std::string& key) {
  if (!j.is_object())
    c.fail(key, "must be an object {\"translation_m\": [x, y, z], \"rpy_deg\": [r, p, y]}");
  const Eigen::Vector3d t =
      vec3From(c.member(j, key, "translation_m", true), key + ".translation_m", c);
  const Eigen::Vector3d rpy = vec3From(c.member(j, key, "rpy_deg", true), key + ".rpy_deg", c);
  return poseFromXyzRpyDeg(t, rpy);
}

}  // namespace

bool Mission::hasTruth() const {
  std::error_code ec;
  return fs::is_regular_file(root / "truth" / "trajectory.tum", ec);
}

json extrinsicsToJson(const Pose& p) {
  return json{{"translation_m", vec3(p.translation())},
              {"rpy_deg", vec3(rpyDegFromRotation(p.rotation()))}};
}

Pose extrinsicsFromJson(const json& j, const fs::path& file_for_errors) {
  Checker c(file_for_errors);
  return extrinsicsWith(j, c, "sonar_to_lidar");
}

Mission readMission(const fs::path& dir) {
  const fs::path file = dir / "mission.json";
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file, "cannot open (is " + dir.string() + " a mission folder?)");
  std::stringstream ss;
  ss << in.rdbuf();
  return readMission(dir, ss.str());
}

Mission readMission(const fs::path& dir, std::string_view text) {
  const fs::path file = dir / "mission.json";
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    throw InputError(file, std::string("invalid JSON: ") + e.what(), e.byte > 0 ? e.byte - 1 : 0);
  } catch (const json::exception& e) {  // e.g. a number beyond double (1e400)
    throw InputError(file, std::string("invalid JSON: ") + e.what());
  }
  const Checker c(file);
  if (!j.is_object()) c.fail("(top level)", "must be a JSON object");
  Mission m;
  m.root = dir;
  const std::string format = c.str(j, "", "format", true);
  if (format != kFormatName) c.fail("format", "\"" + format + "\" is not \"" + kFormatName + "\"");
  m.format_version = c.integer(j, "", "format_version", true, 0);
  if (m.format_version != kMissionFormatVersion)
    c.fail("format_version", std::to_string(m.format_version) +
                                 " is not supported (this build reads version " +
                                 std::to_string(kMissionFormatVersion) + ")");
  m.name = c.str(j, "", "name", false);
  m.created_by = c.str(j, "", "created_by", false);

  const json& lidar = c.member(j, "", "lidar", true);
  if (!lidar.is_object()) c.fail("lidar", "must be an object");
  m.lidar_model = c.str(lidar, "lidar", "model", false, "unknown");
  m.lidar_rate_hz = c.positive(lidar, "lidar", "rate_hz", false, 10.0);
  m.scans = c.fileList<MissionScan>(c.member(lidar, "lidar", "scans", true), "lidar.scans", dir);

  const json& sonar = c.member(j, "", "sonar", false);
  if (!sonar.is_null()) {
    if (!sonar.is_object()) c.fail("sonar", "must be an object");
    SonarSpec s;
    s.model = c.str(sonar, "sonar", "model", false, "unknown");
    s.beams = c.integer(sonar, "sonar", "beams", false, s.beams);
    if (s.beams <= 0) c.fail("sonar.beams", "must be positive");
    s.fan_deg = c.positive(sonar, "sonar", "fan_deg", false, s.fan_deg);
    s.beam_width_deg = c.positive(sonar, "sonar", "beam_width_deg", false, s.beam_width_deg);
    s.range_min_m = c.num(sonar, "sonar", "range_min_m", false, s.range_min_m);
    if (s.range_min_m < 0) c.fail("sonar.range_min_m", "must not be negative");
    s.range_max_m = c.positive(sonar, "sonar", "range_max_m", false, s.range_max_m);
    if (!(s.range_min_m < s.range_max_m))
      c.fail("sonar.range_max_m", "must be greater than range_min_m");
    s.range_bins = c.integer(sonar, "sonar", "range_bins", false, 0);
    if (s.range_bins < 0) c.fail("sonar.range_bins", "must not be negative");
    s.sound_speed_mps = c.positive(sonar, "sonar", "sound_speed_mps", false, s.sound_speed_mps);
    if (s.sound_speed_mps < 1300 || s.sound_speed_mps > 1700)
      c.fail("sonar.sound_speed_mps", "must be that of water (1300-1700 m/s)");
    const json& surface = c.member(sonar, "sonar", "surface", false);
    if (!surface.is_null()) {
      s.surface_up_in_sonar = vec3From(c.member(surface, "sonar.surface", "up_in_sonar", true),
                                       "sonar.surface.up_in_sonar", c);
      if (std::abs(s.surface_up_in_sonar.norm() - 1) > 1e-3)
        c.fail("sonar.surface.up_in_sonar", "must be a unit vector");
      s.depth_m = c.num(surface, "sonar.surface", "depth_m", true, 0);
      if (s.depth_m < 0) c.fail("sonar.surface.depth_m", "must not be negative");
    }
    const json& bg = c.member(sonar, "sonar", "background", false);
    if (!bg.is_null()) s.background = c.relFile(bg, "sonar.background", dir);
    const json& pings = c.member(sonar, "sonar", "pings", false);
    if (!pings.is_null()) s.pings = c.fileList<MissionPing>(pings, "sonar.pings", dir);
    m.sonar = std::move(s);
  }
  const json& ext = c.member(j, "", "sonar_to_lidar", m.sonar.has_value());
  if (!ext.is_null()) m.sonar_to_lidar = extrinsicsWith(ext, c, "sonar_to_lidar");
  return m;
}

json missionToJson(const Mission& m) {
  json scans = json::array();
  for (const auto& s : m.scans) scans.push_back({{"file", s.file.generic_string()}, {"t", s.t}});
  json j{{"format", kFormatName},
         {"format_version", m.format_version},
         {"name", m.name},
         {"created_by", m.created_by},
         {"lidar",
          {{"model", m.lidar_model},
           {"rate_hz", m.lidar_rate_hz},
           {"frame", "sensor frame at the start of each revolution"},
           {"scans", std::move(scans)}}}};
  if (m.sonar) {
    const SonarSpec& s = *m.sonar;
    json pings = json::array();
    for (const auto& p : s.pings) pings.push_back({{"file", p.file.generic_string()}, {"t", p.t}});
    json js{{"model", s.model},
            {"beams", s.beams},
            {"fan_deg", s.fan_deg},
            {"beam_width_deg", s.beam_width_deg},
            {"range_min_m", s.range_min_m},
            {"range_max_m", s.range_max_m},
            {"range_bins", s.range_bins},
            {"sound_speed_mps", s.sound_speed_mps},
            {"pings", std::move(pings)}};
    if (s.depth_m >= 0)
      js["surface"] = {{"up_in_sonar", vec3(s.surface_up_in_sonar)}, {"depth_m", s.depth_m}};
    if (!s.background.empty()) js["background"] = s.background.generic_string();
    j["sonar"] = std::move(js);
  }
  j["sonar_to_lidar"] = extrinsicsToJson(m.sonar_to_lidar);
  return j;
}

void writeMissionJson(const Mission& m) {
  if (m.root.empty()) throw UsageError("writeMissionJson: Mission::root is empty");
  AtomicFile out(m.root / "mission.json");
  out.stream() << missionToJson(m).dump(2) << "\n";
  out.commit();
}

}  // namespace wl
