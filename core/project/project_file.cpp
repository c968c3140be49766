#include "core/project/project_file.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <fstream>
#include <sstream>

#include "core/common/error.hpp"
#include "core/common/version.hpp"
#include "core/geometry/pose.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/json_file.hpp"
#include "core/io/read_cloud.hpp"
#include "core/io/scan_sequence.hpp"
#include "core/pipeline/pipeline.hpp"

namespace wl {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr const char* kTranslationKey = "sonar_to_lidar_translation_m";
constexpr const char* kRpyKey = "sonar_to_lidar_rpy_deg";

// Checks of one document, each refusal naming the file and the key path.
class Checker {
 public:
  explicit Checker(fs::path file)
      : file_(std::move(file)), base_(fs::absolute(file_).parent_path()) {}

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw InputError(file_, "key \"" + key + "\": " + what);
  }
  const json& member(const json& obj, const std::string& path, const char* name) const {
    if (!obj.contains(name)) fail(path + name, "missing");
    return obj[name];
  }
  const json& object(const json& v, const std::string& key) const {
    if (!v.is_object()) fail(key, "must be an object, not " + std::string(v.type_name()));
    return v;
  }
  const json& array(const json& v, const std::string& key) const {
    if (!v.is_array()) fail(key, "must be an array, not " + std::string(v.type_name()));
    return v;
  }
  std::string text(const json& v, const std::string& key) const {
    if (!v.is_string()) fail(key, "must be a string, not " + std::string(v.type_name()));
    return v.get<std::string>();
  }
  bool boolean(const json& v, const std::string& key) const {
    if (!v.is_boolean()) fail(key, "must be true or false, not " + std::string(v.type_name()));
    return v.get<bool>();
  }
  double number(const json& v, const std::string& key, double lo, double hi) const {
    if (!v.is_number()) fail(key, "must be a number, not " + std::string(v.type_name()));
    const double d = v.get<double>();
    if (!std::isfinite(d) || d < lo || d > hi)
      fail(key, v.dump() + " is outside [" + json(lo).dump() + ", " + json(hi).dump() + "]");
    return d;
  }
  int integer(const json& v, const std::string& key, int lo, int hi) const {
    const double d = number(v, key, lo, hi);
    if (std::floor(d) != d) fail(key, "must be an integer");
    return static_cast<int>(d);
  }
  std::array<double, 3> vec3(const json& v, const std::string& key) const {
    if (!v.is_array() || v.size() != 3) fail(key, "must be an array of 3 numbers");
    std::array<double, 3> a{};
    for (std::size_t i = 0; i < 3; ++i)
      a[i] = number(v[i], key + "[" + std::to_string(i) + "]", -1e12, 1e12);
    return a;
  }
  std::string oneOf(const json& v, const std::string& key,
                    const std::vector<std::string>& names) const {
    const std::string s = text(v, key);
    if (std::find(names.begin(), names.end(), s) != names.end()) return s;
    std::string list;
    for (const auto& n : names) list += (list.empty() ? "" : "|") + n;
    fail(key, "\"" + s + "\" is not one of " + list);
  }
  // A stored path: relative to the project file's folder, or absolute.
  fs::path path(const json& v, const std::string& key) const {
    const std::string s = text(v, key);
    if (s.empty()) return {};
    const fs::path p(s);
    fs::path abs = (p.is_absolute() ? p : base_ / p).lexically_normal();
    if (abs.filename().empty() && abs.has_parent_path() && abs != abs.root_path())
      abs = abs.parent_path();  // "dir/" and "." name the folder itself
    return abs;
  }
  const fs::path& file() const { return file_; }

 private:
  fs::path file_;  // as given: the messages name it so
  fs::path base_;  // its folder, absolute: stored paths are relative to it
};

