#pragma once
// The report's pages, in order: title page, model views, characteristic lengths and
// ratios, accuracy against the ground truth, parameters that differ from the defaults,
// sonar extrinsics, registration quality, mesh and occupancy, stage times. Each section
// is a function of the inputs alone (no clock, no machine), so the same inputs give the
// same pages; the date line is the caller's.
#include <QString>
#include <vector>

#include "app/report/report_input.hpp"
#include "app/report/report_layout.hpp"
#include "app/report/report_views.hpp"

namespace wl::report {

struct ReportMeta {
  QString generator;   // "waterline-cli 0.1.0 (commit 0123abcd)"
  QString date_line;   // "Generated 2026-12-25 09:12 UTC"
  QString views_note;  // why there are no views (empty when there are)
};

void writeTitlePage(PageLayout& l, const ReportInput& in, const ReportMeta& meta);
void writeViews(PageLayout& l, const std::vector<ReportView>& views, const QString& note);
void writeLengths(PageLayout& l, const ReportInput& in);
void writeAccuracy(PageLayout& l, const ReportInput& in);
void writeParameters(PageLayout& l, const ReportInput& in);
void writeExtrinsics(PageLayout& l, const ReportInput& in);
void writeRegistration(PageLayout& l, const ReportInput& in);
void writeMesh(PageLayout& l, const ReportInput& in);
void writeStageTimes(PageLayout& l, const ReportInput& in);

// Formatting shared by the sections (and the tests' expectations, docs/cli.md "report"):
// a JSON number with fixed decimals, "n/a" for null or missing.
QString fixed(const nlohmann::json& v, int decimals);
QString integer(const nlohmann::json& v);

}  // namespace wl::report
