#include "core/pipeline/pipeline.hpp"

#include <tbb/global_control.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>
#include <system_error>

#include "core/capture/capture_scans.hpp"
#include "core/common/error.hpp"
#include "core/common/stopwatch.hpp"
#include "core/common/third_party_output.hpp"
#include "core/common/version.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/file_checksum.hpp"
#include "core/mapping/register_sequence.hpp"
#include "core/mapping/track_summary.hpp"
#include "core/pipeline/registration_stage.hpp"
#include "core/pipeline/resource_usage.hpp"

namespace wl {
namespace fs = std::filesystem;
using nlohmann::json;

const char* modeName(ReconstructMode m) {
  switch (m) {
    case ReconstructMode::Online:
      return "online";
    case ReconstructMode::Offline:
      return "offline";
    case ReconstructMode::Combined:
      return "combined";
  }
  return "?";
}

ReconstructMode modeFromName(const std::string& n) {
  if (n == "online") return ReconstructMode::Online;
  if (n == "offline") return ReconstructMode::Offline;
  if (n == "combined") return ReconstructMode::Combined;
  throw UsageError("--mode " + n + ": unknown mode; allowed: online|offline|combined");
}

const StageRecord& StageContext::upstream(const std::string& name) const {
  auto it = done.find(name);
  if (it == done.end()) throw Error("stage input '" + name + "' has not run");
  return it->second;
}

namespace {

// A temporary stage folder that is deleted unless it was renamed into place.
struct TempDir {
  fs::path path;
  bool keep = false;
  ~TempDir() {
    if (keep) return;
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

// OUT/<name>: hard link (no copy of a big dense.ply) to a temporary, then rename.
void publish(const fs::path& from, const fs::path& to) {
  std::error_code eq;
  if (fs::exists(to, eq) && fs::equivalent(from, to, eq)) return;  // already this file
  removeStaleTemps(to.parent_path(), to.filename().string());      // what a killed run left
  const fs::path tmp = to.string() + tempSuffix();
  std::error_code ec;
  fs::create_hard_link(from, tmp, ec);
  if (ec) {
    ec.clear();
    fs::copy_file(from, tmp, fs::copy_options::overwrite_existing, ec);
    if (ec) {
      fs::remove(tmp, ec);
      throw Error("cannot publish " + to.string() + ": " + ec.message());
    }
  }
  fs::rename(tmp, to, ec);
  if (ec) {
    std::error_code ec2;
    fs::remove(tmp, ec2);
    throw Error("cannot publish " + to.string() + ": " + ec.message());
  }
}

json readJson(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return json::parse(ss.str(), nullptr, /*allow_exceptions=*/false);
}

// Keeps the `keep` most recently used cache folders of a stage.
void pruneCache(const fs::path& cache, const std::string& stage, int keep) {
  std::vector<std::pair<fs::file_time_type, fs::path>> dirs;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(cache, ec)) {
    const std::string n = e.path().filename().string();
    if (n.rfind(stage + "-", 0) != 0 || n.find(".tmp-") != std::string::npos) continue;
    if (n.size() != stage.size() + 17) continue;  // <stage>-<16 hex>
    dirs.emplace_back(fs::last_write_time(e.path(), ec), e.path());
  }
  std::sort(dirs.begin(), dirs.end(),
            [](const auto& a, const auto& b) { return a.first > b.first; });
  for (std::size_t i = static_cast<std::size_t>(std::max(keep, 1)); i < dirs.size(); ++i)
    fs::remove_all(dirs[i].second, ec);
}

// The stage's cache key: its name, the input, its own parameters, its revision, an
// external input (a given trajectory file) and the hashes of the stages it reads.
std::string stageKey(const Stage& stage, ReconstructMode mode, std::uint64_t input_hash,
                     const ParameterSet& params,
                     const std::map<std::string, std::uint64_t>& hashes) {
  const std::string name = stage.name();
  std::string key = name + "|" + hex64(input_hash) + "|" +
                    hex64(params.hashOfStages(stage.parameterStages())) +
                    "|rev=" + stage.revision();
  if (const std::string ext = stage.externalInputKey(params); !ext.empty()) key += "|ext=" + ext;
  for (const auto& in : stage.inputs(mode)) {
    const auto it = hashes.find(in);
    if (it == hashes.end())
      throw Error("stage " + name + " needs stage " + in + ", which did not run");
    key += "|" + in + "=" + hex64(it->second);
  }
  return key;
}

// The stages of a run in order, each with its cache key and hash: what run() and plan()
// both compute.
struct PlannedStage {
  Stage* stage;
  std::string key;
  std::uint64_t hash;
};

std::vector<PlannedStage> planStages(const std::vector<std::unique_ptr<Stage>>& stages,
                                     ReconstructMode mode, std::uint64_t input_hash,
                                     const ParameterSet& params) {
  std::vector<PlannedStage> out;
  std::map<std::string, std::uint64_t> hashes;
  for (const auto& stage : stages) {
    if (!stage->runsIn(mode, params)) continue;
    std::string key = stageKey(*stage, mode, input_hash, params, hashes);
    const std::uint64_t h = fnv1a64(key);
    hashes[stage->name()] = h;
    out.push_back({stage.get(), std::move(key), h});
  }
  return out;
}

void writeJsonAtomically(const fs::path& file, const json& j) {
  AtomicFile f(file);
  f.stream() << j.dump(1) << "\n";
  f.commit();
}

// What a stage reads besides its own folder: the run's parameters, the scans, the mode,
// and the records of the stages before it.
struct StageInputs {
  const ParameterSet& params;
  const ScanSequence& seq;
  ReconstructMode mode;
  const std::map<std::string, StageRecord>& done;
  Progress& progress;
};

// Every file a stage wrote into its folder (besides stage.json): its path in the folder,
// size and checksum, recorded in stage.json and checked before the entry is reused.
json folderManifest(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file() && e.path().filename() != "stage.json")
      names.push_back(fs::relative(e.path(), dir).generic_string());
  std::sort(names.begin(), names.end());
  json files = json::array();
  for (const auto& n : names)
    files.push_back({{"name", n},
                     {"bytes", fs::file_size(dir / n)},
                     {"checksum", hex64(fileChecksum(dir / n))}});
  return files;
}

// Why a cache folder cannot be served: a file missing, of another size or checksum than
// recorded, or a file the record does not list. Empty: the entry is intact.
std::string manifestMismatch(const fs::path& dir, const json& files) {
  if (!files.is_array()) return "stage.json records no files";
  std::set<std::string> listed;
  for (const auto& f : files) {
    if (!f.is_object() || !f.contains("name") || !f["name"].is_string() || !f.contains("bytes") ||
        !f["bytes"].is_number_unsigned() || !f.contains("checksum") || !f["checksum"].is_string())
      return "stage.json has a malformed file record";
    const std::string name = f["name"].get<std::string>();
    listed.insert(name);
    std::error_code ec;
    const auto bytes = fs::file_size(dir / name, ec);
    if (ec) return name + " is missing";
    if (bytes != f["bytes"].get<std::uintmax_t>())
      return name + " has " + std::to_string(bytes) + " bytes, " +
             std::to_string(f["bytes"].get<std::uintmax_t>()) + " recorded";
    try {
      if (hex64(fileChecksum(dir / name)) != f["checksum"].get<std::string>())
        return name + " does not match its recorded checksum";
    } catch (const Error& e) {
      return name + " cannot be read: " + e.what();
    }
  }
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file() && e.path().filename() != "stage.json" &&
        !listed.count(fs::relative(e.path(), dir).generic_string()))
      return fs::relative(e.path(), dir).generic_string() + " is not in the record";
  return {};
}

// The summary of a finished run in the stage's cache folder (stage.json with a summary
// and the files it recorded, all intact), or null; `damage` says why a folder that has a
// stage.json cannot be served.
json cachedSummary(const StageRecord& rec, std::string& damage) {
  std::error_code ec;
  if (!fs::exists(rec.dir / "stage.json", ec)) return json();
  const json cached = readJson(rec.dir / "stage.json");
  if (!cached.is_object() || !cached.contains("summary")) {
    damage = "stage.json is unreadable";
    return json();
  }
  damage = manifestMismatch(rec.dir, cached.contains("files") ? cached["files"] : json());
  return damage.empty() ? cached["summary"] : json();
}

// Fills rec.summary from the stage's cache folder when it holds a finished run;
// otherwise runs the stage in a temporary folder, writes its stage.json and renames the
// folder into place, so a cancelled or failed run leaves no entry that looks finished.
void runOrReuse(Stage& stage, const std::string& key, StageRecord& rec, bool use_cache,
                const StageInputs& in) {
  const auto t0 = std::chrono::steady_clock::now();
  std::string damage;
  if (const json summary = use_cache ? cachedSummary(rec, damage) : json(); !summary.is_null()) {
    rec.cached = true;
    rec.summary = summary;
    std::error_code ec;
    fs::last_write_time(rec.dir, fs::file_time_type::clock::now(), ec);  // most recently used
    in.progress.message("cached (" + rec.hash + ")");
    return;
  }
  if (!damage.empty())
    in.progress.message("cache entry " + rec.hash + " damaged (" + damage +
                        "): running the stage again");
  const fs::path cache = rec.dir.parent_path();
  TempDir tmp{cache / (rec.name + "-" + rec.hash + tempSuffix())};
  fs::create_directories(tmp.path);
  StageContext ctx{in.params, in.seq, in.mode, tmp.path, in.done, in.progress};
  rec.summary = stage.run(ctx);
  writeJsonAtomically(tmp.path / "stage.json", {{"stage", rec.name},
                                                {"hash", rec.hash},
                                                {"key", key},
                                                {"wall_s", secondsSince(t0)},
                                                {"summary", rec.summary},
                                                {"files", folderManifest(tmp.path)}});
  std::error_code ec;
  fs::remove_all(rec.dir, ec);  // a stale folder without stage.json
  fs::rename(tmp.path, rec.dir);
  tmp.keep = true;
}

// Outputs of stages that did not run belong to another run: removed, so the folder
// never mixes results of different parameters.
void removeUnpublished(const std::vector<std::unique_ptr<Stage>>& stages, const fs::path& out_dir,
                       const std::set<std::string>& published) {
  for (const auto& stage : stages)
    for (const auto& file : stage->outputs())
      if (!published.count(file)) {
        std::error_code ec;
        fs::remove(out_dir / file, ec);
      }
}

// report.json's registration keys (docs/contract.md): scans, icp, scans_detail, the
// honest track outcome and the published trajectory (the refined one when refinement ran).
void addRegistrationReport(json& report, const std::map<std::string, StageRecord>& done,
                           const ScanSequence& seq, const ParameterSet& params) {
  const auto reg_it = done.find(kStageRegistration);
  if (reg_it == done.end()) return;
  const RegistrationFiles reg = loadRegistrationFiles(reg_it->second.dir);
  report["scans"] = scanSummaryJson(reg.scans, reg.scans_available);
  report["icp"] = icpSummaryJson(reg.scans);
  json detail = json::array();
  for (const auto& r : reg.scans) detail.push_back(toJson(r));
  report["scans_detail"] = detail;
  report["track"] = toJson(summariseTrack(
      reg.scans, seq.timestamp(0), seq.timestamp(seq.size() - 1), params.getDouble("dt_s"),
      scanPeriod(seq), reg.recovery, params.getDouble("min_tracked_pct")));
  const auto ref_it = done.find(kStageRefinement);
  const bool refined = ref_it != done.end();
  const Trajectory& published_traj =
      refined ? loadRegistrationFiles(ref_it->second.dir).trajectory : reg.trajectory;
  report["trajectory"] = {{"poses", published_traj.size()},
                          {"refined", refined},
                          {"path_length_m", pathLength(published_traj)},
                          {"frame", "sensor frame of the first used scan"}};
}

// report.json (docs/contract.md keys) without the run's totals.
json stageReport(const ReconstructOptions& o, const ParameterSet& params,
                 const std::vector<StageRecord>& records) {
  json report;
  report["waterline_version"] = kVersion;
  report["input"] = fs::absolute(o.input).string();
  report["mode"] = modeName(o.mode);
  report["parameters"] = params.toJson();
  json stages = json::object();
  for (const auto& r : records) {
    json s = r.summary;
    s["wall_s"] = r.wall_s;
    s["cached"] = r.cached;
    s["hash"] = r.hash;
    s["peak_rss_mb"] = r.peak_rss_mb;
    stages[r.name] = s;
  }
  report["stages"] = stages;
  return report;
}

}  // namespace

