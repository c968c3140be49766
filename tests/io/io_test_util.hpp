#pragma once
// Helpers shared by the core/io tests.
#include <QtTest/QtTest>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <regex>
#include <sstream>
#include <string>

#include "core/common/error.hpp"
#include "tests/common/test_support.hpp"

namespace wl::test {

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline void spit(const std::filesystem::path& p, const std::string& bytes) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

// The integer after `key` on a header line ("POINTS 397", "element vertex 40256"),
// read with a regex: independent of the readers under test.
inline std::optional<std::uint64_t> headerNumber(const std::string& text, const std::string& key) {
  std::smatch m;
  const std::string head = text.substr(0, 8192);
  if (std::regex_search(head, m, std::regex("(^|\\n)" + key + "\\s+([0-9]+)")))
    return std::stoull(m[2].str());
  return std::nullopt;
}

// Runs fn, expects an InputError that names `file` and, if given, the byte offset and
// a substring of the reason. Returns the error message (for QVERIFY-free reporting).
inline std::string expectInputError(const std::function<void()>& fn,
                                    const std::filesystem::path& file,
                                    std::optional<std::uint64_t> offset = std::nullopt,
                                    const std::string& reason_part = {},
                                    bool require_location = true) {
  try {
    fn();
  } catch (const InputError& e) {
    const std::string msg = e.what();
    if (e.file() != file || msg.find(file.string()) == std::string::npos) {
      QTest::qFail(("error does not name the file: " + msg).c_str(), __FILE__, __LINE__);
      return msg;
    }
    if (offset && e.byteOffset() != offset) {
      QTest::qFail(("wrong offset (expected " + std::to_string(*offset) + "): " + msg).c_str(),
                   __FILE__, __LINE__);
      return msg;
    }
    if (!reason_part.empty() && msg.find(reason_part) == std::string::npos) {
      QTest::qFail(("reason lacks \"" + reason_part + "\": " + msg).c_str(), __FILE__, __LINE__);
      return msg;
    }
    if (require_location && !e.byteOffset() && !e.record()) {
      QTest::qFail(("error gives neither byte offset nor record: " + msg).c_str(), __FILE__,
                   __LINE__);
      return msg;
    }
    return msg;
  } catch (const std::exception& e) {
    QTest::qFail((std::string("wrong exception type: ") + e.what()).c_str(), __FILE__, __LINE__);
    return e.what();
  }
  QTest::qFail(("no error for " + file.string()).c_str(), __FILE__, __LINE__);
  return {};
}

}  // namespace wl::test
