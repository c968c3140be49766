// waterline-cli simulate: writes a synthetic mission with ground truth (core/sim,
// docs/sim.md) and prints what it produced and how fast.
#include <tbb/global_control.h>

#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "app/cli/command_registry.hpp"
#include "core/common/error.hpp"
#include "core/sim/simulator.hpp"

namespace {

struct Options {
  wl::sim::SimOptions sim;
  std::string sonar = "on";
  int threads = 0;
};

const bool registered = wl::cli::registerCommand(
    {"simulate", "Write a synthetic mission (jetty, platform or boat) with ground truth",
     [](CLI::App& sub) -> wl::cli::Runner {
       auto opt = std::make_shared<Options>();
       sub.add_option("--scene", opt->sim.scene, "Scene: jetty, platform or boat")
           ->check(CLI::IsMember({"jetty", "platform", "boat"}))
           ->default_val("jetty");
       sub.add_option("--sea", opt->sim.sea,
                      "Sea state: calm, moderate or rough (currents, waves, ship wakes and "
                      "the kayak's turn-rate limit; docs/sim.md)")
           ->check(CLI::IsMember(wl::sim::seaStateNames()))
           ->default_val(wl::sim::kDefaultSeaState);
       sub.add_option("--duration", opt->sim.duration_s, "Mission length in seconds")->required();
       sub.add_option("--seed", opt->sim.seed, "Random seed (same seed, same bytes)")
           ->default_val(1);
       sub.add_option("--sonar", opt->sonar, "Simulate the sonar: on or off")
           ->check(CLI::IsMember({"on", "off"}))
           ->default_val("on");
       sub.add_option("--rate-hz", opt->sim.lidar_rate_hz, "LiDAR revolutions per second")
           ->default_val(10.0);
       sub.add_option("--sonar-rate-hz", opt->sim.sonar_rate_hz, "Sonar pings per second")
           ->default_val(15.0);
       sub.add_option("--azimuth-steps", opt->sim.azimuth_steps,
                      "LiDAR firings per revolution (64 rays each)")
           ->default_val(4000);
       sub.add_option("--threads", opt->threads, "Worker threads (0: all cores)")->default_val(0);
       sub.add_option("--out", opt->sim.out,
                      "Output mission folder (new, empty or a previous mission)")
           ->required();
       return [opt] {
         if (opt->threads < 0) throw wl::UsageError("simulate: --threads must be >= 0");
         opt->sim.sonar = opt->sonar == "on";
         std::optional<tbb::global_control> limit;
         if (opt->threads > 0)
           limit.emplace(tbb::global_control::max_allowed_parallelism,
                         static_cast<std::size_t>(opt->threads));
         const wl::sim::SimSummary s = wl::sim::simulateMission(opt->sim, wl::cli::progress());
         std::printf("mission written to %s\n", opt->sim.out.string().c_str());
         std::printf("  scans            %zu (%.1f Hz), LiDAR rays %.1f M\n", s.scans,
                     opt->sim.lidar_rate_hz, s.lidar_rays / 1e6);
         std::printf("  ray casting      %.1f s, %.2f M rays/s\n", s.lidar_seconds,
                     s.rays_per_second / 1e6);
         std::printf("  points per scan  min %zu / median %zu / max %zu\n", s.points_min,
                     s.points_median, s.points_max);
         std::printf("  empty scans      %zu (fewer than 0.5 %% of rays returned)\n",
                     s.empty_scans);
         std::printf("  spurious water   %zu points\n", s.spurious_points);
         std::printf("  sonar pings      %zu (%.0f rays)\n", s.pings,
                     static_cast<double>(s.sonar_rays));
         std::printf("  sea state        %s: mean current %.2f m/s, %zu ship wakes\n",
                     s.sea_state.c_str(), s.current_mean_mps, s.wakes);
         std::printf(
             "  vehicle          %.1f m driven, max cross-track %.2f m, max roll %.1f deg, "
             "max tilt (roll and pitch) %.1f deg\n",
             s.path_length_m, s.max_cross_track_m, s.max_roll_deg, s.max_tilt_deg);
         std::printf(
             "  observed surface %zu points (first hit per 5 cm cube, truth/observed.ply), "
             "%.2f s\n",
             s.observed_points, s.observed_seconds);
         std::printf("  wall time        %.1f s\n", s.wall_seconds);
         return 0;
       };
     }});

}  // namespace
