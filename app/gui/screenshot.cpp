#include "app/gui/screenshot.hpp"

#include <vtkRenderer.h>

#include <QColor>
#include <QCoreApplication>
#include <QElapsedTimer>
#include <QPixmap>
#include <QSaveFile>
#include <QThread>
#include <QWidget>
#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "widgets/viewport.hpp"

namespace wl::gui {
namespace {

// Runs the event loop until the window is visible and the viewport painted min_frames.
QString waitForFrames(QWidget* window, widgets::Viewport* viewport, int min_frames,
                      int timeout_ms) {
  QElapsedTimer timer;
  timer.start();
  const int start = viewport->frameCount();
  viewport->update();
  while (viewport->frameCount() - start < min_frames || !window->isVisible()) {
    if (timer.elapsed() > timeout_ms)
      return QStringLiteral("the viewport did not paint within %1 ms").arg(timeout_ms);
    QCoreApplication::processEvents(QEventLoop::AllEvents, 50);
    viewport->update();
    QThread::msleep(5);
  }
  QCoreApplication::processEvents();
  return {};
}

QString savePng(const QImage& image, const QString& file) {
  if (image.isNull()) return QStringLiteral("grabbing the window gave an empty image");
  QSaveFile out(file);  // temporary file + rename: never a half-written PNG
  if (!out.open(QIODevice::WriteOnly))
    return QStringLiteral("cannot write %1: %2").arg(file, out.errorString());
  if (!image.save(&out, "PNG", 0))
    return QStringLiteral("cannot encode PNG %1").arg(file);  // 0: smallest file
  if (!out.commit()) return QStringLiteral("cannot write %1: %2").arg(file, out.errorString());
  return {};
}

QColor toQColor(const double* rgb) {
  return QColor::fromRgbF(static_cast<float>(rgb[0]), static_cast<float>(rgb[1]),
                          static_cast<float>(rgb[2]));
}

}  // namespace

QString saveWindowScreenshot(QWidget* window, widgets::Viewport* viewport, const QString& file,
                             int min_frames, int timeout_ms) {
  if (QString err = waitForFrames(window, viewport, min_frames, timeout_ms); !err.isEmpty())
    return err;
  return savePng(window->grab().toImage(), file);
}

QString saveViewportScreenshot(QWidget* window, widgets::Viewport* viewport, const QString& file,
                               int margin_px, int min_frames, int timeout_ms) {
  if (QString err = waitForFrames(window, viewport, min_frames, timeout_ms); !err.isEmpty())
    return err;
  const QImage frame = viewport->grabFramebuffer().convertToFormat(QImage::Format_RGB32);
  vtkRenderer* ren = viewport->renderer();
  const QRect content =
      contentRect(frame, toQColor(ren->GetBackground()), toQColor(ren->GetBackground2()));
  if (content.isEmpty()) return savePng(frame, file);  // nothing drawn: the whole view
  return savePng(
      frame.copy(
          content.adjusted(-margin_px, -margin_px, margin_px, margin_px).intersected(frame.rect())),
      file);
}

QImage grabViewportAt(widgets::Viewport* viewport, QSize size) {
  const double dpr = viewport->devicePixelRatioF();
  const QSize old = viewport->size();
  // resize() delivers the resize event at once (the frame buffer follows it); the parent
  // layout is not asked, so resizing back restores the window as it was.
  viewport->resize(
      QSize(int(std::lround(size.width() / dpr)), int(std::lround(size.height() / dpr))));
  QImage image = viewport->grabFramebuffer();
  viewport->resize(old);
  viewport->update();
  return image.convertToFormat(QImage::Format_RGB32);
}

QRect contentRect(const QImage& image_in, const QColor& bottom, const QColor& top, int tolerance) {
  const QImage image = image_in.convertToFormat(QImage::Format_RGB32);
  const int w = image.width(), h = image.height();
  int x0 = w, y0 = h, x1 = -1, y1 = -1;
  for (int y = 0; y < h; ++y) {
    // VTK's gradient: Background at the bottom row, Background2 at the top, linear between.
    const double t = h > 1 ? static_cast<double>(h - 1 - y) / (h - 1) : 0.0;
    const int br = static_cast<int>(bottom.red() + t * (top.red() - bottom.red()) + 0.5);
    const int bg = static_cast<int>(bottom.green() + t * (top.green() - bottom.green()) + 0.5);
    const int bb = static_cast<int>(bottom.blue() + t * (top.blue() - bottom.blue()) + 0.5);
    const auto* row = reinterpret_cast<const QRgb*>(image.constScanLine(y));
    for (int x = 0; x < w; ++x) {
      const QRgb p = row[x];
      if (std::abs(qRed(p) - br) <= tolerance && std::abs(qGreen(p) - bg) <= tolerance &&
          std::abs(qBlue(p) - bb) <= tolerance)
        continue;
      x0 = std::min(x0, x);
      x1 = std::max(x1, x);
      y0 = std::min(y0, y);
      y1 = std::max(y1, y);
    }
  }
  if (x1 < 0) return {};
  return QRect(QPoint(x0, y0), QPoint(x1, y1));
}

}  // namespace wl::gui
