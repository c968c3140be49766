#include "app/report/report_plots.hpp"

#include <QLinearGradient>
#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>
#include <limits>

#include "app/report/report_layout.hpp"

namespace wl::report {
namespace {

QString tickText(double v, double step) {
  const int decimals = step >= 1 ? 0 : std::min(6, int(std::ceil(-std::log10(step) - 1e-9)));
  return QString::number(v, 'f', decimals);
}

}  // namespace

double niceStep(double span, int target_ticks) {
  if (!(span > 0)) return 1;
  const double raw = span / std::max(1, target_ticks);
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (raw <= m * p) return m * p;
  return 10 * p;
}

void drawLinePlot(QPainter& p, const QRectF& area, double mm, const LinePlot& plot) {
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
  for (const PlotSeries& s : plot.series)
    for (const QPointF& q : s.points) {
      if (!std::isfinite(q.x()) || !std::isfinite(q.y())) continue;
      x0 = std::min(x0, q.x());
      x1 = std::max(x1, q.x());
      y0 = std::min(y0, q.y());
      y1 = std::max(y1, q.y());
    }
  for (double m : plot.marks_x) {
    x0 = std::min(x0, m);
    x1 = std::max(x1, m);
  }
  if (!std::isfinite(x0)) x0 = 0, x1 = 1;
  if (!std::isfinite(y0)) y0 = 0, y1 = 1;
  if (plot.y_from_zero) y0 = std::min(0.0, y0);
  if (x1 <= x0) x1 = x0 + 1;
  if (y1 <= y0) y1 = y0 + 1;
  const double xs = niceStep(x1 - x0, 8), ys = niceStep(y1 - y0, 5);
  x0 = std::floor(x0 / xs) * xs;
  x1 = std::ceil(x1 / xs) * xs;
  y0 = std::floor(y0 / ys) * ys;
  y1 = std::ceil(y1 / ys) * ys;

  p.save();
  const QFont small = PageLayout::font(7.5);
  p.setFont(small);
  const QRectF box(area.left() + 16 * mm, area.top() + 6 * mm, area.width() - 18 * mm,
                   area.height() - 16 * mm);
  auto X = [&](double v) { return box.left() + (v - x0) / (x1 - x0) * box.width(); };
  auto Y = [&](double v) { return box.bottom() - (v - y0) / (y1 - y0) * box.height(); };
  QPen grid(QColor(215, 215, 215));
  grid.setWidthF(0.15 * mm);
  QPen axis(Qt::black);
  axis.setWidthF(0.25 * mm);
  for (double v = y0; v <= y1 + ys * 1e-6; v += ys) {
    p.setPen(grid);
    p.drawLine(QPointF(box.left(), Y(v)), QPointF(box.right(), Y(v)));
    p.setPen(Qt::black);
    p.drawText(QRectF(area.left(), Y(v) - 2 * mm, 14.5 * mm, 4 * mm),
               Qt::AlignRight | Qt::AlignVCenter, tickText(v, ys));
  }
  for (double v = x0; v <= x1 + xs * 1e-6; v += xs) {
    p.setPen(grid);
    p.drawLine(QPointF(X(v), box.top()), QPointF(X(v), box.bottom()));
    p.setPen(Qt::black);
    p.drawText(QRectF(X(v) - 8 * mm, box.bottom() + 1 * mm, 16 * mm, 4 * mm), Qt::AlignCenter,
               tickText(v, xs));
  }
  p.setPen(axis);
  p.drawRect(box);
  p.drawText(QRectF(box.left(), box.bottom() + 5 * mm, box.width(), 4.5 * mm), Qt::AlignCenter,
             plot.x_label);
  p.drawText(QRectF(area.left(), area.top(), box.width(), 5 * mm), Qt::AlignLeft | Qt::AlignTop,
             plot.y_label);

  p.setClipRect(box.adjusted(-0.5 * mm, -0.5 * mm, 0.5 * mm, 0.5 * mm));
  for (const PlotSeries& s : plot.series) {
    QPainterPath path;
    bool open = false;
    for (const QPointF& q : s.points) {
      if (!std::isfinite(q.y())) {
        open = false;
        continue;
      }
      const QPointF d(X(q.x()), Y(q.y()));
      if (open)
        path.lineTo(d);
      else
        path.moveTo(d);
      open = true;
    }
    if (s.dots) {
      QPainterPath dots;
      for (const QPointF& q : s.points)
        if (std::isfinite(q.y()))
          dots.addEllipse(QPointF(X(q.x()), Y(q.y())), 0.45 * mm, 0.45 * mm);
      p.fillPath(dots, s.colour);
      continue;
    }
    QPen pen(s.colour);
    pen.setWidthF(0.25 * mm);
    p.setPen(pen);
    p.setBrush(Qt::NoBrush);
    p.drawPath(path);
  }
  QPen mark(QColor(200, 30, 30));
  mark.setWidthF(0.3 * mm);
  p.setPen(mark);
  for (double m : plot.marks_x)
    p.drawLine(QPointF(X(m), box.bottom()), QPointF(X(m), box.bottom() - 2.5 * mm));
  p.setClipping(false);

  // Legend, top right, above the box.
  double lx = box.right();
  QList<QPair<QString, QColor>> entries;
  for (const PlotSeries& s : plot.series) entries.append({s.name, s.colour});
  if (!plot.marks_x.isEmpty()) entries.append({plot.marks_name, QColor(200, 30, 30)});
  const QFontMetricsF fm(small, p.device());
  for (auto it = entries.crbegin(); it != entries.crend(); ++it) {
    const double w = fm.horizontalAdvance(it->first);
    lx -= w;
    p.setPen(Qt::black);
    p.drawText(QRectF(lx, area.top(), w + 1, 5 * mm), Qt::AlignLeft | Qt::AlignTop, it->first);
    QPen pen(it->second);
    pen.setWidthF(0.6 * mm);
    p.setPen(pen);
    lx -= 7 * mm;
    p.drawLine(QPointF(lx + 1 * mm, area.top() + 2 * mm),
               QPointF(lx + 6 * mm, area.top() + 2 * mm));
    lx -= 3 * mm;
  }
  p.restore();
}

void drawBarChart(QPainter& p, const QRectF& area, double mm, const QStringList& labels,
                  const QList<double>& values, const QString& unit, int decimals) {
  if (labels.isEmpty()) return;
  double vmax = 0;
  for (double v : values) vmax = std::max(vmax, v);
  if (!(vmax > 0)) vmax = 1;
  p.save();
  const QFont small = PageLayout::font(8);
  p.setFont(small);
  const double label_w = 38 * mm, value_w = 22 * mm;
  const double bar_w = area.width() - label_w - value_w;
  const double row = area.height() / labels.size();
  for (int i = 0; i < labels.size(); ++i) {
    const double y = area.top() + i * row;
    const double v = i < values.size() ? values[i] : 0;
    p.setPen(Qt::black);
    p.drawText(QRectF(area.left(), y, label_w - 2 * mm, row), Qt::AlignRight | Qt::AlignVCenter,
               labels[i]);
    const QRectF bar(area.left() + label_w, y + row * 0.18, bar_w * v / vmax, row * 0.64);
    p.fillRect(bar, QColor(60, 110, 170));
    p.drawText(QRectF(bar.right() + 1.5 * mm, y, value_w, row), Qt::AlignLeft | Qt::AlignVCenter,
               QString::number(v, 'f', decimals) + QLatin1Char(' ') + unit);
  }
  p.restore();
}

void drawColourScale(QPainter& p, const QRectF& area, double mm, double lo, double hi,
                     const std::function<QColor(double)>& colour, const QString& label) {
  p.save();
  const QRectF bar(area.left() + 30 * mm, area.top(), area.width() - 60 * mm, area.height() * 0.45);
  QLinearGradient g(bar.topLeft(), bar.topRight());
  constexpr int kStops = 16;
  for (int i = 0; i <= kStops; ++i) {
    const double t = double(i) / kStops;
    g.setColorAt(t, colour(lo + t * (hi - lo)));
  }
  p.fillRect(bar, g);
  p.setPen(Qt::black);
  p.drawRect(bar);
  p.setFont(PageLayout::font(8));
  const QRectF text(area.left(), bar.bottom() + 0.5 * mm, area.width(), area.height() * 0.5);
  p.drawText(QRectF(bar.left() - 15 * mm, text.top(), 30 * mm, text.height()),
             Qt::AlignHCenter | Qt::AlignTop, QString::number(lo, 'f', 3));
  p.drawText(QRectF(bar.right() - 15 * mm, text.top(), 30 * mm, text.height()),
             Qt::AlignHCenter | Qt::AlignTop, QString::number(hi, 'f', 3));
  p.drawText(text, Qt::AlignHCenter | Qt::AlignTop, label);
  p.restore();
}

}  // namespace wl::report
