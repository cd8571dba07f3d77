// A render-ready Scene drawn with OpenGL 2.1 fixed-function state, in whatever GL context is
// current on the calling thread: the one mapping of docs/SCENE_FORMAT.md onto GL calls, shared
// by every program that draws a scene through a real driver (`shadelab-gl` through EGL,
// src/gl/egl_context.h; the Mesa oracle through OSMesa, tests/oracle/mesa_renderer.h).
//
// How the Scene maps onto GL, in the two ways of Transforms:
//  * EyeSpace (the default): GL_PROJECTION is camera.clipFromEye(viewport); GL_MODELVIEW is the
//    identity, because the scene is already in eye space. Light positions and spot directions
//    are therefore given in eye space too.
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
//    default (last); using both would apply the choice twice.
//  * Each polygon of the polygons extension is one GL_POLYGON of its vertices in order (its
//    first vertex provokes, GL 2.1 §2.14.7 table 2.12, as the loader's fan triangles say), unless
//    DrawOptions::polygonsAsTriangles draws its fan triangles instead.
//  * Colour material is enabled per mesh, only where colorMaterialApplies() says so
//    (src/core/shading/shading_context.h): GL's colour material would otherwise take the current
//    colour of a mesh without vertex colours.
//  * Culling is per mesh: GL_CULL_FACE unless the material is double-sided.
//  * GL_NORMALIZE follows SceneState::normalize; the normals GL receives are the scene's (eye
//    space, unit when normalize is on: the loader already normalised them), so GL_RESCALE_NORMAL
//    has nothing to add and stays off.
//  * Area lights are drawn as their m x n point-light emulation, as local-model renderers do.
//  * Known Mesa 22.3 defects are drawn around where GL semantics allow it (back-face colour
//    material: a separate back-face pass, DrawOptions::workAroundMesaBugs); others are
//    documented by tests in tests/oracle/mesa_model_test.cpp.
//
// DrawOptions::mistakes draws the classic application mistakes that GL state can express (for
// verify's catalogue tests): lights specified under the identity modelview with world
// coordinates, a term of the lighting model set to nothing, fewer lights enabled.
// DrawOptions::rotated180 draws the picture with GL's fill rule turned around (see there).
//
// What this does not do: create a context or a framebuffer, read pixels back (the context
// back-ends do), or draw what GL 2.1 fixed function cannot: the Phong specular model and the
// depth-cue fog, more lights than GL_MAX_LIGHTS, parameters outside GL's ranges (shininess or
// spot exponent above 128; GL would keep the previous value silently), radial fog when
// GL_NV_fog_distance is missing. Those throw UndrawableScene; any GL error after setup or
// drawing throws std::runtime_error naming the call.
#pragma once

#include <map>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include "src/core/camera/camera.h"
#include "src/core/image/image.h"
#include "src/core/scene/scene.h"

namespace shadelab::gl {

// A scene (or a parameter of it) GL 2.1 fixed function cannot draw: the message says what.
class UndrawableScene : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

enum class Transforms {
  EyeSpace,     // GL_MODELVIEW the identity; eye-space vertices, normals and lights
  Application,  // model-space meshes under view * worldFromModel; lights under the view matrix
};

// Mistakes an application makes, drawn through GL state (each off by default).
struct Mistakes {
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

struct DrawOptions {
  bool flat = false;  // GL_FLAT, else GL_SMOOTH (Gouraud, perspective-correct as GL interpolates colours)
  // Draw around the Mesa defects found so far (scene_draw.cpp, drawMeshHere); false draws the
  // plain GL calls, for the tests that show them.
  bool workAroundMesaBugs = true;
  Transforms transforms = Transforms::EyeSpace;
  Mistakes mistakes;
  // Draws the scene with the window turned by 180 degrees (the projection's clip x and y
  // negated, which keeps the winding); the caller turns the image back (turned()): the same
  // picture, except that samples on shared edges go to the other polygon. Mesa's fill rule
  // gives them to left and bottom edges; turned, to right and top edges (GL 2.1 §3.5.1 leaves
  // the owner to the implementation; shadelab's --edge-ownership right-top).
  bool rotated180 = false;
  // Polygons as their fan triangles (GL_TRIANGLES) instead of GL_POLYGON.
  bool polygonsAsTriangles = false;
};

// Vertex buffer objects of the meshes' draw calls, uploaded on first use and drawn from in every
// later frame (warm frames, as an application with static geometry draws them). Must be
// destroyed while its context is current.
class BufferCache {
 public:
  struct Buffers {
    unsigned position = 0, normal = 0, color = 0, index = 0;
    int count = 0;                    // triangle vertices (de-indexed) or indices
    std::vector<int> polygonFirsts;   // GL_POLYGON runs after the triangles
    std::vector<int> polygonCounts;
  };
  BufferCache() = default;
  BufferCache(const BufferCache&) = delete;
  BufferCache& operator=(const BufferCache&) = delete;
  ~BufferCache();
  Buffers* find(const Mesh* mesh, bool colorArray, bool negateNormals);
  Buffers& add(const Mesh* mesh, bool colorArray, bool negateNormals);

 private:
  std::map<std::tuple<const Mesh*, bool, bool>, Buffers> buffers_;
};

// GL's fixed state for the scene: viewport, depth test, projection, lights, light model, fog.
// Throws UndrawableScene before any draw when the scene is outside GL 2.1 fixed function.
void setUpState(const Scene& scene, const Viewport& viewport, const DrawOptions& options);

// One frame: glClear, every mesh, glFinish. With a cache, from its buffer objects (uploaded on
// the first frame; eye-space transforms only); without, from client arrays.
void drawFrame(const Scene& scene, const DrawOptions& options, BufferCache* cache = nullptr);

// The bound framebuffer's colour (glReadPixels, GL rows bottom first) as an RGB float image,
// file rows top first, values k/255.
Image readColor(const Viewport& viewport);

// The image turned by 180 degrees (DrawOptions::rotated180 draws turned; this turns it back).
Image turned(const Image& in);

// GL_VENDOR, GL_RENDERER, GL_VERSION of the current context.
struct DriverStrings {
  std::string vendor, renderer, version;
};
DriverStrings driverStrings();
bool hasExtension(const char* name);

// Throws std::runtime_error "<who>: GL_INVALID_ENUM, ... after <where>" when GL has recorded errors.
void throwOnGlError(const std::string& where);

}  // namespace shadelab::gl
