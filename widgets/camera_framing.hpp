#pragma once
// Where the camera stands for a view preset: one definition shared by the interactive
// viewport (Viewport::frameLayers) and the report's off-screen views (app/report), so a
// report's "iso" is the window's "iso".
#include "core/geometry/bounds.hpp"

class vtkRenderer;

namespace wl::widgets {

// Camera directions that frame the visible layers: Iso from the south-west and above (the
// default), Top straight down, Side level and square to the longer horizontal side of
// the layers' bounds (a jetty seen along its length). Top and Side put that longer side
// across the picture.
enum class ViewPreset { Iso, Top, Side };

// Points renderer's active camera at box from preset's direction and dollies until the
// box fills the view (aspect = width / height; <= 0: VTK's bounding-sphere fit only).
// z_down: the scene's z axis points down, so the presets turn it 180 degrees about x.
void frameBox(vtkRenderer* renderer, const Bounds3f& box, ViewPreset preset, bool z_down,
              double aspect);

}  // namespace wl::widgets
