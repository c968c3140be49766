#pragma once
// The entry points through which the fuzzers (fuzz/) and the regression suite
// (tests/fuzz) feed bytes to every reader of outside data (docs/reliability.md). Each
// target reads the bytes as one file of its format, in memory, through the reader's own
// public entry point, and reports whether the reader accepted or refused them. Refusal
// is the InputError the reader throws, which must name the input; anything else thrown
// (UsageError, std::bad_alloc, a library's exception, an InputError naming no file) is a
// bug and propagates, as do crashes, hangs and unbounded allocation, which the fuzzer's
// sanitizers and limits catch.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>

namespace wl::fuzz {

struct Outcome {
  bool refused = false;
  std::string error;  // the InputError's message when refused
};

struct Target {
  std::string_view name;  // fuzz_<name>, tests/fuzz_regressions/<name>/
  std::string_view what;  // the reader(s) it drives
  std::size_t max_len;    // the fuzzer's -max_len: the largest input worth trying
  Outcome (*run)(const std::uint8_t* data, std::size_t size);
};

// Every target, in a fixed order.
std::span<const Target> targets();
// The target of that name, or nullptr.
const Target* findTarget(std::string_view name);

// For LLVMFuzzerTestOneInput: runs the target and aborts (a crash for libFuzzer, which
// saves the input) when it throws anything but a refusal.
int runOrAbort(const Target& target, const std::uint8_t* data, std::size_t size);

}  // namespace wl::fuzz
