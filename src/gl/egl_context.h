// A headless desktop OpenGL context through EGL, for `shadelab-gl`: no window system, an RGBA8
// colour and 24-bit depth framebuffer object of any size, current on the creating thread.
//
//  * libEGL is loaded at run time (dlopen "libEGL.so.1", or $SHADELAB_EGL_LIBRARY), so a machine
//    without it gets EglUnavailable's one-line message instead of a loader error; GL itself
//    comes from libOpenGL (GLVND), which dispatches to whichever vendor's EGL made the context.
//  * Platforms (EglPlatform): `surfaceless` (EGL_MESA_platform_surfaceless: Mesa's drivers,
//    llvmpipe and softpipe included, GALLIUM_DRIVER picks), `device` (EGL_EXT_device_enumeration
//    + EGL_EXT_platform_device: NVIDIA's and other vendors' EGL, each device tried in order),
//    `default` (eglGetDisplay(EGL_DEFAULT_DISPLAY), whatever the EGL library makes of it), and
//    `auto`: surfaceless, then device, then default.
//  * The context: eglBindAPI(EGL_OPENGL_API), a compatibility-profile context (GL 2.1
//    requested; drivers give their newest compatibility version), made current without a
//    surface (EGL_KHR_surfaceless_context), drawing into its own framebuffer object
//    (GL 3.0 / ARB_framebuffer_object, else EXT_framebuffer_object).
//
// What it does not do: draw (src/gl/scene_draw.h), read pixels (scene_draw.h readColor reads
// the bound framebuffer), multisample, or give a window.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>

#include "src/core/camera/camera.h"

namespace shadelab::gl {

enum class EglPlatform { Auto, Surfaceless, Device, Default };

// "auto" | "surfaceless" | "device" | "default"; nullopt-like false when unknown.
bool parseEglPlatform(const std::string& text, EglPlatform* out);
const char* eglPlatformName(EglPlatform p);

// No EGL here: no libEGL, no display on the asked platform, no desktop-GL context. what() is
// one line saying which and what to install or try.
class EglUnavailable : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class EglContext {
 public:
  // Creates the display, context and a framebuffer of `size`, and makes them current.
  // Throws EglUnavailable when any step is impossible on this machine.
  EglContext(EglPlatform platform, Viewport size);
  ~EglContext();
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

  // Re-allocates the framebuffer's storage for another size (batch runs: one context).
  void resize(Viewport size);
  Viewport size() const { return size_; }
  // The platform that answered ("surfaceless", "device 0", "default").
  const std::string& platformDescription() const { return platformDescription_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  Viewport size_{};
  std::string platformDescription_;
};

}  // namespace shadelab::gl
