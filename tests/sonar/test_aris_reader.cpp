// The ARIS frame reader (core/sonar/aris.hpp, docs/formats.md "ARIS frames"): the
// reordering against the SDK's own fixtures (../shared/data/aris_sonar_sdk_raw_frames,
// every input_*.dat must become its expected_*.dat byte for byte), the rule itself on
// index ramps, the inference of ping mode and order from size and content, and bad input.
#include <QtTest>
#include <numeric>

#include "core/sonar/aris.hpp"
#include "core/sonar/sonar_file.hpp"
#include "tests/sonar/sonar_test_util.hpp"

namespace fs = std::filesystem;
using namespace wl;
using namespace wl::sonar;

namespace {

struct Fixture {
  const char* name;
  int ping_mode;
  int samples;
};
// The SDK's unit tests (Reordering/UnitTests/unittests.cpp) use these modes and sizes.
const Fixture kFixtures[] = {
    {"1_1200", 1, 512}, {"1_1800", 1, 544}, {"3", 3, 512}, {"6", 6, 410}, {"9", 9, 512}};

fs::path fixture(const std::string& kind, const Fixture& f) {
  return test::dataDir() / test::kArisDir / (kind + "_pingmode_" + f.name + ".dat");
}

std::vector<std::uint8_t> bytesOf(const fs::path& f) {
  const std::string s = test::slurp(f);
  return {s.begin(), s.end()};
}

fs::path scratchFile(const std::string& dir, const std::string& bytes) {
  const fs::path f = test::scratchDir(dir) / "frame.dat";
  test::spit(f, bytes);
  return f;
}

}  // namespace

class TestArisReader : public QObject {
  Q_OBJECT

 private slots:
  void reorderingGivesTheSdksExpectedBytes() {
    WL_REQUIRE_DATA("aris_sonar_sdk_raw_frames/input_pingmode_9.dat");
    for (const Fixture& f : kFixtures) {
      const std::vector<std::uint8_t> in = bytesOf(fixture("input", f));
      const std::vector<std::uint8_t> want = bytesOf(fixture("expected", f));
      QCOMPARE(in.size(), std::size_t(arisBeamCount(f.ping_mode)) * f.samples);
      const std::vector<std::uint8_t> got = reorderArisFrame(f.ping_mode, f.samples, in);
      QVERIFY2(got == want, f.name);
    }
  }

  // The mode-6 fixture is all zeros (input and expected are the same file), so the rule
  // is checked on an index ramp too: every output byte comes from exactly one input byte,
  // at (ping x samples + sample) x 16 + channel, with beam = ping + map[channel] x pings.
  void reorderingRuleOnIndexRamps() {
    const int map[16] = {10, 2, 14, 6, 8, 0, 12, 4, 11, 3, 15, 7, 9, 1, 13, 5};
    for (int mode : {1, 3, 6, 9}) {
      const int beams = arisBeamCount(mode), pings = arisPingsPerFrame(mode), samples = 200;
      QCOMPARE(pings * 16, beams);
      std::vector<std::uint32_t> index(std::size_t(beams) * samples);
      std::iota(index.begin(), index.end(), 0u);
      // Reorder the low and the high byte of every index and put them back together.
      std::vector<std::uint8_t> lo(index.size()), hi(index.size());
      for (std::size_t k = 0; k < index.size(); ++k) {
        lo[k] = index[k] & 0xff;
        hi[k] = (index[k] >> 8) & 0xff;
      }
      const auto rlo = reorderArisFrame(mode, samples, lo),
                 rhi = reorderArisFrame(mode, samples, hi);
      for (int p = 0; p < pings; ++p)
        for (int s = 0; s < samples; ++s)
          for (int c = 0; c < 16; ++c) {
            const std::size_t out = std::size_t(s) * beams + p + map[c] * pings;
            const std::uint32_t src = rlo[out] | (rhi[out] << 8);
            QCOMPARE(src, std::uint32_t((p * samples + s) * 16 + c));
          }
    }
  }

