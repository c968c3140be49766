// waterline-cli demo: the README's main job without a display. Simulates the demo
// mission on first use (user cache directory), reconstructs it offline, evaluates the
// result against the simulator's ground truth and prints where everything went.
#include <cstdio>
#include <iostream>
#include <memory>

#include "app/cli/command_registry.hpp"
#include "app/cli/parameter_options.hpp"
#include "core/eval/evaluation.hpp"
#include "core/eval/metrics_json.hpp"
#include "core/pipeline/demo.hpp"
#include "core/pipeline/pipeline.hpp"

namespace {

struct Options {
  std::string out;
};

const bool registered = wl::cli::registerCommand(
    {"demo", "Simulate the demo jetty mission (first use), reconstruct and evaluate it",
     [](CLI::App& sub) -> wl::cli::Runner {
       auto opt = std::make_shared<Options>();
       sub.add_option("--out", opt->out, "output directory (default: the user cache directory)");
       auto params = wl::cli::addParameterOptions(sub);
       return [opt, params] {
         auto& progress = wl::cli::progress();
         const std::filesystem::path mission = wl::demo::ensureMission(progress);
         std::printf("demo mission: %s\n", mission.c_str());
         wl::ReconstructOptions ro;
         ro.input = mission;
         ro.out_dir = opt->out.empty() ? wl::demo::resultDir() : std::filesystem::path(opt->out);
         ro.mode = wl::modeFromName("offline");
         ro.params = params->resolve();
         const wl::ReconstructResult r = wl::reconstruct(ro, progress);
         for (const auto& s : r.stages)
           std::printf("%-16s %s %8.2f s\n", s.name.c_str(), s.cached ? "cached" : "ran   ",
                       s.wall_s);
         progress.setStage("evaluate");
         const wl::Evaluation ev =
             wl::evaluateDirectories(ro.out_dir, mission, wl::EvaluationParams{}, progress);
         wl::writeMetricsJson(ro.out_dir / "metrics.json", ev);
         const nlohmann::json m = wl::metricsJson(ev);
         auto num = [&](const char* k) {
           return m.contains(k) && m[k].is_number() ? m[k].get<double>() : -1.0;
         };
         std::printf(
             "against the ground truth: ATE RMSE %.3f m (%.2f %% of path), accuracy p95 %.3f m"
             " (surface from %s)\n",
             num("ate_rmse_m"), num("ate_rmse_pct"), num("mesh_accuracy_p95_m"),
             ev.mesh_source.c_str());
         // The two completeness figures differ by what no sensor could see from the kayak's
         // path (docs/metrics.md): the model can only be complete where the sensors looked.
         std::printf(
             "completeness: %.1f %% of the surface the sensors observed; %.1f %% of the whole"
             " structure, of which the sensors observed %.1f %% (faces turned away from the path"
             " and hidden behind others stay unseen)\n",
             num("mesh_completeness_observed_pct"), num("mesh_completeness_pct"),
             num("observed_pct"));
         std::printf(
             "reconstruction: %s (trajectory.tum, map.ply, dense.ply, report.json, metrics.json)\n",
             std::filesystem::absolute(ro.out_dir).c_str());
         std::printf("open it in the GUI: waterline %s\n", mission.c_str());
         wl::cli::reportThirdPartyLog(ro.out_dir / wl::kThirdPartyLogFile);
         return 0;
       };
     }});

}  // namespace
