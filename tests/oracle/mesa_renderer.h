// Mesa as an oracle: draws a render-ready Scene with OpenGL 2.1 fixed-function state through
// OSMesa (Gallium llvmpipe on Debian 12; GALLIUM_DRIVER=softpipe for softpipe), so shadelab's
// rasterizer and the shared lighting model can be checked against a real GL implementation.
//
// The mapping of the scene onto GL calls is src/gl/scene_draw.h, the same code `shadelab-gl`
// draws with through EGL; this file owns only the OSMesa context (a colour buffer in client
// memory) and the oracle's entry points. Its option types are scene_draw.h's under the names
// the oracle's tests use.
#pragma once

#include <string>
#include <vector>

#include "src/core/image/image.h"
#include "src/core/scene/scene.h"
#include "src/gl/scene_draw.h"

namespace shadelab::oracle {

struct MesaTiming {
  double setupSeconds = 0.0;  // context creation and state
  double drawSeconds = 0.0;   // clear, vertex submission and glFinish
};

using MesaTransforms = gl::Transforms;
using MesaMistakes = gl::Mistakes;
using MesaDrawOptions = gl::DrawOptions;
using gl::turned;

// The scene drawn by Mesa into an RGB float image (file rows top first, values k/255).
Image renderWithMesa(const Scene& scene, const Viewport& viewport, const MesaDrawOptions& options,
                     MesaTiming* timing = nullptr);
// The same with the default options but `flat` and `workAroundMesaBugs`.
Image renderWithMesa(const Scene& scene, const Viewport& viewport, bool flat, MesaTiming* timing = nullptr,
                     bool workAroundMesaBugs = true);

// `frames` frames of the scene in one context, for timing warm frames against the rasterizer
// (`shadelab-mesa --repeat`, `make bench`): the state is set once, each mesh's arrays go into
// vertex buffer objects on the first frame (indexed when the mesh has vertex normals, as an
// application would draw them), and every frame is glClear, the draws and glFinish. OSMesa
// renders into client memory, so after glFinish the frame is an image in memory, as the
// rasterizer's frame is. The image is the last frame's.
struct MesaFrames {
  Image image;
  double setupSeconds = 0.0;         // context creation and state
  std::vector<double> frameSeconds;  // per frame; the first includes the buffer upload
};
MesaFrames renderFramesWithMesa(const Scene& scene, const Viewport& viewport, bool flat, int frames);

// GL_RENDERER and GL_VERSION of the OSMesa context, for messages.
std::string mesaDescription();

}  // namespace shadelab::oracle
