#pragma once
// Runs an executable of this build (waterline-cli by default) the way a user or script
// does, and returns its exit code and output. One helper for every test of the CLI.
#include <QProcess>
#include <QProcessEnvironment>
#include <QString>
#include <QStringList>

namespace wl::test {

struct CliRun {
  // The exit code; -1 when the process did not start, crashed or ran past the timeout
  // (it is killed then).
  int code = -1;
  QString out, err;
};

inline QString cliPath() { return QStringLiteral(WATERLINE_CLI); }

inline CliRun runProgram(
    const QString& program, const QStringList& args, int timeout_ms,
    const QProcessEnvironment& env = QProcessEnvironment::systemEnvironment()) {
  QProcess p;
  p.setProcessEnvironment(env);
  p.start(program, args);
  CliRun r;
  if (!p.waitForFinished(timeout_ms)) {
    p.kill();
    p.waitForFinished(5000);
    return r;
  }
  r.code = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
  r.out = QString::fromUtf8(p.readAllStandardOutput());
  r.err = QString::fromUtf8(p.readAllStandardError());
  return r;
}

// waterline-cli with args; the default timeout covers a short reconstruction.
inline CliRun runCli(const QStringList& args, int timeout_ms = 300000) {
  return runProgram(cliPath(), args, timeout_ms);
}

}  // namespace wl::test
