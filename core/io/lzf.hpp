#pragma once
// LZF (Marc Lehmann's liblzf format), the codec of PCD's DATA binary_compressed.
// Our own implementation of the published format: a control byte < 32 starts a run of
// ctrl+1 literal bytes; otherwise len = ctrl >> 5 (7 = read one more length byte) and a
// back-reference of len + 2 bytes at distance ((ctrl & 31) << 8 | next) + 1.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace wl {

struct LzfError {
  std::size_t input_offset = 0;  // offset in the compressed input where decoding failed
  std::string what;
};

// Decodes exactly `out_size` bytes into `out` (resized). Returns an error (never throws,
// never reads or writes out of bounds) on corrupt input or a size mismatch, and before
// allocating anything when out_size is more than in_size can expand to (88x).
std::optional<LzfError> lzfDecompress(const std::uint8_t* in, std::size_t in_size,
                                      std::vector<std::uint8_t>& out, std::size_t out_size);

// Compresses (hash-chain-free greedy matcher, 8 KiB window). Always succeeds.
std::vector<std::uint8_t> lzfCompress(const std::uint8_t* in, std::size_t in_size);

}  // namespace wl
