// Convergence basin of our ICP beside Open3D's point-to-plane ICP and GICP, from the same
// perturbed starts, with the same correspondence bound and iteration cap.
//
// Pairs: simulated LiDAR scans 1 s apart (jetty, platform, boat missions; target = scan i,
// source = scan j, both prepared as the pipeline does: range crop + voxelDownsample at
// cell_size_m; truth from truth/trajectory.tum) and the Stanford bunny's neighbouring scans
// (bun.conf poses). Every length of the bunny's runs (bounds, start translations, voxel
// map, kernel and convergence scales) is the LiDAR one times kBunnyLengthScale (its
// ~0.15 m extent against a jetty's tens of metres); its sub-sampling cell is --bunny-cell
// (3 mm: ~3.4k points a scan, the simulated scans' 0.3-3.2k; the scaled 1.8 mm gives
// ~8k and a voxel-map call of 1-3 s).
//
// Starts: T0 = T_true * D, D = (rotation by r about a random unit axis, translation by t
// along a random unit vector), both in the source scan's frame (LiDAR: about the sensor;
// bunny: about bun.conf's scan-frame origin at the turntable, ~10 cm from the bunny's
// centroid). Magnitudes t in {0, 0.25, 0.5, 1.0} m (bunny: x kBunnyLengthScale) x r in
// {0, 2.5, 5, 10} deg, K directions each (std::mt19937_64 seeded with --seed, directions
// drawn cell by cell in that order); the (0, 0) cell is one start. The same starts (same
// D) for every pair and every method.
//
// Success: the final error E = T_true^-1 T_est has |translation| < 5 cm (bunny 2 mm) and
// rotation angle < 0.5 deg. "Same minimum": the same thresholds between the result and
// the method's own result from the true pose (its basin, whatever its bias). Per method,
// bound, data set and start magnitude: both rates, median final error of the successes,
// median wall time of one call from the clouds (target k-d tree, normals / covariances and
// voxel map built inside the timed call for every method, nothing cached across starts).
//
// Open3D runs in bench/registration/basin_open3d.py (python3-open3d) in its own process,
// beside our methods (--threads 1 each: the two share the machine's cores), from the
// clouds and starts this program writes to --work; its transforms are scored here with the
// same code as ours.
//   bench_basin [--missions DIR] [--k 5] [--threads 1]
//               [--out bench/results/registration_basin.json]
#include <tbb/global_control.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <thread>

#include "bench/registration/basin_methods.hpp"
#include "bench/registration/basin_problems.hpp"
#include "bench/registration/basin_scoring.hpp"
#include "core/common/error.hpp"
#include "core/io/ply.hpp"
#include "core/pipeline/parameter_set.hpp"
#include "core/pipeline/registration_stage.hpp"

using namespace wl;
using namespace wl::basin;
namespace fs = std::filesystem;
using json = nlohmann::json;
using Clock = std::chrono::steady_clock;

namespace {

struct Options {
  fs::path data = WATERLINE_DATA_DIR;
  fs::path missions = fs::path(WATERLINE_BINARY_DIR) / "basin_missions";
  fs::path work = fs::path(WATERLINE_BINARY_DIR) / "basin_work";
  fs::path cli = fs::path(WATERLINE_BINARY_DIR) / "bin" / "waterline-cli";
  fs::path python = "/usr/bin/python3";
  fs::path script = fs::path(WATERLINE_SOURCE_DIR) / "bench" / "registration" / "basin_open3d.py";
  std::string out_path = "bench/results/registration_basin.json";
  std::string open3d_json;
  std::vector<std::string> scenes = {"jetty", "platform", "boat"};
  std::vector<double> pair_times = {6.0, 14.0};
  std::vector<double> bounds = {1.5, 0.5};
  double duration_s = 20, gap_s = 1.0, bunny_cell_m = 0.003;
  int k = 5, bunny_count = 2, max_iterations = 60, seed = 1, sim_seed = 1, threads = 1;
  bool no_open3d = false, sequential = false;