ParameterSet effectiveParameters(const ParameterSet& p, const ScanSequence& seq) {
  ParameterSet e = p;
  if (seq.mission() && seq.mission()->sonar) {
    const Pose& x = seq.mission()->sonar_to_lidar;
    const Eigen::Vector3d t = x.translation();
    const Eigen::Vector3d rpy = rpyDegFromRotation(x.linear());
    if (!p.isSet("sonar_to_lidar_translation_m"))
      e.set("sonar_to_lidar_translation_m", json::array({t.x(), t.y(), t.z()}));
    if (!p.isSet("sonar_to_lidar_rpy_deg"))
      e.set("sonar_to_lidar_rpy_deg", json::array({rpy.x(), rpy.y(), rpy.z()}));
  }
  return e;
}

std::uint64_t inputFingerprint(const ScanSequence& seq) {
  std::string s;
  std::error_code ec;
  auto stamp = [&](const fs::path& f) {
    s += f.string();
    s += ':' + std::to_string(fs::file_size(f, ec));
    s += ':' + std::to_string(fs::last_write_time(f, ec).time_since_epoch().count());
    s += '\n';
  };
  for (std::size_t i = 0; i < seq.size(); ++i) {
    stamp(seq.file(i));
    s += std::to_string(seq.timestamp(i)) + '\n';
  }
  if (seq.mission()) stamp(seq.root() / "mission.json");
  if (seq.source()) s += seq.source()->fingerprint() + '\n';
  return fnv1a64(s);
}

