// fuzz_make_seeds --list: every target's name and max_len, one per line.
// fuzz_make_seeds OUT [DATA]: the seed corpus of every fuzz target, in OUT/<target>/:
// small files written by the project's own writers (every encoding they have), inputs
// built by hand for what no writer produces (big-endian PLY, Oculus v2 messages with
// 16-bit samples and gains), and, when DATA (../shared/data) is given, the real files
// there or small valid pieces of them. Seeds are kept at or under the target's max_len.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "core/common/error.hpp"
#include "core/io/json_file.hpp"
#include "core/io/kitti_bin.hpp"
#include "core/io/lzf.hpp"
#include "core/io/mapped_file.hpp"
#include "core/io/mission.hpp"
#include "core/io/pcd.hpp"
#include "core/io/pcd_header.hpp"
#include "core/io/ply.hpp"
#include "core/io/sonar_ping.hpp"
#include "core/io/tum.hpp"
#include "core/occupancy/occupancy_export.hpp"
#include "core/project/project_file.hpp"
#include "fuzz/entries/reader_entries.hpp"

namespace fs = std::filesystem;
using namespace wl;

namespace {

fs::path g_out;

std::string slurp(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Writes a seed unless it is longer than the target's max_len.
void seed(const std::string& target, const std::string& name, const std::string& bytes) {
  const fuzz::Target* t = fuzz::findTarget(target);
  if (!t) throw UsageError("no target " + target);
  if (bytes.size() > t->max_len) return;
  fs::create_directories(g_out / target);
  std::ofstream(g_out / target / name, std::ios::binary) << bytes;
}

// A file written by a writer into a scratch folder, as a seed.
template <class Write>
void written(const std::string& target, const std::string& name, Write&& write) {
  const fs::path tmp = g_out / ".scratch" / name;
  fs::create_directories(tmp.parent_path());
  write(tmp);
  seed(target, name, slurp(tmp));
}

PointCloud smallCloud(std::size_t n, bool intensity, bool normals, bool source) {
  PointCloud c;
  for (std::size_t i = 0; i < n; ++i) {
    const float a = 0.37f * static_cast<float>(i);
    c.points.emplace_back(std::cos(a) * 5, std::sin(a) * 5, 0.1f * static_cast<float>(i));
    if (intensity) c.intensity.push_back(static_cast<float>(i % 7) * 10);
    if (normals) c.normals.emplace_back(std::cos(a), std::sin(a), 0);
    if (source) c.source.push_back(static_cast<std::uint8_t>(i % 2));
  }
  return c;
}

TriangleMesh smallMesh() {
  TriangleMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.5f, 0.5f, 1}};
  m.faces = {{0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}, {0, 2, 1}};
  m.face_submerged = {0, 1, 0, 1, 1};
  m.vertex_source = {0, 0, 1, 1, 0};
  return m;
}

void putU16(std::string& b, std::size_t at, std::uint16_t v) { std::memcpy(&b[at], &v, 2); }
void putU32(std::string& b, std::size_t at, std::uint32_t v) { std::memcpy(&b[at], &v, 4); }
void putF64(std::string& b, std::size_t at, double v) { std::memcpy(&b[at], &v, 8); }
void putF32(std::string& b, std::size_t at, float v) { std::memcpy(&b[at], &v, 4); }

