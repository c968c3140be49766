// Links every core module and touches symbols from the lowest layers, so that its
// dynamic dependencies are the link closure of waterline::core.
#include <iostream>

#include "core/common/version.hpp"
#include "core/geometry/point_cloud.hpp"

int main() {
  wl::PointCloud c;
  c.points.emplace_back(1.f, 2.f, 3.f);
  std::cout << wl::kVersion << " " << c.bounds().size().norm() << "\n";
  return 0;
}
