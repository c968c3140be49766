// waterline-cli reconstruct on packet captures (docs/cli.md "reconstruct"): the real
// captures of ../shared/data give the outputs a mission gives, as many scans as `info`
// counts complete frames, the static HDL-32E a trajectory near identity over its first
// frames, the Ouster one the recorded KITTI poses within 5 cm / 0.5 degrees; the VLP-16
// also offline (dense cloud, occupancy, mesh). A cut capture is exit 3 naming the file;
// capture options on another input are exit 2.
#include <QJsonDocument>
#include <QJsonObject>
#include <fstream>
#include <sstream>

#include "core/geometry/pose.hpp"
#include "tests/capture/capture_test_util.hpp"
#include "tests/capture/kitti_poses.hpp"
#include "tests/common/cli_runner.hpp"

namespace fs = std::filesystem;
namespace cap = wl::test::cap;
using wl::Pose;

namespace {

const char* kHdl32 = "velodyne_pcap_veloview/monterey-first-100-packets_HDL-32E.pcap";
const char* kVlp16 = "velodyne_pcap_veloview/vlp-16-test-90deg-1-50-frames_VLP-16.pcap";
const char* kOuster = "ouster_pcap_with_poses/OS-1-128_v2.3.0_1024x10_lb_n3.pcap";
const char* kPoses = "ouster_pcap_with_poses/OS-1-128_v2.3.0_1024x10_lb_n3_poses_kitti.txt";

QString data(const char* rel) {
  return QString::fromStdString((wl::test::dataDir() / rel).string());
}

QString outDir(const std::string& name) {
  const fs::path d = wl::test::scratchDir("test_cli_reconstruct_capture") / name;
  fs::remove_all(d);
  return QString::fromStdString(d.string());
}

QJsonObject readJson(const QString& file) {
  QFile f(file);
  if (!f.open(QIODevice::ReadOnly)) return {};
  return QJsonDocument::fromJson(f.readAll()).object();
}

// trajectory.tum's poses in file order.
std::vector<Pose> tumPoses(const QString& file) {
  std::ifstream in(file.toStdString());
  std::vector<Pose> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ss(line);
    double t, x, y, z, qx, qy, qz, qw;
    if (!(ss >> t >> x >> y >> z >> qx >> qy >> qz >> qw)) continue;
    Pose p = Pose::Identity();
    p.linear() = Eigen::Quaterniond(qw, qx, qy, qz).normalized().toRotationMatrix();
    p.translation() = Eigen::Vector3d(x, y, z);
    out.push_back(p);
  }
  return out;
}

double angleDeg(const Eigen::Matrix3d& r) { return Eigen::AngleAxisd(r).angle() * 180.0 / M_PI; }

// reconstruct INPUT --out DIR (+ args): exit 0, the capture's frames in report.json equal
// to `info --json`'s complete frames; returns report.json.
QJsonObject reconstructOk(const QString& input, const QString& out, const QStringList& args) {
  QElapsedTimer t;
  t.start();
  const wl::test::CliRun r =
      wl::test::runCli(QStringList{"reconstruct", input, "--out", out} + args, 240000);
  qInfo("reconstruct %s %s: %.1f s", qPrintable(fs::path(input.toStdString()).filename().c_str()),
        qPrintable(args.join(' ')), t.elapsed() / 1000.0);
  if (r.code != 0) qWarning("%s\n%s", qPrintable(r.out), qPrintable(r.err));
  if (r.code != 0) return {};
  const QJsonObject report = readJson(out + "/report.json");
  const wl::test::CliRun info = wl::test::runCli({"info", input, "--json"}, 120000);
  const QJsonObject frames = QJsonDocument::fromJson(info.out.toUtf8())
                                 .object()["capture"]
                                 .toObject()["frames"]
                                 .toObject();
  const QJsonObject got = report["capture"].toObject()["frames"].toObject();
  const QJsonObject skipped = got["skipped"].toObject();
  if (got["scans"].toInt() != frames["complete"].toInt() ||
      got["read"].toInt() != frames["total"].toInt() ||
      skipped["partial_at_start"].toInt() + skipped["partial_at_end"].toInt() +
              skipped["partial_between"].toInt() !=
          frames["partial"].toInt())
    return {};
  if (report["scans"].toObject()["available"].toInt() != frames["complete"].toInt()) return {};
  return report;
}

}  // namespace

