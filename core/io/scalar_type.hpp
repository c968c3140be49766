#pragma once
// Scalar types of binary point records (PCD TYPE/SIZE, PLY property types) and a
// loader that converts one stored value to float, swapping bytes for big-endian data.
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <optional>

namespace wl {

static_assert(std::endian::native == std::endian::little,
              "Waterline's readers assume a little-endian host");

enum class ScalarType : std::uint8_t { I8, U8, I16, U16, I32, U32, I64, U64, F32, F64 };

constexpr int scalarSize(ScalarType t) {
  switch (t) {
    case ScalarType::I8:
    case ScalarType::U8:
      return 1;
    case ScalarType::I16:
    case ScalarType::U16:
      return 2;
    case ScalarType::I32:
    case ScalarType::U32:
    case ScalarType::F32:
      return 4;
    case ScalarType::I64:
    case ScalarType::U64:
    case ScalarType::F64:
      return 8;
  }
  return 0;
}

template <class T>
inline T loadAs(const char* p, bool swap) {
  T v;
  if (!swap) {
    std::memcpy(&v, p, sizeof(T));
    return v;
  }
  char b[sizeof(T)];
  for (std::size_t k = 0; k < sizeof(T); ++k) b[k] = p[sizeof(T) - 1 - k];
  std::memcpy(&v, b, sizeof(T));
  return v;
}

// The value at p as float (integers converted by value).
inline float loadScalar(ScalarType t, const char* p, bool swap = false) {
  switch (t) {
    case ScalarType::I8:
      return static_cast<float>(loadAs<std::int8_t>(p, false));
    case ScalarType::U8:
      return static_cast<float>(loadAs<std::uint8_t>(p, false));
    case ScalarType::I16:
      return static_cast<float>(loadAs<std::int16_t>(p, swap));
    case ScalarType::U16:
      return static_cast<float>(loadAs<std::uint16_t>(p, swap));
    case ScalarType::I32:
      return static_cast<float>(loadAs<std::int32_t>(p, swap));
    case ScalarType::U32:
      return static_cast<float>(loadAs<std::uint32_t>(p, swap));
    case ScalarType::I64:
      return static_cast<float>(loadAs<std::int64_t>(p, swap));
    case ScalarType::U64:
      return static_cast<float>(loadAs<std::uint64_t>(p, swap));
    case ScalarType::F32:
      return loadAs<float>(p, swap);
    case ScalarType::F64:
      return static_cast<float>(loadAs<double>(p, swap));
  }
  return 0.0f;
}

// A float as int64, truncated; INT64_MIN, which every caller's range check refuses, for a
// NaN or a value beyond int64 (converting those is undefined behaviour).
inline std::int64_t floatToInteger(double v) {
  if (!(v > -9.2e18 && v < 9.2e18)) return INT64_MIN;
  return static_cast<std::int64_t>(v);
}

// A per-vertex byte (PLY `source`: 0 LiDAR, 1 sonar) from its value; nullopt unless the
// value is an integer 0-255.
inline std::optional<std::uint8_t> byteValue(float v) {
  if (!(v >= 0 && v <= 255 && v == std::floor(v))) return std::nullopt;
  return static_cast<std::uint8_t>(v);
}

// The value at p as a 64-bit integer (for PLY list counts and vertex indices).
inline std::int64_t loadInteger(ScalarType t, const char* p, bool swap = false) {
  switch (t) {
    case ScalarType::I8:
      return loadAs<std::int8_t>(p, false);
    case ScalarType::U8:
      return loadAs<std::uint8_t>(p, false);
    case ScalarType::I16:
      return loadAs<std::int16_t>(p, swap);
    case ScalarType::U16:
      return loadAs<std::uint16_t>(p, swap);
    case ScalarType::I32:
      return loadAs<std::int32_t>(p, swap);
    case ScalarType::U32:
      return loadAs<std::uint32_t>(p, swap);
    case ScalarType::I64:
      return loadAs<std::int64_t>(p, swap);
    case ScalarType::U64:
      return static_cast<std::int64_t>(loadAs<std::uint64_t>(p, swap));
    case ScalarType::F32:
      return floatToInteger(loadAs<float>(p, swap));
    case ScalarType::F64:
      return floatToInteger(loadAs<double>(p, swap));
  }
  return 0;
}

}  // namespace wl
