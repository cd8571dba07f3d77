// Heatmaps of a per-pixel error map, for a person to read at a glance: a perceptually uniform
// colour map (magma, viridis, inferno from matplotlib's published tables, or gray), a colour
// bar under the image with its numeric scale burnt in (five ticks, 0 to the scale maximum)
// and the metric's name, in a built-in 5x7 bitmap font (no font files, no dependencies).
//
// Layout: the map at its own size (1 image pixel = 1 heatmap pixel), then a dark legend
// strip: the title line ("<metric>  scale 0..max"), the colour bar, the tick labels. The
// canvas is at least 260 pixels wide so the labels fit on small images; glyphs grow with the
// image width (1 to 16 pixels per font pixel, one per 270 image pixels). Values are colour-map
// values (sRGB display values), written as PNG without further transfer, as image_io.h
// writes all PNGs.
// Pixels outside the mask are drawn in a neutral grey; non-finite errors take the top colour.
// What it does not do: no log scale, no diverging (signed) maps, no anti-aliased text.
#pragma once

#include <array>
#include <optional>
#include <string>

#include "src/analysis/compare/idiff.h"
#include "src/core/image/image.h"

namespace shadelab::compare {

enum class Colormap { Magma, Viridis, Inferno, Gray };
std::optional<Colormap> parseColormap(const std::string& name);

// The colour at t in [0, 1] (clamped), linearly interpolated between 17 control points taken
// every 16th entry (and the last) of matplotlib's 256-entry tables.
std::array<float, 3> colormapColor(Colormap map, double t);

struct HeatmapOptions {
  Colormap colormap = Colormap::Magma;
  double scaleMax = 0;  // <= 0: auto (the largest finite error over the mask, 1 when that is 0)
  std::string title;    // e.g. "abs error"
};

// Where the parts of the picture are, for tests and callers that annotate further.
struct HeatmapLayout {
  int mapWidth = 0, mapHeight = 0;                 // the map occupies (0, 0)..(mapWidth, mapHeight)
  int barX0 = 0, barX1 = 0, barY0 = 0, barY1 = 0;  // colour bar: [x0, x1) x [y0, y1)
  int titleY = 0, labelsY = 0, glyphScale = 1;
  double scaleMax = 1;
};

// errorMap: one channel (channel 0 is used). Returns an RGB image.
Image renderHeatmap(const Image& errorMap, const HeatmapOptions& options, const PixelMask& mask = {},
                    HeatmapLayout* layout = nullptr);

// Draws text in the 5x7 font at (x, y) (top-left) with each font pixel `scale` pixels wide.
// Letters are drawn as capitals, except the 'e' of an exponent ("1e-06"); unknown characters
// as a box.
// Returns the x after the text.
int drawText(Image& image, int x, int y, const std::string& text, int scale,
             const std::array<float, 3>& color);
int textWidth(const std::string& text, int scale);

// Tick labels: "%.3g" style ("0", "0.25", "1.5e-06").
std::string tickLabel(double v);

}  // namespace shadelab::compare
