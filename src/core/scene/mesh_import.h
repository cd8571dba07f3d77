// Reads a user's triangle mesh file (.obj, .ply, .stl, .off) through the Open Asset Import
// Library into plain arrays, with every check the glTF path makes (docs/MESH_INPUT.md).
//
// What it does:
//   - picks the format by the extension, case-insensitively (isMeshFilePath); a file whose
//     bytes are really glTF is refused with a hint to rename it;
//   - checks the file's structure before assimp parses it, so that errors carry a place:
//     OBJ `line N` (vertex indices in range, numbers finite), PLY `element face N` (header,
//     element counts against the bytes that are really there, ascii or binary), binary STL
//     (its triangle count against the file size); a corrupt or truncated file never reaches
//     the parser with counts it cannot satisfy;
//   - after assimp: every face's indices in range, every value finite, at least one triangle;
//     assimp's own failures (null scene, exceptions) become InputError;
//   - decodes a PLY's `element tristrips` (vertex index lists, -1 restarts) itself as
//     GL_TRIANGLE_STRIP triangles, since assimp reads them as one wrong triangle; and refuses
//     a file when assimp returns fewer faces than the walk counted, rather than draw a part;
//   - triangulates polygons as fans (v0, vi, vi+1), GL's GL_POLYGON and docs/SCENE_FORMAT.md
//     §2.1's rule (not aiProcess_Triangulate: Debian's assimp has its assertions compiled in,
//     and that step aborts on some malformed files), and drops points and lines with a warning;
//   - flattens the node hierarchy: one ImportedMesh per (node, mesh) instance, positions and
//     normals in world space (normals by the inverse transpose, not renormalised), triangles
//     rewound where a node mirrors so that front faces stay counter-clockwise.
//
// What it does not do: generate normals (a mesh without them has none; the loader then uses
// facet normals, glTF's rule), weld or reorder vertices (no aiProcess_JoinIdenticalVertices:
// an STL stays the triangle soup it is, an OBJ has one vertex per face corner as assimp makes
// it), read materials, textures or texture coordinates, or keep an STL's facet normals (they
// are per facet, often zero, and the facet normal of the winding says the same). It writes
// nothing and prints nothing (assimp's logger is never created).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "src/core/math/vecmath.h"

namespace shadelab {

struct ImportedMesh {
  std::string name;                    // "mesh 'quad'" or "mesh 0", for messages
  std::vector<glm::dvec3> positions;   // world space
  std::vector<glm::dvec3> normals;     // world space; empty when the file has none
  std::vector<glm::dvec4> colors;      // RGBA in [0, 1] for 8-bit files; empty when none
  std::vector<std::uint32_t> indices;  // triangles, three per triangle, counter-clockwise front
  // Per triangle, the corner (0 to 2) holding its provoking vertex (GL 2.1 §2.14.7, table 2.12)
  // under the last-vertex rule and under the first-vertex rule. Empty when every triangle is an
  // independent triangle (corners 2 and 0); set for PLY triangle strips, whose odd triangles
  // are stored (t+1, t, t+2) to keep the strip's orientation.
  std::vector<std::array<std::uint8_t, 2>> provokingCorners;
};

struct ImportedFile {
  std::vector<ImportedMesh> meshes;
  std::vector<std::string> warnings;  // dropped points and lines, ignored STL normals, ...
};

// True when the path's extension is one importMeshFile reads (.obj, .ply, .stl, .off, any case).
bool isMeshFilePath(const std::string& path);

// The extensions importMeshFile reads, for help texts: ".obj, .ply, .stl, .off".
const char* meshFileExtensions();

// Every mesh of the file, transforms applied. Throws InputError naming the file and the line,
// element or mesh face at fault, and how to fix it.
ImportedFile importMeshFileWithWarnings(const std::string& path);
std::vector<ImportedMesh> importMeshFile(const std::string& path);

}  // namespace shadelab