// An Oculus SimplePingResult v2 message (docs/formats.md "Oculus captures" offsets).
std::string oculusV2(int bins, int beams, bool sixteen_bit, bool gain) {
  const std::size_t fixed = 202, image_at = fixed + 2 * static_cast<std::size_t>(beams);
  const std::size_t row = static_cast<std::size_t>(beams) * (sixteen_bit ? 2 : 1) + (gain ? 4 : 0);
  const std::size_t len = image_at + static_cast<std::size_t>(bins) * row;
  std::string m(len, '\0');
  putU16(m, 0, 0x4F53);
  putU16(m, 6, 35);
  putU16(m, 8, 2);
  putU32(m, 10, static_cast<std::uint32_t>(len - 16));
  m[16] = 2;                                // master mode
  m[20] = static_cast<char>(gain ? 5 : 1);  // range in metres (+ send gain)
  putF64(m, 21, 5.0);
  putF64(m, 29, 50.0);
  putU32(m, 89, 7);
  putF64(m, 97, 2.1e6);
  putF64(m, 145, 1500.0);
  putF64(m, 153, 12.5);
  m[161] = sixteen_bit ? 1 : 0;
  putF64(m, 162, 0.01);
  putU16(m, 170, static_cast<std::uint16_t>(bins));
  putU16(m, 172, static_cast<std::uint16_t>(beams));
  putU32(m, 190, static_cast<std::uint32_t>(image_at));
  putU32(m, 194, static_cast<std::uint32_t>(static_cast<std::size_t>(bins) * row));
  putU32(m, 198, static_cast<std::uint32_t>(len));
  for (int b = 0; b < beams; ++b)
    putU16(m, fixed + 2 * static_cast<std::size_t>(b),
           static_cast<std::uint16_t>(static_cast<std::int16_t>(-3000 + 6000 * b / beams)));
  for (int r = 0; r < bins; ++r) {
    std::size_t at = image_at + static_cast<std::size_t>(r) * row;
    if (gain) putF32(m, at, 1.0f + static_cast<float>(r)), at += 4;
    for (int b = 0; b < beams; ++b) {
      const int v = (r * 31 + b * 7) % 250;
      if (sixteen_bit)
        putU16(m, at + 2 * static_cast<std::size_t>(b), static_cast<std::uint16_t>(v * 200));
      else
        m[at + static_cast<std::size_t>(b)] = static_cast<char>(v);
    }
  }
  return m;
}

// The first message of a real v1 capture with its image cut to `bins` rows (sizes fixed
// up), so that a seed stays small and still valid.
std::string shrinkOculusV1(const std::string& real, int bins) {
  if (real.size() < 122) return {};
  std::uint16_t beams = 0;
  std::uint32_t image_at = 0;
  std::memcpy(&beams, &real[108], 2);
  std::memcpy(&image_at, &real[110], 4);
  const bool gain = (static_cast<unsigned char>(real[20]) & 4) != 0;
  const std::size_t row = beams * (real[97] == 1 ? 2u : 1u) + (gain ? 4u : 0u);
  const std::size_t len = image_at + static_cast<std::size_t>(bins) * row;
  if (len > real.size()) return {};
  std::string m = real.substr(0, len);
  putU32(m, 10, static_cast<std::uint32_t>(len - 16));
  putU16(m, 106, static_cast<std::uint16_t>(bins));
  putU32(m, 114, static_cast<std::uint32_t>(static_cast<std::size_t>(bins) * row));
  putU32(m, 118, static_cast<std::uint32_t>(len));
  return m;
}

// ---- Packet captures: little builders from the pcap / IPv4 / UDP layouts ----

void putN(std::string& b, std::uint64_t v, int n, bool big) {
  for (int i = 0; i < n; ++i) b.push_back(static_cast<char>(v >> (big ? 8 * (n - 1 - i) : 8 * i)));
}

// An Ethernet frame of one IPv4 UDP datagram to `port` (fragment fields given).
std::string udpFrame(std::uint16_t port, const std::string& payload, std::uint16_t frag = 0,
                     std::size_t ip_payload = 0, bool vlan = false) {
  std::string f(12, '\x11');
  if (vlan) putN(f, 0x81000064, 4, true);
  putN(f, 0x0800, 2, true);
  std::string udp;
  putN(udp, 2368, 2, true);
  putN(udp, port, 2, true);
  putN(udp, 8 + payload.size(), 2, true);
  putN(udp, 0, 2, true);
  udp += payload;
  const std::string body = frag ? payload : udp;
  putN(f, 0x4500, 2, true);
  putN(f, 20 + (ip_payload ? ip_payload : body.size()), 2, true);
  putN(f, 7, 2, true);
  putN(f, frag, 2, true);
  putN(f, 0x4011, 2, true);
  putN(f, 0, 2, true);
  putN(f, 0xC0A801C8, 4, true);
  putN(f, 0xFFFFFFFF, 4, true);
  return f + body;
}

