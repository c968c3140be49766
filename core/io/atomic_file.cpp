#include "core/io/atomic_file.hpp"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <random>
#include <streambuf>
#include <system_error>
#include <vector>

#include "core/common/error.hpp"

namespace wl {
namespace fs = std::filesystem;

namespace {

std::string randomChars() {
  static thread_local std::mt19937_64 rng{std::random_device{}() ^
                                          static_cast<std::uint64_t>(::getpid())};
  static const char* digits = "0123456789abcdefghijklmnopqrstuvwxyz";
  std::string s(6, '0');
  for (auto& ch : s) ch = digits[rng() % 36];
  return s;
}

// The pid of "<prefix>.tmp-<pid>-..." (any prefix when it is empty), or 0 when the name
// is not such a temporary.
long tempOwner(const std::string& name, const std::string& prefix) {
  std::size_t at = 0;
  if (prefix.empty()) {
    at = name.find(".tmp-");
    if (at == std::string::npos) return 0;
    at += 5;
  } else {
    const std::string head = prefix + ".tmp-";
    if (name.compare(0, head.size(), head) != 0) return 0;
    at = head.size();
  }
  long pid = 0;
  std::size_t i = at;
  for (; i < name.size() && name[i] >= '0' && name[i] <= '9' && i - at < 10; ++i)
    pid = pid * 10 + (name[i] - '0');
  if (i == at || i >= name.size() || name[i] != '-') return 0;
  return pid;
}

bool processEnded(long pid) { return ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH; }

}  // namespace

Error writeFailure(const fs::path& target, const std::string& what, int err) {
  std::string reason = std::strerror(err);
  if (err == ENOSPC || err == EDQUOT)
    reason += " (disk full)";
  else if (err == EFBIG)
    reason += " (over the file size limit)";
  return Error(target.string() + ": " + what + " failed: " + reason +
               "; the previous file, if any, is unchanged");
}

std::string tempSuffix() { return ".tmp-" + std::to_string(::getpid()) + "-" + randomChars(); }

int removeStaleTemps(const fs::path& dir, const std::string& prefix) {
  constexpr int kMaxEntries = 512;  // see the header
  int removed = 0, seen = 0;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end && seen++ < kMaxEntries;
       it.increment(ec)) {
    const std::string name = it->path().filename().string();
    const long pid = tempOwner(name, prefix);
    if (pid <= 0 || pid == ::getpid() || !processEnded(pid)) continue;
    std::error_code rm;
    if (fs::remove_all(it->path(), rm) > 0 && !rm) ++removed;
  }
  return removed;
}

// An output buffer over a file descriptor that keeps the first write error's errno, so
// that commit() can say why (ENOSPC, EFBIG, EIO) instead of "the stream failed".
class AtomicFile::Buffer : public std::streambuf {
 public:
  explicit Buffer(int fd) : fd_(fd), data_(std::size_t{1} << 16) {
    setp(data_.data(), data_.data() + data_.size());
  }
  int error() const { return error_; }
  bool drain() {
    const bool ok = writeAll(pbase(), static_cast<std::size_t>(pptr() - pbase()));
    setp(data_.data(), data_.data() + data_.size());
    return ok;
  }

 protected:
  int_type overflow(int_type ch) override {
    if (!drain()) return traits_type::eof();
    if (!traits_type::eq_int_type(ch, traits_type::eof())) {
      *pptr() = traits_type::to_char_type(ch);
      pbump(1);
    }
    return traits_type::not_eof(ch);
  }
  std::streamsize xsputn(const char* s, std::streamsize n) override {
    if (n < static_cast<std::streamsize>(data_.size())) return std::streambuf::xsputn(s, n);
    if (!drain() || !writeAll(s, static_cast<std::size_t>(n))) return 0;
    return n;
  }
  int sync() override { return drain() ? 0 : -1; }

 private:
  bool writeAll(const char* p, std::size_t n) {
    while (n > 0 && error_ == 0) {
      const ssize_t w = ::write(fd_, p, n);
      if (w < 0) {
        if (errno != EINTR) error_ = errno;
        continue;
      }
      p += w;
      n -= static_cast<std::size_t>(w);
    }
    return error_ == 0;
  }

  int fd_;
  std::vector<char> data_;
  int error_ = 0;
};

AtomicFile::AtomicFile(fs::path target, Sync sync) : target_(std::move(target)), sync_(sync) {
  if (target_.empty()) throw UsageError("AtomicFile: empty output path");
  const auto dir = target_.has_parent_path() ? target_.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw Error(target_.string() + ": cannot write: folder " + dir.string() +
                (pathMissing(ec) ? " does not exist" : ": " + ec.message()));
  removeStaleTemps(dir, target_.filename().string());
  int err = 0;
  for (int attempt = 0; attempt < 16; ++attempt) {
    temp_ = target_;
    temp_ += tempSuffix();
    fd_ = ::open(temp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd_ >= 0) break;
    err = errno;
    if (err != EEXIST) break;
  }
  if (fd_ < 0)
    throw Error(target_.string() + ": cannot write: cannot create a file in " + dir.string() +
                ": " + std::strerror(err));
  buf_ = std::make_unique<Buffer>(fd_);
  out_ = std::make_unique<std::ostream>(buf_.get());
}

std::ostream& AtomicFile::stream() { return *out_; }

void AtomicFile::fail(const std::string& what, int err) {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  std::error_code ec;
  fs::remove(temp_, ec);
  throw writeFailure(target_, what, err);
}

void AtomicFile::throwIfWriteFailed() {
  if (fd_ < 0) throw Error(target_.string() + ": write failed earlier");
  out_->flush();
  if (buf_->error() != 0) fail("write", buf_->error());
}

void AtomicFile::commit() {
  if (committed_) return;
  throwIfWriteFailed();
  if (!*out_) fail("write", EIO);
  if (sync_ == Sync::Yes && ::fsync(fd_) != 0) fail("fsync", errno);
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) fail("close", errno);
  std::error_code ec;
  fs::rename(temp_, target_, ec);
  if (ec) {
    std::error_code rm;
    fs::remove(temp_, rm);
    throw Error(target_.string() + ": cannot rename the temporary file into place: " +
                ec.message() + "; the previous file, if any, is unchanged");
  }
  committed_ = true;
}

AtomicFile::~AtomicFile() {
  if (committed_) return;
  if (fd_ >= 0) ::close(fd_);
  std::error_code ec;
  fs::remove(temp_, ec);
}

}  // namespace wl
