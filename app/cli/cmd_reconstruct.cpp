// waterline-cli reconstruct INPUT --out DIR [--mode online|offline|combined] [parameters]
//   [--export obj,stl] (docs/contract.md): the staged reconstruction of core/pipeline.
// online = Algorithm 1 (trajectory.tum, map.ply); offline adds dense.ply, occupancy.bt,
// occupancy.ply and mesh.ply (Algorithm 2); combined adds sonar. --export also writes
// mesh.obj / mesh.stl from mesh.ply. --trajectory FILE.tum skips ICP and uses the
// given poses (given_trajectory.hpp). INPUT may be a packet capture (.pcap / .pcapng,
// core/capture/capture_scans.hpp) read with --calibration, --model and --port as `info`
// reads it, or a project file (.wlproj): its input, mode and parameters (flags and
// --config still override), results into its result folder unless --out says otherwise.
// Every parameter of the table is a flag; --help-params prints the table as markdown.
#include <cstdio>
#include <iostream>
#include <memory>

#include "app/cli/capture_options.hpp"
#include "app/cli/command_registry.hpp"
#include "app/cli/parameter_options.hpp"
#include "core/capture/capture_scans.hpp"
#include "core/common/error.hpp"
#include "core/io/read_cloud.hpp"
#include "core/mapping/track_summary.hpp"
#include "core/pipeline/mesh_stage.hpp"
#include "core/pipeline/pipeline.hpp"
#include "core/project/project_file.hpp"

