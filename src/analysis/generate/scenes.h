// Procedural test scenes for `shadelab scene KIND`: one function per kind, each returning a
// complete glTF 2.0 asset (docs/SCENE_FORMAT.md) as JSON, ready to be written to a .gltf file.
//
// Every scene has one object node (named after its kind), a camera node, its lights (punctual
// lights, and area-light nodes), one material and the root scene state, all given explicitly in
// the SHADELAB_fixed_function extension so nothing depends on defaults. The kind's geometry is
// in the object node's local frame; CommonOptions::transform becomes that node's glTF
// translation / rotation / scale (absent when the identity), so the numbers in the buffer are
// the kind's own and an exact surface (docs/SCENE_FORMAT.md §2.2), declared in the same local
// frame, moves with the node.
//
// Conventions of the generated geometry (local frame): +Y up (glTF); flat kinds lie in the
// z = 0 plane facing +Z, except `receding` (a floor in y = 0 facing +Y) and `grid` (turned to
// its --normal); `cylinder` stands on the +Y axis, `torus` lies around the +Z axis (facing the
// default camera, so the hole shows); front faces wind counter-clockwise seen from their normal.
// The default camera stands on world +Z of the transformed object and frames the bounding
// sphere of its transformed geometry.
//
// What it does not do: parse the command line (options.h), write files (gltf_writer.h has the
// GLB encoder), load scenes back, read mesh files (makeMeshScene takes the arrays).
#pragma once

#include <cstdint>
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

// The object node's transform, written as its glTF TRS (local = T * R * S, §2). The default
// framing, the kind's own default camera position and its positional default lights move with
// it; lights given with --light and area lights stay where they are given (world).
struct TransformSpec {
  glm::dvec3 translation{0.0};
  // Euler angles in degrees, applied about X, then Y, then Z (world axes): R = Rz Ry Rx.
  glm::dvec3 rotationDegrees{0.0};
  glm::dvec3 scale{1.0};  // each component non-zero; negative mirrors (glTF keeps the front faces)
  bool isIdentity() const {
    return translation == glm::dvec3(0.0) && rotationDegrees == glm::dvec3(0.0) && scale == glm::dvec3(1.0);
  }
};

// A rectangle light (docs/SCENE_FORMAT.md §4.1): a node at `position` (world) whose -Z, the
// side it shines to, points at the object's (transformed) centre and whose +Y leans to world
// +Y; the rectangle is size.x by size.y in that node's local XY plane. The GL colours and
// attenuation are those of LightsSpec, spot exponent 0 and cutoff 180.
struct AreaLightSpec {
  glm::dvec3 position{0.0, 0.0, 1.5};
  glm::dvec2 size{1.0, 1.0};
  // m x n point lights for the local-model renderers, 1 to 4096 each; the default 2 x 2 stays
  // within the 8 lights GL 2.1 guarantees (MAX_LIGHTS), so a GL renderer can draw it.
  glm::ivec2 emulation{2, 2};
};

struct CommonOptions {
  CameraSpec camera;
  LightsSpec lights;
  // Area lights are added to the punctual lights; when any is given and `lights` is empty (and
  // not none), the kind's default punctual light is left out.
  std::vector<AreaLightSpec> areaLights;
  TransformSpec transform;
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
  // Orientation baked into the vertices: the plane's normal (local +Z goes there by the shortest
  // rotation), then `rotateDegrees` about X, Y, Z (in that order) applied to the result. (The
  // command line's --rotate is the node rotation of CommonOptions::transform instead.)
  glm::dvec3 normal{0.0, 0.0, 1.0};
  glm::dvec3 rotateDegrees{0.0};
};

