// Broken mesh files: an InputError naming the file and the line, element or face, never a
// crash (docs/MESH_INPUT.md, "Validation"). Links only shadelab::core, so a sanitizer build of
// this binary alone is quick: cmake -DSHADELAB_SANITIZE=ON, target mesh_broken_tests.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "tests/scene/loader_test_util.h"
#include "tests/support/files.h"
#include "tests/support/temp_dir.h"

namespace shadelab::test {
namespace {

std::string meshFile(const std::string& name) {
  return std::string(SHADELAB_TEST_DATA) + "/meshes/" + name;
}

std::string writeMesh(const std::string& name, const std::string& text) {
  return writeFile(tempDir("mesh-broken-tests") / name, text);
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

InputError meshError(const std::string& path) {
  try {
    (void)loadScene(path);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << path << " loaded without an error";
  return InputError("", "", "");
}

// ---- broken files: InputError with the place, never a crash ----

struct Broken {
  const char* file;
  const char* where;    // InputError::where(), exactly
  const char* problem;  // a part of InputError::problem()
};

TEST(mesh_broken, HandWrittenFiles) {
  const Broken cases[] = {
      {"bad_index.obj", "line 4", "vertex index 99 in 'f ...' but only 3 'v' lines come before this line"},
      {"nan_vertex.obj", "line 2", "non-finite value 'nan'"},
      {"empty.obj", "", "the file is empty"},
      {"bad_index.ply", "element face 0 (line 13)", "vertex index 99 >= 3 vertices"},
      {"truncated_binary.ply", "element face 1", "the file ends here inside its vertex_indices list"},
      {"truncated_binary.stl", "binary STL header",
       "declares 2 triangles, which take 84 + 50 x 2 = 184 bytes, "
       "but the file has 154 (truncated?)"},
  };
  for (const Broken& c : cases) {
    SCOPED_TRACE(c.file);
    const InputError e = meshError(meshFile(c.file));
    EXPECT_EQ(e.file(), meshFile(c.file));
    EXPECT_EQ(e.where(), c.where) << e.what();
    EXPECT_TRUE(contains(e.problem(), c.problem)) << e.what();
  }
}

TEST(mesh_broken, WrittenFiles) {
  const Broken cases[] = {
      {"zero.obj", "line 4", "vertex index 0"},
      {"negative.obj", "line 4", "vertex index -9"},
      {"normal_index.obj", "line 5", "normal index 2"},
      {"short_v.obj", "line 1", "needs 3 numbers"},
      {"inf_normal.obj", "line 4", "non-finite value 'inf'"},
      {"lines_only.obj", "", "has no triangles (only points and lines"},
      {"garbage.obj", "", "has no triangles"},
      {"gltf.obj", "", "holds a glTF scene, not OBJ; rename it .gltf"},
      {"glb.stl", "", "holds a glTF scene"},
      {"huge.ply", "element vertex 1",
       "the file ends here, but the header declares 400000000 vertex elements"},
      {"no_end.ply", "header", "has no 'end_header' line"},
      {"not.ply", "header line 1", "this is not a PLY file"},
      {"truncated_ascii.ply", "element face 1", "the file ends here"},
      {"nan.ply", "element vertex 1", "the position is not finite"},
      {"junk.stl", "binary STL header", "but the file has 200 (truncated?)"},
      {"short.stl", "", "too short for a binary STL (84-byte header), and it does not start with 'solid'"},
      {"solid_binary.stl", "binary STL header", "it holds binary data, so it is not an ASCII STL"},
      {"truncated_ascii.stl", "line 6", "the file ends inside facet 0, before 'vertex' (truncated?)"},
      {"bad_word.stl", "line 2", "'facett' where a 'facet' or 'endsolid' belongs"},
      {"huge.off", "line 3", "the file ends at vertex 1 of the 100000000 that line 2 declares"},
      {"bad_index.off", "line 6", "face 0: vertex index 7 >= 3 vertices"},
      // assimp reads only one of two face elements: 2 faces come back of the 3 declared.
      {"two_face_elements.ply", "", "returned 2 of the 3 faces of 3 or more vertices the file declares"},
      {"faces_and_strips.ply", "header", "has both face and tristrips elements"},
      {"strip_index.ply", "element tristrips 0 (line 13)",
       "strip vertex index 3 is not one of the 3 vertices"},
  };
  const std::string ply =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 2\nproperty list uchar int vertex_indices\nend_header\n";
  writeMesh("zero.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n");
  writeMesh("negative.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -9\n");
  writeMesh("normal_index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//2\n");
  writeMesh("short_v.obj", "v 0 0\n");
  writeMesh("inf_normal.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 inf 1\n");
  writeMesh("lines_only.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\np 3\n");
  writeMesh("garbage.obj", "hello world\nthis is not an OBJ file\n");
  writeMesh("gltf.obj", GltfBuilder().gltfText());
  writeFile(tempDir("mesh-broken-tests") / "glb.stl", readFile(GltfBuilder().writeGlb("for_stl.glb")));
  writeMesh("huge.ply",
            "ply\nformat binary_little_endian 1.0\nelement vertex 400000000\nproperty float x\n"
            "property float y\nproperty float z\nend_header\n0123456789abcdef");
  writeMesh("no_end.ply", "ply\nformat ascii 1.0\nelement vertex 3\n");
  writeMesh("not.ply", "plx\n");
  writeMesh("truncated_ascii.ply", ply + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0\n");
  writeMesh("nan.ply", ply + "0 0 0\nnan 0 0\n0 1 0\n3 0 1 2\n3 0 2 1\n");
  writeMesh("junk.stl", std::string(200, '\x07'));
  writeMesh("truncated_ascii.stl",
            "solid t\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n");
  writeMesh("short.stl", "hello");
  writeMesh("solid_binary.stl", std::string("solid but binary") + std::string(90, '\0'));
  writeMesh("bad_word.stl", "solid x\nfacett normal 0 0 1\n");
  writeMesh("huge.off", "OFF\n100000000 1 0\n0 0 0\n");
  writeMesh("bad_index.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n");
  const std::string quad =
      "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n";
  writeMesh("two_face_elements.ply",
            quad +
                "element face 2\nproperty list uchar int vertex_indices\nelement face 1\n"
                "property list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n"
                "3 0 1 2\n3 0 2 3\n3 1 2 3\n");
  writeMesh("faces_and_strips.ply",
            quad +
                "element face 1\nproperty list uchar int vertex_indices\nelement tristrips 1\n"
                "property list int int vertex_indices\nend_header\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n"
                "3 0 1 2\n4 0 1 3 2\n");
  writeMesh("strip_index.ply",
            "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
            "property float z\nelement tristrips 1\nproperty list int int vertex_indices\nend_header\n"
            "0 0 0\n1 0 0\n0 1 0\n4 0 1 2 3\n");
  for (const Broken& c : cases) {
    SCOPED_TRACE(c.file);
    const std::string path = (tempDir("mesh-broken-tests") / c.file).string();
    const InputError e = meshError(path);
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.where(), c.where) << e.what();
    EXPECT_TRUE(contains(e.problem(), c.problem)) << e.what();
  }
}

TEST(mesh_broken, DirectoryAndMissingFile) {
  const std::filesystem::path dir = tempDir("mesh-broken-tests") / "folder.obj";
  std::filesystem::create_directories(dir);
  EXPECT_TRUE(contains(meshError(dir.string()).problem(), "is a directory"));
  EXPECT_TRUE(contains(meshError(meshFile("missing.ply")).problem(), "cannot open the file"));
}

// Every prefix of every hand-written mesh: an InputError or a scene, never a crash (run under
// -DSHADELAB_SANITIZE=ON to catch reads past the end).
TEST(mesh_broken, EveryTruncationOfTheGoodFiles) {
  for (const char* name : {"quad_normals.obj", "two_objects.obj", "colors_ascii.ply", "colors_binary.ply",
                           "tri_ascii.stl", "tri_binary.stl"}) {
    const std::string bytes = readFile(meshFile(name));
    const std::string ext = std::filesystem::path(name).extension().string();
    int refused = 0;
    for (std::size_t n = 0; n < bytes.size(); n += 3) {
      const std::string path = writeMesh(std::string("prefix") + ext, bytes.substr(0, n));
      try {
        (void)loadScene(path);
      } catch (const InputError&) {
        ++refused;
      }
    }
    EXPECT_GT(refused, 0) << name;
  }
}

// Single-byte changes at fixed pseudo-random places (digits, signs, separators, NUL, 0xFF):
// each load gives a scene or an InputError; anything else (another exception, a crash, a
// sanitizer report) fails.
TEST(mesh_broken, ByteMutationsOfTheGoodFiles) {
  const char kBytes[] = {'0', '9', '-', '\n', ' ', '/', '\0', '\xff', 'e', '.'};
  std::uint32_t state = 12345u;
  const auto next = [&] {
    state = state * 1664525u + 1013904223u;
    return state >> 8;
  };
  for (const char* name : {"quad_normals.obj", "two_objects.obj", "colors_ascii.ply", "colors_binary.ply",
                           "tri_ascii.stl", "tri_binary.stl"}) {
    const std::string bytes = readFile(meshFile(name));
    const std::string ext = std::filesystem::path(name).extension().string();
    int loaded = 0, refused = 0;
    for (int i = 0; i < 150; ++i) {
      std::string mutated = bytes;
      mutated[next() % mutated.size()] = kBytes[next() % sizeof kBytes];
      const std::string path = writeMesh(std::string("mutated") + ext, mutated);
      try {
        (void)loadScene(path);
        ++loaded;
      } catch (const InputError&) {
        ++refused;
      }
    }
    // Both outcomes occur: the checks are neither blind nor refusing everything.
    EXPECT_GT(loaded, 0) << name;
    EXPECT_GT(refused, 0) << name;
  }
}

}  // namespace
}  // namespace shadelab::test
