// `waterline-cli mesh` end to end: exit codes (docs/contract.md) and the files it writes.
#include <QtTest/QtTest>
#include <fstream>

#include "core/io/ply.hpp"
#include "core/surface/mesh_cleanup.hpp"
#include "surface_samples.hpp"
#include "tests/common/cli_runner.hpp"
#include "tests/common/test_support.hpp"

using namespace wl;

namespace {
int runCli(const QStringList& args, QString* err = nullptr) {
  const test::CliRun r = test::runCli(args);
  if (err) *err = r.err;
  return r.code;
}
QString q(const std::filesystem::path& p) { return QString::fromStdString(p.string()); }
}  // namespace

class TestCliMesh : public QObject {
  Q_OBJECT
 private slots:
  void meshesACloudAndExports() {
    const auto dir = test::scratchDir("cli_mesh");
    PointCloud c = test::fibonacciSphere(5000, 1.0);
    c.normals.clear();  // the command estimates them
    writePlyCloud(dir / "sphere.ply", c);
    QString err;
    QCOMPARE(runCli({"mesh", q(dir / "sphere.ply"), "--out", q(dir / "out/mesh.ply"), "--radius",
                     "0.06", "--export", "obj,stl"},
                    &err),
             0);
    const TriangleMesh m = readPlyMesh(dir / "out/mesh.ply");
    QCOMPARE(m.vertexCount(), c.size());
    QCOMPARE(meshTopology(m).boundary_edges, std::size_t(0));
    QVERIFY(std::filesystem::file_size(dir / "out/mesh.stl") == 84 + 50 * m.faceCount());
    QVERIFY(std::filesystem::exists(dir / "out/mesh.obj"));
  }

  void exitCodes() {
    const auto dir = test::scratchDir("cli_mesh_errors");
    {
      std::ofstream bad(dir / "bad.ply");
      bad << "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nend_header\n1\n";
    }
    QCOMPARE(runCli({"mesh", q(dir / "bad.ply"), "--out", q(dir / "m.ply")}), 3);  // bad input
    QCOMPARE(runCli({"mesh", q(dir / "bad.ply"), "--out", q(dir / "m.ply"), "--mesher", "alpha"}),
             2);  // usage
    QVERIFY(!std::filesystem::exists(dir / "m.ply"));
  }
};

QTEST_GUILESS_MAIN(TestCliMesh)
#include "test_cli_mesh.moc"
