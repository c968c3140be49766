// Fault injection on every writer of an output (docs/reliability.md "Fault injection"):
// report.json, the clouds (PLY binary and ascii, PCD, LAS, KITTI .bin, dense.ply's
// streaming writer, occupancy.ply), the meshes (PLY, OBJ, STL), occupancy.bt, the .ot
// tree, trajectory.tum and the project file. Each writer replaces a previous, complete
// file in a forked child that
//  - runs out of space (RLIMIT_FSIZE at half the new file, SIGXFSZ ignored: EFBIG),
//  - may not write into the folder (mode 0555; as root the child drops to user 65534),
//  - is killed with SIGKILL at a random moment of the save (200 times for four writers),
// and afterwards the folder holds the previous file byte for byte (or, after a kill, the
// new one, complete), an error naming the file, and no temporary file; a temporary that
// a killed save left is removed by the next save.
#include <octomap/OcTree.h>
#include <sys/stat.h>
#include <unistd.h>

#include <QtTest/QtTest>
#include <chrono>
#include <fstream>
#include <functional>
#include <memory>
#include <random>
#include <sstream>

#include "core/io/atomic_file.hpp"
#include "core/io/json_file.hpp"
#include "core/io/kitti_bin.hpp"
#include "core/io/las.hpp"
#include "core/io/mesh_obj.hpp"
#include "core/io/mesh_stl.hpp"
#include "core/io/pcd.hpp"
#include "core/io/ply.hpp"
#include "core/io/tum.hpp"
#include "core/mapping/streaming_ply_writer.hpp"
#include "core/occupancy/occupancy_export.hpp"
#include "core/occupancy/octree_io.hpp"
#include "core/pipeline/parameter_set.hpp"
#include "core/project/project_file.hpp"
#include "tests/common/synthetic_scene.hpp"
#include "tests/common/test_support.hpp"
#include "tests/reliability/fault_child.hpp"
#include "tests/reliability/reliability_support.hpp"

using namespace wl;
namespace fs = std::filesystem;

namespace {

// The folder's entries besides the file and what its writer puts beside it (an OBJ's
// .mtl): temporaries, partial files.
std::vector<std::string> strayEntries(const fs::path& dir, const std::string& keep) {
  const std::string stem = fs::path(keep).stem().string() + ".";
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name != keep && (name.find(".tmp-") != std::string::npos || name.rfind(stem, 0) != 0))
      out.push_back(name);
  }
  return out;
}

// The error names the file (or the file its writer writes beside it).
bool namesTheFile(const std::string& message, const std::string& file) {
  return message.find(file) != std::string::npos ||
         message.find(fs::path(file).stem().string() + ".") != std::string::npos;
}

PointCloud cloudOf(std::size_t n) {
  PointCloud c;
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-20, 20);
  for (std::size_t i = 0; i < n; ++i) {
    c.points.emplace_back(u(rng), u(rng), u(rng) * 0.2f);
    c.intensity.push_back(float(i % 100) / 100.0f);
  }
  return c;
}

TriangleMesh meshOf(int side) {
  TriangleMesh m;
  for (int y = 0; y <= side; ++y)
    for (int x = 0; x <= side; ++x) m.vertices.emplace_back(0.1f * x, 0.1f * y, 0.01f * (x ^ y));
  for (int y = 0; y < side; ++y)
    for (int x = 0; x < side; ++x) {
      const int a = y * (side + 1) + x, b = a + 1, c = a + side + 1, d = c + 1;
      m.faces.emplace_back(a, b, d);
      m.faces.emplace_back(a, d, c);
    }
  return m;
}

std::unique_ptr<octomap::OcTree> treeOf(std::size_t points) {
  auto tree = std::make_unique<octomap::OcTree>(0.1);
  for (const auto& p : cloudOf(points).points) tree->updateNode(p.x(), p.y(), p.z(), true);
  return tree;
}

struct WriterCase {
  std::string name;  // the output it stands for
  std::string file;
  std::function<void(const fs::path&, bool big)> write;  // big: the new, larger content
};

}  // namespace