  void addTo(CLI::App& app) {
    app.add_option("--data", data, "the shared data folder (stanford_bunny/)");
    app.add_option("--missions", missions,
                   "folder of simulated missions <scene>/ (simulated with --cli when missing)");
    app.add_option("--cli", cli, "waterline-cli, to simulate missing missions");
    app.add_option("--scenes", scenes, "simulated scenes")->delimiter(',');
    app.add_option("--duration", duration_s, "simulated mission length, s");
    app.add_option("--sim-seed", sim_seed, "simulation seed");
    app.add_option("--pair-times", pair_times, "mission times of the target scans, s")
        ->delimiter(',');
    app.add_option("--gap", gap_s, "source scan this long after the target scan, s");
    app.add_option("--bunny-pairs", bunny_count, "bunny neighbouring pairs (0-5)");
    app.add_option(
        "--bunny-cell", bunny_cell_m,
        "bunny sub-sampling cell, m (0: cell_size_m x the bunny's length scale, 1.8 mm)");
    app.add_option("--k", k, "random directions per start magnitude")->check(CLI::PositiveNumber);
    app.add_option("--seed", seed, "seed of the start directions");
    app.add_option("--bounds", bounds, "correspondence bounds, m (LiDAR units)")->delimiter(',');
    app.add_option("--max-iterations", max_iterations, "iteration cap of every method");
    app.add_option("--work", work, "folder for the pairs' clouds, starts and Open3D results");
    app.add_option("--python", python, "interpreter with open3d");
    app.add_option("--script", script, "basin_open3d.py");
    app.add_option("--open3d-json", open3d_json,
                   "reuse these Open3D results instead of running it");
    app.add_flag("--no-open3d", no_open3d, "our methods only");
    app.add_option("--threads", threads, "threads of every method (TBB here, OpenMP in Open3D)")
        ->check(CLI::PositiveNumber);
    app.add_flag("--sequential", sequential,
                 "run Open3D after our methods instead of beside them (one process per core)");
    app.add_option("--out", out_path, "JSON result file");
  }
};

// 1-minute load average of the machine (other users' jobs inflate the wall times).
double loadAverage() {
  double l = -1;
  std::ifstream("/proc/loadavg") >> l;
  return l;
}

// The simulated pairs of every scene (simulating a missing mission with waterline-cli)
// and the bunny pairs.
std::vector<BasinPair> makePairs(Options& opt, const RegistrationParams& rp) {
  std::vector<BasinPair> pairs;
  if (!(opt.bunny_cell_m > 0)) opt.bunny_cell_m = rp.cell_size_m * kBunnyLengthScale;
  for (const std::string& scene : opt.scenes) {
    if (scene.empty() || scene == "none") continue;
    const fs::path dir = opt.missions / scene;
    if (!fs::exists(dir / "mission.json")) {
      if (!fs::exists(opt.cli))
        throw InputError(opt.cli,
                         "missing: build waterline-cli or pass --missions with " + scene + "/");
      const std::string cmd = "\"" + opt.cli.string() + "\" simulate --scene " + scene +
                              " --duration " + std::to_string(opt.duration_s) + " --seed " +
                              std::to_string(opt.sim_seed) + " --sonar off --out \"" +
                              dir.string() + "\" > /dev/null";
      std::printf("simulating %s: %s\n", scene.c_str(), cmd.c_str());
      if (std::system(cmd.c_str()) != 0) throw InputError(dir, "simulate failed: " + cmd);
    }
    for (auto& p : simulatedPairs(dir, scene, opt.pair_times, opt.gap_s, rp))
      pairs.push_back(std::move(p));
  }
  if (opt.bunny_count > 0)
    for (auto& p : bunnyPairs(opt.data, opt.bunny_count, opt.bunny_cell_m, rp))
      pairs.push_back(std::move(p));
  return pairs;
}

// The work folder for Open3D: every pair's clouds (binary PLY, points only) and starts,
// in pairs.json. Returns that file.
fs::path writeOpen3dInputs(const Options& opt, const std::vector<BasinPair>& pairs,
                           const std::vector<StartRule>& rules, const RegistrationParams& rp) {
  fs::create_directories(opt.work);
  json jpairs = json::array();
  for (std::size_t pi = 0; pi < pairs.size(); ++pi) {
    const BasinPair& p = pairs[pi];
    const std::string stem = "pair" + std::to_string(pi);
    writePlyCloud(opt.work / (stem + "_target.ply"), p.target);
    writePlyCloud(opt.work / (stem + "_source.ply"), p.source);
    json starts = json::array();
    for (const StartRule& r : rules)
      starts.push_back(
          {{"id", r.id}, {"initial", poseJson(p.truth * perturbation(r, p.length_scale))}});
    json jb = json::array();
    for (double b : opt.bounds) jb.push_back(b * p.length_scale);
    jpairs.push_back({{"name", p.name},
                      {"set", p.set},
                      {"target", stem + "_target.ply"},
                      {"source", stem + "_source.ply"},
                      {"truth", poseJson(p.truth)},
                      {"length_scale", p.length_scale},
                      {"bounds_m", jb},
                      {"max_iterations", opt.max_iterations},
                      {"huber_m", rp.fine.icp.kernel_scale_m * p.length_scale},
                      {"starts", starts}});
  }
  const fs::path pairs_file = opt.work / "pairs.json";
  std::ofstream(pairs_file) << json{{"pairs", jpairs}}.dump(1) << "\n";
  return pairs_file;
}

// Every method's outcome of every pair and start: rows in the order they were first met.
class Results {
 public:
  Results(std::size_t pairs, std::size_t starts) : pairs_(pairs), starts_(starts) {}
  // row[pair index][start id], created on first use.
  std::vector<std::vector<Outcome>>& row(const std::string& name, const std::string& desc) {
    if (!rows_.count(name)) {
      order_.push_back(name);
      desc_[name] = desc;
      rows_[name].assign(pairs_, std::vector<Outcome>(starts_));
    }
    return rows_[name];
  }
  std::vector<std::vector<Outcome>>& at(const std::string& name) { return rows_.at(name); }
  const std::vector<std::string>& order() const { return order_; }
  const std::string& description(const std::string& name) const { return desc_.at(name); }

