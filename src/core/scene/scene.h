// The render-ready scene: what both renderers read, and all they read.
//
// Built once from a validated glTF file (gltf_loader.h) or directly by tests. Everything is in
// eye space and double precision: positions, normals, lights. Meshes are flattened (one entry
// per glTF primitive per node instance), strips and fans are expanded into triangles with
// their provoking vertex recorded, attributes are resolved (vertex colour =
// baseColorFactor * COLOR_0), and materials carry both faces with every default applied.
// No renderer ever sees a tinygltf type.
//
// What this does not hold: textures (ignored with a warning), animation, skins, morph targets,
// KHR_lights_punctual `range` (ignored with a warning).
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "src/core/camera/camera.h"
#include "src/core/math/vecmath.h"

namespace shadelab {

// ---- materials (docs/SCENE_FORMAT.md §3) ----

struct MaterialFace {
  glm::dvec4 ambient{0.2, 0.2, 0.2, 1.0};
  glm::dvec4 diffuse{0.8, 0.8, 0.8, 1.0};
  glm::dvec4 specular{0.0, 0.0, 0.0, 1.0};
  glm::dvec4 emission{0.0, 0.0, 0.0, 1.0};
  double shininess = 0.0;
};

struct Material {
  std::string name;
  MaterialFace front, back;
  bool doubleSided = false;  // glTF: back faces are culled unless true
  // True when the material had no SHADELAB_fixed_function extension and the primitive's vertex
  // colour drives ambient and diffuse (the plain-glTF rule, as GL_COLOR_MATERIAL with
  // GL_AMBIENT_AND_DIFFUSE on both faces). Set per primitive by the loader: see
  // Mesh::vertexColorDrivesMaterial.
  bool hasExtension = false;
};

// ---- lights (docs/SCENE_FORMAT.md §4), in eye space, GL parameters resolved ----

enum class LightType { Directional, Point, Spot };

struct Light {
  std::string name;
  std::string source;  // where the file declares it ("nodes[3]"), for messages; "" for built lights
  LightType type = LightType::Point;
  // GL_POSITION in eye space: w = 0 is a direction toward the light, w = 1 a position.
  glm::dvec4 positionEye{0.0, 0.0, 1.0, 0.0};
  glm::dvec3 spotDirectionEye{0.0, 0.0, -1.0};  // unit
  glm::dvec4 ambient{0.0, 0.0, 0.0, 1.0};
  glm::dvec4 diffuse{1.0, 1.0, 1.0, 1.0};
  glm::dvec4 specular{1.0, 1.0, 1.0, 1.0};
  glm::dvec3 attenuation{1.0, 0.0, 0.0};  // k0, k1, k2
  double spotExponent = 0.0;
  double spotCutoffDegrees = 180.0;  // 180: no spot; else in [0, 90]

  bool isPositional() const { return positionEye.w != 0.0; }
  bool hasSpot() const { return spotCutoffDegrees != 180.0; }
};

// A rectangle light (§4.1): `size` in its node's local XY plane, centred, facing -Z. Its
// contribution is the area average of the point-light term over the rectangle. The GL
// parameters (colours, attenuation, spot) are those of a point light at each of its points,
// spot direction the rectangle's -Z.
struct AreaLight {
  std::string name;
  std::string source;  // where the file declares it ("nodes[3]"), for messages
  glm::dvec3 centerEye{0.0};
  // The rectangle's full edges in eye space (node local X * size[0] and Y * size[1]).
  glm::dvec3 uEye{1.0, 0.0, 0.0};
  glm::dvec3 vEye{0.0, 1.0, 0.0};
  glm::dvec3 normalEye{0.0, 0.0, -1.0};  // unit, the direction it shines (node -Z)
  int emulationM = 1, emulationN = 1;
  Light pointLight;  // colours, attenuation, spot; position and direction unused

  // A point of the rectangle for (s, t) in [0, 1]^2: centre + (s - 1/2) u + (t - 1/2) v, where
  // u and v are the full edges (length size[0] and size[1]) in eye space.
  glm::dvec3 pointEye(double s, double t) const { return centerEye + (s - 0.5) * uEye + (t - 0.5) * vEye; }
  // The m x n point lights, each weighted 1/(m n), that local-model renderers use instead.
  std::vector<Light> emulation() const;
};

// ---- geometry (docs/SCENE_FORMAT.md §2) ----

// An exact surface that a mesh tessellates (§2.2), in the node's local (model) space.
struct Surface {
  enum class Type { Sphere, Cylinder, Torus, Bilinear, Subdivision };
  Type type = Type::Sphere;
  glm::dvec3 center{0.0};
  glm::dvec3 axis{0.0, 1.0, 0.0};                // unit; cylinder and torus
  double radius = 1.0;                           // sphere, cylinder
  double height = 1.0;                           // cylinder: from center - axis h/2 to center + axis h/2
  double majorRadius = 1.0, minorRadius = 0.25;  // torus
};

struct Triangle {
  std::uint32_t v[3];       // vertex indices into Mesh arrays, counter-clockwise for a front face
  std::uint32_t provoking;  // the vertex (0, 1 or 2 of v) whose colour flat shading takes
};

// A convex planar polygon of the polygons extension (§2.1): vertices
// polygonVertices[first .. first + count), in order. Its triangles are the fan (v0, vi, vi+1),
// stored in Mesh::triangles at [firstTriangle, firstTriangle + count - 2).
struct Polygon {
  std::uint32_t first = 0, count = 0, firstTriangle = 0;
};

// The quads of a bilinear surface (§2.2) given as triangles, not polygons: each consecutive
// pair (2k, 2k + 1) is the fan (a, b, c), (a, c, d) of the quad (a, b, c, d), up to the
// rotation of either triangle, i.e. the two share the edge a-c in opposite directions. Returns
// that quad, or nothing when the pair shares no edge that way. The loader refuses a bilinear
// mesh whose triangles do not pair; the tracer builds its patches with the same function.
std::optional<std::array<std::uint32_t, 4>> quadOfTrianglePair(const Triangle& first, const Triangle& second);

struct Mesh {
  std::string name;  // "mesh 'name' primitive 0 on node 'name'" for messages
  int nodeIndex = -1, meshIndex = -1, primitiveIndex = -1;

