#pragma once
// Deterministic random numbers for the simulator. std:: distributions are not
// guaranteed to give the same numbers across standard libraries, so the
// distributions here are our own formulas on top of the raw 64-bit generators:
//  - Rng: std::mt19937_64 (its output sequence is fixed by the C++ standard) for the
//    sequential parts (scene parameters, sea state, vehicle);
//  - counterUniform/counterNormal: a stateless hash (SplitMix64 finaliser) of
//    (seed, stream, index), so per-ray noise does not depend on thread scheduling.
#include <cstdint>
#include <random>

namespace wl::sim {

// SplitMix64 finaliser (Steele, Lea, Flood 2014): a bijective 64-bit mixer.
std::uint64_t mix64(std::uint64_t x);

// 53 random bits to a double in [0, 1).
inline double unitFromBits(std::uint64_t bits) {
  return static_cast<double>(bits >> 11) * (1.0 / 9007199254740992.0);
}

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(mix64(seed)) {}
  std::uint64_t bits() { return engine_(); }
  double uniform() { return unitFromBits(engine_()); }  // [0, 1)
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  double normal();  // Box-Muller, N(0, 1)
  double normal(double mean, double sigma) { return mean + sigma * normal(); }
  // A derived, independent generator (for one sub-system), so adding draws in one
  // sub-system does not shift the numbers of another.
  Rng fork(std::uint64_t stream) { return Rng(mix64(bits() ^ mix64(stream))); }

 private:
  std::mt19937_64 engine_;
  bool has_spare_ = false;
  double spare_ = 0;
};

// Stateless noise keyed by (seed, stream, index): uniform in [0, 1) and N(0, 1).
double counterUniform(std::uint64_t seed, std::uint64_t stream, std::uint64_t index);
double counterNormal(std::uint64_t seed, std::uint64_t stream, std::uint64_t index);

}  // namespace wl::sim