// The parameters of `j` (an object of table keys) over the defaults, each validated.
ParameterSet readParameters(const Checker& c, const json& j, const std::string& key) {
  c.object(j, key);
  ParameterSet p;
  for (const auto& [name, value] : j.items()) {
    if (!findParameterSpec(name))
      c.fail(key + "." + name,
             "unknown parameter (waterline-cli reconstruct --help-params lists them)");
    try {
      p.set(name, value);
    } catch (const UsageError& e) {
      c.fail(key + "." + name, e.what());
    }
  }
  // trajectory_file is a path like the others: relative to the project file.
  if (const std::string tf = p.getString("trajectory_file"); !tf.empty())
    p.set("trajectory_file", c.path(json(tf), key + ".trajectory_file").string());
  return p;
}

ExtrinsicRecord readRecord(const Checker& c, const json& j, const std::string& key) {
  c.object(j, key);
  ExtrinsicRecord r;
  const auto t = c.vec3(c.member(j, key + ".", "translation_m"), key + ".translation_m");
  const auto a = c.vec3(c.member(j, key + ".", "rpy_deg"), key + ".rpy_deg");
  r.translation_m = {t[0], t[1], t[2]};
  r.rpy_deg = {a[0], a[1], a[2]};
  r.time = c.text(c.member(j, key + ".", "time"), key + ".time");
  r.how = c.oneOf(c.member(j, key + ".", "how"), key + ".how", {"mission", "hand", "refined"});
  return r;
}

ProjectView readView(const Checker& c, const json& j, const std::string& key) {
  c.object(j, key);
  ProjectView v;
  auto opt = [&](const char* name) -> const json* { return j.contains(name) ? &j[name] : nullptr; };
  const std::string k = key + ".";
  if (auto* x = opt("current_scan")) v.current_scan = c.integer(*x, k + "current_scan", 0, 1 << 30);
  if (auto* x = opt("colouring")) v.colouring = c.oneOf(*x, k + "colouring", projectColourings());
  if (auto* x = opt("colour_map"))
    v.colour_map = c.oneOf(*x, k + "colour_map", projectColourMaps());
  if (auto* x = opt("point_size_px")) v.point_size_px = c.number(*x, k + "point_size_px", 1, 20);
  if (auto* x = opt("accumulate")) v.accumulate = c.boolean(*x, k + "accumulate");
  if (auto* x = opt("camera"); x && !x->is_null()) {
    c.object(*x, k + "camera");
    CameraState cam;
    cam.position = c.vec3(c.member(*x, k + "camera.", "position"), k + "camera.position");
    cam.focal_point = c.vec3(c.member(*x, k + "camera.", "focal_point"), k + "camera.focal_point");
    cam.view_up = c.vec3(c.member(*x, k + "camera.", "view_up"), k + "camera.view_up");
    if (x->contains("view_angle_deg"))
      cam.view_angle_deg = c.number((*x)["view_angle_deg"], k + "camera.view_angle_deg", 1, 179);
    v.camera = cam;
  }
  return v;
}

// Each measurement: {"kind": "distance" | "polyline" | "point", "points_m": [[x, y, z], ...],
// "label": "..."} (the GUI's Measure tool writes them; docs/formats.md): one point for a
// point, two for a distance, two or more for a polyline.
json readMeasurements(const Checker& c, const json& j, const std::string& key) {
  c.array(j, key);
  for (std::size_t i = 0; i < j.size(); ++i) {
    const std::string k = key + "[" + std::to_string(i) + "]";
    c.object(j[i], k);
    const std::string kind =
        c.oneOf(c.member(j[i], k + ".", "kind"), k + ".kind", {"distance", "polyline", "point"});
    const json& pts = c.array(c.member(j[i], k + ".", "points_m"), k + ".points_m");
    for (std::size_t n = 0; n < pts.size(); ++n)
      c.vec3(pts[n], k + ".points_m[" + std::to_string(n) + "]");
    // A point is one point, a distance two, a polyline two or more.
    const std::size_t got = pts.size();
    if ((kind == "point" && got != 1) || (kind == "distance" && got != 2) ||
        (kind == "polyline" && got < 2))
      c.fail(k + ".points_m", "a " + kind + " needs " +
                                  (kind == "point"      ? std::string("1 point")
                                   : kind == "distance" ? std::string("2 points")
                                                        : std::string("at least 2 points")) +
                                  ", not " + std::to_string(got));
    if (j[i].contains("label")) c.text(j[i]["label"], k + ".label");
  }
  return j;
}