class TestCliReconstructCapture : public QObject {
  Q_OBJECT

 private slots:
  // The sensor is static up to its last GPS fix (test_capture_registration.cpp): the
  // first five poses stay within 3 cm and 0.3 degrees of the first.
  void staticHdl32Online() {
    WL_REQUIRE_DATA(kHdl32);
    const QString out = outDir("hdl32");
    const QJsonObject rep = reconstructOk(data(kHdl32), out, {"--mode", "online"});
    QVERIFY(!rep.isEmpty());
    QCOMPARE(rep["capture"].toObject()["frames"].toObject()["scans"].toInt(), 17);
    const std::vector<Pose> t = tumPoses(out + "/trajectory.tum");
    QVERIFY(t.size() >= 5);
    for (std::size_t k = 0; k < 5; ++k) {
      const Pose d = t[0].inverse() * t[k];
      qInfo("HDL-32E pose %zu: %.4f m, %.4f deg from the first", k, d.translation().norm(),
            angleDeg(d.linear()));
      QVERIFY(d.translation().norm() < 0.03 && angleDeg(d.linear()) < 0.3);
    }
    QVERIFY(fs::exists((out + "/map.ply").toStdString()));
  }

  void ousterOnlineMatchesThePoses() {
    WL_REQUIRE_DATA(kOuster);
    WL_REQUIRE_DATA(kPoses);
    const QString out = outDir("ouster");
    const QJsonObject rep = reconstructOk(data(kOuster), out, {"--mode", "online"});
    QVERIFY(!rep.isEmpty());
    const std::vector<Pose> t = tumPoses(out + "/trajectory.tum");
    const std::vector<Pose> truth = wl::test::cap::kittiPoses(wl::test::dataDir() / kPoses);
    QCOMPARE(t.size(), std::size_t(3));
    QCOMPARE(truth.size(), std::size_t(3));
    for (std::size_t k = 1; k < 3; ++k) {
      const Pose err = (truth[0].inverse() * truth[k]).inverse() * (t[0].inverse() * t[k]);
      qInfo("Ouster pose %zu: %.4f m, %.4f deg from the recorded pose", k, err.translation().norm(),
            angleDeg(err.linear()));
      QVERIFY(err.translation().norm() < 0.05 && angleDeg(err.linear()) < 0.5);
    }
  }

  void vlp16Offline() {
    WL_REQUIRE_DATA(kVlp16);
    const QString out = outDir("vlp16");
    const QJsonObject rep = reconstructOk(data(kVlp16), out, {"--mode", "offline"});
    QVERIFY(!rep.isEmpty());
    QCOMPARE(rep["capture"].toObject()["frames"].toObject()["scans"].toInt(), 50);
    for (const char* f : {"trajectory.tum", "map.ply", "dense.ply", "occupancy.bt", "occupancy.ply",
                          "mesh.ply", "report.json"})
      QVERIFY2(fs::exists((out + "/" + f).toStdString()), f);
  }

  void cutCaptureIsExit3NamingTheFile() {
    WL_REQUIRE_DATA(kHdl32);
    const std::string bytes = wl::test::slurp(wl::test::dataDir() / kHdl32);
    for (std::size_t keep : {std::size_t(20), std::size_t(60000)}) {
      const fs::path cut =
          cap::writeCapture("test_cli_reconstruct_capture", "cut" + std::to_string(keep) + ".pcap",
                            bytes.substr(0, keep));
      const QString file = QString::fromStdString(cut.string());
      const wl::test::CliRun r = wl::test::runCli({"reconstruct", file, "--out", outDir("cut")});
      QCOMPARE(r.code, 3);
      QVERIFY2(r.err.contains(QString::fromStdString(cut.filename().string())), qPrintable(r.err));
    }
  }

  void captureOptionsOnAFolderAreUsageErrors() {
    WL_REQUIRE_DATA(kVlp16);
    const wl::test::CliRun r = wl::test::runCli({"reconstruct", data("velodyne_pcap_veloview"),
                                                 "--out", outDir("folder"), "--model", "VLP-16"});
    QCOMPARE(r.code, 2);
  }
};

QTEST_APPLESS_MAIN(TestCliReconstructCapture)
#include "test_cli_reconstruct_capture.moc"