std::string classicPcap(const std::vector<std::string>& frames, bool big, bool nano) {
  std::string b;
  putN(b, nano ? 0xa1b23c4d : 0xa1b2c3d4, 4, big);
  putN(b, 0x00020004, 4, big);
  putN(b, 0, 8, big);
  putN(b, 65535, 4, big);
  putN(b, 1, 4, big);
  for (std::size_t k = 0; k < frames.size(); ++k) {
    putN(b, 1000 + k / 1000, 4, big);
    putN(b, (k % 1000) * (nano ? 553000 : 553), 4, big);
    putN(b, frames[k].size(), 4, big);
    putN(b, frames[k].size(), 4, big);
    b += frames[k];
  }
  return b;
}

// A Velodyne data payload: 12 blocks at azimuth az0 + 40 b, upper (or alternating
// lower) blocks, ranges of 10 m, then time stamp and factory bytes.
std::string velodynePayload(int az0, bool lower, std::uint32_t us, std::uint8_t ret,
                            std::uint8_t product) {
  std::string p;
  for (int b = 0; b < 12; ++b) {
    putN(p, lower && b % 2 ? 0xDDFF : 0xEEFF, 2, false);
    putN(p, static_cast<std::uint64_t>((az0 + 40 * (lower ? b / 2 : b)) % 36000), 2, false);
    for (int j = 0; j < 32; ++j) {
      putN(p, 5000 + 3 * j, 2, false);
      p.push_back(static_cast<char>(j));
    }
  }
  putN(p, us, 4, false);
  p.push_back(static_cast<char>(ret));
  p.push_back(static_cast<char>(product));
  return p;
}

void captureSeeds() {
  std::vector<std::string> vlp, hdl32, hdl64;
  for (int k = 0; k < 30; ++k) {
    vlp.push_back(udpFrame(2368, velodynePayload(35000 + 480 * k, false, 1327 * k, 0x37, 0x22)));
    hdl32.push_back(udpFrame(2368, velodynePayload(35000 + 480 * k, false, 553 * k, 0x39, 0x21)));
    hdl64.push_back(udpFrame(2368, velodynePayload(35500 + 240 * k, true, 288 * k, 0, 0)));
  }
  std::string position(512, '\0');
  const std::string nmea =
      "$GPRMC,220632,A,3707.8324,N,12139.2864,W,000.0,144.7,111212,013.8,E,D*09";
  position.replace(206, nmea.size(), nmea);
  vlp.insert(vlp.begin() + 3, udpFrame(8308, position, 0, 0, true));
  seed("pcap", "hand_vlp16_le_us.pcap", classicPcap(vlp, false, false));
  seed("pcap", "hand_hdl32_dual_be_ns.pcap", classicPcap(hdl32, true, true));
  seed("pcap", "hand_hdl64_le_us.pcap", classicPcap(hdl64, false, false));
  // One data packet in two IP fragments of 1000 and 214 bytes (UDP header included).
  const std::string payload = velodynePayload(0, false, 0, 0x37, 0x22);
  std::string udp;
  putN(udp, 2368, 2, true);
  putN(udp, 2368, 2, true);
  putN(udp, 8 + payload.size(), 2, true);
  putN(udp, 0, 2, true);
  udp += payload;
  std::vector<std::string> frags = {udpFrame(2368, udp.substr(0, 1000), 0x2000, 1000),
                                    udpFrame(2368, udp.substr(1000), 1000 / 8, udp.size() - 1000)};
  seed("pcap", "hand_fragmented.pcap", classicPcap(frags, false, false));
  seed("velodyne_db_xml", "hand_two_lasers_of_32.xml", [] {
    std::string x = "<DB><distLSB_>0.2</distLSB_><enabled_><item>1</item></enabled_><points_>";
    for (int i = 0; i < 32; ++i)
      x += "<item><px><id_>" + std::to_string(i) + "</id_><rotCorrection_>-1.5</rotCorrection_>" +
           "<vertCorrection_>" + std::to_string(-30 + i) + "</vertCorrection_><distCorrection_>" +
           "110.2</distCorrection_><distCorrectionX_>112</distCorrectionX_><distCorrectionY_>" +
           "111</distCorrectionY_><vertOffsetCorrection_>20.1</vertOffsetCorrection_>" +
           "<horizOffsetCorrection_>2.6</horizOffsetCorrection_><focalDistance_>1500" +
           "</focalDistance_><focalSlope_>1.1</focalSlope_></px></item>";
    return x + "</points_></DB>";
  }());
}

