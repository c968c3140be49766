// One libFuzzer target: the reader entry point WL_FUZZ_TARGET (fuzz/entries), built once
// per target by fuzz/CMakeLists.txt.
#include <cstdio>
#include <cstdlib>

#include "fuzz/entries/reader_entries.hpp"

namespace {

const wl::fuzz::Target& target() {
  static const wl::fuzz::Target* t = [] {
    const wl::fuzz::Target* found = wl::fuzz::findTarget(WL_FUZZ_TARGET);
    if (!found) {
      std::fprintf(stderr, "no fuzz target \"%s\"\n", WL_FUZZ_TARGET);
      std::abort();
    }
    return found;
  }();
  return *t;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, std::size_t size) {
  return wl::fuzz::runOrAbort(target(), data, size);
}
