// Procedural test scenes for `shadelab scene KIND`: one function per kind, each returning a
// complete glTF 2.0 asset (docs/SCENE_FORMAT.md) as JSON, ready to be written to a .gltf file.
//
// Every scene has one object node (named after its kind), a camera node, its lights, one
// material and the root scene state, all given explicitly in the SHADELAB_fixed_function
// extension so nothing depends on defaults. Geometry is baked into the vertices in world
// space (the object node has no transform), so the numbers in the file are the numbers a
// test reads back.
//
// Conventions of the generated geometry: world +Y up (glTF); flat kinds lie in the z = 0
// plane facing +Z, except `receding` (a floor in y = 0 facing +Y) and `grid` (turned to
// --normal); front faces wind counter-clockwise seen from their normal; the default camera
// stands on +Z of the object and frames its bounding sphere.
//
// What it does not do: parse the command line (options.h), write files, load scenes back.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "src/core/scene/scene.h"

namespace shadelab::generate {

// ---- options shared by every kind ----

struct CameraSpec {
  std::optional<glm::dvec3> position;  // default: the kind's framing
  std::optional<glm::dvec3> lookAt;    // default: the object's centre
  glm::dvec3 up{0.0, 1.0, 0.0};        // world up hint for the camera's +Y
  double yfovDegrees = 45.0;
  std::optional<double> znear;         // default: from the framing distance
  std::optional<double> zfar;          // perspective: absent = infinite far plane
  std::optional<glm::dvec2> orthoMag;  // xmag, ymag: orthographic when set
};

// One light; its GL colours and attenuation come from LightsSpec (shared by all lights).
struct LightSpec {
  LightType type = LightType::Directional;
  glm::dvec3 position{0.0};                // point, spot (world)
  glm::dvec3 direction{-1.0, -1.0, -1.0};  // directional, spot: the way the light travels
  double spotCutoffDegrees = 180.0;        // spot: [0, 90]
  double spotExponent = 0.0;
};

struct LightsSpec {
  // Empty and !none: the kind's default light. none: a scene without lights.
  std::vector<LightSpec> lights;
  bool none = false;
  glm::dvec4 ambient{0.0, 0.0, 0.0, 1.0};
  glm::dvec4 diffuse{1.0, 1.0, 1.0, 1.0};
  glm::dvec4 specular{1.0, 1.0, 1.0, 1.0};
  std::optional<glm::dvec3> attenuation;  // default (1, 0, 0), GL's
};

struct MaterialSpec {
  MaterialFace front{
      {0.2, 0.2, 0.2, 1.0}, {0.8, 0.8, 0.8, 1.0}, {1.0, 1.0, 1.0, 1.0}, {0.0, 0.0, 0.0, 1.0}, 32.0};
  std::optional<glm::dvec4> backDiffuse;  // the back face's diffuse; others as the front
  bool doubleSided = false;
};

struct CommonOptions {
  CameraSpec camera;
  LightsSpec lights;
  MaterialSpec material;
  SceneState state;
  // colorMaterial was chosen explicitly (else, when the geometry carries vertex colours and
  // lighting is on, ambient_and_diffuse on both faces is switched on so they show).
  bool colorMaterialExplicit = false;
};

// ---- per kind ----

struct SphereOptions {
  int segments = 32;  // around the Y axis, >= 3
  int rings = 16;     // pole to pole, >= 2
  double radius = 1.0;
};

struct GridOptions {
  int cellsU = 8, cellsV = 8;  // along the plane's local X and Y
  glm::dvec2 size{2.0, 2.0};
  // Orientation: the plane's normal (local +Z goes there by the shortest rotation), then
  // `rotateDegrees` about X, Y, Z (in that order) applied to the result.
  glm::dvec3 normal{0.0, 0.0, 1.0};
  glm::dvec3 rotateDegrees{0.0};
};

struct PolygonOptions {
  int sides = 4;                     // regular polygon, when `vertices` is empty
  double radius = 1.0;               // regular polygon's circumradius
  std::vector<glm::dvec2> vertices;  // explicit convex CCW vertices in the z = 0 plane
  std::vector<double> values;        // COLOR_0 grey per vertex (empty: no COLOR_0)
  double rotateDegrees = 0.0;        // about +Z (the default view axis)
};

struct TVertexOptions {
  double size = 2.0;             // the patch is size x size
  double tPosition = 0.5;        // where the T vertex lies along the large quad's bottom edge, (0, 1)
  std::optional<double> tValue;  // COLOR_0 grey at the T vertex (others: baseValue)
  double baseValue = 0.0;
};

struct StripOptions {
  int quads = 8;          // facets along X
  double quadSize = 0.5;  // each facet's width along X and the strip's height along Y
  double depth = 0.25;    // ridge height along +Z (even columns are raised)
};

enum class Pattern { None, Checker, Stripes };

struct RecedingOptions {
  int cellsAcross = 4, cellsAlong = 40;
  double width = 4.0, length = 40.0;  // x in [-width/2, width/2], z in [-length, 0], y = 0
  Pattern pattern = Pattern::Stripes;
  glm::dvec2 patternValues{0.0, 1.0};  // COLOR_0 grey of the two pattern classes
};

nlohmann::json makeSphereScene(const SphereOptions& options, const CommonOptions& common);
nlohmann::json makeGridScene(const GridOptions& options, const CommonOptions& common);
nlohmann::json makePolygonScene(const PolygonOptions& options, const CommonOptions& common);
nlohmann::json makeTVertexScene(const TVertexOptions& options, const CommonOptions& common);
nlohmann::json makeStripScene(const StripOptions& options, const CommonOptions& common);
nlohmann::json makeRecedingScene(const RecedingOptions& options, const CommonOptions& common);

// The kinds, in the order `shadelab scene --help` lists them.
const std::vector<std::string>& sceneKinds();

}  // namespace shadelab::generate
