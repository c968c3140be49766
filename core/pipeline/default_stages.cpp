// The stages of a standard reconstruction, in execution order; see
// core/pipeline/stage.hpp for adding one.
#include "core/pipeline/mesh_stage.hpp"
#include "core/pipeline/occupancy_stage.hpp"
#include "core/pipeline/refinement_stage.hpp"
#include "core/pipeline/registration_stage.hpp"
#include "core/pipeline/sonar_stage.hpp"
#include "core/pipeline/stage.hpp"

namespace wl {

std::vector<std::unique_ptr<Stage>> defaultStages() {
  std::vector<std::unique_ptr<Stage>> s;
  s.push_back(std::make_unique<RegistrationStage>());
  s.push_back(std::make_unique<RefinementStage>());  // offline: trajectory refinement
  s.push_back(std::make_unique<SonarStage>());       // combined: Algorithm 3
  s.push_back(std::make_unique<DenseStage>());
  s.push_back(std::make_unique<OccupancyStage>());        // Algorithm 2 line 10
  s.push_back(std::make_unique<OccupancyExportStage>());  // threshold: occupancy.ply / .bt
  s.push_back(std::make_unique<MeshStage>());             // mesh.ply
  return s;
}

}  // namespace wl
