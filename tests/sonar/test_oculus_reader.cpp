// The Oculus reader (core/sonar/oculus.hpp, docs/formats.md "Oculus captures") against
// the real captures of ../shared/data/oculus_sonar_pings (figures of its PROVENANCE.txt,
// the image against the file's own bytes), synthetic v1/v2, 8/16-bit and gain messages
// built from the documented layout, and every kind of bad input.
#include <QtTest>
#include <cmath>
#include <limits>
#include <random>

#include "core/sonar/oculus.hpp"
#include "core/sonar/sonar_file.hpp"
#include "tests/sonar/sonar_test_util.hpp"

namespace fs = std::filesystem;
using namespace wl;
using namespace wl::sonar;

namespace {

fs::path realFile(const char* name) { return test::dataDir() / test::kOculusDir / name; }

fs::path writeScratch(const std::string& dir, const std::string& name, const std::string& bytes) {
  const fs::path f = test::scratchDir(dir) / name;
  test::spit(f, bytes);
  return f;
}

// A corrupted copy of one_ping_8bit.raw (in the test scratch folder).
fs::path corruptCopy(const std::string& name, const std::function<void(std::string&)>& edit) {
  std::string b = test::slurp(realFile("one_ping_8bit.raw"));
  edit(b);
  return writeScratch("oculus_bad_" + name, name + ".raw", b);
}

void expectBad(const fs::path& f, std::optional<std::uint64_t> offset, const std::string& part) {
  test::expectInputError([&] { readOculusFile(f); }, f, offset, part);
}

}  // namespace

class TestOculusReader : public QObject {
  Q_OBJECT

 private slots:
  void onePingMatchesProvenance() {
    WL_REQUIRE_DATA("oculus_sonar_pings/one_ping_8bit.raw");
    const fs::path f = realFile("one_ping_8bit.raw");
    std::size_t skipped = 99;
    const std::vector<OculusPing> pings = readOculusFile(f, &skipped);
    QCOMPARE(pings.size(), std::size_t(1));
    QCOMPARE(skipped, std::size_t(0));
    const Ping& p = pings[0].ping;
    const OculusPingInfo& i = pings[0].info;
    QCOMPARE(p.beams, 256);
    QCOMPARE(p.bins, 703);
    QCOMPARE(p.id, std::uint64_t(415323));
    QCOMPARE(p.bit_depth, 8);
    QVERIFY(p.row_gain.empty());
    QVERIFY(!i.gain_sent);
    QCOMPARE(i.version, 1);
    QCOMPARE(i.image_offset, std::uint32_t(2048));
    QCOMPARE(i.image_size, std::uint32_t(179968));
    QVERIFY(std::abs(p.bearing_rad.front() * 180 / M_PI + 30.0) < 1e-9);
    QVERIFY(std::abs(p.bearing_rad.back() * 180 / M_PI - 30.0) < 1e-9);
    QVERIFY2(std::abs(p.bin_size_m - 0.0028) < 0.00005, qPrintable(QString::number(p.bin_size_m)));
    QVERIFY(std::abs(p.rangeMax() - 2.0) < 0.01);  // range setting 2 m
    QVERIFY2(std::abs(p.sound_speed_mps - 1490.7) < 0.05,
             qPrintable(QString::number(p.sound_speed_mps, 'f', 4)));
    QVERIFY(std::abs(i.frequency_hz - 2098881) < 1);
    QCOMPARE(i.gain_percent, 50.0);
    QCOMPARE(i.range_setting, 2.0);
    QCOMPARE(p.beam_width_deg, 12.0);  // 2.1 MHz (liboculus Constants.h)
    QCOMPARE(p.range_start_m, 0.0);
    QCOMPARE(p.source, std::string("Oculus SimplePingResult"));
  }

  void imageAndBearingsAreTheFilesBytes() {
    WL_REQUIRE_DATA("oculus_sonar_pings/one_ping_8bit.raw");
    const fs::path f = realFile("one_ping_8bit.raw");
    const std::string raw = test::slurp(f);
    const Ping p = readOculusFile(f).at(0).ping;
    // The bearing table right after the 122-byte v1 result, int16 in 0.01 degree.
    for (int b = 0; b < 256; ++b)
      QVERIFY(std::abs(p.bearing_rad[b] - test::getI16(raw, 122 + 2 * b) / 100.0 * M_PI / 180) <
              1e-12);
    // Row r of the image at 2048 + r x 256: bin r, beam b.
    for (std::size_t k = 0; k < p.intensity.size(); ++k)
      QCOMPARE(p.intensity[k], std::uint16_t(static_cast<unsigned char>(raw[2048 + k])));
    // The table is not uniform: 0.22 to 0.26 degree steps, denser at the centre.
    const BearingSpan s = bearingSpan(p);
    QVERIFY(!s.uniform);
    QVERIFY(s.max_step_deviation_deg > 0.01);
  }