void readInput(const Checker& c, const json& j, Project& p) {
  const json& in = c.object(c.member(j, "", "input"), "input");
  p.input = c.path(c.member(in, "input.", "path"), "input.path");
  if (p.input.empty()) c.fail("input.path", "must name the mission or scan folder");
  p.input_kind = c.oneOf(c.member(in, "input.", "kind"), "input.kind", {"mission", "scans"});
}

ReconstructMode readMode(const Checker& c, const json& j) {
  if (!j.contains("mode")) return ReconstructMode::Offline;
  return modeFromName(c.oneOf(j["mode"], "mode", {"online", "offline", "combined"}));
}

Project readVersion1(const Checker& c, const json& j) {
  Project p;
  readInput(c, j, p);
  p.mode = readMode(c, j);
  p.parameters = readParameters(c, c.member(j, "", "parameters"), "parameters");
  if (j.contains("sonar_extrinsics")) {
    const json& x = c.object(j["sonar_extrinsics"], "sonar_extrinsics");
    const json& h =
        c.array(c.member(x, "sonar_extrinsics.", "history"), "sonar_extrinsics.history");
    for (std::size_t i = 0; i < h.size(); ++i)
      p.extrinsics_history.push_back(
          readRecord(c, h[i], "sonar_extrinsics.history[" + std::to_string(i) + "]"));
  }
  if (j.contains("result_dir")) p.result_dir = c.path(j["result_dir"], "result_dir");
  if (j.contains("views")) {
    const json& v = c.array(j["views"], "views");
    if (v.empty()) c.fail("views", "must hold at least one view");
    p.views.clear();
    for (std::size_t i = 0; i < v.size(); ++i)
      p.views.push_back(readView(c, v[i], "views[" + std::to_string(i) + "]"));
  }
  if (j.contains("measurements"))
    p.measurements = readMeasurements(c, j["measurements"], "measurements");
  return p;
}

// Version 0, the pre-release layout: {"input": PATH, "input_kind", "mode", "parameters":
// {only the changed ones}, "sonar_to_lidar": {"translation_m", "rpy_deg"}, "result_dir"}.
// Its extrinsics become the parameters' and the one history record ("hand": the file
// does not say where they came from), at migrated_time.
Project migrateVersion0(const Checker& c, const json& j, const std::string& migrated_time) {
  Project p;
  p.input = c.path(c.member(j, "", "input"), "input");
  if (p.input.empty()) c.fail("input", "must name the mission or scan folder");
  p.input_kind = j.contains("input_kind")
                     ? c.oneOf(j["input_kind"], "input_kind", {"mission", "scans"})
                     : (fs::exists(p.input / "mission.json") ? "mission" : "scans");
  p.mode = readMode(c, j);
  if (j.contains("parameters")) p.parameters = readParameters(c, j["parameters"], "parameters");
  if (j.contains("sonar_to_lidar")) {
    json r = c.object(j["sonar_to_lidar"], "sonar_to_lidar");
    r["time"] = migrated_time;
    r["how"] = "hand";
    const ExtrinsicRecord rec = readRecord(c, r, "sonar_to_lidar");
    const Eigen::Vector3d& t = rec.translation_m;
    const Eigen::Vector3d& a = rec.rpy_deg;
    try {
      p.parameters.set(kTranslationKey, json::array({t.x(), t.y(), t.z()}));
      p.parameters.set(kRpyKey, json::array({a.x(), a.y(), a.z()}));
    } catch (const UsageError& e) {
      c.fail("sonar_to_lidar", e.what());
    }
    p.extrinsics_history.push_back(rec);
  }
  if (j.contains("result_dir")) p.result_dir = c.path(j["result_dir"], "result_dir");
  return p;
}