class TestFaultInjection : public QObject {
  Q_OBJECT
  std::vector<WriterCase> cases_;
  fs::path project_input_;
  // As root the permission-denied child becomes user 65534, which must reach every folder
  // it reads or writes: the build tree may sit under a folder only root may enter (a fresh
  // clone under /root or /src), so as root those folders lie here instead, under the
  // system's temporary folder (world-searchable). Empty when not root.
  fs::path reachable_;

  // A fresh folder the dropped child can reach.
  fs::path childDir(const std::string& name) const {
    if (reachable_.empty()) return test::scratchDir(name);
    const fs::path d = reachable_ / name;
    fs::remove_all(d);
    fs::create_directories(d);
    openToAll(d);
    return d;
  }

  // Folders searchable and files readable by every user, whatever the umask (a fresh
  // root's may be 077): the dropped child reads what root wrote there.
  static void openToAll(const fs::path& root) {
    using fs::perms;
    const perms dir = perms::owner_all | perms::group_read | perms::group_exec |
                      perms::others_read | perms::others_exec;
    const perms file =
        perms::owner_read | perms::owner_write | perms::group_read | perms::others_read;
    fs::permissions(root, dir);
    for (const auto& e : fs::recursive_directory_iterator(root))
      fs::permissions(e.path(), e.is_directory() ? dir : file);
  }

  const WriterCase& find(const std::string& name) const {
    for (const auto& c : cases_)
      if (c.name == name) return c;
    throw std::runtime_error("no writer case " + name);
  }

  // A case's previous file in a fresh folder; returns its bytes.
  std::string prepare(const WriterCase& c, const fs::path& dir) {
    c.write(dir / c.file, false);
    return test::readBytes(dir / c.file);
  }

  // The new content's bytes, written without a fault in a folder of its own.
  std::string newBytes(const WriterCase& c) {
    const fs::path dir = test::scratchDir("fault_ref_" + c.name);
    c.write(dir / c.file, true);
    return test::readBytes(dir / c.file);
  }

