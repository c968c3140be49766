#include "core/io/lzf.hpp"

#include <algorithm>
#include <cstring>

namespace wl {

namespace {
// The most output one input byte can give: a 3-byte back-reference copies 264 bytes.
constexpr std::size_t kMaxExpansion = 264 / 3;
}  // namespace

std::optional<LzfError> lzfDecompress(const std::uint8_t* in, std::size_t in_size,
                                      std::vector<std::uint8_t>& out, std::size_t out_size) {
  // A declared size the input cannot produce is refused before anything is allocated.
  if (out_size / kMaxExpansion + (out_size % kMaxExpansion != 0) > in_size)
    return LzfError{0, "declared size " + std::to_string(out_size) + " bytes cannot come from " +
                           std::to_string(in_size) + " compressed bytes (LZF expands at most " +
                           std::to_string(kMaxExpansion) + "x)"};
  out.resize(out_size);
  std::uint8_t* const o = out.data();
  std::size_t ip = 0, op = 0;
  while (ip < in_size) {
    const std::size_t ctrl_at = ip;
    std::size_t ctrl = in[ip++];
    if (ctrl < 32) {  // literal run of ctrl + 1 bytes
      const std::size_t len = ctrl + 1;
      if (ip + len > in_size)
        return LzfError{ctrl_at, "literal run past the end of the compressed data"};
      if (op + len > out_size)
        return LzfError{ctrl_at, "decompressed data longer than the declared size"};
      std::memcpy(o + op, in + ip, len);
      ip += len;
      op += len;
    } else {  // back-reference
      std::size_t len = ctrl >> 5;
      if (len == 7) {
        if (ip >= in_size) return LzfError{ctrl_at, "back-reference length byte missing"};
        len += in[ip++];
      }
      if (ip >= in_size) return LzfError{ctrl_at, "back-reference offset byte missing"};
      const std::size_t dist = ((ctrl & 0x1f) << 8) + in[ip++] + 1;
      len += 2;
      if (dist > op) return LzfError{ctrl_at, "back-reference before the start of the output"};
      if (op + len > out_size)
        return LzfError{ctrl_at, "decompressed data longer than the declared size"};
      const std::uint8_t* ref = o + op - dist;
      if (dist >= len) {
        std::memcpy(o + op, ref, len);
      } else {
        for (std::size_t k = 0; k < len; ++k) o[op + k] = ref[k];  // overlapping copy
      }
      op += len;
    }
  }
  if (op != out_size)
    return LzfError{in_size, "decompressed " + std::to_string(op) + " bytes, header declares " +
                                 std::to_string(out_size)};
  return std::nullopt;
}

std::vector<std::uint8_t> lzfCompress(const std::uint8_t* in, std::size_t n) {
  constexpr std::size_t kHashBits = 14;
  constexpr std::size_t kMaxDistance = 8192;                         // 13-bit offset
  constexpr std::size_t kMaxMatch = 264;                             // 7 + 255 + 2
  std::vector<std::uint32_t> table(std::size_t{1} << kHashBits, 0);  // position + 1, 0 = empty
  std::vector<std::uint8_t> out;
  out.reserve(n + n / 32 + 16);
  std::size_t lit_ctrl = 0, lit_len = 0;
  bool in_literal = false;
  std::size_t i = 0;
  while (i < n) {
    if (i + 2 < n) {
      const std::uint32_t v =
          (std::uint32_t{in[i]} << 16) | (std::uint32_t{in[i + 1]} << 8) | in[i + 2];
      const std::size_t h =
          ((v * 2654435761u) >> (32 - kHashBits)) & ((std::size_t{1} << kHashBits) - 1);
      const std::size_t ref1 = table[h];
      table[h] = static_cast<std::uint32_t>(i + 1);
      if (ref1 != 0) {
        const std::size_t r = ref1 - 1;
        const std::size_t off = i - r - 1;
        if (off < kMaxDistance && std::memcmp(in + r, in + i, 3) == 0) {
          const std::size_t max_len = std::min(n - i, kMaxMatch);
          std::size_t len = 3;
          while (len < max_len && in[r + len] == in[i + len]) ++len;
          in_literal = false;
          const std::size_t l = len - 2;
          if (l < 7) {
            out.push_back(static_cast<std::uint8_t>((off >> 8) | (l << 5)));
          } else {
            out.push_back(static_cast<std::uint8_t>((off >> 8) | (7u << 5)));
            out.push_back(static_cast<std::uint8_t>(l - 7));
          }
          out.push_back(static_cast<std::uint8_t>(off & 0xff));
          i += len;
          continue;
        }
      }
    }
    if (!in_literal || lit_len == 32) {
      lit_ctrl = out.size();
      out.push_back(0);
      lit_len = 0;
      in_literal = true;
    }
    out.push_back(in[i++]);
    out[lit_ctrl] = static_cast<std::uint8_t>(lit_len++);
  }
  return out;
}

}  // namespace wl