// A stored path: relative to base when both share a root, else absolute.
std::string storedPath(const fs::path& p, const fs::path& base) {
  if (p.empty()) return "";
  const fs::path abs = fs::absolute(p).lexically_normal();
  if (base.empty()) return abs.generic_string();
  const fs::path rel = abs.lexically_relative(fs::absolute(base).lexically_normal());
  return rel.empty() ? abs.generic_string() : rel.generic_string();
}

json vec3Json(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }
json arrayJson(const std::array<double, 3>& a) { return json::array({a[0], a[1], a[2]}); }

}  // namespace

const std::vector<std::string>& projectColourings() {
  static const std::vector<std::string> names{"height", "intensity", "uniform", "source"};
  return names;
}

const std::vector<std::string>& projectColourMaps() {
  static const std::vector<std::string> names{"viridis", "inferno", "cool_warm", "grey"};
  return names;
}

std::string utcNowIso8601() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

ExtrinsicRecord currentExtrinsics(const ParameterSet& params) {
  ExtrinsicRecord r;
  r.translation_m = params.getVec3(kTranslationKey);
  r.rpy_deg = params.getVec3(kRpyKey);
  return r;
}

bool recordExtrinsics(Project& p, const std::string& how, const std::string& time) {
  ExtrinsicRecord r = currentExtrinsics(p.parameters);
  if (!p.extrinsics_history.empty()) {
    const ExtrinsicRecord& last = p.extrinsics_history.back();
    if (last.translation_m == r.translation_m && last.rpy_deg == r.rpy_deg) return false;
  }
  r.how = how;
  r.time = time;
  p.extrinsics_history.push_back(r);
  return true;
}

Project newProject(const fs::path& input, const ParameterSet& parameters, ReconstructMode mode) {
  const ScanSequence seq = ScanSequence::open(input);  // InputError for a bad input
  Project p;
  p.input = fs::absolute(input).lexically_normal();
  if (p.input.filename().empty()) p.input = p.input.parent_path();  // "dir/" -> "dir"
  p.input_kind = seq.mission() ? "mission" : "scans";
  p.mode = mode;
  ParameterSet given = parameters;
  if (const std::string tf = given.getString("trajectory_file"); !tf.empty())
    given.set("trajectory_file", fs::absolute(tf).lexically_normal().string());
  // Every key explicit: the project file is the whole configuration.
  p.parameters = ParameterSet::fromJson(effectiveParameters(given, seq).toJson(), "project");
  const std::string now = utcNowIso8601();
  const bool hand = parameters.isSet(kTranslationKey) || parameters.isSet(kRpyKey);
  if (seq.mission() && seq.mission()->sonar) {
    if (hand) {
      ParameterSet from_mission = p.parameters;
      const ParameterSet mission_values = effectiveParameters(ParameterSet{}, seq);
      from_mission.set(kTranslationKey, mission_values.value(kTranslationKey));
      from_mission.set(kRpyKey, mission_values.value(kRpyKey));
      ExtrinsicRecord m = currentExtrinsics(from_mission);
      m.how = "mission";
      m.time = now;
      p.extrinsics_history.push_back(m);
    } else {
      recordExtrinsics(p, "mission", now);
    }
  }
  if (hand) recordExtrinsics(p, "hand", now);
  return p;
}

Project parseProjectText(const fs::path& file, std::string_view text,
                         const std::string& migrated_time) {
  const json j = parseJsonText(file, text);
  const Checker c(file);
  if (!j.is_object()) throw InputError(file, "not a Waterline project: the JSON is not an object");
  if (!j.contains("format") || j["format"] != kProjectFormat)
    throw InputError(
        file, std::string("not a Waterline project: \"format\" is not \"") + kProjectFormat + "\"");
  const json& v = c.member(j, "", "version");
  if (!v.is_number_integer() && !v.is_number_unsigned())
    c.fail("version", "must be an integer, not " + v.dump());
  const auto version = v.get<std::int64_t>();
  if (version == 1) return readVersion1(c, j);
  if (version == 0) {
    Project p = migrateVersion0(c, j, migrated_time);
    p.file_version = 0;
    return p;
  }
  throw InputError(file, "project file version " + std::to_string(version) +
                             " is not known to this build (it reads versions 0 to " +
                             std::to_string(kProjectVersion) + "); a newer Waterline wrote it");
}

