#include "core/pipeline/refinement_stage.hpp"

#include <filesystem>

#include "core/io/ply.hpp"
#include "core/io/tum.hpp"
#include "core/mapping/offline_refinement.hpp"
#include "core/pipeline/choice_names.hpp"
#include "core/pipeline/registration_stage.hpp"

namespace wl {
namespace fs = std::filesystem;
using nlohmann::json;

RefinementParams refinementParamsFrom(const ParameterSet& params) {
  RefinementParams p;
  p.method = refinementMethodFromName(params.getString("refine_method"));
  p.loop_radius_m = params.getDouble("refine_loop_radius_m");
  p.loop_neighbours = params.getInt("refine_loop_neighbours");
  p.map_prior_sigma_m = params.getDouble("refine_prior_sigma_m");
  return p;
}

json RefinementStage::run(StageContext& ctx) {
  const fs::path from = ctx.upstream(kStageRegistration).dir;
  const RegistrationFiles reg = loadRegistrationFiles(from);
  fs::copy_file(from / "registration.json", ctx.dir / "registration.json");
  const bool given = !ctx.params.getString("trajectory_file").empty();
  if (!ctx.params.getBool("refine_trajectory") || given) {
    fs::copy_file(from / "trajectory.tum", ctx.dir / "trajectory.tum");
    fs::copy_file(from / "map.ply", ctx.dir / "map.ply");
    return {{"refined", false}, {"reason", given ? "trajectory_file" : "refine_trajectory is off"}};
  }
  const RegistrationParams rp = registrationParamsFrom(ctx.params);
  const RefinementParams p = refinementParamsFrom(ctx.params);
  std::vector<bool> in_map(reg.trajectory.size(), true);
  std::vector<bool> tracked(reg.scans_available, false);
  for (const auto& s : reg.scans)
    if (s.status == ScanStatus::Tracked && s.index < tracked.size()) tracked[s.index] = true;
  for (std::size_t k = 0; k < reg.trajectory.size(); ++k) in_map[k] = !tracked[reg.used_indices[k]];
  const RefinementResult r =
      refineTrajectory(ctx.scans, reg.trajectory, reg.used_indices, in_map, rp, p, ctx.progress);
  writeTum(ctx.dir / "trajectory.tum", r.trajectory);
  if (r.map.empty())
    fs::copy_file(from / "map.ply", ctx.dir / "map.ply");
  else
    writePlyCloud(ctx.dir / "map.ply", r.map);
  return toJson(r);
}

}  // namespace wl
