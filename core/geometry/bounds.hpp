#pragma once
#include <Eigen/Core>
#include <limits>

namespace wl {

struct Bounds3f {
  Eigen::Vector3f min = Eigen::Vector3f::Constant(std::numeric_limits<float>::infinity());
  Eigen::Vector3f max = Eigen::Vector3f::Constant(-std::numeric_limits<float>::infinity());

  bool valid() const { return (min.array() <= max.array()).all(); }
  void extend(const Eigen::Vector3f& p) {
    min = min.cwiseMin(p);
    max = max.cwiseMax(p);
  }
  void extend(const Bounds3f& b) {
    if (!b.valid()) return;
    extend(b.min);
    extend(b.max);
  }
  Eigen::Vector3f size() const {
    return valid() ? Eigen::Vector3f(max - min) : Eigen::Vector3f::Zero();
  }
  Eigen::Vector3f center() const { return 0.5f * (min + max); }
};

}  // namespace wl
