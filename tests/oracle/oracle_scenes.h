// Scenes built in code, in eye space, for the Mesa oracle tests: small geometry builders
// (tessellated sphere, grid, GL triangle strips and fans expanded with GL's provoking vertex)
// and the named scenes that together cover every fixed-function feature GL can draw — every
// light type, attenuation, spot exponent and cutoff, local viewer, two-sided lighting with a
// back material, colour material, unlit vertex colours, strips and fans, and the three fog
// modes at the eye-plane distance — with parameters inside GL's ranges.
//
// What these scenes avoid on purpose: coplanar or intersecting surfaces (depth-buffer
// precision differs between a 24-bit fixed-point and a float buffer), radial fog, depth cue,
// the Phong specular model and area lights (GL has no such thing).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "src/core/scene/scene.h"

namespace shadelab::oracle {

// Vertex colour as a function of the eye-space position (for meshes with COLOR_0).
using ColorFunction = std::function<glm::dvec4(const glm::dvec3& pEye)>;

// A UV sphere: `slices` around the axis (eye Y), `stacks` from pole to pole; smooth normals.
// Outward-facing triangles are counter-clockwise seen from outside.
void appendSphere(Mesh& mesh, const glm::dvec3& centerEye, double radius, int slices, int stacks,
                  const ColorFunction& color = nullptr);

// A grid of nu x nv quads spanning origin + [0, 1] u + [0, 1] v, normal normalize(u x v)
// (the front side, counter-clockwise), two triangles per quad.
void appendGrid(Mesh& mesh, const glm::dvec3& originEye, const glm::dvec3& uEye,
                const glm::dvec3& vEye, int nu, int nv, const ColorFunction& color = nullptr);

// GL_TRIANGLE_STRIP and GL_TRIANGLE_FAN over vertex indices already in the mesh, expanded into
// independent triangles as GL 2.1 §2.6.1 defines them: strip triangle i is (i, i+1, i+2) for
// even i and (i+1, i, i+2) for odd i; fan triangle i is (0, i+1, i+2); the provoking vertex of
// both is vertex i+2 (table 2.12), i.e. corner 2 of each expanded triangle.
void appendStrip(Mesh& mesh, const std::vector<std::uint32_t>& indices);
void appendFan(Mesh& mesh, const std::vector<std::uint32_t>& indices);

// Adds a vertex (and its normal, and its colour when `color` is given or the mesh has colours).
std::uint32_t addVertex(Mesh& mesh, const glm::dvec3& pEye, const glm::dvec3& nEye,
                        const ColorFunction& color = nullptr);

// Recomputes Mesh::facetNormalsEye from the triangles (unit, counter-clockwise front).
void computeFacetNormals(Mesh& mesh);

// The camera every oracle scene uses: perspective, 45 degrees, near 0.5, far 50.
Camera oracleCamera();

struct OracleScene {
  std::string name;
  Scene scene;
  Viewport viewport;
};

// The named scenes (at least six), (the feature mask is derived when a renderer is set up).
std::vector<OracleScene> oracleScenes();

// A sphere field of about `triangles` triangles for timing, Gouraud-lit by a point light.
Scene timingScene(int triangles);

}  // namespace shadelab::oracle
