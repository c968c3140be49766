#include "core/sonar/detector_factory.hpp"

#include "core/common/error.hpp"
#include "core/sonar/beam_detector.hpp"
#include "core/sonar/cfar.hpp"
#include "core/sonar/region_filter.hpp"

namespace wl::sonar {

namespace {
// regions_pfa when RegionFilterParams::pfa is left at 0 (the paper's threshold).
constexpr double kRegionsPfaDefault = 1e-4;
}  // namespace

const std::vector<std::string>& detectorNames() {
  static const std::vector<std::string> names = {"regions", "regions_first", "regions_pfa",
                                                 "cfar_ca", "cfar_so",       "cfar_go",
                                                 "cfar_os", "edge",          "peak"};
  return names;
}

std::unique_ptr<Detector> makeDetector(const std::string& name, const DetectorParams& params) {
  if (name == "regions" || name == "regions_first" || name == "regions_pfa") {
    RegionFilterParams p = params.regions;
    p.first_return = name == "regions_first";
    if (name == "regions_pfa" && !(p.pfa > 0)) p.pfa = kRegionsPfaDefault;
    if (name != "regions_pfa") p.pfa = 0;
    return std::make_unique<RegionFilterDetector>(p);
  }
  const struct {
    const char* name;
    CfarKind kind;
  } cfar[] = {{"cfar_ca", CfarKind::CellAveraging},
              {"cfar_so", CfarKind::SmallestOf},
              {"cfar_go", CfarKind::GreatestOf},
              {"cfar_os", CfarKind::OrderedStatistic}};
  for (const auto& c : cfar)
    if (name == c.name) {
      CfarParams p = params.cfar;
      p.kind = c.kind;
      return std::make_unique<CfarDetector>(p);
    }
  if (name == "edge" || name == "peak") {
    BeamParams p = params.beam;
    p.peak = name == "peak";
    return std::make_unique<BeamDetector>(p);
  }
  std::string known;
  for (const auto& n : detectorNames()) known += (known.empty() ? "" : ", ") + n;
  throw UsageError("unknown sonar detector \"" + name + "\" (known: " + known + ")");
}

}  // namespace wl::sonar