  void readsFramesWithGivenLayout() {
    WL_REQUIRE_DATA("aris_sonar_sdk_raw_frames/input_pingmode_1_1200.dat");
    for (const Fixture& f : kFixtures) {
      ArisFrameOptions o;
      o.ping_mode = f.ping_mode;
      o.order = ArisOrder::AsSent;
      const ArisFrame sent = readArisFrame(fixture("input", f), o);
      o.order = ArisOrder::Reordered;
      const ArisFrame stored = readArisFrame(fixture("expected", f), o);
      QCOMPARE(sent.ping.intensity, stored.ping.intensity);
      const std::vector<std::uint8_t> want = bytesOf(fixture("expected", f));
      QCOMPARE(sent.ping.intensity, std::vector<std::uint16_t>(want.begin(), want.end()));
      QCOMPARE(sent.ping.beams, arisBeamCount(f.ping_mode));
      QCOMPARE(sent.ping.bins, f.samples);
      QVERIFY(!sent.layout.ping_mode_inferred && !sent.layout.order_inferred);
    }
  }

  void geometryOfAFrame() {
    WL_REQUIRE_DATA("aris_sonar_sdk_raw_frames/input_pingmode_1_1200.dat");
    ArisFrameOptions o;
    o.ping_mode = 1;
    o.window = arisWindowFromTiming(2000, 17, 512, 1480);
    const Ping p = readArisFrame(fixture("input", kFixtures[0]), o).ping;
    QCOMPARE(p.source, std::string("ARIS frame"));
    QCOMPARE(p.bit_depth, 8);
    // Beam 0 (right-most) and 47 of the SDK's 48-beam table.
    QVERIFY(std::abs(p.bearing_rad.front() * 180 / M_PI + 13.5735) < 1e-9);
    QVERIFY(std::abs(p.bearing_rad.back() * 180 / M_PI - 13.5735) < 1e-9);
    QVERIFY(!bearingSpan(p).uniform);  // the lens spreads the beams unevenly
    // WindowStart = 2000 us x 1480 / 2 = 1.48 m; length 17 us x 512 x 1480 / 2 = 6.44096 m.
    QVERIFY(std::abs(p.range_start_m - 1.48) < 1e-12);
    QVERIFY(std::abs(p.rangeMax() - (1.48 + 6.44096)) < 1e-9);
    QCOMPARE(p.sound_speed_mps, 1480.0);
    // The SDK's SampleRange[idx] = WindowStart + idx x SampleLength: the near edge of bin idx.
    QVERIFY(std::abs(p.binRange(10) - (1.48 + 10.5 * 17e-6 * 1480 / 2)) < 1e-12);
    for (int mode : {1, 3, 6, 9}) {
      const auto a = arisBeamAnglesDeg(mode);
      QCOMPARE(int(a.size()), arisBeamCount(mode));
      for (std::size_t b = 1; b < a.size(); ++b) QVERIFY(a[b] > a[b - 1]);
    }
    QVERIFY(arisBeamAnglesDeg(2).empty());
  }

  void layoutInferredFromSizeAndContent() {
    WL_REQUIRE_DATA("aris_sonar_sdk_raw_frames/input_pingmode_1_1200.dat");
    for (const Fixture& f : kFixtures) {
      if (f.ping_mode == 6) continue;  // all zeros: below
      for (const char* kind : {"input", "expected"}) {
        const ArisFrame a = readArisFrame(fixture(kind, f));
        QCOMPARE(a.layout.ping_mode, f.ping_mode);
        QCOMPARE(a.layout.samples_per_beam, f.samples);
        QCOMPARE(a.layout.order,
                 std::string(kind) == "input" ? ArisOrder::AsSent : ArisOrder::Reordered);
        QVERIFY(a.layout.ping_mode_inferred && a.layout.order_inferred);
        QVERIFY(a.layout.runner_up_roughness > 1.02 * a.layout.roughness);
        qInfo("%s_pingmode_%s: roughness %.2f, next reading %.2f (+%.1f %%)", kind, f.name,
              a.layout.roughness, a.layout.runner_up_roughness,
              100 * (a.layout.runner_up_roughness / a.layout.roughness - 1));
      }
    }
  }

