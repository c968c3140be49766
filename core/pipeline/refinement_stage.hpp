#pragma once
// Stage "refinement" (offline and combined modes): the pose graph over the map scans of
// the registration stage (core/mapping/offline_refinement.hpp). Its folder holds the same
// files as the registration stage's (trajectory.tum, map.ply, registration.json) with the
// refined poses, so every later stage reads them alike (loadRegistrationFiles). With
// refine_trajectory off, or poses given by trajectory_file, it passes the poses through.
#include "core/mapping/offline_refinement.hpp"
#include "core/pipeline/stage.hpp"

namespace wl {

// refine_method, refine_loop_radius_m, refine_loop_neighbours; the rest at the struct's
// defaults (which the parameter table's rows read).
RefinementParams refinementParamsFrom(const ParameterSet& p);

class RefinementStage : public Stage {
 public:
  std::string name() const override { return kStageRefinement; }
  std::vector<std::string> inputs(ReconstructMode) const override { return {kStageRegistration}; }
  bool runsIn(ReconstructMode m, const ParameterSet&) const override {
    return m != ReconstructMode::Online;
  }
  std::vector<std::string> outputs() const override { return {"trajectory.tum", "map.ply"}; }
  nlohmann::json run(StageContext& ctx) override;
};

}  // namespace wl
