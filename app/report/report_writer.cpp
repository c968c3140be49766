#include "app/report/report_writer.hpp"

#include <QBuffer>
#include <QByteArray>
#include <QHashFunctions>
#include <QPageLayout>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
#include <QRegularExpression>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iterator>

#include "app/report/build_commit.hpp"
#include "app/report/report_input.hpp"
#include "app/report/report_sections.hpp"
#include "app/report/report_views.hpp"
#include "app/report/x_display.hpp"
#include "core/common/error.hpp"
#include "core/io/atomic_file.hpp"

namespace fs = std::filesystem;

namespace wl::report {
namespace {

constexpr int kResolutionDpi = 300;

// Qt writes the moment of writing as the PDF's /CreationDate (no API sets it). With
// SOURCE_DATE_EPOCH set, the same moment as the date line replaces it, in a string of the
// same length so the cross-reference offsets stay right: the file is then byte for byte
// the same for the same inputs.
void pinCreationDate(QByteArray& pdf, const QDateTime& when) {
  static const QRegularExpression re(QStringLiteral(R"(/CreationDate \(D:(\d{14})([^)]*)\))"));
  const QString head = QString::fromLatin1(pdf.left(4096));
  const QRegularExpressionMatch m = re.match(head);
  if (!m.hasMatch()) return;
  const QString zone = m.captured(2);  // "Z" or "+01'00'": keep its length, say UTC
  QString utc = zone.size() == 1 ? QStringLiteral("Z") : QStringLiteral("+00'00'");
  if (utc.size() != zone.size()) return;
  const QByteArray stamp = (QStringLiteral("/CreationDate (D:") +
                            when.toUTC().toString(QStringLiteral("yyyyMMddHHmmss")) + utc + ')')
                               .toLatin1();
  if (stamp.size() != m.capturedLength(0)) return;
  pdf.replace(m.capturedStart(0), stamp.size(), stamp);
}

}  // namespace

QDateTime reportTime() {
  if (const char* epoch = std::getenv("SOURCE_DATE_EPOCH"); epoch && *epoch) {
    bool ok = false;
    const qint64 s = QByteArray(epoch).toLongLong(&ok);
    if (ok) return QDateTime::fromSecsSinceEpoch(s, Qt::UTC);
  }
  return QDateTime::currentDateTimeUtc();
}

RenderedViews renderViews(const ReportInput& in, const ReportOptions& options,
                          const StepCallback& after_each) {
  RenderedViews out;
  if (options.views) {
    const XDisplay display;
    out.note = QString::fromStdString(display.unavailable());
    if (display.handle())
      out.views = renderReportViews(in, options.view_size_px, display.handle(), after_each);
  } else {
    out.note = QStringLiteral("views were switched off for this report");
  }
  return out;
}

ReportSummary writeReport(const fs::path& input, const fs::path& pdf_file,
                          const ReportOptions& options) {
  const ReportInput in = loadReportInput(input);  // every input error before any output
  return writeReportPdf(in, renderViews(in, options), pdf_file, options);
}

ReportSummary writeReportPdf(const ReportInput& in, const RenderedViews& rendered,
                             const fs::path& pdf_file, const ReportOptions& options,
                             const StepCallback& after_section) {
  ReportSummary summary;
  summary.views_note = rendered.note;
  const std::vector<ReportView>& views = rendered.views;
  summary.views = int(views.size());

  const QDateTime when = reportTime();
  ReportMeta meta;
  meta.generator = QStringLiteral("%1 (commit %2)").arg(options.generator, QLatin1String(kCommit));
  meta.date_line =
      QStringLiteral("Generated %1 UTC").arg(when.toString(QStringLiteral("yyyy-MM-dd HH:mm")));
  meta.views_note = summary.views_note;

  // Qt's PDF engine keeps its fonts in a QHash and writes them in its order; a fixed
  // seed while this report is built makes that order, and so the bytes, repeatable. (The
  // seed is process-wide: a QHash another thread makes meanwhile gets it too, which only
  // makes that hash's order predictable.)
  QHashSeed::setDeterministicGlobalSeed();
  struct RandomSeedAgain {
    ~RandomSeedAgain() { QHashSeed::resetRandomGlobalSeed(); }
  } random_seed_again;
  QByteArray bytes;
  {
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    QPdfWriter writer(&buffer);
    writer.setResolution(kResolutionDpi);
    writer.setPageLayout(
        QPageLayout(QPageSize(QPageSize::A4), QPageLayout::Portrait, QMarginsF(0, 0, 0, 0)));
    writer.setTitle(
        QStringLiteral("Waterline inspection report: %1").arg(QString::fromStdString(in.title())));
    writer.setCreator(options.generator);
    QPainter painter;
    if (!painter.begin(&writer))
      throw Error("cannot start the PDF writer for " + pdf_file.string());
    PageLayout layout(
        writer, painter,
        QStringLiteral("Waterline inspection report: %1").arg(QString::fromStdString(in.title())));
    const std::function<void()> sections[] = {[&] { writeTitlePage(layout, in, meta); },
                                              [&] { writeViews(layout, views, summary.views_note); },
                                              [&] { writeLengths(layout, in); },
                                              [&] { writeAccuracy(layout, in); },
                                              [&] { writeParameters(layout, in); },
                                              [&] { writeExtrinsics(layout, in); },
                                              [&] { writeRegistration(layout, in); },
                                              [&] { writeMesh(layout, in); },
                                              [&] { writeStageTimes(layout, in); }};
    const int total = int(std::size(sections));
    try {
      for (int i = 0; i < total; ++i) {
        sections[i]();
        if (after_section) after_section(i + 1, total);
      }
    } catch (const nlohmann::json::exception& e) {
      painter.end();
      throw InputError(in.result_dir / "report.json",
                       std::string("a value has an unexpected type: ") + e.what());
    } catch (...) {
      painter.end();  // the PDF is in memory only: nothing was written
      throw;
    }
    layout.finish();
    summary.pages = layout.pages();
    painter.end();
  }
  if (std::getenv("SOURCE_DATE_EPOCH")) pinCreationDate(bytes, when);

  if (pdf_file.has_parent_path()) fs::create_directories(pdf_file.parent_path());
  AtomicFile out(pdf_file);
  out.stream().write(bytes.constData(), bytes.size());
  out.commit();
  summary.bytes = std::uintmax_t(bytes.size());
  return summary;
}

}  // namespace wl::report