  void threePingsStream() {
    WL_REQUIRE_DATA("oculus_sonar_pings/three_pings_8bit.raw");
    const fs::path f = realFile("three_pings_8bit.raw");
    OculusReader reader(f);
    OculusPing p;
    std::vector<std::uint64_t> ids, offsets;
    while (reader.next(p)) {
      ids.push_back(p.ping.id);
      offsets.push_back(p.info.offset);
      QCOMPARE(p.ping.beams, 256);
      QCOMPARE(p.ping.bins, 703);
    }
    QCOMPARE(ids, (std::vector<std::uint64_t>{415323, 415324, 415325}));
    QCOMPARE(offsets, (std::vector<std::uint64_t>{0, 182016, 364032}));
    QCOMPARE(reader.messages(), std::size_t(3));
    QCOMPARE(reader.offset(), std::uint64_t(546048));
    QVERIFY(!reader.next(p));
    // The first ping of both captures is the same ping.
    QCOMPARE(readOculusFile(f).at(0).ping.intensity,
             readOculusFile(realFile("one_ping_8bit.raw")).at(0).ping.intensity);
  }

  void version2SixteenBitWithGain() {
    test::SynthPing s;
    s.version = 2;
    s.bytes = 2;
    s.gain = true;
    s.beams = 5;
    s.bins = 4;
    s.gains = {4.0f, 16.0f, 100.0f, 4.0f};
    s.pixels.resize(20);
    for (std::size_t k = 0; k < 20; ++k) s.pixels[k] = static_cast<std::uint16_t>(1000 + 997 * k);
    const fs::path f = writeScratch("oculus_v2", "v2.raw", test::oculusMessage(s));
    const OculusPing p = readOculusFile(f).at(0);
    QCOMPARE(p.info.version, 2);
    QVERIFY(p.info.gain_sent);
    QCOMPARE(p.ping.bit_depth, 16);
    QCOMPARE(p.ping.id, std::uint64_t(7));
    QCOMPARE(p.ping.sound_speed_mps, 1480.0);
    QCOMPARE(p.ping.bin_size_m, 0.01);
    QCOMPARE(p.ping.beam_width_deg, 20.0);  // 1.2 MHz
    // Gains 4, 16, 100, 4: amplitude factors 2, 4, 10, 2, relative to the smallest.
    QCOMPARE(p.ping.row_gain, (std::vector<float>{1, 2, 5, 1}));
    for (int r = 0; r < 4; ++r)
      for (int b = 0; b < 5; ++b) {
        const double raw = s.pixels[r * 5 + b];
        QCOMPARE(int(p.ping.at(r, b)), int(std::lround(raw / p.ping.row_gain[r])));
      }
  }

  void version1EightBitAndOtherMessagesSkipped() {
    test::SynthPing a, other;
    a.ping_id = 11;
    other.msg_id = 0x80;  // not a SimplePingResult
    test::SynthPing b = a;
    b.ping_id = 12;
    const std::string bytes =
        test::oculusMessage(a) + test::oculusMessage(other) + test::oculusMessage(b);
    const fs::path f = writeScratch("oculus_mixed", "mixed.raw", bytes);
    std::size_t skipped = 0;
    const auto pings = readOculusFile(f, &skipped);
    QCOMPARE(pings.size(), std::size_t(2));
    QCOMPARE(skipped, std::size_t(1));
    QCOMPARE(pings[1].ping.id, std::uint64_t(12));
    QCOMPARE(pings[1].info.message, std::size_t(2));
    QCOMPARE(int(pings[0].ping.at(2, 3)), int((11 * 37) % 251));
  }

