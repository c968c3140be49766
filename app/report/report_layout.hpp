#pragma once
// A small flowing layout on QPainter pages (A4 portrait at the writer's resolution):
// headings, wrapped paragraphs, tables that break between rows and repeat their header,
// pictures with captions, and blocks reserved for vector plots. Every page gets a footer
// with the report's title and its page number. Sizes are in millimetres; text sizes in
// points, so the layout is the same at any resolution.
#include <QFont>
#include <QImage>
#include <QList>
#include <QRectF>
#include <QString>
#include <QStringList>

class QPainter;
class QPagedPaintDevice;

namespace wl::report {

struct Table {
  QStringList header;
  QList<QStringList> rows;
  QList<double> widths;      // share of the text width per column (sums to 1); empty: equal
  QList<int> right_aligned;  // columns whose cells align right (numbers)
};

class PageLayout {
 public:
  // footer: left part of every page's footer ("Waterline inspection report: NAME").
  PageLayout(QPagedPaintDevice& device, QPainter& painter, QString footer);

  void title(const QString& text);    // large, the title page's
  void heading(const QString& text);  // a section: starts a new page when little is left
  void subheading(const QString& text);
  void paragraph(const QString& text, double point_size = 10.0);
  void table(const Table& t);
  // A picture scaled to the text width (or less, keeping its aspect), then its caption;
  // keep_with_mm: room for what follows it on the same page (a colour scale).
  void picture(const QImage& image, const QString& caption, double max_height_mm,
               double keep_with_mm = 0);
  // A block height_mm tall across the text width, on a new page when it does not fit
  // (painter coordinates, device pixels).
  QRectF reserve(double height_mm);
  void space(double mm);
  void newPage();
  void finish();  // draws the last page's footer

  int pages() const { return page_; }
  QPainter& painter() { return painter_; }
  double mm() const { return px_per_mm_; }  // device pixels per millimetre
  double textWidth() const { return right_ - left_; }

  // The layout's text font at point_size (DejaVu Sans: embedded, the same on every machine).
  static QFont font(double point_size, bool bold = false);

 private:
  double textHeight(const QString& text, const QFont& f, double width) const;
  void ensure(double height_px);
  void drawFooter();

  QPagedPaintDevice& device_;
  QPainter& painter_;
  QString footer_;
  double px_per_mm_ = 1;
  double left_ = 0, right_ = 0, top_ = 0, bottom_ = 0;
  double y_ = 0;
  int page_ = 1;
};

}  // namespace wl::report
