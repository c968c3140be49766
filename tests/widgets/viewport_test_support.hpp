#pragma once
// Helpers shared by the viewport tests: a fixed orthographic camera whose pixel mapping is
// known, pixel probes, image comparison and the process's resident memory.
#include <unistd.h>
#include <vtkCamera.h>
#include <vtkRenderer.h>

#include <QImage>
#include <QString>
#include <QtTest/QtTest>
#include <fstream>
#include <string>

#include "widgets/viewport.hpp"

namespace wl::test {

// Looks down -z at the origin, y up, orthographic: the view shows world y in
// [-half_height, half_height] and x in [-half_height*aspect, +...].
inline void setTopDownCamera(widgets::Viewport& v, double half_height_m) {
  vtkCamera* cam = v.renderer()->GetActiveCamera();
  cam->ParallelProjectionOn();
  cam->SetFocalPoint(0, 0, 0);
  cam->SetPosition(0, 0, 10);
  cam->SetViewUp(0, 1, 0);
  cam->SetParallelScale(half_height_m);
  cam->SetClippingRange(1, 100);
  v.update();
}

// Device pixel (column, row from top) where world (x, y) lands for setTopDownCamera().
inline QPoint projectTopDown(const QImage& img, double half_height_m, double x, double y) {
  const double w = img.width(), h = img.height();
  const double px_per_m = (h / 2.0) / half_height_m;
  return QPoint(static_cast<int>(w / 2.0 + x * px_per_m), static_cast<int>(h / 2.0 - y * px_per_m));
}

// Brightest pixel (by sum of channels) in the (2r+1)^2 neighbourhood of p.
inline QColor brightestNear(const QImage& img, QPoint p, int r) {
  QColor best(0, 0, 0);
  int best_sum = -1;
  for (int dy = -r; dy <= r; ++dy)
    for (int dx = -r; dx <= r; ++dx) {
      const QPoint q(p.x() + dx, p.y() + dy);
      if (!img.valid(q)) continue;
      const QColor c = img.pixelColor(q);
      const int s = c.red() + c.green() + c.blue();
      if (s > best_sum) best_sum = s, best = c;
    }
  return best;
}

struct ImageDiff {
  double mean_abs = 0;         // mean absolute channel difference, 0..255
  double share_different = 0;  // share of pixels with a channel differing by more than 40
};

inline ImageDiff compareImages(const QImage& a_in, const QImage& b_in) {
  const QImage a = a_in.convertToFormat(QImage::Format_RGB32);
  const QImage b = b_in.convertToFormat(QImage::Format_RGB32);
  ImageDiff d;
  if (a.size() != b.size()) return {255, 1};
  double sum = 0;
  long long different = 0;
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x) {
      const QRgb p = a.pixel(x, y), q = b.pixel(x, y);
      const int dr = std::abs(qRed(p) - qRed(q)), dg = std::abs(qGreen(p) - qGreen(q)),
                db = std::abs(qBlue(p) - qBlue(q));
      sum += dr + dg + db;
      if (std::max({dr, dg, db}) > 40) ++different;
    }
  const double n = static_cast<double>(a.width()) * a.height();
  d.mean_abs = sum / (3 * n);
  d.share_different = different / n;
  return d;
}

// Resident set size of this process in MiB (/proc/self/statm).
inline double residentMiB() {
  std::ifstream statm("/proc/self/statm");
  long pages_total = 0, pages_resident = 0;
  statm >> pages_total >> pages_resident;
  return pages_resident * static_cast<double>(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

inline bool qt5Mapped(QString* which) {
  std::ifstream maps("/proc/self/maps");
  std::string line;
  while (std::getline(maps, line))
    if (line.find("libQt5") != std::string::npos) {
      if (which) *which = QString::fromStdString(line);
      return true;
    }
  return false;
}

}  // namespace wl::test
