#include "app/gui/screenshot.hpp"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QImage>
#include <QPixmap>
#include <QSaveFile>
#include <QThread>
#include <QWidget>

#include "widgets/viewport.hpp"

namespace wl::gui {

QString saveWindowScreenshot(QWidget* window, widgets::Viewport* viewport, const QString& file,
                             int min_frames, int timeout_ms) {
  QElapsedTimer timer;
  timer.start();
  const int start = viewport->frameCount();
  viewport->update();
  while (viewport->frameCount() - start < min_frames || !window->isVisible()) {
    if (timer.elapsed() > timeout_ms) return QStringLiteral("the viewport did not paint within %1 ms").arg(timeout_ms);
    QCoreApplication::processEvents(QEventLoop::AllEvents, 50);
    viewport->update();
    QThread::msleep(5);
  }
  QCoreApplication::processEvents();
  const QImage image = window->grab().toImage();
  if (image.isNull()) return QStringLiteral("grabbing the window gave an empty image");
  QSaveFile out(file);  // temporary file + rename: never a half-written PNG
  if (!out.open(QIODevice::WriteOnly)) return QStringLiteral("cannot write %1: %2").arg(file, out.errorString());
  if (!image.save(&out, "PNG")) return QStringLiteral("cannot encode PNG %1").arg(file);
  if (!out.commit()) return QStringLiteral("cannot write %1: %2").arg(file, out.errorString());
  return {};
}

}  // namespace wl::gui
