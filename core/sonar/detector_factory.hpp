#pragma once
// Detectors by name (docs/sonar.md "Detection"), so the harness and the pipeline choose
// one by a string. The name picks the family and the variant; params hold the rest (the
// variant fields the name implies, e.g. CfarParams::kind, are overridden by the name).
#include <memory>
#include <string>
#include <vector>

#include "core/sonar/detection.hpp"
#include "core/sonar/detector_params.hpp"

namespace wl::sonar {

// regions, regions_first, regions_pfa (the seed paper's filter, Sec. 4.3); cfar_ca,
// cfar_so, cfar_go, cfar_os; edge, peak. regions_pfa takes RegionFilterParams::pfa, 1e-4
// when that is 0.
// The pipeline's default (parameter sonar_detector): the best of the harness
// (docs/sonar.md "Detection").
inline constexpr const char* kDefaultDetector = "cfar_ca";
const std::vector<std::string>& detectorNames();
// Throws UsageError listing the known names when `name` is not one of them.
std::unique_ptr<Detector> makeDetector(const std::string& name, const DetectorParams& params = {});

}  // namespace wl::sonar
