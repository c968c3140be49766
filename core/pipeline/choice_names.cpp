#include "core/pipeline/choice_names.hpp"

#include "core/common/error.hpp"

namespace wl {

const char* icpMetricName(IcpMetric m) {
  switch (m) {
    case IcpMetric::PointToPoint:
      return "point_to_point";
    case IcpMetric::PointToPlane:
      return "point_to_plane";
    case IcpMetric::PlaneToPlane:
      return "plane_to_plane";
  }
  return "?";
}

IcpMetric icpMetricFromName(const std::string& name) {
  for (IcpMetric m : {IcpMetric::PointToPoint, IcpMetric::PointToPlane, IcpMetric::PlaneToPlane})
    if (name == icpMetricName(m)) return m;
  throw UsageError("unknown ICP metric '" + name + "'");
}

const char* robustKernelName(RobustKernel k) {
  switch (k) {
    case RobustKernel::None:
      return "none";
    case RobustKernel::Huber:
      return "huber";
    case RobustKernel::Cauchy:
      return "cauchy";
  }
  return "?";
}

RobustKernel robustKernelFromName(const std::string& name) {
  for (RobustKernel k : {RobustKernel::None, RobustKernel::Huber, RobustKernel::Cauchy})
    if (name == robustKernelName(k)) return k;
  throw UsageError("unknown robust kernel '" + name + "'");
}

const char* refinementMethodName(RefinementMethod m) {
  return m == RefinementMethod::MapReRegistration ? "map" : "pose_graph";
}

RefinementMethod refinementMethodFromName(const std::string& name) {
  if (name == "map") return RefinementMethod::MapReRegistration;
  if (name == "pose_graph") return RefinementMethod::PoseGraph;
  throw UsageError("unknown refinement method '" + name + "'");
}

}  // namespace wl
