#include "fuzz/entries/reader_entries.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <mutex>
#include <stdexcept>
#include <typeinfo>
#include <vector>

#include "core/capture/capture_reader.hpp"
#include "core/capture/velodyne_calibration.hpp"
#include "core/common/error.hpp"
#include "core/io/json_file.hpp"
#include "core/io/kitti_bin.hpp"
#include "core/io/lzf.hpp"
#include "core/io/mapped_file.hpp"
#include "core/io/mission.hpp"
#include "core/io/pcd.hpp"
#include "core/io/ply.hpp"
#include "core/io/ply_vertex_stream.hpp"
#include "core/io/sonar_ping.hpp"
#include "core/io/tum.hpp"
#include "core/occupancy/occupancy_export.hpp"
#include "core/project/project_file.hpp"
#include "core/sonar/aris.hpp"
#include "core/sonar/mission_ping.hpp"
#include "core/sonar/oculus.hpp"
#include "core/sonar/sonar_file.hpp"

namespace wl::fuzz {
namespace {

namespace fs = std::filesystem;

MappedFile bytesAs(const char* name, const std::uint8_t* data, std::size_t size) {
  return MappedFile(name, reinterpret_cast<const char*>(data), size);
}

// Runs f; an InputError that names a file under `input` (the input itself, or for a
// mission the folder it is read in) is a refusal, any other exception propagates.
template <class F>
Outcome refusedOr(const fs::path& input, F&& f) {
  try {
    f();
    return {};
  } catch (const InputError& e) {
    const std::string file = e.file().string(), where = input.string();
    if (file.empty() || file.compare(0, where.size(), where) != 0)
      throw std::logic_error("the InputError names \"" + file + "\", not the input \"" + where +
                             "\": " + e.what());
    if (e.reason().empty()) throw std::logic_error("an InputError without a reason: " + file);
    return {true, e.what()};
  }
}

Outcome pcd(const std::uint8_t* d, std::size_t n) {
  const MappedFile bytes = bytesAs("fuzz.pcd", d, n);
  return refusedOr(bytes.path(), [&] {
    ReadStats stats;
    const PointCloud c = readPcd(bytes, stats);
    if (c.size() + stats.dropped_non_finite != stats.points_in_file)
      throw std::logic_error("readPcd: kept + dropped is not the points in the file");
  });
}

// The LZF decoder alone: the first 4 bytes (little-endian) are the declared decompressed
// size, the rest the compressed block; and the rest compressed by our encoder must
// decompress to itself.
Outcome lzf(const std::uint8_t* d, std::size_t n) {
  if (n < 4) return {true, "shorter than the size word"};
  std::uint32_t declared = 0;
  std::memcpy(&declared, d, 4);
  std::vector<std::uint8_t> out;
  const auto err = lzfDecompress(d + 4, n - 4, out, declared);
  const std::vector<std::uint8_t> packed = lzfCompress(d + 4, n - 4);
  std::vector<std::uint8_t> back;
  if (lzfDecompress(packed.data(), packed.size(), back, n - 4) ||
      !std::equal(back.begin(), back.end(), d + 4, d + n))
    throw std::logic_error("lzfCompress output does not decompress to its input");
  if (err) return {true, "at byte " + std::to_string(err->input_offset) + ": " + err->what};
  return {};
}

Outcome plyCloud(const std::uint8_t* d, std::size_t n) {
  const MappedFile bytes = bytesAs("fuzz.ply", d, n);
  return refusedOr(bytes.path(), [&] {
    ReadStats stats;
    const PointCloud c = readPlyCloud(bytes, stats);
    c.checkConsistent();
  });
}

Outcome plyMesh(const std::uint8_t* d, std::size_t n) {
  const MappedFile bytes = bytesAs("mesh.ply", d, n);
  return refusedOr(bytes.path(), [&] {
    const TriangleMesh m = readPlyMesh(bytes);
    for (const auto& f : m.faces)
      for (int k = 0; k < 3; ++k)
        if (f[k] < 0 || static_cast<std::size_t>(f[k]) >= m.vertices.size())
          throw std::logic_error("readPlyMesh returned a face with an index out of range");
  });
}

// The chunked reader of dense.ply, in small chunks so that chunk boundaries are crossed.
Outcome plyStream(const std::uint8_t* d, std::size_t n) {
  const fs::path name = "dense.ply";
  return refusedOr(name, [&] {
    PlyVertexStream s(std::make_unique<MappedFile>(name, reinterpret_cast<const char*>(d), n));
    PointCloud chunk;
    std::uint64_t total = 0;
    while (s.next(chunk, 7)) total += chunk.size();
    if (total != s.size()) throw std::logic_error("PlyVertexStream: chunks do not add up");
  });
}

Outcome occupancyPly(const std::uint8_t* d, std::size_t n) {
  const MappedFile bytes = bytesAs("occupancy.ply", d, n);
  return refusedOr(bytes.path(), [&] { (void)readOccupancyPly(bytes); });
}

Outcome kittiBin(const std::uint8_t* d, std::size_t n) {
  const MappedFile bytes = bytesAs("fuzz.bin", d, n);
  return refusedOr(bytes.path(), [&] {
    ReadStats stats;
    (void)readKittiBin(bytes, stats);
  });
}

Outcome tum(const std::uint8_t* d, std::size_t n) {
  const MappedFile bytes = bytesAs("trajectory.tum", d, n);
  return refusedOr(bytes.path(), [&] { (void)readTum(bytes); });
}

// report.json and the other JSON files of a result folder (readJsonFile).
Outcome json(const std::uint8_t* d, std::size_t n) {
  const fs::path name = "report.json";
  return refusedOr(name, [&] {
    (void)parseJsonText(name, std::string_view(reinterpret_cast<const char*>(d), n));
  });
}

// A project file (.wlproj): the schema's checks, version 0's migration, the parameters'
// validation (parseProjectText, as readProjectFile reads it).
Outcome project(const std::uint8_t* d, std::size_t n) {
  const fs::path name = "fuzz.wlproj";
  return refusedOr(name, [&] {
    (void)parseProjectText(name, std::string_view(reinterpret_cast<const char*>(d), n));
  });
}

// The fixture folder's path for the exit handler that removes it (plain storage, which
// static destruction does not touch).
char g_mission_folder[4096];

void removeMissionFolder() {
  std::error_code ec;
  fs::remove_all(g_mission_folder, ec);
}

// A mission folder whose listed files exist (two scans, two 16-beam x 8-bin pings and a
// background), made once per process and removed at exit; the input is its mission.json.
const fs::path& missionFolder() {
  static const fs::path dir = [] {
    const fs::path root =
        fs::temp_directory_path() / ("waterline-fuzz-mission-" + std::to_string(::getpid()));
    std::snprintf(g_mission_folder, sizeof g_mission_folder, "%s", root.c_str());
    std::atexit(removeMissionFolder);
    fs::create_directories(root / "lidar");
    fs::create_directories(root / "sonar");
    PointCloud c;
    c.points = {{1, 2, 3}, {4, 5, 6}};
    writePcd(root / "lidar/000000.pcd", c);
    writePcd(root / "lidar/000001.pcd", c);
    SonarPing p;
    p.beams = 16;
    p.bins = 8;
    p.intensity.assign(16 * 8, 7);
    for (const char* f : {"sonar/000000.pgm", "sonar/000001.pgm", "sonar/background.pgm"})
      writeSonarPgm(root / f, p);
    return root;
  }();
  return dir;
}

Outcome mission(const std::uint8_t* d, std::size_t n) {
  const fs::path& dir = missionFolder();
  return refusedOr(dir, [&] {
    const Mission m = readMission(dir, std::string_view(reinterpret_cast<const char*>(d), n));
    if (!m.sonar) return;
    for (std::size_t i = 0; i < m.sonar->pings.size(); ++i) (void)sonar::readMissionPing(m, i);
    if (!m.sonar->background.empty()) (void)sonar::readMissionBackground(m);
  });
}

// A sonar ping file (PGM) of a mission whose sonar block matches the image's size, and
// of the default 256-beam sonar.
Outcome sonarPgm(const std::uint8_t* d, std::size_t n) {
  const MappedFile bytes = bytesAs("000000.pgm", d, n);
  return refusedOr(bytes.path(), [&] {
    const SonarPing pgm = readSonarPgm(bytes);
    if (pgm.intensity.size() !=
        static_cast<std::size_t>(pgm.bins) * static_cast<std::size_t>(pgm.beams))
      throw std::logic_error("readSonarPgm: image size is not bins x beams");
    SonarSpec spec;
    spec.beams = pgm.beams;
    (void)sonar::missionPing(spec, pgm, 0, bytes.path());
    (void)sonar::missionPing(SonarSpec{}, pgm, 0, bytes.path());
  });
}

Outcome oculus(const std::uint8_t* d, std::size_t n) {
  const fs::path name = "capture.oculus";
  return refusedOr(name, [&] {
    auto bytes = std::make_unique<MappedFile>(name, reinterpret_cast<const char*>(d), n);
    (void)sonar::detectSonarFile(*bytes);
    sonar::OculusReader reader(std::move(bytes));
    (void)sonar::summarizeOculus(reader);
  });
}

// An ARIS frame read with everything inferred, then with each ping mode given.
Outcome aris(const std::uint8_t* d, std::size_t n) {
  const MappedFile bytes = bytesAs("frame.aris", d, n);
  Outcome first = refusedOr(bytes.path(), [&] {
    (void)sonar::detectSonarFile(bytes);
    (void)sonar::readArisFrame(bytes);
  });
  for (int mode : {1, 3, 6, 9}) {
    sonar::ArisFrameOptions opt;
    opt.ping_mode = mode;
    opt.order = sonar::ArisOrder::Reordered;
    (void)refusedOr(bytes.path(), [&] { (void)sonar::readArisFrame(bytes, opt); });
  }
  return first;
}

// A packet capture read to the end through the whole path: pcap / pcapng records, the
// link layers, IPv4 fragment reassembly, Velodyne model detection and decoding (an
// Ouster capture is refused: no metadata beside bytes in memory).
Outcome pcap(const std::uint8_t* d, std::size_t n) {
  const fs::path name = "capture.pcap";
  return refusedOr(name, [&] {
    capture::CaptureOptions opt;
    opt.metadata_beside = false;
    capture::CaptureReader reader(
        std::make_unique<MappedFile>(name, reinterpret_cast<const char*>(d), n), opt);
    capture::LidarFrame f;
    while (reader.next(f))
      if (f.points.size() != f.time_s.size() || f.points.size() != f.laser.size())
        throw std::logic_error("CaptureReader: frame channels of different sizes");
  });
}

Outcome velodyneDbXml(const std::uint8_t* d, std::size_t n) {
  const fs::path name = "db.xml";
  return refusedOr(name, [&] {
    (void)capture::parseVelodyneDbXml(std::string(reinterpret_cast<const char*>(d), n), name);
  });
}

constexpr std::size_t kKiB = 1024;

const Target kTargets[] = {
    {"pcd", "readPcd: PCD ascii, binary, binary_compressed", 128 * kKiB, pcd},
    {"lzf", "lzfDecompress alone, and lzfCompress round trips", 64 * kKiB, lzf},
    {"ply_cloud", "readPlyCloud: PLY ascii, binary LE / BE (map.ply, dense.ply, scans)", 128 * kKiB,
     plyCloud},
    {"ply_mesh", "readPlyMesh (mesh.ply, truth/structure.ply)", 128 * kKiB, plyMesh},
    {"ply_stream", "PlyVertexStream (dense.ply in chunks)", 64 * kKiB, plyStream},
    {"occupancy_ply", "readOccupancyPly (occupancy.ply)", 64 * kKiB, occupancyPly},
    {"kitti_bin", "readKittiBin", 16 * kKiB, kittiBin},
    {"tum", "readTum (trajectory.tum)", 16 * kKiB, tum},
    {"json", "readJsonFile's parser (report.json, stage records)", 16 * kKiB, json},
    {"mission", "readMission (mission.json) and the mission's pings", 16 * kKiB, mission},
    {"project", "parseProjectText (project files, .wlproj; version 0 migrated)", 32 * kKiB,
     project},
    {"sonar_pgm", "readSonarPgm and missionPing (sonar/NNNNNN.pgm)", 64 * kKiB, sonarPgm},
    {"oculus", "detectSonarFile, OculusReader (Oculus captures)", 64 * kKiB, oculus},
    {"aris", "detectSonarFile, readArisFrame (header-less ARIS frames)", 64 * kKiB, aris},
    {"pcap", "CaptureReader: pcap / pcapng, UDP reassembly, Velodyne detection and decoding",
     64 * kKiB, pcap},
    {"velodyne_db_xml", "parseVelodyneDbXml (HDL-64E db.xml calibrations)", 32 * kKiB,
     velodyneDbXml},
};

}  // namespace

std::span<const Target> targets() { return kTargets; }

const Target* findTarget(std::string_view name) {
  for (const Target& t : kTargets)
    if (t.name == name) return &t;
  return nullptr;
}

int runOrAbort(const Target& target, const std::uint8_t* data, std::size_t size) {
  try {
    (void)target.run(data, size);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz_%.*s: %s thrown, not a refusal: %s\n",
                 static_cast<int>(target.name.size()), target.name.data(), typeid(e).name(),
                 e.what());
    std::abort();
  }
  return 0;
}

}  // namespace wl::fuzz
