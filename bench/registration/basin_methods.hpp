#pragma once
// The methods bench_basin runs from every start: ours (this file's table); Open3D's are in
// basin_open3d.py.
#include <functional>
#include <string>
#include <vector>

#include "bench/registration/basin_problems.hpp"

namespace wl::basin {

using MethodFn = std::function<Pose(const BasinPair&, const Start&)>;
struct Method {
  std::string name;
  std::string description;
  MethodFn run;
};

// Our methods. Each is (pair, start) -> estimated source -> target pose; the table row
// reports it for every bound.
const std::vector<Method>& methods();

}  // namespace wl::basin
