// Layer-check fixture (never compiled): the scene layer including the layers below it.
#pragma once
#include "src/core/math/vecmath.h"
#include "src/core/util/check.h"
