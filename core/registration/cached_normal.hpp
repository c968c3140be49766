#pragma once
// A plane normal computed on first use and cached in a (state, normal) slot, safe when
// many ICP threads ask at once: state 0 = not computed, 1 = being computed, 2 = plane,
// 3 = no plane (read through std::atomic_ref). Two threads may both compute; the first
// to claim the slot stores its result, which is the same value.
#include <Eigen/Core>
#include <atomic>
#include <cstdint>

namespace wl {

template <class Compute>
bool cachedNormal(std::uint8_t& state_byte, Eigen::Vector3f& slot, Eigen::Vector3f* normal,
                  Compute&& compute) {
  std::atomic_ref<std::uint8_t> state(state_byte);
  const std::uint8_t s = state.load(std::memory_order_acquire);
  if (s >= 2) {
    *normal = slot;
    return s == 2;
  }
  Eigen::Vector3f n;
  const bool ok = compute(&n);
  std::uint8_t expected = 0;
  if (state.compare_exchange_strong(expected, 1, std::memory_order_acq_rel)) {
    slot = ok ? n : Eigen::Vector3f::Zero();
    state.store(ok ? 2 : 3, std::memory_order_release);
  }
  if (ok) *normal = n;
  return ok;
}

}  // namespace wl