  void truncatedAtEveryInterestingOffset() {
    WL_REQUIRE_DATA("oculus_sonar_pings/three_pings_8bit.raw");
    const std::string whole = test::slurp(realFile("three_pings_8bit.raw"));
    // Inside the header, the fire message, the result, the bearings, the gap, the image,
    // one byte short of a whole message, and the same in the second and third message.
    for (std::size_t cut :
         {std::size_t(0), std::size_t(1), std::size_t(9), std::size_t(15), std::size_t(16),
          std::size_t(21), std::size_t(60), std::size_t(121), std::size_t(122), std::size_t(400),
          std::size_t(634), std::size_t(2047), std::size_t(2048), std::size_t(90000),
          std::size_t(182015), std::size_t(182016 + 5), std::size_t(182016 + 16),
          std::size_t(364032 + 100000), std::size_t(546047)}) {
      const fs::path f =
          writeScratch("oculus_cut", "cut_" + std::to_string(cut) + ".raw", whole.substr(0, cut));
      const std::size_t msg = cut / 182016, start = msg * 182016;
      const std::string why = cut == 0           ? "empty"
                              : cut - start < 16 ? "truncated header"
                                                 : "claims a payload of 182000 bytes";
      const std::uint64_t at = cut == 0 ? 0 : cut - start < 16 ? start : start + 10;
      const std::string msg_text = test::expectInputError([&] { readOculusFile(f); }, f, at, why);
      if (cut > 0)
        QVERIFY2(msg_text.find("message " + std::to_string(msg)) != std::string::npos,
                 msg_text.c_str());
    }
  }

  void wrongMagic() {
    WL_REQUIRE_DATA("oculus_sonar_pings/three_pings_8bit.raw");
    const fs::path f = corruptCopy("magic", [](std::string& b) { b[1] = 'X'; });
    expectBad(f, 0, "wrong magic");
    std::string three = test::slurp(realFile("three_pings_8bit.raw"));
    three[182016] = 'Q';
    const fs::path g = writeScratch("oculus_bad_magic2", "m.raw", three);
    test::expectInputError([&] { readOculusFile(g); }, g, 182016, "Oculus message 1: wrong magic");
  }

  void fourGigabytePayloadIsRefused() {
    WL_REQUIRE_DATA("oculus_sonar_pings/one_ping_8bit.raw");
    const fs::path f =
        corruptCopy("payload", [](std::string& b) { test::putU32(b, 10, 0xFFFFFFF0u); });
    expectBad(f, 10, "claims a payload of 4294967280 bytes");
    // The same claim in a file of a header alone.
    std::string h = test::slurp(realFile("one_ping_8bit.raw")).substr(0, 16);
    test::putU32(h, 10, 0xFFFFFFFFu);
    const fs::path g = writeScratch("oculus_bad_payload_h", "h.raw", h);
    expectBad(g, 10, "claims a payload of 4294967295 bytes");
  }

  void imageSizeMustMatchBeamsTimesRanges() {
    WL_REQUIRE_DATA("oculus_sonar_pings/one_ping_8bit.raw");
    expectBad(corruptCopy("beams", [](std::string& b) { test::putU16(b, 108, 255); }), 114,
              "imageSize 179968 is not nRanges 703 x (nBeams 255 x 1 bytes) = 179265");
    expectBad(corruptCopy("ranges", [](std::string& b) { test::putU16(b, 106, 704); }), 114,
              "imageSize 179968 is not nRanges 704");
    expectBad(corruptCopy("gainflag", [](std::string& b) { b[20] = static_cast<char>(b[20] | 4); }),
              114, "+ 4 gain bytes");
    expectBad(corruptCopy("datasize", [](std::string& b) { b[97] = 1; }), 114, "x 2 bytes");
    expectBad(corruptCopy("zerobeams", [](std::string& b) { test::putU16(b, 108, 0); }), 108,
              "nBeams is 0");
    expectBad(corruptCopy("manybeams", [](std::string& b) { test::putU16(b, 108, 65535); }), 110,
              "overlaps the header and bearing table (they end at 131192)");
    test::SynthPing s;
    std::string m = test::oculusMessage(s);
    test::putU16(m, 108, 60000);  // 120000 bytes of bearings in a 206-byte message
    const fs::path f = writeScratch("oculus_bad_bearings", "b.raw", m);
    expectBad(f, 122, "bearing table of 60000 int16 runs past the end of the message");
  }