 private slots:
  void initTestCase() {
    if (::geteuid() == 0) {
      reachable_ = fs::temp_directory_path() / ("wl-fault-injection-" + std::to_string(::getpid()));
      fs::remove_all(reachable_);
      fs::create_directories(reachable_);
      ::chmod(reachable_.c_str(), 0755);
    }
    project_input_ = childDir("fault_project_scans");
    test::writeSyntheticFolder(project_input_, 3, {}, 5.0f);
    if (!reachable_.empty()) openToAll(project_input_);
    const fs::path input = project_input_;
    cases_ = {
        {"report.json", "report.json",
         [](const fs::path& f, bool big) {
           nlohmann::json j;
           for (int i = 0; i < (big ? 4000 : 10); ++i) j["scans_detail"].push_back({{"index", i}});
           writeJsonFile(f, j);
         }},
        {"cloud.ply", "cloud.ply",
         [](const fs::path& f, bool big) { writePlyCloud(f, cloudOf(big ? 20000 : 50)); }},
        {"cloud_ascii.ply", "cloud_ascii.ply",
         [](const fs::path& f, bool big) {
           writePlyCloud(f, cloudOf(big ? 5000 : 50), {}, PlyEncoding::Ascii);
         }},
        {"cloud.pcd", "cloud.pcd",
         [](const fs::path& f, bool big) { writePcd(f, cloudOf(big ? 20000 : 50)); }},
        {"cloud.las", "cloud.las",
         [](const fs::path& f, bool big) { writeLas(f, cloudOf(big ? 20000 : 50)); }},
        {"scan.bin", "scan.bin",
         [](const fs::path& f, bool big) { writeKittiBin(f, cloudOf(big ? 20000 : 50)); }},
        {"dense.ply", "dense.ply",
         [](const fs::path& f, bool big) {
           StreamingPlyWriter w(f, "fault injection");
           const PointCloud c = cloudOf(2000);
           for (int s = 0; s < (big ? 25 : 1); ++s)
             w.append(c, Pose::Identity(), static_cast<std::uint32_t>(s));
           w.commit();
         }},
        {"occupancy.ply", "occupancy.ply",
         [](const fs::path& f, bool big) {
           OccupiedVoxels v;
           v.centres = cloudOf(big ? 20000 : 50);
           v.centres.intensity.clear();
           v.probability.assign(v.centres.size(), 0.7f);
           writeOccupancyPly(f, v);
         }},
        {"mesh.ply", "mesh.ply",
         [](const fs::path& f, bool big) { writePlyMesh(f, meshOf(big ? 160 : 4)); }},
        {"mesh.obj", "mesh.obj",
         [](const fs::path& f, bool big) { writeObjMesh(f, meshOf(big ? 60 : 4)); }},
        {"mesh.stl", "mesh.stl",
         [](const fs::path& f, bool big) { writeStlMesh(f, meshOf(big ? 60 : 4)); }},
        {"occupancy.bt", "occupancy.bt",
         [](const fs::path& f, bool big) { writeOccupancyBt(f, *treeOf(big ? 20000 : 50), 0.5); }},
        {"tree.ot", "tree.ot",
         [](const fs::path& f, bool big) { writeOcTreeFile(f, *treeOf(big ? 20000 : 50)); }},
        {"trajectory.tum", "trajectory.tum",
         [](const fs::path& f, bool big) {
           Trajectory t;
           for (int i = 0; i < (big ? 5000 : 5); ++i)
             t.push_back({0.1 * i, test::truePose(0.1 * i)});
           writeTum(f, t);
         }},
        {"project", "inspection.wlproj",
         [input](const fs::path& f, bool big) {
           ParameterSet params;
           if (big) params.set("cell_size_m", 0.25);
           Project p = newProject(input, params);
           if (big)
             for (int i = 0; i < 40; ++i) {
               ProjectView v;
               v.current_scan = i % 3;
               v.camera = CameraState{};
               p.views.push_back(v);
             }
           writeProjectFile(f, p);
         }},
    };
  }

  void diskFullKeepsThePreviousFile() {
    int trials = 0, lost = 0, stray = 0;
    for (const auto& c : cases_) {
      const std::string fresh = newBytes(c);
      const fs::path dir = test::scratchDir("fault_full_" + c.name);
      const std::string before = prepare(c, dir);
      QVERIFY2(fresh.size() > 1000, qPrintable(QString::fromStdString(c.name)));
      test::FaultOptions o;
      o.file_size_limit = static_cast<long long>(fresh.size() / 2);
      const auto r = test::runInChild([&] { c.write(dir / c.file, true); }, o);
      ++trials;
      const QString what = QString::fromStdString(c.name + ": " + r.message);
      QVERIFY2(r.exited && r.threw, qPrintable(what));
      QVERIFY2(namesTheFile(r.message, c.file), qPrintable(what));
      QVERIFY2(r.message.find("File too large") != std::string::npos, qPrintable(what));
      const bool intact = test::readBytes(dir / c.file) == before;
      lost += !intact;
      stray += static_cast<int>(strayEntries(dir, c.file).size());
      QVERIFY2(intact, qPrintable(what));
      QVERIFY2(strayEntries(dir, c.file).empty(), qPrintable(what));
    }
    qInfo("disk full: %d writers, %d files lost, %d stray files", trials, lost, stray);
  }

