#pragma once
// The view parameters a project stores (what the user sees, not how it is computed):
// the scan shown, how points are coloured and drawn, whether scans accumulate.
#include "widgets/cloud_layer.hpp"

namespace wl::gui {

struct ViewParameters {
  int current_scan = 0;
  widgets::CloudColouring colouring = widgets::CloudColouring::Height;
  widgets::ColourMap colour_map = widgets::ColourMap::Viridis;
  double point_size_px = 2.0;
  bool accumulate = false;  // show scans 0..current merged instead of the current one only
};

}  // namespace wl::gui
