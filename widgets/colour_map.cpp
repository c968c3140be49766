#include "widgets/colour_map.hpp"

#include <vtkColorTransferFunction.h>
#include <vtkLookupTable.h>

#include <vector>

namespace wl::widgets {
namespace {

struct Stop {
  double x;
  unsigned rgb;  // 0xRRGGBB
};

std::vector<Stop> stopsFor(ColourMap map) {
  switch (map) {
    case ColourMap::Viridis:
      return {{0.0, 0x440154},   {0.125, 0x482878}, {0.25, 0x3e4989},
              {0.375, 0x31688e}, {0.5, 0x26828e},   {0.625, 0x1f9e89},
              {0.75, 0x35b779},  {0.875, 0x6ece58}, {1.0, 0xfde725}};
    case ColourMap::Inferno:
      return {{0.0, 0x000004},   {0.111, 0x1b0c41}, {0.222, 0x4a0c6b}, {0.333, 0x781c6d},
              {0.444, 0xa52c60}, {0.556, 0xcf4446}, {0.667, 0xed6925}, {0.778, 0xfb9b06},
              {0.889, 0xf7d13d}, {1.0, 0xfcffa4}};
    case ColourMap::CoolWarm:
      return {{0.0, 0x3b4cc0}, {0.5, 0xdddddd}, {1.0, 0xb40426}};
    case ColourMap::Grey:
      return {{0.0, 0x1a1a1a}, {1.0, 0xffffff}};
  }
  return {{0.0, 0x000000}, {1.0, 0xffffff}};
}

}  // namespace

vtkSmartPointer<vtkLookupTable> makeLookupTable(ColourMap map, double min, double max) {
  auto ctf = vtkSmartPointer<vtkColorTransferFunction>::New();
  if (map == ColourMap::CoolWarm) ctf->SetColorSpaceToDiverging();
  for (const Stop& s : stopsFor(map))
    ctf->AddRGBPoint(s.x, ((s.rgb >> 16) & 0xff) / 255.0, ((s.rgb >> 8) & 0xff) / 255.0,
                     (s.rgb & 0xff) / 255.0);
  constexpr int kEntries = 256;
  auto lut = vtkSmartPointer<vtkLookupTable>::New();
  lut->SetNumberOfTableValues(kEntries);
  for (int i = 0; i < kEntries; ++i) {
    double rgb[3];
    ctf->GetColor(static_cast<double>(i) / (kEntries - 1), rgb);
    lut->SetTableValue(i, rgb[0], rgb[1], rgb[2], 1.0);
  }
  if (!(max > min)) max = min + 1.0;  // a flat scalar field still maps to one colour
  lut->SetTableRange(min, max);
  lut->SetNanColor(0.6, 0.6, 0.6, 1.0);
  lut->UseBelowRangeColorOff();
  lut->UseAboveRangeColorOff();
  return lut;
}

QString colourMapName(ColourMap map) {
  switch (map) {
    case ColourMap::Viridis:
      return QStringLiteral("viridis");
    case ColourMap::Inferno:
      return QStringLiteral("inferno");
    case ColourMap::CoolWarm:
      return QStringLiteral("coolwarm");
    case ColourMap::Grey:
      return QStringLiteral("grey");
  }
  return QStringLiteral("viridis");
}

std::array<unsigned char, 3> sourceRgb(std::uint8_t source) {
  switch (source) {
    case 0:
      return {40, 110, 235};
    case 1:
      return {225, 40, 30};
    case 2:
      return {245, 185, 20};
    default:
      return {160, 160, 160};
  }
}

}  // namespace wl::widgets
