// Layer-check fixture (never compiled): the rasterizer reaching into the tracer, a back-edge.
#include "raster/rasterizer.h"
#include "tracer/tracer.h"
