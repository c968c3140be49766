#pragma once
// Runs a piece of the test in a forked child process under a fault: a file size limit
// (RLIMIT_FSIZE with SIGXFSZ ignored, so write() fails with EFBIG as on a full disk),
// without root's right to write into a read-only folder, or killed with SIGKILL after a
// delay. The child reports the wl::Error it threw (or nothing) through a pipe.
#include <linux/capability.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <cerrno>
#include <exception>
#include <functional>
#include <string>

namespace wl::test {

// Root becomes user 65534 but keeps CAP_DAC_READ_SEARCH: it still reaches and reads every
// folder (a build tree, or even "/", may be searchable by root alone, as in a fresh
// chroot whose root folder is 0700), while writes are checked against the folder's mode
// like any user's. True when the user changed; the capability is kept where the system
// allows it.
inline bool dropRootKeepingReadSearch() {
  ::prctl(PR_SET_KEEPCAPS, 1L, 0L, 0L, 0L);
  if (::setgid(65534) != 0 || ::setuid(65534) != 0) return false;
  __user_cap_header_struct header{};
  header.version = _LINUX_CAPABILITY_VERSION_3;
  __user_cap_data_struct data[2]{};
  data[0].effective = data[0].permitted = 1u << CAP_DAC_READ_SEARCH;
  ::syscall(SYS_capset, &header, data);
  return true;
}

struct ChildOutcome {
  bool exited = false;   // ran to the end (not killed)
  bool threw = false;    // the work threw; `message` is what()
  bool dropped = false;  // ran without root's rights (see FaultOptions::drop_root)
  std::string message;
};

struct FaultOptions {
  long long file_size_limit = -1;  // bytes; -1: none
  // When the test runs as root (where a folder's mode does not stop a write), the child
  // becomes the unprivileged user 65534 first, so a read-only folder refuses it.
  bool drop_root = false;
  long long kill_after_us = -1;  // SIGKILL the child this long after the fork; -1: never
};

inline ChildOutcome runInChild(const std::function<void()>& work, const FaultOptions& o) {
  int fds[2];
  ChildOutcome r;
  if (::pipe(fds) != 0) {
    r.message = "pipe failed";
    return r;
  }
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(fds[0]);
    std::string report = "-";  // first character: '-' no error, 'E' an exception
    bool dropped = false;
    ::signal(SIGXFSZ, SIG_IGN);
    if (o.file_size_limit >= 0) {
      rlimit lim{};
      ::getrlimit(RLIMIT_FSIZE, &lim);
      lim.rlim_cur = static_cast<rlim_t>(o.file_size_limit);
      ::setrlimit(RLIMIT_FSIZE, &lim);
    }
    if (o.drop_root && ::geteuid() == 0) dropped = dropRootKeepingReadSearch();
    try {
      work();
    } catch (const std::exception& e) {
      report = std::string("E") + e.what();
    }
    report.insert(report.begin(), dropped ? 'D' : '.');
    const char* p = report.data();
    std::size_t n = report.size();
    while (n > 0) {
      const ssize_t w = ::write(fds[1], p, n);
      if (w <= 0) break;
      p += w;
      n -= static_cast<std::size_t>(w);
    }
    ::_exit(0);
  }
  ::close(fds[1]);
  if (pid < 0) {
    ::close(fds[0]);
    r.message = "fork failed";
    return r;
  }
  if (o.kill_after_us >= 0) {
    timespec ts{static_cast<time_t>(o.kill_after_us / 1000000),
                static_cast<long>(o.kill_after_us % 1000000) * 1000};
    while (::nanosleep(&ts, &ts) != 0 && errno == EINTR) {
    }
    ::kill(pid, SIGKILL);
  }
  std::string got;
  char buf[4096];
  for (;;) {
    const ssize_t n = ::read(fds[0], buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    got.append(buf, static_cast<std::size_t>(n));
  }
  ::close(fds[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  r.exited = WIFEXITED(status) && got.size() >= 2;
  if (r.exited) {
    r.dropped = got[0] == 'D';
    r.threw = got[1] == 'E';
    r.message = got.substr(2);
  }
  return r;
}

}  // namespace wl::test