void writerSeeds() {
  captureSeeds();
  const PointCloud full = smallCloud(40, true, true, false);
  const PointCloud bare = smallCloud(25, false, false, false);
  for (auto [e, n] : {std::pair{PcdEncoding::Ascii, "ascii"},
                      {PcdEncoding::Binary, "binary"},
                      {PcdEncoding::BinaryCompressed, "binary_compressed"}}) {
    written("pcd", std::string("writer_") + n + ".pcd",
            [&, e = e](const fs::path& f) { writePcd(f, full, e); });
    written("pcd", std::string("writer_bare_") + n + ".pcd",
            [&, e = e](const fs::path& f) { writePcd(f, bare, e); });
  }
  seed("pcd", "hand_types.pcd",
       "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z intensity _ rgb\nSIZE 8 2 1 4 1 4\n"
       "TYPE F I U U U F\nCOUNT 1 1 1 1 3 1\nWIDTH 2\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\n"
       "POINTS 2\nDATA ascii\n1.5 -2 3 9 0 0 0 1e3\nnan 4 5 6 1 2 3 0\n");
  seed("pcd", "hand_v05.pcd",
       "COLUMNS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 1\nDATA ascii\n1 2 3\n");

  // LZF: the declared size, then a block from our encoder.
  for (const std::string& text :
       {std::string(3000, 'a'), std::string("x y z intensity 0.125 0.25 0.5 1 2 4 8 16 32"),
        slurp(g_out / "pcd" / "writer_binary.pcd")}) {
    const auto packed =
        lzfCompress(reinterpret_cast<const std::uint8_t*>(text.data()), text.size());
    std::string s(4, '\0');
    putU32(s, 0, static_cast<std::uint32_t>(text.size()));
    s.append(reinterpret_cast<const char*>(packed.data()), packed.size());
    seed("lzf", "writer_" + std::to_string(text.size()) + ".lzf", s);
  }

  const PointCloud with_source = smallCloud(30, true, true, true);
  std::vector<float> prob(with_source.size(), 0.75f);
  PlyCloudExtras extras;
  extras.float_props.emplace_back("probability", &prob);
  for (auto [e, n] : {std::pair{PlyEncoding::BinaryLittleEndian, "binary"},
                      std::pair{PlyEncoding::Ascii, "ascii"}}) {
    written("ply_cloud", std::string("writer_") + n + ".ply",
            [&, e = e](const fs::path& f) { writePlyCloud(f, with_source, extras, e); });
    written("ply_cloud", std::string("writer_bare_") + n + ".ply",
            [&, e = e](const fs::path& f) { writePlyCloud(f, bare, {}, e); });
    written("ply_mesh", std::string("writer_") + n + ".ply",
            [&, e = e](const fs::path& f) { writePlyMesh(f, smallMesh(), e); });
    written("ply_stream", std::string("writer_") + n + ".ply",
            [&, e = e](const fs::path& f) { writePlyCloud(f, with_source, {}, e); });
  }
  std::string be =
      "ply\nformat binary_big_endian 1.0\ncomment hand-made\nelement range_grid 2\n"
      "property uchar n\nelement vertex 2\nproperty double x\nproperty short y\n"
      "property float z\nproperty list uchar int extra\nproperty ushort intensity\nend_header\n";
  be += std::string("\x01\x02", 2);
  for (int v = 0; v < 2; ++v) {
    be += std::string("\x3f\xf0\0\0\0\0\0\0", 8) + std::string("\xff\xfe", 2) +
          std::string("\x40\x40\0\0", 4) + std::string("\x01\0\0\0\x05", 5) +
          std::string("\x01\x00", 2);
  }
  seed("ply_cloud", "hand_big_endian.ply", be);
  seed("ply_mesh", "hand_ascii_quad.ply",
       "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
       "property float z\nproperty uchar source\nelement face 1\nproperty list uchar int "
       "vertex_indices\nproperty uchar submerged\nend_header\n0 0 0 0\n1 0 0 1\n1 1 0 0\n0 1 0 "
       "1\n4 0 1 2 3 1\n");

  OccupiedVoxels vox;
  vox.centres = smallCloud(20, false, false, true);
  for (auto& s : vox.centres.source) s = static_cast<std::uint8_t>(s * 2);
  vox.probability.assign(20, 0.8f);
  written("occupancy_ply", "writer_sources.ply",
          [&](const fs::path& f) { writeOccupancyPly(f, vox); });
  vox.centres.source.clear();
  written("occupancy_ply", "writer.ply", [&](const fs::path& f) { writeOccupancyPly(f, vox); });
  seed("occupancy_ply", "hand_ascii.ply",
       "ply\nformat ascii 1.0\nelement note 1\nproperty uchar a\nelement vertex 2\nproperty float "
       "x\nproperty float y\nproperty float z\nproperty uchar source\nproperty float "
       "probability\nend_header\n7\n0 0 0 1 0.5\n1 2 3 2 1\n");

  written("kitti_bin", "writer.bin", [&](const fs::path& f) { writeKittiBin(f, full); });
  written("kitti_bin", "writer_no_intensity.bin",
          [&](const fs::path& f) { writeKittiBin(f, bare); });

  Trajectory traj;
  for (int i = 0; i < 6; ++i) {
    StampedPose sp;
    sp.t = 0.1 * i;
    sp.pose = Pose::Identity();
    sp.pose.translation() = Eigen::Vector3d(i, 0.5 * i, -0.1 * i);
    sp.pose.linear() = Eigen::AngleAxisd(0.1 * i, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    traj.push_back(sp);
  }
  written("tum", "writer.tum", [&](const fs::path& f) { writeTum(f, traj); });
  seed("tum", "hand_comments.tum",
       "# t tx ty tz qx qy qz qw\n\n1.0 0 0 0 0 0 0 1\r\n  # indented comment\n"
       "1.5 1e-3 -2 3.25 0 0 0.7071068 0.7071068 # trailing\n");

  // Missions read in the fuzzer's fixture folder (fuzz/entries: lidar/00000{0,1}.pcd,
  // sonar/00000{0,1}.pgm, sonar/background.pgm, 16 beams x 8 bins).
  Mission m;
  m.root = g_out / ".scratch" / "mission";
  m.name = "fuzz-seed";
  m.created_by = "fuzz_make_seeds";
  m.lidar_model = "simulated";
  m.scans = {{"lidar/000000.pcd", 0.0}, {"lidar/000001.pcd", 0.1}};
  seed("mission", "writer_lidar_only.json", missionToJson(m).dump(2));
  SonarSpec s;
  s.model = "simulated";
  s.beams = 16;
  s.range_bins = 8;
  s.surface_up_in_sonar = Eigen::Vector3d(0, 0, 1);
  s.depth_m = 0.35;
  s.background = "sonar/background.pgm";
  s.pings = {{"sonar/000000.pgm", 0.03}, {"sonar/000001.pgm", 0.13}};
  m.sonar = s;
  m.sonar_to_lidar = poseFromXyzRpyDeg(Eigen::Vector3d(0, -0.3, -1.2), Eigen::Vector3d(90, 0, 0));
  const std::string mission_json = missionToJson(m).dump(2);
  seed("mission", "writer_sonar.json", mission_json);
  seed("json", "writer_mission.json", mission_json);
  seed("json", "hand_report.json",
       R"({"input": "jetty", "parameters": {"voxel_m": 0.1, "occupancy_threshold": 0.5},)"
       R"( "scans_detail": [{"index": 0, "t": 0.0, "status": "used"}, {"index": 1, "t": 0.1,)"
       R"( "status": "rejected"}], "track": {"tracked_pct": 97.5, "lost_intervals":)"
       R"( [{"start_s": 1.0, "end_s": 1.5}]}, "stages": {"mesh": {"vertices": 12, "s": 1e-3,)"
       R"( "ok": true, "note": null, "u": "\u00e9\ud83d\ude00"}}})");

  // Project files: this build's writer (every parameter, a history, a camera, a
  // measurement) and a version-0 file by hand.
  Project proj;
  proj.input = "/data/jetty";
  proj.input_kind = "mission";
  proj.result_dir = "/data/jetty-result";
  proj.extrinsics_history.push_back({Eigen::Vector3d(0, -0.3, -1.2), Eigen::Vector3d(90, 0, 0),
                                     "2026-12-25T06:00:00Z", "mission"});
  proj.views.front().camera = CameraState{};
  proj.measurements = nlohmann::json::array(
      {{{"kind", "distance"}, {"points_m", {{0, 0, 0}, {1, 2, 3}}}, {"label", "pillar"}}});
  seed("project", "writer.wlproj", projectToJson(proj, "/data").dump(1));
  seed("project", "hand_version0.wlproj",
       R"({"format": "waterline-project", "version": 0, "input": "jetty", "input_kind":)"
       R"( "mission", "mode": "combined", "parameters": {"cell_size_m": 0.25},)"
       R"( "sonar_to_lidar": {"translation_m": [0, -0.3, -1.2], "rpy_deg": [90, 0, 0]},)"
       R"( "result_dir": "out"})");

  SonarPing pgm;
  pgm.beams = 16;
  pgm.bins = 8;
  for (int i = 0; i < 128; ++i) pgm.intensity.push_back(static_cast<std::uint8_t>(i * 2));
  written("sonar_pgm", "writer.pgm", [&](const fs::path& f) { writeSonarPgm(f, pgm); });
  seed("sonar_pgm", "hand_comment.pgm", std::string("P5 # c\n4\n# c2\n2 255\n") + "abcdefgh");

  seed("oculus", "hand_v2_16bit_gain.oculus", oculusV2(6, 8, true, true));
  seed("oculus", "hand_v2_8bit.oculus", oculusV2(5, 12, false, false));
  std::string other(24, '\0');  // a message of another type, then a ping
  putU16(other, 0, 0x4F53);
  putU16(other, 6, 0x80);
  putU32(other, 10, 8);
  seed("oculus", "hand_other_then_ping.oculus", other + oculusV2(3, 4, false, true));

  std::string frame(48 * 200, '\0');  // a smooth ping mode 1 frame, reordered
  for (std::size_t i = 0; i < frame.size(); ++i)
    frame[i] = static_cast<char>((i / 48) % 200 + (i % 48));
  seed("aris", "hand_mode1_smooth.aris", frame);
}

void realSeeds(const fs::path& data) {
  auto each = [&](const fs::path& dir, auto&& f) {
    std::error_code ec;
    if (!fs::is_directory(data / dir, ec)) {
      std::printf("fuzz_make_seeds: %s not found, no real seeds from it\n",
                  (data / dir).string().c_str());
      return;
    }
    for (const auto& e : fs::directory_iterator(data / dir))
      if (e.is_regular_file()) f(e.path());
  };
  each("pcl_testdata", [&](const fs::path& p) {
    if (p.extension() != ".pcd") return;
    const std::string bytes = slurp(p);
    seed("pcd", "real_" + p.filename().string(), bytes);
    // A binary_compressed file's LZF block, as the LZF target's input.
    try {
      const PcdHeader h = parsePcdHeader(p, bytes.data(), bytes.size());
      if (h.data != PcdHeader::Data::BinaryCompressed || bytes.size() < h.data_offset + 8) return;
      std::uint32_t sz[2];
      std::memcpy(sz, &bytes[h.data_offset], 8);
      if (bytes.size() < h.data_offset + 8 + sz[0]) return;
      std::string s(4, '\0');
      putU32(s, 0, sz[1]);
      s += bytes.substr(h.data_offset + 8, sz[0]);
      seed("lzf", "real_" + p.stem().string() + ".lzf", s);
    } catch (const Error&) {
    }
  });
  each("stanford_bunny/reconstruction", [&](const fs::path& p) {
    if (p.extension() != ".ply") return;
    const std::string bytes = slurp(p);
    seed("ply_mesh", "real_" + p.filename().string(), bytes);
    seed("ply_cloud", "real_" + p.filename().string(), bytes);
  });
  each("stanford_bunny/data", [&](const fs::path& p) {
    if (p.extension() != ".ply") return;
    // A range scan's first 400 points, rewritten in both encodings (whole scans are
    // ~2 MB); the real header is a seed of its own.
    PointCloud c = readPlyCloud(p);
    c.points.resize(std::min<std::size_t>(c.size(), 400));
    if (c.hasIntensity()) c.intensity.resize(c.size());
    if (c.hasNormals()) c.normals.resize(c.size());
    written("ply_cloud", "real_" + p.stem().string() + "_400.ply",
            [&](const fs::path& f) { writePlyCloud(f, c); });
    const std::string bytes = slurp(p);
    const std::size_t end = bytes.find("end_header\n");
    if (end != std::string::npos)
      seed("ply_cloud", "real_" + p.stem().string() + "_head.ply", bytes.substr(0, end + 4000));
  });
  each("oculus_sonar_pings", [&](const fs::path& p) {
    if (p.extension() != ".raw") return;
    const std::string bytes = slurp(p);
    for (int bins : {3, 40})
      if (auto m = shrinkOculusV1(bytes, bins); !m.empty())
        seed("oculus", "real_" + p.stem().string() + "_" + std::to_string(bins) + "rows.oculus", m);
  });
  // The head of each real capture (its last record cut: a truncated end is read too).
  for (const char* dir : {"velodyne_pcap_veloview", "ouster_pcap_with_poses"})
    each(dir, [&](const fs::path& p) {
      if (p.extension() == ".pcap")
        seed("pcap", "real_" + p.stem().string() + "_head.pcap", slurp(p).substr(0, 60000));
    });
  each("aris_sonar_sdk_raw_frames", [&](const fs::path& p) {
    if (p.extension() == ".dat") seed("aris", "real_" + p.filename().string(), slurp(p));
  });
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 2 && std::string(argv[1]) == "--list") {
    for (const fuzz::Target& t : fuzz::targets())
      std::printf("%.*s %zu\n", static_cast<int>(t.name.size()), t.name.data(), t.max_len);
    return 0;
  }
  if (argc < 2) {
    std::fprintf(stderr, "usage: fuzz_make_seeds OUT [DATA]\n");
    return 2;
  }
  g_out = argv[1];
  try {
    writerSeeds();
    if (argc > 2) realSeeds(argv[2]);
    fs::remove_all(g_out / ".scratch");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz_make_seeds: %s\n", e.what());
    return 1;
  }
  return 0;
}