  void readOnlyFolderKeepsThePreviousFile() {
    int trials = 0;
    for (const auto& c : cases_) {
      const fs::path dir = childDir("fault_readonly_" + c.name);
      const std::string before = prepare(c, dir);
      ::chmod(dir.c_str(), 0555);
      test::FaultOptions o;
      o.drop_root = true;
      const auto r = test::runInChild([&] { c.write(dir / c.file, true); }, o);
      ::chmod(dir.c_str(), 0755);
      if (::geteuid() == 0 && !r.dropped)
        QSKIP("running as root and cannot become user 65534: a read-only folder stops no write");
      ++trials;
      const QString what = QString::fromStdString(c.name + ": " + r.message);
      QVERIFY2(r.exited && r.threw, qPrintable(what));
      QVERIFY2(namesTheFile(r.message, c.file), qPrintable(what));
      QVERIFY2(r.message.find("Permission denied") != std::string::npos, qPrintable(what));
      QVERIFY2(test::readBytes(dir / c.file) == before, qPrintable(what));
      QVERIFY2(strayEntries(dir, c.file).empty(), qPrintable(what));
    }
    qInfo("read-only folder: %d writers refused, previous files intact", trials);
  }

  void killDuringSaveLeavesTheOldOrTheNewFile() {
    constexpr int kTrials = 200;
    std::mt19937_64 rng(17);
    for (const char* name : {"project", "report.json", "mesh.ply", "dense.ply"}) {
      const WriterCase& c = find(name);
      const std::string fresh = newBytes(c);
      const fs::path dir = test::scratchDir(std::string("fault_kill_") + name);
      const std::string before = prepare(c, dir);
      // How long a save takes in a child, so that the kills spread over all of it.
      const auto t0 = std::chrono::steady_clock::now();
      QVERIFY(test::runInChild([&] { c.write(dir / c.file, true); }, {}).exited);
      const auto save_us = std::chrono::duration_cast<std::chrono::microseconds>(
                               std::chrono::steady_clock::now() - t0)
                               .count();
      int lost = 0, old_kept = 0, new_kept = 0, killed = 0, temps_left = 0;
      std::uniform_int_distribution<long long> delay(0, save_us + save_us / 4);
      for (int t = 0; t < kTrials; ++t) {
        if (test::readBytes(dir / c.file) != before) c.write(dir / c.file, false);
        test::FaultOptions o;
        o.kill_after_us = delay(rng);
        const auto r = test::runInChild([&] { c.write(dir / c.file, true); }, o);
        killed += !r.exited;
        const std::string now = test::readBytes(dir / c.file);
        old_kept += now == before;
        new_kept += now == fresh;
        lost += now != before && now != fresh;
        temps_left += !strayEntries(dir, c.file).empty();
      }
      c.write(dir / c.file, false);  // the next save removes what killed ones left
      const auto left_after = strayEntries(dir, c.file);
      qInfo(
          "kill during save, %s: %d trials (%d killed before the end, save %lld us), old file "
          "%d, new file %d, lost %d; a temporary left after %d, after the next save %zu",
          name, kTrials, killed, static_cast<long long>(save_us), old_kept, new_kept, lost,
          temps_left, left_after.size());
      QCOMPARE(lost, 0);
      QVERIFY(killed > 0);
      QVERIFY2(left_after.empty(), left_after.empty() ? "" : left_after.front().c_str());
    }
  }

  void staleTemporariesOfLiveProcessesStay() {
    // A temporary whose process still runs (another save in progress) is never removed;
    // one of a process that ended is.
    const fs::path dir = test::scratchDir("fault_stale");
    const fs::path live = dir / ("a.ply.tmp-" + std::to_string(::getpid()) + "-abcdef");
    const fs::path dead = dir / "a.ply.tmp-999999999-abcdef";
    const fs::path other = dir / "b.ply.tmp-999999999-abcdef";
    for (const auto& f : {live, dead, other}) std::ofstream(f) << "x";
    QCOMPARE(removeStaleTemps(dir, "a.ply"), 1);
    QVERIFY(fs::exists(live));
    QVERIFY(!fs::exists(dead));
    QVERIFY(fs::exists(other));
    QCOMPARE(removeStaleTemps(dir, ""), 1);
    QVERIFY(!fs::exists(other));
  }

  void cleanupTestCase() {
    if (!reachable_.empty()) fs::remove_all(reachable_);
  }
};

QTEST_GUILESS_MAIN(TestFaultInjection)
#include "test_fault_injection.moc"
