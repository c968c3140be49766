// The stages of a standard reconstruction, in execution order. Later stages plug in
// here (occupancy, occupancy_export, mesh, sonar): see core/pipeline/stage.hpp.
#include "core/pipeline/registration_stage.hpp"
#include "core/pipeline/stage.hpp"

namespace wl {

std::vector<std::unique_ptr<Stage>> defaultStages() {
  std::vector<std::unique_ptr<Stage>> s;
  s.push_back(std::make_unique<RegistrationStage>());
  s.push_back(std::make_unique<DenseStage>());
  return s;
}

}  // namespace wl
