// waterline-cli sweep INPUT --dt-s 0.1,0.5,1,2 --cell-size-m 0.18,0.3 --out DIR: registration
// for every combination, with cost and the trajectories' convergence as dt shrinks (seed
// paper Fig. 5), and the ATE when the mission has truth/. Writes DIR/sweep.json.
#include <cstdio>
#include <iostream>
#include <memory>

#include "app/cli/command_registry.hpp"
#include "app/cli/parameter_options.hpp"
#include "core/common/error.hpp"
#include "core/pipeline/sweep.hpp"

namespace {

struct Options {
  std::string input, out;
  std::vector<double> dt{0.1, 0.5, 1.0, 2.0};
  std::vector<double> cell{0.18, 0.3};
};

const bool registered = wl::cli::registerCommand(
    {"sweep", "Registration over several dt and cell sizes: cost and convergence (paper Fig. 5)",
     [](CLI::App& sub) -> wl::cli::Runner {
       auto opt = std::make_shared<Options>();
       sub.add_option("input", opt->input, "mission directory or folder of scans")->required();
       sub.add_option("--out", opt->out, "output directory (sweep.json, runs/)")->required();
       // The parameters dt_s and cell_size_m, several values each; --dt, --cell-size: aliases.
       sub.add_option("--dt-s,--dt", opt->dt, "temporal resolutions, s (comma separated)")
           ->delimiter(',')
           ->capture_default_str();
       sub.add_option("--cell-size-m,--cell-size", opt->cell, "cell sizes s, m (comma separated)")
           ->delimiter(',')
           ->capture_default_str();
       auto params = wl::cli::addParameterOptions(sub, {"dt_s", "cell_size_m"});
       return [opt, params] {
         wl::SweepOptions so;
         so.input = opt->input;
         so.out_dir = opt->out;
         so.params = params->resolve();
         so.dt_s = opt->dt;
         so.cell_size_m = opt->cell;
         const auto j = wl::runSweep(so, wl::cli::progress());
         std::printf("%-14s %8s %6s %6s %12s %10s\n", "run", "wall_s", "used", "rej", "diff_fin_m",
                     "ate_%");
         for (const auto& r : j["runs"]) {
           std::printf(
               "%-14s %8.2f %6d %6d %12.4f %10s\n", r["name"].get<std::string>().c_str(),
               r["wall_s"].get<double>(), r["scans_used"].get<int>(),
               r["scans_rejected"].get<int>(), r["diff_to_finest_dt"]["rms_m"].get<double>(),
               r.contains("ate") ? std::to_string(r["ate"]["rmse_pct"].get<double>()).c_str()
                                 : "-");
         }
         std::printf("wrote %s\n", (std::filesystem::path(opt->out) / "sweep.json").c_str());
         return 0;
       };
     }});

}  // namespace