fs::path resultFolderOf(const fs::path& input, std::optional<Project>* project) {
  if (lowercaseExtension(input) != kProjectExtension) return input;
  Project p = readProjectFile(input);
  if (p.result_dir.empty())
    throw InputError(input, "the project names no result folder (key \"result_dir\")");
  fs::path dir = p.result_dir;
  if (project) *project = std::move(p);
  return dir;
}

Project readProjectFile(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file, "cannot open the project file");
  std::stringstream ss;
  ss << in.rdbuf();
  // A version-0 file's extrinsics were known when it was last saved.
  std::string saved = "1970-01-01T00:00:00Z";
  std::error_code ec;
  const auto mtime = fs::last_write_time(file, ec);
  if (!ec) {
    const auto sys = std::chrono::time_point_cast<std::chrono::system_clock::duration>(
        std::chrono::file_clock::to_sys(mtime));
    const std::time_t t = std::chrono::system_clock::to_time_t(sys);
    std::tm tm{};
    gmtime_r(&t, &tm);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
    saved = buf;
  }
  return parseProjectText(file, ss.str(), saved);
}

json projectToJson(const Project& p, const fs::path& base_dir) {
  json j;
  j["format"] = kProjectFormat;
  j["version"] = kProjectVersion;
  j["saved_by"] = std::string("waterline ") + kVersion;
  j["input"] = {{"path", storedPath(p.input, base_dir)}, {"kind", p.input_kind}};
  j["mode"] = modeName(p.mode);
  json params = p.parameters.toJson();
  if (const std::string tf = p.parameters.getString("trajectory_file"); !tf.empty())
    params["trajectory_file"] = storedPath(tf, base_dir);
  j["parameters"] = params;
  json history = json::array();
  for (const auto& r : p.extrinsics_history)
    history.push_back({{"translation_m", vec3Json(r.translation_m)},
                       {"rpy_deg", vec3Json(r.rpy_deg)},
                       {"time", r.time},
                       {"how", r.how}});
  j["sonar_extrinsics"] = {{"history", history}};
  j["result_dir"] = storedPath(p.result_dir, base_dir);
  json views = json::array();
  for (const auto& v : p.views) {
    json o = {{"current_scan", v.current_scan}, {"colouring", v.colouring},
              {"colour_map", v.colour_map},     {"point_size_px", v.point_size_px},
              {"accumulate", v.accumulate},     {"camera", nullptr}};
    if (v.camera)
      o["camera"] = {{"position", arrayJson(v.camera->position)},
                     {"focal_point", arrayJson(v.camera->focal_point)},
                     {"view_up", arrayJson(v.camera->view_up)},
                     {"view_angle_deg", v.camera->view_angle_deg}};
    views.push_back(o);
  }
  j["views"] = views;
  j["measurements"] = p.measurements;
  return j;
}

std::string projectText(const Project& p, const fs::path& base_dir) {
  // The top-level keys in the order docs/formats.md lists them (format and version
  // first), not nlohmann's alphabetical one.
  const json j = projectToJson(p, base_dir);
  nlohmann::ordered_json o;
  for (const char* key : {"format", "version", "saved_by", "input", "mode", "parameters",
                          "sonar_extrinsics", "result_dir", "views", "measurements"})
    o[key] = j.at(key);
  return o.dump(1) + "\n";
}

void writeProjectFile(const fs::path& file, const Project& p) {
  const fs::path abs = fs::absolute(file);
  AtomicFile f(abs, AtomicFile::Sync::Yes);  // the user's work, not a recomputable result
  f.stream() << projectText(p, abs.parent_path());
  f.commit();
}

}  // namespace wl