namespace {

struct Options {
  std::string input, out, mode = "offline";
  std::vector<std::string> exports;
  bool help_params = false, no_cache = false;
  wl::cli::CaptureOptions capture;
};

// One line of the stage's own figures (report.json stages.<name> holds all of them).
std::string stageFigures(const std::string& name, const nlohmann::json& s) {
  char b[200] = "";
  auto u = [&](const char* k) { return s.contains(k) ? s[k].get<double>() : 0.0; };
  if (name == "dense")
    std::snprintf(b, sizeof b, "%.0f points", u("points"));
  else if (name == "occupancy")
    std::snprintf(b, sizeof b, "%.0f rays, %.0f tree nodes, %.0f known voxels", u("rays"),
                  u("tree_nodes"), u("known_voxels"));
  else if (name == "occupancy_export")
    std::snprintf(b, sizeof b, "%.0f occupied voxels at P >= %.2f", u("occupied_voxels"),
                  u("threshold"));
  else if (name == "mesh")
    std::snprintf(b, sizeof b, "%s: %.0f vertices, %.0f faces", s.value("mesher", "").c_str(),
                  u("vertices"), u("faces"));
  return b;
}

const bool registered = wl::cli::registerCommand(
    {"reconstruct",
     "Rebuild trajectory, merged map, dense cloud, occupancy grid and mesh from LiDAR scans",
     [](CLI::App& sub) -> wl::cli::Runner {
       auto opt = std::make_shared<Options>();
       sub.add_option("input", opt->input,
                      "mission directory, folder of scans (PCD/PLY/KITTI .bin), packet capture "
                      "(.pcap/.pcapng of Velodyne or Ouster packets) or project file (.wlproj)");
       sub.add_option("--out", opt->out, "output directory (a project: default its result folder)");
       CLI::Option* mode =
           sub.add_option("--mode", opt->mode,
                          "online (Algorithm 1) | offline (Algorithm 2) | combined (Algorithm 3); "
                          "a project: default its mode")
               ->capture_default_str();
       sub.add_option("--export", opt->exports,
                      "also write mesh.obj and/or mesh.stl (obj,stl) next to mesh.ply")
           ->delimiter(',');
       sub.add_flag("--no-cache", opt->no_cache,
                    "run every stage even when its cached result is valid");
       sub.add_flag("--help-params", opt->help_params,
                    "print the parameter table as markdown and exit");
       wl::cli::addCaptureOptions(sub, opt->capture);
       auto params = wl::cli::addParameterOptions(sub);
       return [opt, params, mode] {
         if (opt->help_params) {
           std::cout << wl::parameterTableMarkdown();
           return 0;
         }
         if (opt->input.empty()) throw wl::UsageError("reconstruct: INPUT is required");
         wl::ReconstructOptions ro;
         ro.input = opt->input;
         ro.out_dir = opt->out;
         ro.mode = wl::modeFromName(opt->mode);
         if (wl::lowercaseExtension(opt->input) == wl::kProjectExtension) {
           const wl::Project p = wl::readProjectFile(opt->input);
           ro.input = p.input;
           if (ro.out_dir.empty()) ro.out_dir = p.result_dir;
           if (mode->count() == 0) ro.mode = p.mode;
           ro.params = params->resolve(p.parameters);
         } else {
           ro.params = params->resolve();
         }
         // After the project: its input may be the capture.
         if (opt->capture.given() && !wl::capture::isCaptureInput(ro.input))
           throw wl::UsageError("--calibration, --model and --port apply to packet captures only");
         ro.capture.calibration = opt->capture.calibration;
         ro.capture.model = opt->capture.model;
         ro.capture.ports = opt->capture.ports;
         if (ro.out_dir.empty())
           throw wl::UsageError(ro.input == opt->input
                                    ? "reconstruct: --out DIR is required"
                                    : "reconstruct: --out DIR is required (the project names "
                                      "no result folder)");
         // --trajectory FILE.tum: kept absolute, so report.json and the cache key do not
         // depend on the working directory.
         if (const std::string tf = ro.params.getString("trajectory_file"); !tf.empty())
           ro.params.set("trajectory_file",
                         std::filesystem::absolute(tf).lexically_normal().string());
         ro.use_cache = !opt->no_cache;
         const wl::MeshExportFormats formats = wl::meshExportFormatsFrom(opt->exports);
         if (formats.any() &&
             (ro.mode == wl::ReconstructMode::Online || ro.params.getString("mesher") == "none"))
           throw wl::UsageError(
               "--export needs a mesh: use --mode offline|combined and --mesher bpa|poisson");
         const wl::ReconstructResult r = wl::reconstruct(ro, wl::cli::progress());
         const auto exported = wl::writeMeshExports(ro.out_dir, formats, wl::cli::progress());
         for (const auto& s : r.stages)
           std::printf("%-16s %s %8.2f s %7.0f MiB  %s  %s\n", s.name.c_str(),
                       s.cached ? "cached" : "ran   ", s.wall_s, s.peak_rss_mb, s.hash.c_str(),
                       stageFigures(s.name, s.summary).c_str());
         for (const auto& f : exported) std::printf("wrote %s\n", f.c_str());
         const auto& rep = r.report;
         if (rep.contains("capture")) {
           const auto& fr = rep["capture"]["frames"];
           const auto& sk = fr["skipped"];
           std::printf(
               "capture: %s; %d frames read, %d complete used as scans, skipped partial: %d at "
               "the start, %d at the end, %d between (packets lost)\n",
               rep["capture"]["sensor"].get<std::string>().c_str(), fr["read"].get<int>(),
               fr["scans"].get<int>(), sk["partial_at_start"].get<int>(),
               sk["partial_at_end"].get<int>(), sk["partial_between"].get<int>());
         }
         if (rep.contains("scans"))
           std::printf(
               "scans: %d read, %d used, %d rejected; ICP goodness mean %.3f, iterations mean "
               "%.1f\n",
               rep["scans"]["read"].get<int>(), rep["scans"]["used"].get<int>(),
               rep["scans"]["rejected"].get<int>(), rep["icp"]["goodness_mean"].get<double>(),
               rep["icp"]["iterations_mean"].get<double>());
         std::printf("peak RSS %.0f MiB; outputs in %s\n", rep["peak_rss_mb"].get<double>(),
                     std::filesystem::absolute(ro.out_dir).c_str());
         wl::cli::reportThirdPartyLog(ro.out_dir / wl::kThirdPartyLogFile);
         if (rep.contains("track")) {
           const wl::TrackSummary track = wl::trackSummaryFromJson(rep["track"]);
           std::printf(
               "track: %.1f %% of the mission tracked, %zu lost interval(s), %d recover%s\n",
               track.tracked_pct, track.lost_intervals.size(), track.recoveries,
               track.recoveries == 1 ? "y" : "ies");
           if (!track.ok()) {
             std::fprintf(
                 stderr,
                 "waterline-cli: warning: only %.1f %% of the mission was tracked (min_tracked_pct "
                 "= %.0f %%); the model covers part of the survey only. Lost:",
                 track.tracked_pct, track.min_tracked_pct);
             for (const auto& l : track.lost_intervals)
               std::fprintf(stderr, " %.1f-%.1f s (%s)", l.start_s, l.end_s, l.reason.c_str());
             std::fprintf(stderr, "\n");
             return static_cast<int>(wl::cli::kFailed);
           }
         }
         return 0;
       };
     }});

}  // namespace
