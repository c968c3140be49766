#include "core/sim/rng.hpp"

#include <cmath>

namespace wl::sim {

std::uint64_t mix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

double Rng::normal() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  // Box-Muller transform; 1 - u keeps the logarithm finite.
  const double u1 = 1.0 - uniform();
  const double u2 = uniform();
  const double r = std::sqrt(-2.0 * std::log(u1));
  const double a = 2.0 * M_PI * u2;
  spare_ = r * std::sin(a);
  has_spare_ = true;
  return r * std::cos(a);
}

namespace {
std::uint64_t key(std::uint64_t seed, std::uint64_t stream, std::uint64_t index) {
  return mix64(mix64(seed ^ 0x5bd1e995ULL) ^ mix64(stream * 0x2545F4914F6CDD1DULL) ^ index);
}
}  // namespace

double counterUniform(std::uint64_t seed, std::uint64_t stream, std::uint64_t index) {
  return unitFromBits(mix64(key(seed, stream, index)));
}

double counterNormal(std::uint64_t seed, std::uint64_t stream, std::uint64_t index) {
  const std::uint64_t k = key(seed, stream, index);
  const double u1 = 1.0 - unitFromBits(mix64(k));
  const double u2 = unitFromBits(mix64(k ^ 0xd6e8feb86659fd93ULL));
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

}  // namespace wl::sim
