// Scenes built in code, in eye space, for the Mesa oracle tests: GL triangle strips and fans
// expanded with GL's provoking vertex, and the named scenes that together cover every
// fixed-function feature GL can draw — every light type, attenuation, spot exponent and cutoff,
// local viewer, two-sided lighting with a back material, colour material, unlit vertex colours,
// strips and fans, and the three fog modes at the eye-plane distance — with parameters inside
// GL's ranges. Their meshes (spheres: SphereStyle::Unwelded, grids, vertices with colours) come
// from tests/support/scene_builders.h.
//
// What these scenes avoid on purpose: coplanar or intersecting surfaces (depth-buffer
// precision differs between a 24-bit fixed-point and a float buffer), radial fog, depth cue,
// the Phong specular model and area lights (GL has no such thing).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "src/core/scene/scene.h"

namespace shadelab::oracle {

// GL_TRIANGLE_STRIP and GL_TRIANGLE_FAN over vertex indices already in the mesh, expanded into
// independent triangles as GL 2.1 §2.6.1 defines them: strip triangle i is (i, i+1, i+2) for
// even i and (i+1, i, i+2) for odd i; fan triangle i is (0, i+1, i+2); the provoking vertex of
// both is vertex i+2 (table 2.12), i.e. corner 2 of each expanded triangle.
void appendStrip(Mesh& mesh, const std::vector<std::uint32_t>& indices);
void appendFan(Mesh& mesh, const std::vector<std::uint32_t>& indices);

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
