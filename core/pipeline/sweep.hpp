#pragma once
// `waterline-cli sweep`: registration (Algorithm 1) for every combination of dt and cell
// size, with each run's cost and how its trajectory differs from the finest-dt one of the
// same cell size and from the next finer dt (the seed paper's Fig. 5: the trajectories
// form a Cauchy sequence as dt -> 0), plus the ATE when the mission has truth/.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <vector>

#include "core/common/progress.hpp"
#include "core/pipeline/parameter_set.hpp"

namespace wl {

struct SweepOptions {
  std::filesystem::path input, out_dir;
  ParameterSet params;              // everything but dt_s and cell_size_m
  std::vector<double> dt_s;         // e.g. 0.1, 0.5, 1, 2
  std::vector<double> cell_size_m;  // e.g. 0.18, 0.3
};

// Writes OUT/runs/dt<dt>_s<s>/trajectory.tum per run and OUT/sweep.json (returned).
nlohmann::json runSweep(const SweepOptions& options, Progress& progress);

}  // namespace wl
