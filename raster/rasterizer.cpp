#include "raster/rasterizer.h"

#include "util/error.h"

namespace shadelab::raster {

RenderOutput render(const Scene&, const RasterOptions&) {
  throw InputError("", "--method", "the rasterizer is not built yet (issue: the scanline rasterizer)");
}

}  // namespace shadelab::raster
