// Layer-check fixture (never compiled): the scene layer including shading, which sits above it.
#pragma once
#include "src/core/math/vecmath.h"
#include "src/core/shading/x.h"
