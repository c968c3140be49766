#include "app/report/report_layout.hpp"

#include <QPagedPaintDevice>
#include <QPainter>
#include <algorithm>

namespace wl::report {
namespace {

constexpr double kMarginMm = 18.0;
constexpr double kFooterMm = 8.0;
constexpr double kCellPadMm = 1.2;

}  // namespace

QFont PageLayout::font(double point_size, bool bold) {
  QFont f(QStringLiteral("DejaVu Sans"));
  f.setPointSizeF(point_size);
  f.setBold(bold);
  f.setKerning(true);
  f.setStyleHint(QFont::SansSerif);
  return f;
}

PageLayout::PageLayout(QPagedPaintDevice& device, QPainter& painter, QString footer)
    : device_(device), painter_(painter), footer_(std::move(footer)) {
  px_per_mm_ = device.logicalDpiX() / 25.4;
  const double w = device.width(), h = device.height();
  left_ = kMarginMm * px_per_mm_;
  right_ = w - kMarginMm * px_per_mm_;
  top_ = kMarginMm * px_per_mm_;
  bottom_ = h - (kMarginMm + kFooterMm) * px_per_mm_;
  y_ = top_;
}

double PageLayout::textHeight(const QString& text, const QFont& f, double width) const {
  painter_.setFont(f);
  return painter_.boundingRect(QRectF(0, 0, width, 1e6), Qt::TextWordWrap | Qt::AlignLeft, text)
      .height();
}

void PageLayout::ensure(double height_px) {
  if (y_ + height_px > bottom_ && y_ > top_) newPage();
}

void PageLayout::drawFooter() {
  painter_.save();
  painter_.setFont(font(8));
  painter_.setPen(QColor(90, 90, 90));
  const QRectF r(left_, bottom_ + 3 * px_per_mm_, right_ - left_, (kFooterMm - 2) * px_per_mm_);
  painter_.drawLine(QPointF(left_, r.top()), QPointF(right_, r.top()));
  painter_.drawText(r, Qt::AlignLeft | Qt::AlignBottom, footer_);
  painter_.drawText(r, Qt::AlignRight | Qt::AlignBottom, QStringLiteral("page %1").arg(page_));
  painter_.restore();
}

void PageLayout::newPage() {
  drawFooter();
  device_.newPage();
  ++page_;
  y_ = top_;
}

void PageLayout::finish() { drawFooter(); }

void PageLayout::space(double mm) { y_ = std::min(bottom_, y_ + mm * px_per_mm_); }

void PageLayout::title(const QString& text) {
  const QFont f = font(24, true);
  const double h = textHeight(text, f, textWidth());
  ensure(h);
  painter_.setFont(f);
  painter_.setPen(Qt::black);
  painter_.drawText(QRectF(left_, y_, textWidth(), h), Qt::TextWordWrap, text);
  y_ += h + 4 * px_per_mm_;
}

void PageLayout::heading(const QString& text) {
  const QFont f = font(15, true);
  const double h = textHeight(text, f, textWidth());
  if (y_ > top_ && y_ + h + 60 * px_per_mm_ > bottom_) newPage();  // not alone at the bottom
  if (y_ > top_) y_ += 4 * px_per_mm_;
  painter_.setFont(f);
  painter_.setPen(QColor(20, 50, 90));
  painter_.drawText(QRectF(left_, y_, textWidth(), h), Qt::TextWordWrap, text);
  y_ += h + 0.8 * px_per_mm_;
  painter_.drawLine(QPointF(left_, y_), QPointF(right_, y_));
  painter_.setPen(Qt::black);
  y_ += 2.5 * px_per_mm_;
}

void PageLayout::subheading(const QString& text) {
  const QFont f = font(11.5, true);
  const double h = textHeight(text, f, textWidth());
  ensure(h + 25 * px_per_mm_);
  y_ += 1.5 * px_per_mm_;
  painter_.setFont(f);
  painter_.drawText(QRectF(left_, y_, textWidth(), h), Qt::TextWordWrap, text);
  y_ += h + 1.5 * px_per_mm_;
}

void PageLayout::paragraph(const QString& text, double point_size) {
  const QFont f = font(point_size);
  const double h = textHeight(text, f, textWidth());
  ensure(h);
  painter_.setFont(f);
  painter_.drawText(QRectF(left_, y_, textWidth(), h), Qt::TextWordWrap, text);
  y_ += h + 2 * px_per_mm_;
}

void PageLayout::table(const Table& t) {
  const int n = int(t.header.size());
  if (n == 0) return;
  QList<double> x(n + 1, left_);
  for (int c = 0; c < n; ++c)
    x[c + 1] = x[c] + textWidth() * (t.widths.size() == n ? t.widths[c] : 1.0 / n);
  const double pad = kCellPadMm * px_per_mm_;
  const QFont body = font(9), bold = font(9, true);
  auto rowHeight = [&](const QStringList& cells, const QFont& f) {
    double h = 0;
    for (int c = 0; c < n; ++c)
      h = std::max(
          h, textHeight(c < cells.size() ? cells[c] : QString(), f, x[c + 1] - x[c] - 2 * pad));
    return h + 2 * pad;
  };
  auto drawRow = [&](const QStringList& cells, const QFont& f, bool shaded) {
    const double h = rowHeight(cells, f);
    if (shaded) painter_.fillRect(QRectF(left_, y_, textWidth(), h), QColor(232, 238, 246));
    painter_.setFont(f);
    for (int c = 0; c < n && c < cells.size(); ++c) {
      const Qt::Alignment align = t.right_aligned.contains(c) ? Qt::AlignRight : Qt::AlignLeft;
      painter_.drawText(QRectF(x[c] + pad, y_ + pad, x[c + 1] - x[c] - 2 * pad, h - 2 * pad),
                        Qt::TextWordWrap | align, cells[c]);
    }
    painter_.setPen(QColor(190, 190, 190));
    painter_.drawLine(QPointF(left_, y_ + h), QPointF(right_, y_ + h));
    painter_.setPen(Qt::black);
    y_ += h;
  };
  ensure(rowHeight(t.header, bold) + (t.rows.isEmpty() ? 0 : rowHeight(t.rows.front(), body)));
  drawRow(t.header, bold, true);
  for (const QStringList& r : t.rows) {
    if (y_ + rowHeight(r, body) > bottom_) {
      newPage();
      drawRow(t.header, bold, true);  // the header again on the new page
    }
    drawRow(r, body, false);
  }
  y_ += 3 * px_per_mm_;
}

void PageLayout::picture(const QImage& image, const QString& caption, double max_height_mm,
                         double keep_with_mm) {
  if (image.isNull()) return;
  double w = textWidth();
  double h = w * image.height() / image.width();
  if (h > max_height_mm * px_per_mm_) {
    h = max_height_mm * px_per_mm_;
    w = h * image.width() / image.height();
  }
  const QFont f = font(8.5);
  const double ch = textHeight(caption, f, textWidth());
  ensure(h + ch + (6 + keep_with_mm) * px_per_mm_);
  const double x0 = left_ + (textWidth() - w) / 2;
  painter_.drawImage(QRectF(x0, y_, w, h), image);
  painter_.setPen(QColor(160, 160, 160));
  painter_.drawRect(QRectF(x0, y_, w, h));
  painter_.setPen(Qt::black);
  y_ += h + 1.5 * px_per_mm_;
  painter_.setFont(f);
  painter_.drawText(QRectF(left_, y_, textWidth(), ch), Qt::TextWordWrap | Qt::AlignHCenter,
                    caption);
  y_ += ch + 4 * px_per_mm_;
}

QRectF PageLayout::reserve(double height_mm) {
  const double h = height_mm * px_per_mm_;
  ensure(h);
  const QRectF r(left_, y_, textWidth(), h);
  y_ += h + 2 * px_per_mm_;
  return r;
}

}  // namespace wl::report
