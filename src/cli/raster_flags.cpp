#include <cstdio>

#include "src/cli/commands.h"
#include "src/core/util/error.h"

namespace shadelab::cli {

void RasterFlags::add(CLI::Option_group* group) {
  interp_ = group
                ->add_option("--interp", interp,
                             "perspective (GL's hyperbolic interpolation) or screen (affine in window space)")
                ->capture_default_str()
                ->check(CLI::IsMember({"perspective", "screen"}));
  eval_ = group
              ->add_option("--eval", eval,
                           "incremental (DDA along edges and spans) or direct (plane equations per pixel)")
              ->capture_default_str()
              ->check(CLI::IsMember({"incremental", "direct"}));
  polygons_ = group
                  ->add_option("--polygons", polygons,
                               "native (scan-convert polygons whole) or triangulate (draw the fan)")
                  ->capture_default_str()
                  ->check(CLI::IsMember({"native", "triangulate"}));
  subpixelBits_ =
      group->add_option("--subpixel-bits", subpixelBits, "Vertex snapping precision in bits (0 to 16)")
          ->capture_default_str();
  ownership_ =
      group
          ->add_option("--edge-ownership", ownership,
                       "Owner of samples exactly on a shared edge: left-bottom (llvmpipe's top-left "
                       "rule in GL rows) or right-top (its mirror; GL 2.1 section 3.5.1 allows either)")
          ->capture_default_str()
          ->check(CLI::IsMember({"left-bottom", "right-top"}));
  fogInterpolation_ =
      group
          ->add_option("--fog-interpolation", fogInterpolation,
                       "Flat and Gouraud fog: coordinate (GL: interpolate c, factor per fragment) or factor "
                       "(interpolate the per-vertex factor: a known mistake, for verify)")
          ->capture_default_str()
          ->check(CLI::IsMember({"coordinate", "factor"}));
  windowOffset_ = group->add_option("--window-offset", windowOffset,
                                    "DX,DY: move the whole image by a sub-pixel amount (pixels, each within "
                                    "-1..1) before snapping, as verify's envelope does");
}

void RasterFlags::apply(render::RasterSettings& r) const {
  if (interp_->count())
    r.interpolation = interp == "screen" ? render::Interpolation::Screen : render::Interpolation::Perspective;
  if (eval_->count())
    r.evaluation = eval == "direct" ? render::Evaluation::Direct : render::Evaluation::Incremental;
  if (polygons_->count())
    r.polygons = polygons == "triangulate" ? render::PolygonMode::Triangulate : render::PolygonMode::Native;
  if (subpixelBits_->count()) r.subpixelBits = subpixelBits;
  if (ownership_->count())
    r.ownership =
        ownership == "right-top" ? render::EdgeOwnership::RightTop : render::EdgeOwnership::LeftBottom;
  if (fogInterpolation_->count())
    r.fogInterpolation = fogInterpolation == "factor" ? render::FogInterpolation::Factor
                                                      : render::FogInterpolation::Coordinate;
  if (windowOffset_->count()) {
    double dx = 0, dy = 0;
    char comma = 0, extra = 0;
    if (std::sscanf(windowOffset.c_str(), "%lf%c%lf%c", &dx, &comma, &dy, &extra) != 3 || comma != ',')
      throw InputError("", "--window-offset", "'" + windowOffset + "' is not DX,DY (for example 0.05,-0.02)");
    r.windowOffset = glm::dvec2(dx, dy);
  }
}

}  // namespace shadelab::cli
