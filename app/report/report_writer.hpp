#pragma once
// The PDF inspection report (docs/cli.md "report", docs/user-guide.md "Export Report"):
// one function for `waterline-cli report` and the GUI's File > Export Report, so both
// write the same pages. Needs a QGuiApplication (fonts); the model views need an X
// display with GLX as well (report_views.hpp), and are replaced by a note without one.
#include <QDateTime>
#include <QSize>
#include <QString>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <vector>

#include "app/report/report_input.hpp"
#include "app/report/report_views.hpp"

namespace wl::report {

struct ReportOptions {
  QString generator;               // who wrote it: "waterline-cli 0.1.0"
  QSize view_size_px{2400, 1500};  // each model view (about 300 dpi across the page)
  bool views = true;               // false: no model views (the report says so)
};

struct ReportSummary {
  int pages = 0;
  std::uintmax_t bytes = 0;
  int views = 0;       // model views drawn
  QString views_note;  // why none were drawn (empty when they were)
};

// Reads input (a result folder or a project file), lays the report out and writes it to
// pdf atomically: a temporary file renamed at the end, so a failure leaves no file.
// Throws wl::InputError naming the file for a missing or bad input, wl::Error when the
// PDF cannot be written.
ReportSummary writeReport(const std::filesystem::path& input, const std::filesystem::path& pdf,
                          const ReportOptions& options);

// writeReport's phases, for a caller that runs them on different threads (the GUI: the
// input and the PDF on a worker, the views on the thread VTK is used on; see
// app/gui/report_export.cpp). Input: loadReportInput (report_input.hpp), any thread.

// Called after each step of a phase with the steps done and their total; it may throw
// (CancelledError, to stop the phase).
using StepCallback = std::function<void(int done, int total)>;

struct RenderedViews {
  std::vector<ReportView> views;
  QString note;  // why there are none (empty when there are)
};
// The model views of in as options ask (none when options.views is false or without a
// display), rendered with VTK on the calling thread; after_each: after every view.
RenderedViews renderViews(const ReportInput& in, const ReportOptions& options,
                          const StepCallback& after_each = {});

// Lays the report out with views and writes it to pdf atomically (nothing is written
// when it throws, also from after_section); after_section: after every section. Touches
// no VTK and no widget, so it may run on a worker thread.
ReportSummary writeReportPdf(const ReportInput& in, const RenderedViews& views,
                             const std::filesystem::path& pdf, const ReportOptions& options,
                             const StepCallback& after_section = {});

// The report's date line: SOURCE_DATE_EPOCH (seconds, reproducible builds' convention)
// when set, else now; UTC.
QDateTime reportTime();

}  // namespace wl::report
