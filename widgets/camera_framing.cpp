#include "widgets/camera_framing.hpp"

#include <vtkCamera.h>
#include <vtkMatrix4x4.h>
#include <vtkRenderer.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

namespace wl::widgets {
namespace {

// VTK's ResetCamera fits the box's bounding sphere, so a long structure (a jetty: 50 x 13
// x 3 m) fills a small part of the picture. Dolly until the box's projected corners span
// kFill of the view's half-width or half-height, whichever binds; a few fixed-point
// steps, since under perspective the span is not linear in the distance.
void fitBoxToView(vtkCamera* cam, const Bounds3f& b, double aspect) {
  constexpr double kFill = 0.95;
  for (int step = 0; step < 6; ++step) {
    vtkMatrix4x4* m = cam->GetCompositeProjectionTransformMatrix(aspect, -1, 1);
    double span = 0;
    bool behind = false;
    for (int i = 0; i < 8; ++i) {
      const double in[4] = {(i & 1) ? b.max.x() : b.min.x(), (i & 2) ? b.max.y() : b.min.y(),
                            (i & 4) ? b.max.z() : b.min.z(), 1.0};
      double p[4];
      m->MultiplyPoint(in, p);
      if (p[3] <= 1e-9)
        behind = true;
      else
        span = std::max({span, std::abs(p[0] / p[3]), std::abs(p[1] / p[3])});
    }
    if (behind) {
      cam->Dolly(0.5);  // a corner behind the camera: back off and measure again
      continue;
    }
    if (!(span > 0)) return;
    const double f = kFill / span;
    if (std::abs(f - 1.0) < 0.01) return;
    cam->Dolly(f);  // distance / f
  }
}

}  // namespace

void frameBox(vtkRenderer* renderer, const Bounds3f& b, ViewPreset preset, bool z_down,
              double aspect) {
  // z is up (the structure's frame). offset: camera position minus focal point.
  const Eigen::Vector3f c = b.center();
  const Eigen::Vector3f size = b.max - b.min;
  const bool x_longer = size.x() >= size.y();
  Eigen::Vector3d offset(-1.0, -1.6, 0.9), up(0, 0, 1);  // Iso: from the south-west, above
  if (preset == ViewPreset::Top) {
    offset = Eigen::Vector3d(0, 0, 1);
    up = x_longer ? Eigen::Vector3d(0, 1, 0) : Eigen::Vector3d(-1, 0, 0);  // long side across
  } else if (preset == ViewPreset::Side) {
    offset = x_longer ? Eigen::Vector3d(0, -1, 0) : Eigen::Vector3d(1, 0, 0);  // square to it
  }
  if (z_down) {  // the same views of the scene turned 180 degrees about x
    const Eigen::Vector3d flip(1, -1, -1);
    offset = offset.cwiseProduct(flip);
    up = up.cwiseProduct(flip);
  }
  vtkCamera* cam = renderer->GetActiveCamera();
  cam->SetFocalPoint(c.x(), c.y(), c.z());
  cam->SetPosition(c.x() + offset.x(), c.y() + offset.y(), c.z() + offset.z());
  cam->SetViewUp(up.x(), up.y(), up.z());
  const double bounds[6] = {b.min.x(), b.max.x(), b.min.y(), b.max.y(), b.min.z(), b.max.z()};
  renderer->ResetCamera(bounds);
  if (aspect > 0) fitBoxToView(cam, b, aspect);
}

}  // namespace wl::widgets
