// ThirdPartyOutputScope against the real descriptors: stdout and stderr are pointed at
// files first, so the test reads exactly what a terminal would have shown. Known library
// messages (written through stdio, as PCL and OctoMap write them, whole or in pieces)
// must land in the log and nowhere else; Waterline's own lines, partial progress lines
// and unknown text must pass through unchanged and in order; a real OctoMap .bt write
// must print nothing.
#include <fcntl.h>
#include <octomap/OcTree.h>
#include <unistd.h>

#include <QtTest/QtTest>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "core/common/third_party_output.hpp"
#include "core/occupancy/occupancy_export.hpp"
#include "tests/common/test_support.hpp"

using namespace wl;
namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Points stdout and stderr at two files while it lives (what the test reads afterwards).
class Redirected {
 public:
  Redirected(const fs::path& out, const fs::path& err) {
    std::fflush(nullptr);
    saved_[0] = ::dup(1);
    saved_[1] = ::dup(2);
    const int o = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int e = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(o, 1);
    ::dup2(e, 2);
    ::close(o);
    ::close(e);
  }
  ~Redirected() {
    std::fflush(nullptr);
    ::dup2(saved_[0], 1);
    ::dup2(saved_[1], 2);
    ::close(saved_[0]);
    ::close(saved_[1]);
  }

 private:
  int saved_[2];
};

}  // namespace

class TestThirdPartyOutput : public QObject {
  Q_OBJECT
 private slots:
  void knownMessagesAreRecognised() {
    QCOMPARE(thirdPartySource("Vertex pair not in list 1 (123) 0\t[7] (1 2 3)\n"),
             std::string("PCL Poisson"));
    QCOMPARE(thirdPartySource("[WARNING] Initial residual too low: 1e-12 < 1e-10\n"),
             std::string("PCL Poisson"));
    QCOMPARE(thirdPartySource("Writing 81024 nodes to output stream... done.\n"),
             std::string("OctoMap"));
    QCOMPARE(thirdPartySource(" done.\n"), std::string("OctoMap"));
    QCOMPARE(thirdPartySource("Writing the tree\n"), std::string());  // ours, not OctoMap's
    QCOMPARE(thirdPartySource("mesh: 50% Poisson solve\n"), std::string());
    QCOMPARE(thirdPartySource("done.\n"), std::string());
  }

  void onlyKnownMessagesAreKeptOut() {
    const fs::path dir = test::scratchDir("third_party_output");
    const fs::path out = dir / "stdout.txt", err = dir / "stderr.txt",
                   log = dir / "third_party.log";
    const std::size_t before = thirdPartyLinesCaught();
    {
      Redirected files(out, err);
      std::printf("ours before\n");
      const ThirdPartyLogScope log_scope(log);
      {
        const ThirdPartyOutputScope scope;
        std::printf("Vertex pair not in list 1 (42) 0\t[7] (1 2 3)\n");
        std::printf("result line 1\n");
        std::fprintf(stderr, "[WARNING] Initial residual too low: %g < %f\n", 1e-12, 1e-10);
        std::fprintf(stderr, "\r\033[Kmesh [####      ]  40%% Poisson solve");  // a progress bar
        std::fprintf(stderr, "Writing %zu nodes to output stream...", std::size_t(5));  // OctoMap's
        std::fflush(stderr);  //   two halves, flushed apart as OctoMap does
        std::fprintf(stderr, " done.\n");
        std::fprintf(stderr, "an unknown library's warning\n");
        {
          const ThirdPartyOutputScope nested;  // scopes nest
          std::printf("Vertex pair not in list 2\t[3] (0 0 1)\n");
        }
        std::printf("result line 2\n");
      }
      std::printf("ours after\n");
    }
    QCOMPARE(slurp(out), std::string("ours before\nresult line 1\nresult line 2\nours after\n"));
    QCOMPARE(slurp(err), std::string("\r\033[Kmesh [####      ]  40% Poisson solve"
                                     "an unknown library's warning\n"));
    const std::string kept = slurp(log);
    QVERIFY2(kept.find("[PCL Poisson] Vertex pair not in list 1 (42)") != std::string::npos,
             kept.c_str());
    QVERIFY2(kept.find("[PCL Poisson] Vertex pair not in list 2") != std::string::npos,
             kept.c_str());
    QVERIFY2(kept.find("[PCL Poisson] [WARNING] Initial residual too low") != std::string::npos,
             kept.c_str());
    QVERIFY2(kept.find("[OctoMap] Writing 5 nodes to output stream... done.") != std::string::npos,
             kept.c_str());
    QCOMPARE(thirdPartyLinesCaught() - before, std::size_t(4));
  }

  // The real library: writing a .bt prints OctoMap's debug line, which must not show.
  void anOctoMapWriteShowsNothing() {
    const fs::path dir = test::scratchDir("third_party_octomap");
    const fs::path out = dir / "stdout.txt", err = dir / "stderr.txt",
                   log = dir / "third_party.log";
    octomap::OcTree tree(0.1);
    for (int i = 0; i < 50; ++i) tree.updateNode(octomap::point3d(0.1f * float(i), 0.f, 0.f), true);
    {  // the premise: left alone, the library does print (else this test proves nothing)
      Redirected files(out, err);
      if (!tree.writeBinaryConst(dir.string() + "/raw.bt")) QFAIL("OctoMap could not write");
    }
    const std::string raw = slurp(out) + slurp(err);
    QVERIFY2(raw.find(" done.") != std::string::npos, raw.c_str());  // Debian 12's liboctomap
    {
      Redirected files(out, err);
      const ThirdPartyLogScope log_scope(log);
      writeOccupancyBt(dir / "grid.bt", tree, 0.5);
    }
    QCOMPARE(slurp(out), std::string());
    QCOMPARE(slurp(err), std::string());
    QVERIFY(slurp(log).find("[OctoMap]  done.") != std::string::npos);
    QVERIFY(fs::file_size(dir / "grid.bt") > 0);
    octomap::OcTree back(dir.string() + "/grid.bt");
    QCOMPARE(back.size(), tree.size());
  }

  // Without a scope nothing is redirected: output reaches the descriptor directly.
  void withoutAScopeNothingIsCaught() {
    const fs::path dir = test::scratchDir("third_party_none");
    const fs::path out = dir / "stdout.txt", err = dir / "stderr.txt";
    const std::size_t before = thirdPartyLinesCaught();
    {
      Redirected files(out, err);
      std::printf("Vertex pair not in list 1 (1)\n");
    }
    QCOMPARE(slurp(out), std::string("Vertex pair not in list 1 (1)\n"));
    QCOMPARE(thirdPartyLinesCaught(), before);
  }
};

QTEST_APPLESS_MAIN(TestThirdPartyOutput)
#include "test_third_party_output.moc"