 private:
  std::size_t pairs_, starts_;
  std::map<std::string, std::vector<std::vector<Outcome>>> rows_;
  std::vector<std::string> order_;
  std::map<std::string, std::string> desc_;
};

// basin_open3d.py in its own process: beside our methods unless --sequential (with one
// thread each, the two share the machine's cores), or its results read from --open3d-json.
class Open3dRun {
 public:
  Open3dRun(const Options& opt, const fs::path& pairs_file)
      : opt_(opt), file_(opt.work / "open3d.json"), log_(opt.work / "open3d.log") {
    cmd_ = "OMP_NUM_THREADS=" + std::to_string(opt.threads) + " \"" + opt.python.string() +
           "\" \"" + opt.script.string() + "\" \"" + pairs_file.string() + "\" \"" +
           file_.string() + "\" > \"" + log_.string() + "\" 2>&1";
  }
  bool runs() const { return opt_.open3d_json.empty() && !opt_.no_open3d; }
  bool beside() const { return runs() && !opt_.sequential; }
  void start() {
    if (!runs()) return;
    fs::remove(file_);
    std::printf("running %s\n", cmd_.c_str());
    std::fflush(stdout);
    if (opt_.sequential)
      status_ = -1;  // run in finish()
    else
      thread_ = std::thread([this] { status_ = std::system(cmd_.c_str()); });
  }
  // The results JSON (null when Open3D is off).
  json finish() {
    if (!opt_.open3d_json.empty()) {
      std::ifstream in(opt_.open3d_json);
      if (!in) throw InputError(opt_.open3d_json, "cannot open");
      return json::parse(in);
    }
    if (!runs()) return json();
    if (opt_.sequential) status_ = std::system(cmd_.c_str());
    if (thread_.joinable()) thread_.join();
    if (status_ != 0) throw InputError(opt_.script, "failed (see " + log_.string() + "): " + cmd_);
    std::ifstream in(file_);
    if (!in) throw InputError(file_, "cannot open (written by " + opt_.script.string() + ")");
    return json::parse(in);
  }
  ~Open3dRun() {
    if (thread_.joinable()) thread_.join();
  }

