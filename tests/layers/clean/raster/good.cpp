// Layer-check fixture (never compiled): includes its own layer, the core below it, a sibling
// header and a system header, all allowed.
#include "raster/rasterizer.h"
#include "src/core/scene/scene.h"
#include "good.h"
#include <vector>
