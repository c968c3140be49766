#include "app/gui/view_screenshot.hpp"

#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QMessageBox>
#include <QSaveFile>
#include <QSettings>
#include <QSpinBox>
#include <cmath>

#include "app/gui/screenshot.hpp"
#include "widgets/viewport.hpp"

namespace wl::gui {
namespace {

// Mesa's software renderer draws frame buffers up to 16384 pixels a side; 8192 keeps one
// picture under 256 MB.
constexpr int kMinSide = 16, kMaxSide = 8192;

}  // namespace

ViewScreenshotDialog::ViewScreenshotDialog(QSize initial, QWidget* parent) : QDialog(parent) {
  setObjectName(QStringLiteral("screenshotSizeDialog"));
  setWindowTitle(tr("Screenshot of the View"));
  auto* form = new QFormLayout(this);
  auto side = [this](const char* name, int value) {
    auto* box = new QSpinBox(this);
    box->setObjectName(QLatin1String(name));
    box->setRange(kMinSide, kMaxSide);
    box->setSuffix(tr(" px"));
    box->setValue(value);
    return box;
  };
  width_ = side("screenshotWidth", initial.width());
  height_ = side("screenshotHeight", initial.height());
  form->addRow(tr("Width:"), width_);
  form->addRow(tr("Height:"), height_);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  form->addRow(buttons);
}

QSize ViewScreenshotDialog::chosenSize() const { return {width_->value(), height_->value()}; }

QString saveViewScreenshot(widgets::Viewport* viewport, QSize size, const QString& file) {
  const QImage image = grabViewportAt(viewport, size);
  if (image.isNull()) return ViewScreenshotDialog::tr("the view gave an empty picture");
  QSaveFile out(file);  // temporary file + rename: never a half-written PNG
  if (!out.open(QIODevice::WriteOnly)) return out.errorString();
  if (!image.save(&out, "PNG")) return ViewScreenshotDialog::tr("the PNG could not be encoded");
  if (!out.commit()) return out.errorString();
  return {};
}

QString saveViewScreenshotFromDialog(QWidget* window, widgets::Viewport* viewport) {
  const double dpr = viewport->devicePixelRatioF();
  ViewScreenshotDialog size_dialog(
      QSize(int(std::lround(viewport->width() * dpr)), int(std::lround(viewport->height() * dpr))),
      window);
  if (size_dialog.exec() != QDialog::Accepted) return {};
  const QSize size = size_dialog.chosenSize();
  QSettings settings;
  const QString folder = settings.value(QStringLiteral("paths/lastScreenshotFolder")).toString();
  QString file = QFileDialog::getSaveFileName(
      window, ViewScreenshotDialog::tr("Save Screenshot"),
      folder.isEmpty() ? QStringLiteral("view.png") : folder + QStringLiteral("/view.png"),
      ViewScreenshotDialog::tr("PNG images (*.png)"));
  if (file.isEmpty()) return {};
  if (!file.endsWith(QStringLiteral(".png"), Qt::CaseInsensitive)) file += QStringLiteral(".png");
  settings.setValue(QStringLiteral("paths/lastScreenshotFolder"), QFileInfo(file).absolutePath());
  const QString error = saveViewScreenshot(viewport, size, file);
  if (error.isEmpty()) return file;
  QMessageBox box(QMessageBox::Warning, ViewScreenshotDialog::tr("Cannot save the screenshot"),
                  ViewScreenshotDialog::tr("Cannot write %1:\n%2").arg(file, error),
                  QMessageBox::Ok, window);
  box.setObjectName(QStringLiteral("screenshotErrorBox"));
  box.exec();
  return {};
}

}  // namespace wl::gui