 private:
  const Options& opt_;
  fs::path file_, log_;
  std::string cmd_;
  int status_ = 0;
  std::thread thread_;
};

// Our methods from every start of every pair, for every bound; prints each row's count.
void runOurs(const Options& opt, const std::vector<BasinPair>& pairs,
             const std::vector<StartRule>& rules, Results& results) {
  for (double b : opt.bounds)
    for (const Method& m : methods()) results.row(rowName(m.name, b), m.description);
  for (std::size_t pi = 0; pi < pairs.size(); ++pi) {
    const BasinPair& p = pairs[pi];
    std::printf("== %s: target %zu, source %zu points, true motion %.3f m %.2f deg\n",
                p.name.c_str(), p.target.size(), p.source.size(), p.truth.translation().norm(),
                rotationAngleDeg(p.truth.linear()));
    std::fflush(stdout);
    for (double b : opt.bounds)
      for (const Method& m : methods()) {
        auto& res = results.row(rowName(m.name, b), m.description)[pi];
        int ok = 0;
        for (const StartRule& r : rules) {
          Start s;
          s.id = r.id;
          s.trans_m = r.trans_m;
          s.rot_deg = r.rot_deg;
          s.initial = p.truth * perturbation(r, p.length_scale);
          s.bound_m = b * p.length_scale;
          s.max_iterations = opt.max_iterations;
          const auto t0 = Clock::now();
          const Pose est = m.run(p, s);
          const double ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
          res[r.id] = score(p, est, ms);
          ok += res[r.id].success;
        }
        std::printf("  %-32s %3d / %zu\n", rowName(m.name, b).c_str(), ok, rules.size());
        std::fflush(stdout);
      }
  }
}

// Open3D's transforms, scored with the same code as ours.
void addOpen3d(const json& o3d, const std::vector<BasinPair>& pairs,
               const std::vector<StartRule>& rules, const std::vector<double>& bounds,
               Results& results) {
  if (o3d.is_null()) return;
  for (const auto& r : o3d.at("results")) {
    const std::size_t pi = r.at("pair").get<std::size_t>();
    const int sid = r.at("start").get<int>();
    if (pi >= pairs.size() || sid < 0 || sid >= static_cast<int>(rules.size())) continue;
    const double b = r.at("bound_index").get<std::size_t>() < bounds.size()
                         ? bounds[r.at("bound_index").get<std::size_t>()]
                         : 0.0;
    const std::string row = rowName(r.at("method").get<std::string>(), b);
    results.row(row, r.value("description", ""))[pi][sid] =
        score(pairs[pi], poseFromJson(r.at("transform")), r.at("wall_ms").get<double>());
  }
}

// Same minimum: the start ends within the success thresholds of where the same method
// ends from the true pose (start 0, the (0, 0) cell): its basin, whatever its bias.
void markSameMinimum(const std::vector<BasinPair>& pairs, Results& results) {
  for (const std::string& row : results.order())
    for (std::size_t pi = 0; pi < pairs.size(); ++pi) {
      auto& res = results.at(row)[pi];
      if (res[0].wall_ms <= 0) continue;
      for (Outcome& o : res)
        o.same_minimum = o.wall_ms > 0 && samePose(pairs[pi], res[0].estimate, o.estimate);
    }
}

const std::vector<std::string> kSets = {"simulated", "real"};
// figure[set][row][cell] = %
using Figure = std::map<std::string, std::map<std::string, std::map<std::string, double>>>;

// The summary per row, data set and start magnitude (the result file's rows), and the
// success and same-minimum percentages of the printed tables.
json summarise(const std::vector<BasinPair>& pairs, const std::vector<StartRule>& rules,
               Results& results, Figure& success, Figure& basin) {
  json jrows = json::array();
  for (const std::string& row : results.order()) {
    for (const std::string& set : kSets) {
      for (double t : kStartTransM)
        for (double rdeg : kStartRotDeg) {
          std::vector<double> em, ed, ms;
          int n = 0, ok = 0, same = 0;
          for (std::size_t pi = 0; pi < pairs.size(); ++pi) {
            if (pairs[pi].set != set) continue;
            for (const StartRule& r : rules) {
              if (r.trans_m != t || r.rot_deg != rdeg) continue;
              const Outcome& o = results.at(row)[pi][r.id];
              if (o.wall_ms <= 0) continue;  // not run
              ++n;
              same += o.same_minimum;
              ms.push_back(o.wall_ms);
              if (o.success) {
                ++ok;
                em.push_back(o.err_m);
                ed.push_back(o.err_deg);
              }
            }
          }
          if (n == 0) continue;
          const double scale = set == "real" ? kBunnyLengthScale : 1.0;
          json jr{{"method", row},
                  {"description", results.description(row)},
                  {"set", set},
                  {"start_translation_m", t * scale},
                  {"start_rotation_deg", rdeg},
                  {"runs", n},
                  {"successes", ok},
                  {"success_rate", double(ok) / n},
                  {"same_minimum_rate", double(same) / n},
                  {"median_wall_ms", median(ms)}};
          if (ok > 0) {
            jr["median_success_error_m"] = median(em);
            jr["median_success_error_deg"] = median(ed);
          }
          jrows.push_back(jr);
          success[set][row][cellName(t, rdeg)] = 100.0 * ok / n;
          basin[set][row][cellName(t, rdeg)] = 100.0 * same / n;
        }
    }
  }
  return jrows;
}

// Per-start outcomes (thousands: written to the work folder, for anyone re-scoring).
json perStartOutcomes(const std::vector<BasinPair>& pairs, const std::vector<StartRule>& rules,
                      Results& results) {
  json jruns = json::array();
  for (const std::string& row : results.order())
    for (std::size_t pi = 0; pi < pairs.size(); ++pi)
      for (const StartRule& r : rules) {
        const Outcome& o = results.at(row)[pi][r.id];
        if (o.wall_ms <= 0) continue;
        jruns.push_back({{"method", row},
                         {"pair", pi},
                         {"start", r.id},
                         {"error_m", std::isfinite(o.err_m) ? json(o.err_m) : json(nullptr)},
                         {"error_deg", std::isfinite(o.err_deg) ? json(o.err_deg) : json(nullptr)},
                         {"success", o.success},
                         {"same_minimum", o.same_minimum},
                         {"wall_ms", o.wall_ms}});
      }
  return jruns;
}

// The result file: the rules, the settings, the pairs and starts, the summary rows.
json resultJson(const Options& opt, const RegistrationParams& rp,
                const std::vector<BasinPair>& pairs, const std::vector<StartRule>& rules,
                const json& o3d, bool open3d_beside, double load_start, double total_s,
                json jrows) {
  json jp = json::array();
  for (const BasinPair& p : pairs)
    jp.push_back({{"name", p.name},
                  {"set", p.set},
                  {"target_points", p.target.size()},
                  {"source_points", p.source.size()},
                  {"true_translation_m", p.truth.translation().norm()},
                  {"true_rotation_deg", rotationAngleDeg(p.truth.linear())}});
  json js = json::array();
  for (const StartRule& r : rules)
    js.push_back({{"id", r.id},
                  {"translation_m", r.trans_m},
                  {"rotation_deg", r.rot_deg},
                  {"translation_dir", {r.t_dir.x(), r.t_dir.y(), r.t_dir.z()}},
                  {"rotation_axis", {r.r_axis.x(), r.r_axis.y(), r.r_axis.z()}}});
  return json{{"hardware_threads", std::thread::hardware_concurrency()},
              {"rule_starts",
               "T0 = T_true * D; D rotates by the cell's angle about a random unit axis and "
               "translates by the cell's distance along a random unit vector, in the source "
               "frame; K directions per cell from std::mt19937_64(seed), the (0,0) cell once; "
               "bunny translations x " +
                   std::to_string(kBunnyLengthScale)},
              {"rule_success", "|t(T_true^-1 T_est)| < 0.05 m (bunny 0.002 m) and angle < 0.5 deg"},
              {"rule_same_minimum",
               "the same thresholds between T_est and the method's own result from the true pose"},
              {"threads", opt.threads},
              {"open3d_beside_ours", open3d_beside},
              {"k", opt.k},
              {"seed", opt.seed},
              {"bounds_m_lidar_units", opt.bounds},
              {"max_iterations", opt.max_iterations},
              {"bunny_length_scale", kBunnyLengthScale},
              {"bunny_cell_m", opt.bunny_cell_m},
              {"load_average_start_end", {load_start, loadAverage()}},
              {"cell_size_m", rp.cell_size_m},
              {"map_voxel_m", rp.map.voxel_m},
              {"map_points_per_voxel", rp.map.points_per_voxel},
              {"huber_m", rp.fine.icp.kernel_scale_m},
              {"simulated",
               {{"scenes", opt.scenes},
                {"duration_s", opt.duration_s},
                {"seed", opt.sim_seed},
                {"pair_times_s", opt.pair_times},
                {"gap_s", opt.gap_s}}},
              {"open3d", o3d.is_null() ? json(nullptr) : o3d.value("settings", json::object())},
              {"total_wall_s", total_s},
              {"pairs", jp},
              {"starts", js},
              {"per_start_outcomes", (opt.work / "runs.json").string()},
              {"rows", std::move(jrows)}};
}

// Markdown: start magnitude x method, one table per data set and figure.
void printTables(const Results& results, const Figure& success, const Figure& basin) {
  for (const auto& [what, tab] : {std::pair<const char*, const Figure*>{"success", &success},
                                  {"same minimum as from the true pose", &basin}})
    for (const std::string& set : kSets) {
      const Figure& figure = *tab;
      if (!figure.count(set)) continue;
      const double scale = set == "real" ? kBunnyLengthScale : 1.0;
      std::printf("\n%s pairs: %s %% (start translation / rotation)\n\n| start |", set.c_str(),
                  what);
      std::vector<std::string> rows;
      for (const std::string& row : results.order())
        if (figure.at(set).count(row)) rows.push_back(row);
      for (const auto& row : rows) std::printf(" %s |", row.c_str());
      std::printf("\n|---|");
      for (std::size_t i = 0; i < rows.size(); ++i) std::printf("---|");
      std::printf("\n");
      for (double t : kStartTransM)
        for (double rdeg : kStartRotDeg) {
          std::printf("| %s |", cellName(t * scale, rdeg).c_str());
          for (const auto& row : rows) {
            const auto& cells = figure.at(set).at(row);
            const auto it = cells.find(cellName(t, rdeg));
            if (it == cells.end())
              std::printf(" |");
            else
              std::printf(" %.0f |", it->second);
          }
          std::printf("\n");
        }
    }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Convergence basin of our ICP beside Open3D point-to-plane ICP and GICP"};
  Options opt;
  opt.addTo(app);
  CLI11_PARSE(app, argc, argv);

  try {
    const auto t_start = Clock::now();
    const double load_start = loadAverage();
    const tbb::global_control tbb_threads(tbb::global_control::max_allowed_parallelism,
                                          static_cast<std::size_t>(opt.threads));
    const RegistrationParams rp = registrationParamsFrom(ParameterSet());
    const std::vector<BasinPair> pairs = makePairs(opt, rp);
    const std::vector<StartRule> rules = drawStarts(opt.k, static_cast<std::uint64_t>(opt.seed));
    std::printf(
        "%zu pairs x %zu starts x %zu bounds; success: < %.0f mm (bunny %.0f mm) and < %.1f deg\n",
        pairs.size(), rules.size(), opt.bounds.size(), kSuccessLidarM * 1e3, kSuccessBunnyM * 1e3,
        kSuccessDeg);

    Open3dRun open3d(opt, writeOpen3dInputs(opt, pairs, rules, rp));
    Results results(pairs.size(), rules.size());
    open3d.start();
    runOurs(opt, pairs, rules, results);
    const json o3d = open3d.finish();
    addOpen3d(o3d, pairs, rules, opt.bounds, results);
    markSameMinimum(pairs, results);

    Figure success, basin;
    json jrows = summarise(pairs, rules, results, success, basin);
    const json jruns = perStartOutcomes(pairs, rules, results);
    const double total_s = std::chrono::duration<double>(Clock::now() - t_start).count();
    const json j = resultJson(opt, rp, pairs, rules, o3d, open3d.beside(), load_start, total_s,
                              std::move(jrows));
    std::ofstream(opt.work / "runs.json") << json{{"runs", jruns}}.dump() << "\n";
    const fs::path out(opt.out_path);
    if (out.has_parent_path()) fs::create_directories(out.parent_path());
    const fs::path tmp = out.string() + ".tmp";
    std::ofstream(tmp) << j.dump(1) << "\n";
    fs::rename(tmp, out);
    printTables(results, success, basin);
    std::printf("\nwrote %s (%.0f s)\n", out.string().c_str(), total_s);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_basin: %s\n", e.what());
    return 2;
  }
  return 0;
}