Pipeline::Pipeline() : stages_(defaultStages()) {}
Pipeline::Pipeline(std::vector<std::unique_ptr<Stage>> stages) : stages_(std::move(stages)) {
  // A stage's name keys its cache folder, its report entry and its downstream inputs: two
  // stages of one name would overwrite each other's records.
  std::set<std::string> names;
  for (const auto& s : stages_)
    if (!names.insert(s->name()).second)
      throw Error("pipeline: two stages are named \"" + s->name() + "\"");
}

ReconstructResult Pipeline::run(const ReconstructOptions& o, Progress& progress) const {
  const auto t_run = std::chrono::steady_clock::now();
  const double rss_before = peakRssMb();
  progress.setStage("input");
  const ScanSequence seq =
      capture::openScanInput(o.input, o.capture, [&](std::uint64_t done, std::uint64_t total) {
        progress.update(done, total, "indexing the capture's frames");
      });
  if (seq.empty()) throw InputError(o.input, "no LiDAR scans found");
  const ParameterSet params = effectiveParameters(o.params, seq);
  std::optional<tbb::global_control> threads;
  if (params.getInt("threads") > 0)
    threads.emplace(tbb::global_control::max_allowed_parallelism,
                    static_cast<std::size_t>(params.getInt("threads")));

  fs::create_directories(o.out_dir);
  // What third-party libraries print during this run (core/common/third_party_output.hpp).
  fs::remove(o.out_dir / kThirdPartyLogFile);
  const ThirdPartyLogScope third_party_log(o.out_dir / kThirdPartyLogFile);
  const fs::path cache = o.out_dir / ".cache";
  fs::create_directories(cache);
  removeStaleTemps(cache, "");  // stage folders of a run that was killed
  const std::uint64_t input_hash = inputFingerprint(seq);

  for (const auto& stage : stages_)
    if (stage->runsIn(o.mode, params)) stage->checkInput(seq, params);

  ReconstructResult result;
  std::map<std::string, StageRecord> done;
  std::set<std::string> published;
  double peak_mb = rss_before;
  for (const auto& [stage, key, h] : planStages(stages_, o.mode, input_hash, params)) {
    StageRecord rec;
    rec.name = stage->name();
    rec.hash = hex64(h);
    rec.dir = cache / (rec.name + "-" + rec.hash);
    progress.setStage(rec.name);
    const bool reset = resetPeakRss();
    const auto t0 = std::chrono::steady_clock::now();
    runOrReuse(*stage, key, rec, o.use_cache, {params, seq, o.mode, done, progress});
    for (const auto& file : stage->outputs()) {
      if (!fs::exists(rec.dir / file)) continue;
      publish(rec.dir / file, o.out_dir / file);
      published.insert(file);
    }
    rec.wall_s = secondsSince(t0);
    rec.peak_rss_mb = reset ? peakRssMb() : 0;
    peak_mb = std::max(peak_mb, peakRssMb());
    pruneCache(cache, rec.name, o.keep_cache_per_stage);
    done[rec.name] = rec;
    result.stages.push_back(rec);
  }
  removeUnpublished(stages_, o.out_dir, published);

  json report = stageReport(o, params, result.stages);
  if (seq.source()) report["capture"] = seq.source()->report();
  addRegistrationReport(report, done, seq, params);
  report["outputs"] = json(std::vector<std::string>(published.begin(), published.end()));
  report["peak_rss_mb"] = std::max(peak_mb, peakRssMb());
  report["wall_s"] = secondsSince(t_run);
  result.report_file = o.out_dir / "report.json";
  writeJsonAtomically(result.report_file, report);
  result.report = std::move(report);
  return result;
}

std::vector<StagePlan> Pipeline::plan(const ReconstructOptions& o, const ScanSequence& seq) const {
  const ParameterSet params = effectiveParameters(o.params, seq);
  std::vector<StagePlan> out;
  for (const auto& p : planStages(stages_, o.mode, inputFingerprint(seq), params)) {
    StagePlan sp;
    sp.name = p.stage->name();
    sp.hash = hex64(p.hash);
    std::error_code ec;
    sp.cached = o.use_cache &&
                fs::exists(o.out_dir / ".cache" / (sp.name + "-" + sp.hash) / "stage.json", ec);
    out.push_back(std::move(sp));
  }
  return out;
}

ReconstructResult reconstruct(const ReconstructOptions& options, Progress& progress) {
  return Pipeline().run(options, progress);
}

}  // namespace wl
