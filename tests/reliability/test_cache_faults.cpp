// The stage cache under faults (docs/reliability.md "Fault injection"), on a small
// synthetic scan folder run offline through every stage (registration, refinement,
// dense, occupancy, occupancy_export, mesh), one thread:
//  - a damaged cache entry (a byte flipped, a file cut short, a file deleted, a stray
//    file added) is found, run again and never served; the outputs equal a clean run's;
//  - a run cancelled in each stage leaves no temporary, no entry that looks finished for
//    that stage, and every published output a complete file of a stage that finished
//    (registration's map.ply until refinement replaces it); the next run reuses exactly
//    the stages before it and ends with the clean run's outputs;
//  - a run that hits a full disk (RLIMIT_FSIZE in a child) over a previous result fails
//    naming the file, leaves every output complete (the previous or the new one) and no
//    temporary; the next run finishes with the clean run's outputs.
#include <QtTest/QtTest>
#include <algorithm>
#include <fstream>
#include <map>
#include <sstream>

#include "core/common/error.hpp"
#include "core/io/file_checksum.hpp"
#include "core/io/json_file.hpp"
#include "core/pipeline/pipeline.hpp"
#include "tests/common/synthetic_scene.hpp"
#include "tests/common/test_support.hpp"
#include "tests/reliability/fault_child.hpp"
#include "tests/reliability/reliability_support.hpp"

using namespace wl;
namespace fs = std::filesystem;

namespace {

std::map<std::string, std::string> outputsOf(const fs::path& out) {
  std::map<std::string, std::string> m;
  for (const char* f : test::kResultOutputs)
    if (fs::exists(out / f)) m[f] = test::readBytes(out / f);
  return m;
}

int tempEntries(const fs::path& dir) {
  int n = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    n += e.path().filename().string().find(".tmp-") != std::string::npos;
  return n;
}

// Whether OUT/name is a hard link of the same-named file of a finished cache entry, with
// the size and checksum that entry recorded: a complete output of a stage that finished.
bool fromIntactEntry(const fs::path& out, const std::string& name) {
  for (const auto& e : fs::directory_iterator(out / ".cache")) {
    const fs::path f = e.path() / name;
    std::error_code ec;
    if (!fs::exists(f, ec) || !fs::equivalent(f, out / name, ec)) continue;
    if (!fs::exists(e.path() / "stage.json")) return false;
    const nlohmann::json record = readJsonFile(e.path() / "stage.json");
    for (const auto& r : record["files"])
      if (r["name"] == name)
        return r["bytes"].get<std::uintmax_t>() == fs::file_size(f) &&
               r["checksum"].get<std::string>() == hex64(fileChecksum(f));
  }
  return false;
}

std::map<std::string, bool> cachedFlags(const ReconstructResult& r) {
  std::map<std::string, bool> m;
  for (const auto& s : r.stages) m[s.name] = s.cached;
  return m;
}

}  // namespace

class TestCacheFaults : public QObject {
  Q_OBJECT
  fs::path scans_;
  std::map<std::string, std::string> clean_;  // the outputs of an undisturbed run
  std::vector<std::string> stages_;           // in execution order

  ReconstructOptions options(const fs::path& out, double threshold = 0.5) const {
    ReconstructOptions o;
    o.input = scans_;
    o.out_dir = out;
    o.mode = ReconstructMode::Offline;
    o.params.set("threads", 1);
    o.params.set("bootstrap_s", 0.3);  // 6 scans registered: refinement stays cheap
    o.params.set("voxel_m", 0.25);     // coarse and short: a run takes a second or two
    o.params.set("dense_max_range_m", 8.0);
    o.params.set("max_range_m", 8.0);
    o.params.set("mesher", "poisson");
    o.params.set("poisson_depth", 6);
    o.params.set("occupancy_threshold", threshold);
    return o;
  }

 private slots:
  void initTestCase() {
    scans_ = test::scratchDir("cache_faults_scans");
    test::writeSyntheticFolder(scans_, 21, {}, 8.0f);  // 2 s at 10 Hz
    const fs::path out = test::scratchDir("cache_faults_clean");
    const ReconstructResult r = reconstruct(options(out), Progress::null());
    for (const auto& s : r.stages) stages_.push_back(s.name);
    clean_ = outputsOf(out);
    QCOMPARE(clean_.size(), std::size(test::kResultOutputs));
    QCOMPARE(stages_.size(), std::size_t{6});
  }

