#include "widgets/interactor_bridge.hpp"

#include <vtkCommand.h>
#include <vtkRenderWindowInteractor.h>

#include <QKeyEvent>
#include <QMouseEvent>
#include <QWheelEvent>
#include <cmath>
#include <string>

namespace wl::widgets {
namespace {

// X11 keysym names VTK's interactor styles compare against.
const char* keySymFor(int key) {
  switch (key) {
    case Qt::Key_Left:
      return "Left";
    case Qt::Key_Right:
      return "Right";
    case Qt::Key_Up:
      return "Up";
    case Qt::Key_Down:
      return "Down";
    case Qt::Key_PageUp:
      return "Prior";
    case Qt::Key_PageDown:
      return "Next";
    case Qt::Key_Home:
      return "Home";
    case Qt::Key_End:
      return "End";
    case Qt::Key_Escape:
      return "Escape";
    case Qt::Key_Return:
      return "Return";
    case Qt::Key_Enter:
      return "KP_Enter";
    case Qt::Key_Space:
      return "space";
    case Qt::Key_Tab:
      return "Tab";
    case Qt::Key_Backspace:
      return "BackSpace";
    case Qt::Key_Delete:
      return "Delete";
    case Qt::Key_Shift:
      return "Shift_L";
    case Qt::Key_Control:
      return "Control_L";
    case Qt::Key_Alt:
      return "Alt_L";
    case Qt::Key_Plus:
      return "plus";
    case Qt::Key_Minus:
      return "minus";
    default:
      return nullptr;
  }
}

void setPosition(vtkRenderWindowInteractor* rwi, const QPointF& pos, double dpr, int height_px,
                 Qt::KeyboardModifiers mods, int repeat) {
  const int x = static_cast<int>(std::lround(pos.x() * dpr));
  const int y = height_px - 1 - static_cast<int>(std::lround(pos.y() * dpr));
  rwi->SetEventInformation(x, y, (mods & Qt::ControlModifier) ? 1 : 0,
                           (mods & Qt::ShiftModifier) ? 1 : 0, 0, repeat);
  rwi->SetAltKey((mods & Qt::AltModifier) ? 1 : 0);
}

unsigned long buttonEvent(Qt::MouseButton b, bool press) {
  switch (b) {
    case Qt::LeftButton:
      return press ? vtkCommand::LeftButtonPressEvent : vtkCommand::LeftButtonReleaseEvent;
    case Qt::MiddleButton:
      return press ? vtkCommand::MiddleButtonPressEvent : vtkCommand::MiddleButtonReleaseEvent;
    case Qt::RightButton:
      return press ? vtkCommand::RightButtonPressEvent : vtkCommand::RightButtonReleaseEvent;
    default:
      return vtkCommand::NoEvent;
  }
}

bool forwardKey(vtkRenderWindowInteractor* rwi, QKeyEvent* e, bool press) {
  const QString text = e->text();
  char keycode = 0;
  if (text.size() == 1 && text.at(0).unicode() < 128)
    keycode = static_cast<char>(text.at(0).unicode());
  std::string sym;
  if (const char* s = keySymFor(e->key()))
    sym = s;
  else if (keycode > 32)
    sym = std::string(1, keycode);
  const auto mods = e->modifiers();
  rwi->SetKeyEventInformation((mods & Qt::ControlModifier) ? 1 : 0,
                              (mods & Qt::ShiftModifier) ? 1 : 0, keycode,
                              e->isAutoRepeat() ? 1 : 0, sym.empty() ? nullptr : sym.c_str());
  rwi->SetAltKey((mods & Qt::AltModifier) ? 1 : 0);
  if (press) {
    rwi->InvokeEvent(vtkCommand::KeyPressEvent, e);
    if (keycode) rwi->InvokeEvent(vtkCommand::CharEvent, e);
  } else {
    rwi->InvokeEvent(vtkCommand::KeyReleaseEvent, e);
  }
  return true;
}

}  // namespace

bool forwardToInteractor(vtkRenderWindowInteractor* rwi, QEvent* event, double dpr, int height_px) {
  if (!rwi || !rwi->GetEnabled()) return false;
  switch (event->type()) {
    case QEvent::MouseButtonPress:
    case QEvent::MouseButtonDblClick:
    case QEvent::MouseButtonRelease: {
      auto* e = static_cast<QMouseEvent*>(event);
      const bool press = event->type() != QEvent::MouseButtonRelease;
      const unsigned long id = buttonEvent(e->button(), press);
      if (id == vtkCommand::NoEvent) return false;
      setPosition(rwi, e->position(), dpr, height_px, e->modifiers(),
                  event->type() == QEvent::MouseButtonDblClick ? 1 : 0);
      rwi->InvokeEvent(id, e);
      return true;
    }
    case QEvent::MouseMove: {
      auto* e = static_cast<QMouseEvent*>(event);
      setPosition(rwi, e->position(), dpr, height_px, e->modifiers(), 0);
      rwi->InvokeEvent(vtkCommand::MouseMoveEvent, e);
      return true;
    }
    case QEvent::Wheel: {
      auto* e = static_cast<QWheelEvent*>(event);
      const int dy = e->angleDelta().y();
      if (dy == 0) return false;
      setPosition(rwi, e->position(), dpr, height_px, e->modifiers(), 0);
      rwi->InvokeEvent(
          dy > 0 ? vtkCommand::MouseWheelForwardEvent : vtkCommand::MouseWheelBackwardEvent, e);
      return true;
    }
    case QEvent::KeyPress:
      return forwardKey(rwi, static_cast<QKeyEvent*>(event), true);
    case QEvent::KeyRelease:
      return forwardKey(rwi, static_cast<QKeyEvent*>(event), false);
    case QEvent::Enter:
      rwi->InvokeEvent(vtkCommand::EnterEvent, event);
      return true;
    case QEvent::Leave:
      rwi->InvokeEvent(vtkCommand::LeaveEvent, event);
      return true;
    default:
      return false;
  }
}

}  // namespace wl::widgets