  void allZeroFrameNeedsItsPingMode() {
    WL_REQUIRE_DATA("aris_sonar_sdk_raw_frames/input_pingmode_6.dat");
    const fs::path f = fixture("input", kFixtures[3]);
    // 26240 bytes: 64 x 410 (mode 6) or 128 x 205 (mode 9); zeros tell nothing.
    QCOMPARE(arisPingModesForSize(26240), (std::vector<int>{6, 9}));
    test::expectInputError([&] { readArisFrame(f); }, f, 0, "give the ping mode");
    ArisFrameOptions o;
    o.ping_mode = 6;
    const ArisFrame a = readArisFrame(f, o);  // both orders give the same image
    QCOMPARE(a.ping.beams, 64);
    QCOMPARE(a.ping.bins, 410);
  }

  void badInput() {
    const fs::path empty = scratchFile("aris_empty", "");
    test::expectInputError([&] { readArisFrame(empty); }, empty, 0, "empty file");
    const fs::path odd = scratchFile("aris_odd", std::string(1000, '\x10'));
    test::expectInputError([&] { readArisFrame(odd); }, odd, 0,
                           "size 1000 bytes is not the samples of one ARIS frame");
    ArisFrameOptions o;
    o.ping_mode = 3;
    const fs::path short_row = scratchFile("aris_row", std::string(96 * 300 + 5, '\x10'));
    test::expectInputError([&] { readArisFrame(short_row, o); }, short_row, 96 * 300,
                           "the last sample row is incomplete");
    const fs::path few = scratchFile("aris_few", std::string(96 * 100, '\x10'));
    test::expectInputError([&] { readArisFrame(few, o); }, few, 0,
                           "100 samples per beam for ping mode 3 is outside");
    o.ping_mode = 2;
    QVERIFY_THROWS_EXCEPTION(UsageError, readArisFrame(few, o));
    QVERIFY_THROWS_EXCEPTION(UsageError, reorderArisFrame(7, 10, std::vector<std::uint8_t>(10)));
    QVERIFY_THROWS_EXCEPTION(UsageError, reorderArisFrame(1, 10, std::vector<std::uint8_t>(479)));
    o = {};
    o.window.sound_speed_mps = std::numeric_limits<double>::quiet_NaN();
    QVERIFY_THROWS_EXCEPTION(UsageError, readArisFrame(few, o));
    o = {};
    o.window.length_m = 0;
    QVERIFY_THROWS_EXCEPTION(UsageError, readArisFrame(few, o));
  }

  void detectedFromContentAndSize() {
    WL_REQUIRE_DATA("aris_sonar_sdk_raw_frames/input_pingmode_3.dat");
    QCOMPARE(detectSonarFile(fixture("input", kFixtures[2])), SonarFileKind::ArisFrame);
    QCOMPARE(detectSonarFile(scratchFile("aris_det", std::string(1000, 'x'))), SonarFileKind::None);
    // A PGM of a frame's size is a PGM, not a frame.
    std::string pgm = "P5\n48 512\n255\n";
    pgm.resize(48 * 512, '\0');
    QCOMPARE(detectSonarFile(scratchFile("aris_pgm", pgm)), SonarFileKind::None);
    WL_REQUIRE_DATA("oculus_sonar_pings/one_ping_8bit.raw");
    QCOMPARE(detectSonarFile(test::dataDir() / test::kOculusDir / "one_ping_8bit.raw"),
             SonarFileKind::Oculus);
  }
};

QTEST_GUILESS_MAIN(TestArisReader)
#include "test_aris_reader.moc"
