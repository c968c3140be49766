#pragma once
// The names the parameter table gives the core's enums (its Choice values), both ways:
// the stages turn a name into the enum, the table writes a struct's default as its name.
#include <string>

#include "core/mapping/offline_refinement.hpp"
#include "core/registration/icp.hpp"

namespace wl {

// "point_to_point" | "point_to_plane" | "plane_to_plane"
const char* icpMetricName(IcpMetric m);
IcpMetric icpMetricFromName(const std::string& name);  // UsageError for any other name
// "none" | "huber" | "cauchy"
const char* robustKernelName(RobustKernel k);
RobustKernel robustKernelFromName(const std::string& name);
// "pose_graph" | "map"
const char* refinementMethodName(RefinementMethod m);
RefinementMethod refinementMethodFromName(const std::string& name);

}  // namespace wl