struct PolygonOptions {
  int sides = 4;                     // regular polygon, when `vertices` is empty
  double radius = 1.0;               // regular polygon's circumradius
  std::vector<glm::dvec2> vertices;  // explicit convex CCW vertices in the z = 0 plane
  std::vector<double> values;        // COLOR_0 grey per vertex (empty: no COLOR_0)
  double rotateDegrees = 0.0;        // baked into the vertices, about +Z (the default view axis)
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

// The open lateral surface of a cylinder of `radius` around the +Y axis, y in
// [-height/2, height/2]; vertices on `segments` meridians (the first at +Z) and rings + 1
// circles; normals the cylinder's radial normals.
struct CylinderOptions {
  int segments = 32;  // around the axis, >= 3
  int rings = 4;      // bands along the axis, >= 1
  double radius = 1.0;
  double height = 2.0;
};

// A ring torus around the +Z axis through the origin: centre circle of radius `major`, tube of
// radius `minor` (< major); `segments` around the axis, `rings` around the tube.
struct TorusOptions {
  int segments = 48;  // >= 3
  int rings = 24;     // >= 3
  double major = 1.0;
  double minor = 0.35;
};

// One bilinear patch P(u, v) = (1-u)(1-v) c0 + u(1-v) c1 + u v c2 + (1-u) v c3 through the
// corners c0..c3 (counter-clockwise seen from the front), meshed as a cellsU x cellsV grid of
// quads with corners on the patch; each quad is then itself a bilinear patch (the restriction
// of P to its parameter rectangle), so the declared `bilinear` surface is P exactly. The
// default is a saddle: twisted, visibly non-planar.
struct BilinearOptions {
  glm::dvec3 corners[4] = {{-1.0, -1.0, -0.5}, {1.0, -1.0, 0.5}, {1.0, 1.0, -0.5}, {-1.0, 1.0, 0.5}};
  int cellsU = 8, cellsV = 8;
};

// A Catmull-Clark control cage (docs/SCENE_FORMAT.md §2.2 `subdivision`): a cube of edge
// `size` centred on the origin, its six faces 4-vertex polygons (§2.1) sharing 8 vertices. The
// mesh the rasterizer draws is the cage itself, as the format prescribes; the vertex normals
// are the average of the adjacent faces' normals, which for the cube is the limit surface's
// normal at each vertex (the cube's symmetry about its diagonal fixes it).
struct SubdivisionOptions {
  double size = 2.0;
};

// A user's mesh, for makeMeshScene: positions in the object node's local frame; normals and
// colours (RGBA) empty, or one per position; indices empty (the vertices in order) or the
// elements of the primitive, counter-clockwise for a front face.
struct MeshGeometry {
  std::vector<glm::dvec3> positions, normals;
  std::vector<glm::dvec4> colors;
  std::vector<std::uint32_t> indices;
  std::string name;  // the object node's and mesh's name; empty: "mesh"
  // The glTF primitive mode, GL's glBegin mode (GL §2.6.1): 4 TRIANGLES (three elements per
  // triangle), 5 TRIANGLE_STRIP or 6 TRIANGLE_FAN (at least three elements).
  int mode = 4;
  // Empty, or the vertex count of each convex planar polygon (the polygons extension,
  // docs/SCENE_FORMAT.md §2.1; mode 4 only): the elements are then the polygons' fan triangles,
  // polygon after polygon.
  std::vector<std::uint32_t> polygonCounts;
};

nlohmann::json makeSphereScene(const SphereOptions& options, const CommonOptions& common);
nlohmann::json makeGridScene(const GridOptions& options, const CommonOptions& common);
nlohmann::json makePolygonScene(const PolygonOptions& options, const CommonOptions& common);
nlohmann::json makeTVertexScene(const TVertexOptions& options, const CommonOptions& common);
nlohmann::json makeStripScene(const StripOptions& options, const CommonOptions& common);
nlohmann::json makeRecedingScene(const RecedingOptions& options, const CommonOptions& common);
nlohmann::json makeCylinderScene(const CylinderOptions& options, const CommonOptions& common);
nlohmann::json makeTorusScene(const TorusOptions& options, const CommonOptions& common);
nlohmann::json makeBilinearScene(const BilinearOptions& options, const CommonOptions& common);
nlohmann::json makeSubdivisionScene(const SubdivisionOptions& options, const CommonOptions& common);

// A user's mesh in the same scene as every kind: the same camera framing, lights, material,
// state, transform and area lights. Without normals the primitive has no NORMAL (the loader
// then uses facet normals, glTF's rule); without colours no COLOR_0 (with them, a VEC4
// COLOR_0 and the kinds' colour-material default). A malformed geometry throws InputError with
// an empty file and the array as the path ("positions[3]", "indices", ...), for the caller to
// name its file.
nlohmann::json makeMeshScene(const MeshGeometry& geometry, const CommonOptions& common);

// The kinds, in the order `shadelab scene --help` lists them.
const std::vector<std::string>& sceneKinds();

}  // namespace shadelab::generate