  glm::dmat4 eyeFromModel{1.0};
  glm::dmat3 normalEyeFromModel{1.0};  // normalMatrix(eyeFromModel)

  std::vector<glm::dvec3> positionsEye;
  // Per-vertex eye-space normals, transformed by normalEyeFromModel and renormalised when the
  // scene's `normalize` is true. Empty when the primitive has no NORMAL: then every triangle
  // uses its facet normal (facetNormalsEye), as glTF prescribes.
  std::vector<glm::dvec3> normalsEye;
  std::vector<glm::dvec3> facetNormalsEye;  // one per triangle, unit, always filled
  // Vertex colours (baseColorFactor * COLOR_0, RGBA). Empty when the primitive has no COLOR_0.
  std::vector<glm::dvec4> colors;

  std::vector<Triangle> triangles;
  std::vector<std::uint32_t> polygonVertices;  // only with the polygons extension
  std::vector<Polygon> polygons;

  int material = -1;  // index into Scene::materials; -1 = GL default material
  // The plain-glTF rule of §3: a material without the extension, a primitive with vertex
  // colours and no scene colorMaterial: vertex colours drive ambient and diffuse.
  bool vertexColorDrivesMaterial = false;
  std::optional<Surface> surface;

  bool hasVertexNormals() const { return !normalsEye.empty(); }
  bool hasVertexColors() const { return !colors.empty(); }
  // Fills facetNormalsEye anew from positionsEye and the triangles' winding: the unit
  // (b - a) x (c - a) of each, or zero for a degenerate triangle. Every path that builds a mesh
  // (the glTF loader, the mesh-file path, re-tessellation) calls this once its triangles are final.
  void computeFacetNormals();
  // The normal at corner c (0..2) of triangle t: the vertex normal, or the facet normal.
  glm::dvec3 cornerNormalEye(std::size_t t, int c) const {
    return hasVertexNormals() ? normalsEye[triangles[t].v[c]] : facetNormalsEye[t];
  }
};

// ---- scene state (docs/SCENE_FORMAT.md §5) ----

enum class SpecularModel { Blinn, Phong };
enum class Face { Front, Back, FrontAndBack };
enum class ColorMaterialMode { Ambient, Diffuse, Specular, Emission, AmbientAndDiffuse };
enum class FogMode { None, Linear, Exp, Exp2, DepthCue };
enum class FogDistance { EyePlane, Radial };
enum class ProvokingVertex { Last, First };

struct ColorMaterial {
  bool enabled = false;
  Face face = Face::FrontAndBack;
  ColorMaterialMode mode = ColorMaterialMode::AmbientAndDiffuse;
};

struct Fog {
  FogMode mode = FogMode::None;
  glm::dvec3 color{0.0};
  double start = 0.0, end = 1.0, density = 1.0;
  double nearDistance = 0.0, farDistance = 1.0, nearScale = 1.0, farScale = 0.0;  // depthcue
  FogDistance distance = FogDistance::EyePlane;
};

struct SceneState {
  bool lighting = true;
  glm::dvec4 lightModelAmbient{0.2, 0.2, 0.2, 1.0};
  bool localViewer = false;
  bool twoSide = false;
  SpecularModel specular = SpecularModel::Blinn;
  ColorMaterial colorMaterial;
  bool normalize = true;
  ProvokingVertex provokingVertex = ProvokingVertex::Last;
  Fog fog;
  glm::dvec3 background{0.0};
};

struct Scene {
  std::string sourceFile;    // for messages
  Camera camera;             // the chosen camera, projection and eye frame
  std::string cameraSource;  // its glTF camera ("cameras[0]"), for messages; "" for the default camera
  SceneState state;
  std::vector<Material> materials;
  std::vector<Light> lights;  // punctual lights, eye space
  std::vector<AreaLight> areaLights;
  std::vector<Mesh> meshes;
  // Non-fatal findings of the loader (aspect ratio override, ignored textures, range, ...).
  std::vector<std::string> warnings;

  std::size_t triangleCount() const;
  std::size_t vertexCount() const;
};

// The material a primitive uses, or the GL default material.
const Material& materialOf(const Scene& scene, const Mesh& mesh);

// The scene format's names of these values (docs/SCENE_FORMAT.md), as the loader reads them
// and the writers, summaries and draw lists spell them; FogMode::None is "none".
const char* faceName(Face f);                            // "front", "back", "front_and_back"
const char* colorMaterialModeName(ColorMaterialMode m);  // "ambient", ..., "ambient_and_diffuse"
const char* fogModeName(FogMode m);                      // "linear", "exp", "exp2", "depthcue"
const char* lightTypeName(LightType t);                  // "directional", "point", "spot"

}  // namespace shadelab
