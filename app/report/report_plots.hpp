#pragma once
// The report's vector figures, drawn with QPainter paths into a rectangle of the page
// (so they stay lines and text in the PDF, not pictures): a line plot of values per scan
// with the rejected scans marked, a horizontal bar chart, and a colour scale.
#include <QColor>
#include <QList>
#include <QPointF>
#include <QRectF>
#include <QString>
#include <functional>

class QPainter;

namespace wl::report {

struct PlotSeries {
  QString name;
  QColor colour;
  QList<QPointF> points;  // (x, y); a NaN y breaks the line
  bool dots = false;      // a dot per point instead of a line
};

struct LinePlot {
  QString x_label, y_label;
  QList<PlotSeries> series;
  QList<double> marks_x;  // drawn as short red ticks under the axis (rejected scans)
  QString marks_name;     // their legend entry
  bool y_from_zero = true;
};

// mm: device pixels per millimetre (text and line sizes).
void drawLinePlot(QPainter& p, const QRectF& area, double mm, const LinePlot& plot);

// One bar per label, values >= 0, the value written beside each bar with unit.
void drawBarChart(QPainter& p, const QRectF& area, double mm, const QStringList& labels,
                  const QList<double>& values, const QString& unit, int decimals);

// A horizontal colour scale from lo to hi; colour(v) gives the colour of value v.
void drawColourScale(QPainter& p, const QRectF& area, double mm, double lo, double hi,
                     const std::function<QColor(double)>& colour, const QString& label);

// 1, 2 or 5 times a power of ten near span / target_ticks.
double niceStep(double span, int target_ticks);

}  // namespace wl::report