  void damagedEntryIsRunAgainNotServed() {
    const fs::path out = test::scratchDir("cache_faults_damage");
    const ReconstructResult first = reconstruct(options(out), Progress::null());
    const char* damages[] = {"flip", "truncate", "delete", "stray"};
    int detected = 0, trials = 0;
    for (std::size_t i = 0; i < first.stages.size(); ++i) {
      const StageRecord& rec = first.stages[i];
      const nlohmann::json files = readJsonFile(rec.dir / "stage.json")["files"];
      QVERIFY2(!files.empty(), rec.name.c_str());
      const fs::path victim = rec.dir / files[0]["name"].get<std::string>();
      const std::string how = damages[i % std::size(damages)];
      if (how == "flip") {
        std::fstream f(victim, std::ios::in | std::ios::out | std::ios::binary);
        f.seekg(static_cast<std::streamoff>(fs::file_size(victim) / 2));
        const char c = static_cast<char>(f.get());
        f.seekp(static_cast<std::streamoff>(fs::file_size(victim) / 2));
        f.put(static_cast<char>(c ^ 0x10));
      } else if (how == "truncate") {
        fs::resize_file(victim, fs::file_size(victim) / 2);
      } else if (how == "delete") {
        fs::remove(victim);
      } else {
        std::ofstream(rec.dir / "left-over.bin") << "not written by the stage";
      }
      const ReconstructResult again = reconstruct(options(out), Progress::null());
      ++trials;
      const auto flags = cachedFlags(again);
      detected += !flags.at(rec.name);
      for (const auto& [name, cached] : flags)
        QVERIFY2(cached == (name != rec.name),
                 qPrintable(QString::fromStdString(how + " in " + rec.name + ": " + name)));
      QVERIFY2(outputsOf(out) == clean_, qPrintable(QString::fromStdString(how + " " + rec.name)));
      QCOMPARE(tempEntries(out), 0);
    }
    qInfo("damaged cache entries: %d trials, %d detected and run again", trials, detected);
  }

  void cancelInEachStageLeavesNothingCorrupt() {
    for (std::size_t k = 0; k < stages_.size(); ++k) {
      const fs::path out = test::scratchDir("cache_faults_cancel_" + stages_[k]);
      // The first report of stage k or later stops the job (a stage that reports nothing
      // finishes, and the next one is cancelled).
      Progress progress;
      std::string stopped_in;
      progress.setCallback([&](const std::string& stage, double, const std::string&) {
        const auto it = std::find(stages_.begin(), stages_.end(), stage);
        if (stopped_in.empty() && it != stages_.end() && std::size_t(it - stages_.begin()) >= k) {
          stopped_in = stage;
          progress.cancel();
        }
      });
      bool cancelled = false;
      try {
        reconstruct(options(out), progress);
      } catch (const CancelledError&) {
        cancelled = true;
      }
      QVERIFY2(cancelled, stages_[k].c_str());
      const std::size_t stop =
          std::size_t(std::find(stages_.begin(), stages_.end(), stopped_in) - stages_.begin());
      QCOMPARE(tempEntries(out), 0);
      QVERIFY(!fs::exists(out / "report.json"));
      for (const auto& entry : outputsOf(out))  // what was published is complete
        QVERIFY2(fromIntactEntry(out, entry.first),
                 qPrintable(QString::fromStdString(stopped_in + ": " + entry.first)));
      const ReconstructResult next = reconstruct(options(out), Progress::null());
      const auto flags = cachedFlags(next);
      for (std::size_t j = 0; j < stages_.size(); ++j)
        QVERIFY2(
            flags.at(stages_[j]) == (j < stop),
            qPrintable(QString::fromStdString("cancelled in " + stopped_in + ", " + stages_[j])));
      QVERIFY2(outputsOf(out) == clean_, stopped_in.c_str());
      qInfo("cancelled in %s: nothing corrupt, %zu stages reused", stopped_in.c_str(), stop);
    }
  }

  void diskFullDuringAReRunKeepsCompleteFiles() {
    const fs::path out = test::scratchDir("cache_faults_full");
    reconstruct(options(out, 0.6), Progress::null());  // the previous result
    const auto before = outputsOf(out);
    const std::string report_before = test::readBytes(out / "report.json");
    // Half of the new occupancy.ply: registration and dense are served from the cache
    // (no write), occupancy's tree is small, the export fails.
    test::FaultOptions o;
    o.file_size_limit = static_cast<long long>(clean_.at("occupancy.ply").size() / 2);
    const auto r = test::runInChild([&] { reconstruct(options(out), Progress::null()); }, o);
    QVERIFY2(r.exited && r.threw, r.message.c_str());
    QVERIFY2(r.message.find("File too large") != std::string::npos, r.message.c_str());
    QVERIFY2(r.message.find(out.string()) != std::string::npos, r.message.c_str());
    QCOMPARE(tempEntries(out), 0);
    QCOMPARE(test::readBytes(out / "report.json"), report_before);
    int lost = 0;
    for (const auto& [name, bytes] : outputsOf(out)) {
      const bool complete = bytes == before.at(name) || bytes == clean_.at(name);
      lost += !complete;
      QVERIFY2(complete, name.c_str());
    }
    qInfo("disk full during a re-run: \"%s\"; %d outputs lost", r.message.c_str(), lost);
    const ReconstructResult next = reconstruct(options(out), Progress::null());
    QVERIFY(cachedFlags(next).at("registration"));
    QVERIFY(outputsOf(out) == clean_);
  }
};

QTEST_GUILESS_MAIN(TestCacheFaults)
#include "test_cache_faults.moc"
