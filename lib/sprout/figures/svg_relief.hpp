#pragma once
// The terrain as a map layer: shaded relief (a hillshade lit from the north-west) blended with a
// hypsometric tint (colour by height), drawn as vector cells, and the colour bar that explains it.
#include "sprout/figures/svg_writer.hpp"
#include "sprout/scenario/height_field.hpp"

namespace sprout::svg {

// The heights the tint spans: the lowest and highest sample of the drawn window.
struct HeightRange {
  double low = 0, high = 0;
};

// Draws the terrain over the data window [x0, x1] x [y0, y1] into `plot` (north up), sampled on
// a raster of about `cells_across` cells across and square cells.
HeightRange draw_relief(Writer& w, const Box& plot, const HeightField& terrain, double x0,
                        double x1, double y0, double y1, int cells_across);

// A colour bar of the tint over `range`, `width` wide at (x, y), with a caption and its end
// heights in metres; returns the y below it.
double draw_height_bar(Writer& w, double x, double y, double width, const HeightRange& range);

}  // namespace sprout::svg
