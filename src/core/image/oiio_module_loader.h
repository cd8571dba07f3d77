// Finds and loads the OpenImageIO module (oiio_module_abi.h) once per process, on first use,
// thread-safely; it stays loaded until the process ends (never dlclose'd, so leak reports and
// stacks can still name it).
//
// Where it is looked for, first match wins:
//  1. the environment variable SHADELAB_OIIO_MODULE, when set and not empty: that file only
//     (an installation that keeps the module elsewhere, or a test of the failure below);
//  2. libshadelab_oiio.so in the folder of the running executable (/proc/self/exe): an
//     installed or copied shadelab with its module beside it;
//  3. the module's path in the build tree that built this code (a compile definition), so
//     every executable and test of a build tree finds it wherever it runs from.
// A module that cannot be loaded (missing, of another ABI version, not a module) is an
// InputError naming the image the caller was working on, every path tried and why each
// failed, and how to fix it. Does not: call OpenImageIO (image_io.cpp does, through the table).
#pragma once

#include <string>

#include "src/core/image/oiio_module_abi.h"

namespace shadelab {

// The module's table; throws InputError(imagePath, ...) when it cannot be loaded.
const ShadelabOiioModule& oiioModule(const std::string& imagePath);

}  // namespace shadelab
