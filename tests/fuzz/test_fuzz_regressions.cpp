// Replays the fuzzers' regression inputs (tests/fuzz_regressions/<target>/, one folder per
// fuzz target) and hand-made absurd-size headers through the fuzz entry points: each must
// be refused with an InputError naming the input and what is wrong (inputs whose name
// starts with "accepted-" must be read), quickly, without a crash, and without any single
// allocation above kAllocationLimit: a header claiming more data than the bytes hold is
// refused before anything is allocated for it.
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <new>
#include <string>
#include <typeinfo>

#include "fuzz/entries/reader_entries.hpp"
#include "tests/common/test_support.hpp"

namespace {

constexpr std::size_t kAllocationLimit = std::size_t{256} << 20;  // inputs here are < 1 MB
constexpr double kSecondsPerInput = 5;  // a few ms in a release build; generous for sanitizers

}  // namespace

// Every allocation of this program goes through here; one above the limit throws
// std::bad_alloc, which the replay reports as a failure (readers never catch it). Not under
// AddressSanitizer, which has its own operator new (and its own allocation limit).
#if !defined(__SANITIZE_ADDRESS__)
void* operator new(std::size_t n) {
  if (n > kAllocationLimit) throw std::bad_alloc();
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return ::operator new(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
#endif

namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void putU16(std::string& b, std::size_t at, std::uint16_t v) { std::memcpy(&b[at], &v, 2); }
void putU32(std::string& b, std::size_t at, std::uint32_t v) { std::memcpy(&b[at], &v, 4); }

// An Oculus message header (16 bytes): "SO", message id, version, payload size.
std::string oculusHeader(std::uint16_t msg_id, std::uint32_t payload) {
  std::string h(16, '\0');
  putU16(h, 0, 0x4F53);
  putU16(h, 6, msg_id);
  putU16(h, 8, 1);
  putU32(h, 10, payload);
  return h;
}

// A classic pcap file header (little-endian, microseconds, snap length 65535, Ethernet).
std::string pcapHeader() {
  std::string h(24, '\0');
  putU32(h, 0, 0xa1b2c3d4);
  putU16(h, 4, 2);
  putU16(h, 6, 4);
  putU32(h, 16, 65535);
  putU32(h, 20, 1);
  return h;
}

std::string pcapRecordHeader(std::uint32_t caplen) {
  std::string h(16, '\0');
  putU32(h, 8, caplen);
  putU32(h, 12, caplen);
  return h;
}

struct HandMade {
  const char* target;
  const char* name;
  std::string bytes;
  const char* error;  // a phrase the refusal must contain
};

// Headers claiming absurd sizes; each must be refused before anything is allocated.
std::vector<HandMade> handMade() {
  const std::string pcd_head =
      "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 1000000000000\n"
      "HEIGHT 1\nPOINTS 1000000000000\nDATA ";
  std::string lzf_huge(4, '\0');
  putU32(lzf_huge, 0, 0xFFFFFFF0u);  // 4 GB from a 3-byte block
  lzf_huge += std::string("\x00\x41\x20", 3);
  std::string pcd_lzf =
      "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 333333333\nPOINTS 333333333\n"
      "DATA binary_compressed\n";  // 3,999,999,996 bytes from 3
  pcd_lzf += std::string("\x03\x00\x00\x00\xfc\x27\x6b\xee", 8) + std::string("\x00\x41\x20", 3);
  std::string ply_list =
      "ply\nformat binary_little_endian 1.0\nelement vertex 1\nproperty float x\n"
      "property float y\nproperty float z\nelement face 1\nproperty list uint int "
      "vertex_indices\nend_header\n";
  ply_list += std::string(12, '\0') + std::string("\xff\xff\xff\xff", 4) + std::string(8, '\0');
  std::string ply_vertex_list =
      "ply\nformat binary_little_endian 1.0\nelement vertex 1\nproperty float x\n"
      "property float y\nproperty float z\nproperty list uint float extra\nend_header\n";
  ply_vertex_list += std::string(12, '\0') + std::string("\xff\xff\xff\xff", 4);
  const std::string ping = oculusHeader(35, 300);
  return {
      {"pcd", "pcd_1e12_points_binary", pcd_head + "binary\n" + std::string(24, '\0'), "truncated"},
      {"pcd", "pcd_1e12_points_ascii", pcd_head + "ascii\n1 2 3\n", "data ends after 1"},
      {"pcd", "pcd_1e12_points_compressed",
       pcd_head + "binary_compressed\n" + std::string("\x03\0\0\0\xff\xff\xff\xff", 8) +
           std::string("\x00\x41\x20", 3),
       "uncompressed size"},
      {"pcd", "pcd_lzf_4gb_from_3_bytes", pcd_lzf, "impossible for LZF"},
      {"lzf", "lzf_4gb_from_3_bytes", lzf_huge, "declared"},
      {"ply_mesh", "ply_4gb_face_list", ply_list, "invalid length 4294967295"},
      {"ply_cloud", "ply_4gb_vertex_list", ply_vertex_list, "invalid length 4294967295"},
      {"ply_cloud", "ply_2e19_vertices",
       "ply\nformat binary_little_endian 1.0\nelement vertex 18446744073709551615\nproperty "
       "float x\nproperty float y\nproperty float z\nend_header\n" +
           std::string(12, '\0'),
       "truncated"},
      {"occupancy_ply", "occupancy_2e19_vertices",
       "ply\nformat ascii 1.0\nelement vertex 18446744073709551615\nproperty float x\nproperty "
       "float y\nproperty float z\nproperty float probability\nend_header\n0 0 0 1\n",
       "truncated"},
      {"sonar_pgm", "pgm_999999_squared", "P5\n999999 999999\n255\n" + std::string(16, '\0'),
       "truncated"},
      {"oculus", "oculus_truncated_header", ping.substr(0, 10), "truncated header"},
      {"oculus", "oculus_4gb_payload", oculusHeader(35, 0xFFFFFFFFu) + std::string(200, '\0'),
       "payload of 4294967295"},
      {"oculus", "oculus_truncated_result", ping + std::string(60, '\0'), "payload of 300"},
      {"oculus", "oculus_result_shorter_than_v1", oculusHeader(35, 60) + std::string(60, '\0'),
       "the v1 result alone needs 122"},
      {"pcap", "pcap_4gb_record",
       pcapHeader() + pcapRecordHeader(0xFFFFFFF0u) + std::string(64, '\0'),
       "more than the snap length"},
      {"pcap", "pcapng_4gb_block",
       std::string("\x0a\x0d\x0d\x0a\x1c\x00\x00\x00\x4d\x3c\x2b\x1a\x01\x00\x00\x00", 16) +
           std::string(8, '\xff') + std::string("\x1c\x00\x00\x00", 4) +
           std::string("\x06\x00\x00\x00\xf0\xff\xff\xff", 8) + std::string(64, '\0'),
       "no LiDAR data packets"},
      {"velodyne_db_xml", "db_xml_unclosed_points", "<points_><item><px><id_>0</id_>",
       "is not closed"},
  };
}

}  // namespace

class TestFuzzRegressions : public QObject {
  Q_OBJECT

 private slots:
  void replay_data() {
    QTest::addColumn<QString>("target");
    QTest::addColumn<QByteArray>("bytes");
    QTest::addColumn<bool>("refuse");
    QTest::addColumn<QString>("error");
    for (const HandMade& h : handMade())
      QTest::newRow(h.name) << h.target << QByteArray(h.bytes.data(), qsizetype(h.bytes.size()))
                            << true << h.error;
    const fs::path root = fs::path(WATERLINE_SOURCE_DIR) / "tests" / "fuzz_regressions";
    for (const auto& dir : fs::directory_iterator(root)) {
      if (!dir.is_directory()) continue;
      for (const auto& f : fs::directory_iterator(dir.path())) {
        if (!f.is_regular_file() || f.path().filename() == "README.md") continue;
        const std::string bytes = slurp(f.path());
        const std::string name = f.path().filename().string();
        const std::string row = dir.path().filename().string() + "/" + name;
        QTest::newRow(row.c_str()) << QString::fromStdString(dir.path().filename().string())
                                   << QByteArray(bytes.data(), qsizetype(bytes.size()))
                                   << (name.rfind("accepted-", 0) != 0) << QString();
      }
    }
  }

  void replay() {
    QFETCH(QString, target);
    QFETCH(QByteArray, bytes);
    QFETCH(bool, refuse);
    QFETCH(QString, error);
    const wl::fuzz::Target* t = wl::fuzz::findTarget(target.toStdString());
    QVERIFY2(t, qPrintable("tests/fuzz_regressions/" + target + " is no fuzz target's folder"));
    wl::fuzz::Outcome out;
    const auto start = std::chrono::steady_clock::now();
    try {
      out = t->run(reinterpret_cast<const std::uint8_t*>(bytes.constData()),
                   static_cast<std::size_t>(bytes.size()));
    } catch (const std::exception& e) {
      QFAIL(qPrintable(
          QString("%1 thrown instead of an InputError: %2").arg(typeid(e).name(), e.what())));
    }
    const double s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    QVERIFY2(s < kSecondsPerInput, qPrintable(QString("took %1 s").arg(s)));
    if (!refuse) {
      QVERIFY2(!out.refused, qPrintable("refused: " + QString::fromStdString(out.error)));
      return;
    }
    QVERIFY2(out.refused, "read without an error");
    QVERIFY2(error.isEmpty() || QString::fromStdString(out.error).contains(error),
             qPrintable("the error \"" + QString::fromStdString(out.error) + "\" does not say \"" +
                        error + "\""));
  }

  // The real files of ../shared/data go through the same entry points and are read.
  void realFilesAccepted_data() {
    QTest::addColumn<QString>("target");
    QTest::addColumn<QString>("file");
    for (const char* f : {"bun0.pcd", "bun4.pcd", "car6.pcd", "milk.pcd", "lamppost.pcd"})
      QTest::newRow(f) << "pcd" << QString("pcl_testdata/") + f;
    QTest::newRow("bun_zipper_res4.ply mesh")
        << "ply_mesh"
        << "stanford_bunny/reconstruction/bun_zipper_res4.ply";
    QTest::newRow("bun_zipper_res4.ply cloud")
        << "ply_cloud"
        << "stanford_bunny/reconstruction/bun_zipper_res4.ply";
    QTest::newRow("one_ping_8bit.raw") << "oculus"
                                       << "oculus_sonar_pings/one_ping_8bit.raw";
    QTest::newRow("three_pings_8bit.raw") << "oculus"
                                          << "oculus_sonar_pings/three_pings_8bit.raw";
    QTest::newRow("VLP-16 capture") << "pcap"
                                    << "velodyne_pcap_veloview/"
                                       "vlp-16-test-90deg-1-50-frames_VLP-16.pcap";
    QTest::newRow("HDL-32E capture") << "pcap"
                                     << "velodyne_pcap_veloview/"
                                        "monterey-first-100-packets_HDL-32E.pcap";
    QTest::newRow("input_pingmode_3.dat") << "aris"
                                          << "aris_sonar_sdk_raw_frames/input_pingmode_3.dat";
  }

  void realFilesAccepted() {
    QFETCH(QString, target);
    QFETCH(QString, file);
    WL_REQUIRE_DATA(file.toStdString());
    const std::string bytes = slurp(wl::test::dataDir() / file.toStdString());
    const wl::fuzz::Outcome out =
        wl::fuzz::findTarget(target.toStdString())
            ->run(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
    QVERIFY2(!out.refused, qPrintable(QString::fromStdString(out.error)));
  }
};

QTEST_APPLESS_MAIN(TestFuzzRegressions)
#include "test_fuzz_regressions.moc"