  void imagePlacementIsChecked() {
    WL_REQUIRE_DATA("oculus_sonar_pings/one_ping_8bit.raw");
    expectBad(corruptCopy("imgoff", [](std::string& b) { test::putU32(b, 110, 3000); }), 110,
              "runs past the end of the message (182016 bytes)");
    expectBad(corruptCopy("imgoff2", [](std::string& b) { test::putU32(b, 110, 500); }), 110,
              "overlaps the header and bearing table");
    expectBad(corruptCopy("imgsize", [](std::string& b) { test::putU32(b, 114, 0xFFFFFFFFu); }),
              110, "runs past the end");
    expectBad(corruptCopy("short",
                          [](std::string& b) {
                            b.resize(16 + 50);
                            test::putU32(b, 10, 50);
                          }),
              10, "the v1 result alone needs 122");
    expectBad(corruptCopy("v2short",
                          [](std::string& b) {
                            test::putU16(b, 8, 2);  // v2 layout: the v1 fields read as v2 ones
                            b.resize(16 + 150);
                            test::putU32(b, 10, 150);
                          }),
              10, "the v2 result alone needs 202");
  }

  void soundSpeedAndRangeResolutionAreChecked() {
    WL_REQUIRE_DATA("oculus_sonar_pings/one_ping_8bit.raw");
    const double nan = std::numeric_limits<double>::quiet_NaN();
    expectBad(corruptCopy("sosnan", [&](std::string& b) { test::putF64(b, 85, nan); }), 85,
              "speedOfSoundUsed nan m/s is not that of water");
    expectBad(corruptCopy("sosbig", [](std::string& b) { test::putF64(b, 85, 15000); }), 85,
              "speedOfSoundUsed 15000 m/s");
    expectBad(corruptCopy("soszero", [](std::string& b) { test::putF64(b, 85, 0); }), 85,
              "not that of water");
    expectBad(corruptCopy("resneg", [](std::string& b) { test::putF64(b, 98, -0.01); }), 98,
              "rangeResolution -0.01 m");
    expectBad(corruptCopy("resnan", [&](std::string& b) { test::putF64(b, 98, nan); }), 98,
              "rangeResolution nan");
    expectBad(corruptCopy("reshuge", [](std::string& b) { test::putF64(b, 98, 10.0); }), 98,
              "reaches past 1000 m");
    expectBad(corruptCopy("ds24", [](std::string& b) { b[97] = 2; }), 97,
              "data size code 2 (24- or 32-bit samples) is not supported");
    expectBad(corruptCopy("ds9", [](std::string& b) { b[97] = 9; }), 97, "not a known sample size");
  }

  void bearingsMustAscend() {
    WL_REQUIRE_DATA("oculus_sonar_pings/one_ping_8bit.raw");
    expectBad(corruptCopy("bearings", [](std::string& b) { test::putU16(b, 122 + 2 * 10, 0); }),
              122 + 2 * 11, "not ascending at beam 11");
    expectBad(corruptCopy("bearing180", [](std::string& b) { test::putU16(b, 122, 0x8000); }), 122,
              "bearing 0 is -327.68 degrees");
  }

  void badRowGainIsRefused() {
    test::SynthPing s;
    s.gain = true;
    s.gains = {1.0f, std::numeric_limits<float>::quiet_NaN(), 2.0f};
    const fs::path f = writeScratch("oculus_badgain", "g.raw", test::oculusMessage(s));
    const std::size_t row1 = 122 + 2 * 4 + 64 + (4 + 4);
    expectBad(f, row1, "gain of image row 1 is nan");
    s.gains = {1.0f, -3.0f, 2.0f};
    const fs::path g = writeScratch("oculus_badgain2", "g.raw", test::oculusMessage(s));
    expectBad(g, row1, "gain of image row 1 is -3");
  }

  void randomByteFlipsNeverCrash() {
    WL_REQUIRE_DATA("oculus_sonar_pings/one_ping_8bit.raw");
    const std::string whole = test::slurp(realFile("one_ping_8bit.raw"));
    std::mt19937 rng(5);
    std::uniform_int_distribution<std::size_t> where(0, 2047);
    std::uniform_int_distribution<int> byte(0, 255);
    const fs::path dir = test::scratchDir("oculus_fuzz");
    int refused = 0;
    for (int k = 0; k < 300; ++k) {
      std::string b = whole;
      for (int n = 0; n < 3; ++n) b[where(rng)] = static_cast<char>(byte(rng));
      const fs::path f = dir / "f.raw";
      test::spit(f, b);
      try {
        for (const OculusPing& p : readOculusFile(f)) p.ping.validate();
      } catch (const InputError& e) {
        QVERIFY(e.file() == f && e.byteOffset().has_value());
        ++refused;
      }
    }
    qInfo("%d of 300 corrupted copies refused", refused);
  }
};

QTEST_GUILESS_MAIN(TestOculusReader)
#include "test_oculus_reader.moc"
