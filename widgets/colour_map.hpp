#pragma once
// Named colour maps as VTK lookup tables (256 entries). Viridis and Inferno are the
// perceptually uniform maps of matplotlib (van der Walt and Smith), sampled at their
// published 9/10-step hex stops; CoolWarm is Moreland's diverging map (blue low, red
// high: the occupancy-probability map, docs/occupancy_and_meshes.md).
#include <vtkSmartPointer.h>

#include <QString>
#include <QStringList>
#include <array>
#include <cstdint>

class vtkLookupTable;

namespace wl::widgets {

enum class ColourMap { Viridis, Inferno, CoolWarm, Grey };

vtkSmartPointer<vtkLookupTable> makeLookupTable(ColourMap map, double min, double max);
QString colourMapName(ColourMap map);  // not translated: an identifier for settings

// The colours of the "by source" colourings: 0 LiDAR blue, 1 sonar red, 2 both
// (occupancy voxels the two sensors' evidence made occupied) amber; anything else grey.
std::array<unsigned char, 3> sourceRgb(std::uint8_t source);

}  // namespace wl::widgets
