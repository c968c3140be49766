#include "core/io/atomic_file.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <random>
#include <system_error>

#include "core/common/error.hpp"

namespace wl {
namespace {

std::string randomSuffix() {
  static thread_local std::mt19937_64 rng{std::random_device{}() ^
                                          static_cast<std::uint64_t>(::getpid())};
  static const char* digits = "0123456789abcdefghijklmnopqrstuvwxyz";
  std::string s(6, '0');
  for (auto& ch : s) ch = digits[rng() % 36];
  return s;
}

}  // namespace

AtomicFile::AtomicFile(std::filesystem::path target) : target_(std::move(target)) {
  if (target_.empty()) throw UsageError("AtomicFile: empty output path");
  const auto dir = target_.has_parent_path() ? target_.parent_path() : std::filesystem::path(".");
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec))
    throw Error(target_.string() + ": cannot write: folder " + dir.string() + " does not exist");
  for (int attempt = 0; attempt < 16; ++attempt) {
    temp_ = target_;
    temp_ += ".tmp-" + randomSuffix();
    if (std::filesystem::exists(temp_, ec)) continue;
    out_.open(temp_, std::ios::binary | std::ios::trunc);
    if (out_) return;
    break;
  }
  throw Error(target_.string() + ": cannot create temporary file " + temp_.string() + ": " +
              std::strerror(errno));
}

std::ostream& AtomicFile::stream() { return out_; }

void AtomicFile::commit() {
  if (committed_) return;
  out_.flush();
  const bool ok = static_cast<bool>(out_);
  out_.close();
  if (!ok || out_.fail()) {
    std::error_code ec;
    std::filesystem::remove(temp_, ec);
    throw Error(target_.string() + ": write failed (disk full or I/O error)");
  }
  std::error_code ec;
  std::filesystem::rename(temp_, target_, ec);
  if (ec) {
    std::filesystem::remove(temp_, ec);
    throw Error(target_.string() + ": cannot rename temporary file into place: " + ec.message());
  }
  committed_ = true;
}

AtomicFile::~AtomicFile() {
  if (committed_) return;
  if (out_.is_open()) out_.close();
  std::error_code ec;
  std::filesystem::remove(temp_, ec);
}

}  // namespace wl
