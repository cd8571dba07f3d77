// Mesa as an oracle: draws a render-ready Scene with OpenGL 2.1 fixed-function state through
// OSMesa (Gallium llvmpipe on Debian 12), so shadelab's rasterizer and the shared lighting
// model can be checked against a real GL implementation.
//
// How the Scene maps onto GL, in the two ways of MesaTransforms:
//  * EyeSpace (the default, the oracle's own draws): GL_PROJECTION is
//    camera.clipFromEye(viewport); GL_MODELVIEW is the identity, because the scene is already in
//    eye space. Light positions and spot directions are therefore given in eye space too.
//  * Application: as an application draws its model. Each mesh's vertices and normals go to GL
//    in model space (positions inverse(eyeFromModel) * positionsEye, normals
//    inverse(normalEyeFromModel) * normalsEye, both computed in double and rounded to float);
//    GL_MODELVIEW is loaded with the view matrix eyeFromWorld = inverse(camera.worldFromEye) as
//    floats, lights are specified with glLightfv while it holds the view matrix (world-space
//    positions and spot directions, rounded to float, which GL carries to eye space), and each
//    mesh is drawn under glPushMatrix / glMultMatrixf(worldFromModel as floats) / glPopMatrix.
//    GL does the matrix arithmetic (the products, the normal matrix) in its own float, as for
//    any application: this is what a precision test of a scene far from the origin needs.
//  * Each Triangle is drawn as an independent GL triangle with its corners rotated cyclically
//    so that Triangle::provoking comes last (GL's provoking vertex for GL_TRIANGLES), which
//    keeps the winding. Triangle::provoking is authoritative: the scene's
//    SceneState::provokingVertex is already folded into it, so glProvokingVertex stays at its
//    default (last) — using both would apply the choice twice.
//  * Colour material is enabled per mesh, only where colorMaterialApplies() says so
//    (shading_context.h): GL's colour material would otherwise take the current colour of a
//    mesh without vertex colours.
//  * Culling is per mesh: GL_CULL_FACE unless the material is double-sided.
//  * Area lights are drawn as their m x n point-light emulation, as local-model renderers do.
//  * Known Mesa 22.3 defects are drawn around where GL semantics allow it (back-face colour
//    material: a separate back-face pass); others are documented by tests in
//    mesa_model_test.cpp (oracle_mesa_bugs.*) and avoided by the oracle scenes.
//
// MesaDrawOptions::mistakes draws the classic application mistakes that GL state can express
// (for verify's catalogue tests): lights specified under the identity modelview with world
// coordinates, a term of the lighting model set to nothing, fewer lights enabled.
// MesaDrawOptions::rotated180 draws the picture with GL's fill rule turned around (see there).
//
// What this does not do (throws std::invalid_argument instead of drawing something else):
// the Phong specular model and the depth-cue fog (not in GL), more lights than
// GL_MAX_LIGHTS, parameters outside GL's ranges (shininess or spot exponent above 128; GL
// would keep the previous value silently), radial fog when GL_NV_fog_distance is missing.
// Any GL error after setup or drawing throws std::runtime_error.
#pragma once

#include <string>
#include <vector>

#include "src/core/image/image.h"
#include "src/core/scene/scene.h"

namespace shadelab::oracle {

struct MesaTiming {
  double setupSeconds = 0.0;  // context creation and state
  double drawSeconds = 0.0;   // clear, vertex submission and glFinish
};

enum class MesaTransforms {
  EyeSpace,     // GL_MODELVIEW the identity; eye-space vertices, normals and lights
  Application,  // model-space meshes under view * worldFromModel; lights under the view matrix
};

// Mistakes an application makes, drawn through GL state (each off by default).
struct MesaMistakes {
  // glLightfv issued under the identity modelview with the lights' world-space positions and
  // spot directions: world coordinates taken as eye coordinates.
  bool lightsInWorldSpace = false;
  bool noGlobalAmbient = false;  // GL_LIGHT_MODEL_AMBIENT (0, 0, 0, 1)
  bool noEmission = false;       // glMaterial GL_EMISSION (0, 0, 0, 1), both faces
  bool noAttenuation = false;    // every light's attenuation 1, 0, 0
  bool noSpotExponent = false;   // every light's GL_SPOT_EXPONENT 0
  bool noSpecular = false;       // every light's GL_SPECULAR (0, 0, 0, 1)
  int firstLights = -1;          // only GL_LIGHT0 .. firstLights - 1 enabled; -1: every light
};

struct MesaDrawOptions {
  bool flat = false;  // GL_FLAT, else GL_SMOOTH (Gouraud, perspective-correct as GL interpolates colours)
  // Draw around the Mesa defects this oracle has found (see mesa_renderer.cpp, drawMesh); false
  // draws the plain GL calls, for the tests that show them.
  bool workAroundMesaBugs = true;
  MesaTransforms transforms = MesaTransforms::EyeSpace;
  MesaMistakes mistakes;
  // Draws the scene with the window turned by 180 degrees (the projection's clip x and y
  // negated, which keeps the winding) and turns the image back: the same picture, except that
  // samples on shared edges go to the other polygon. Mesa's fill rule gives them to left and
  // bottom edges; turned, to right and top edges (GL 2.1 §3.5.1 leaves the owner to the
  // implementation; shadelab's --edge-ownership right-top).
  bool rotated180 = false;
};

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
