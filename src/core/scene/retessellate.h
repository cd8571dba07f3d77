// Re-tessellation of a loaded scene's exact surfaces (docs/SCENE_FORMAT.md §2.2) at another
// segment count, in memory: what `shadelab tradeoff` sweeps when a user's file declares its
// surfaces.
//
// A mesh whose node declares a sphere, an open cylinder or a torus gets new triangles (or quad
// polygons, when the file drew it with the polygons extension) from the surface's parameters,
// in the node's model space, moved to eye space with the mesh's own eyeFromModel and
// normalEyeFromModel, exactly as the loader moves a file's vertices: positions by the
// model-view, normals by its inverse transpose, renormalised when the scene's `normalize` is
// on. Vertex normals are the surface's true normals, and only when the original mesh had vertex
// normals (without them glTF shades facets, and so does the new mesh). Front faces wind
// counter-clockwise seen from outside, whatever the handedness of eyeFromModel.
//
// Grids (rings as `shadelab scene sphere`: N segments around, max(2, N/2) rings):
//   sphere   N around the model Y axis x max(2, N/2) rings from pole to pole;
//   cylinder N around its axis x 1 band over its height (open, as the format says);
//   torus    N around its axis x max(3, N/2) around the tube.
//
// What it does not do: bilinear patches and subdivision cages are kept as they are (their
// tessellation is the file's control mesh, not a parameter); a mesh with differing vertex
// colours is kept (there is no colour to give new vertices), one with a single colour gets it
// everywhere. Each kept mesh is named in the report's notes.
#pragma once

#include <string>
#include <vector>

#include "src/core/scene/scene.h"

namespace shadelab {

struct RetessellationReport {
  int retessellated = 0;          // meshes given new triangles
  std::vector<std::string> kept;  // "mesh 'x' ...: why", one per surface mesh left as it was
};

// True when retessellate() would change at least one mesh of `scene`.
bool hasRetessellatableSurface(const Scene& scene);

// A copy of `scene` whose sphere, cylinder and torus meshes have `segments` segments (>= 3;
// InputError otherwise, naming `where`). Features, lights and materials are unchanged.
Scene retessellate(const Scene& scene, int segments, RetessellationReport* report = nullptr,
                   const std::string& where = "--tessellations");

}  // namespace shadelab
