#pragma once
// Shared helpers for the QtTest suite.
#include <QtTest/QtTest>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>

namespace wl::test {

// ../shared/data (CMake cache variable WATERLINE_DATA_DIR, or the environment variable).
inline std::filesystem::path dataDir() {
  if (const char* env = std::getenv("WATERLINE_DATA_DIR")) return env;
  return WATERLINE_DATA_DIR;
}

// Under CI (the environment variable CI=true, where ../shared is always beside the clone)
// a test that needs a real data file fails when it is missing: a skip would pass the
// suite with the check never run.
inline bool runningInCI() {
  const char* ci = std::getenv("CI");
  return ci && std::string(ci) == "true";
}

// A fresh, empty scratch directory for one test.
inline std::filesystem::path scratchDir(const std::string& name) {
  std::filesystem::path base = std::filesystem::temp_directory_path() / "waterline-tests";
  if (const char* env = std::getenv("WATERLINE_TEST_TMP")) base = env;
  auto dir = base / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace wl::test

// Skips the current test, saying why, when a file of ../shared/data is missing (a fresh
// clone without ../shared still passes); fails instead under CI (runningInCI()).
#define WL_REQUIRE_DATA(relpath)                                                          \
  do {                                                                                    \
    const auto wl_p_ = ::wl::test::dataDir() / (relpath);                                 \
    if (!std::filesystem::exists(wl_p_)) {                                                \
      const QString wl_m_ = QString(                                                      \
                                "real data not found: %1 (set WATERLINE_DATA_DIR to the " \
                                "shared/data folder)")                                    \
                                .arg(QString::fromStdString(wl_p_.string()));             \
      if (::wl::test::runningInCI()) QFAIL(qPrintable(wl_m_ + ", and CI=true"));          \
      QSKIP(qPrintable(wl_m_));                                                           \
    }                                                                                     \
  } while (0)
