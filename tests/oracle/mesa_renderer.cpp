#include "tests/oracle/mesa_renderer.h"

#include <GL/osmesa.h>
#include <GL/gl.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace shadelab::oracle {
namespace {

using Clock = std::chrono::steady_clock;

// Owns one OSMesa context and its colour buffer; current for its lifetime.
class MesaContext {
 public:
  MesaContext(int width, int height) {
    context_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
    if (!context_) throw std::runtime_error("OSMesaCreateContextExt failed");
    pixels_.assign(std::size_t(width) * std::size_t(height) * 4, 0);
    if (!OSMesaMakeCurrent(context_, pixels_.data(), GL_UNSIGNED_BYTE, width, height)) {
      OSMesaDestroyContext(context_);
      throw std::runtime_error("OSMesaMakeCurrent failed");
    }
    // Row 0 of the buffer is GL's bottom row (the OSMesa default, stated so it cannot drift).
    OSMesaPixelStore(OSMESA_Y_UP, 1);
  }
  ~MesaContext() {
    OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
    OSMesaDestroyContext(context_);
  }
  MesaContext(const MesaContext&) = delete;
  MesaContext& operator=(const MesaContext&) = delete;

 private:
  OSMesaContext context_ = nullptr;
  std::vector<std::uint8_t> pixels_;
};

}  // namespace

Image renderWithMesa(const Scene& scene, const Viewport& vp, const MesaDrawOptions& options,
                     MesaTiming* timing) {
  const Clock::time_point t0 = Clock::now();
  MesaContext context(vp.width, vp.height);
  gl::setUpState(scene, vp, options);
  const Clock::time_point t1 = Clock::now();
  gl::drawFrame(scene, options);
  const Clock::time_point t2 = Clock::now();
  if (timing) {
    timing->setupSeconds = std::chrono::duration<double>(t1 - t0).count();
    timing->drawSeconds = std::chrono::duration<double>(t2 - t1).count();
  }
  const Image image = gl::readColor(vp);
  return options.rotated180 ? turned(image) : image;
}

Image renderWithMesa(const Scene& scene, const Viewport& vp, bool flat, MesaTiming* timing,
                     bool workAroundMesaBugs) {
  MesaDrawOptions options;
  options.flat = flat;
  options.workAroundMesaBugs = workAroundMesaBugs;
  return renderWithMesa(scene, vp, options, timing);
}

MesaFrames renderFramesWithMesa(const Scene& scene, const Viewport& vp, bool flat, int frames) {
  MesaFrames out;
  const Clock::time_point t0 = Clock::now();
  MesaContext context(vp.width, vp.height);
  MesaDrawOptions options;
  options.flat = flat;
  gl::setUpState(scene, vp, options);
  out.setupSeconds = std::chrono::duration<double>(Clock::now() - t0).count();
  {
    gl::BufferCache cache;  // deleted while the context is current
    for (int f = 0; f < std::max(frames, 1); ++f) {
      const Clock::time_point start = Clock::now();
      gl::drawFrame(scene, options, &cache);
      out.frameSeconds.push_back(std::chrono::duration<double>(Clock::now() - start).count());
    }
    out.image = gl::readColor(vp);
  }
  return out;
}

std::string mesaDescription() {
  MesaContext context(1, 1);
  const gl::DriverStrings s = gl::driverStrings();
  return s.renderer + ", " + s.version;
}

}  // namespace shadelab::oracle
