// shadelab scene wrap MESH -o SCENE.gltf|.glb: a user's mesh (docs/MESH_INPUT.md: OBJ, PLY, STL,
// OFF) in a scene file with the generator's camera framing, lights, material, state, transform
// and area lights (the very flags of every kind, scene_options.h). The geometry is kept as the
// file has it: positions, normals and vertex colours where it has them, every mesh of the file
// in one primitive. It is embedded (.gltf data URI, .glb BIN chunk) or, with --external-buffer,
// written beside a .gltf as SCENE.bin and referenced by a relative URI.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>

#include "src/analysis/generate/gltf_writer.h"
#include "src/analysis/generate/scenes.h"
#include "src/cli/commands.h"
#include "src/cli/scene_options.h"
#include "src/core/scene/mesh_import.h"
#include "src/core/util/atomic_file.h"
#include "src/core/util/error.h"

namespace shadelab::cli {

namespace {

struct WrapArgs {
  std::string mesh;
  SceneCommonFlags flags;
  bool externalBuffer = false;
};

// Every mesh of the file in one geometry. Normals and colours stay only when every mesh has
// them (a primitive has an attribute on all its vertices or on none); otherwise they are
// dropped with a warning, and glTF's rule (facet normals, no vertex colour) applies.
generate::MeshGeometry mergedGeometry(const std::string& path, const std::vector<ImportedMesh>& meshes) {
  generate::MeshGeometry g;
  g.name = std::filesystem::path(path).stem().string();
  bool allNormals = true, allColors = true, anyNormals = false, anyColors = false;
  for (const ImportedMesh& m : meshes) {
    allNormals = allNormals && !m.normals.empty();
    allColors = allColors && !m.colors.empty();
    anyNormals = anyNormals || !m.normals.empty();
    anyColors = anyColors || !m.colors.empty();
  }
  if (anyNormals && !allNormals)
    std::fprintf(
        stderr,
        "shadelab scene wrap: warning: %s: only some of its %zu meshes have normals; all are written "
        "without (facet normals)\n",
        path.c_str(), meshes.size());
  if (anyColors && !allColors)
    std::fprintf(stderr,
                 "shadelab scene wrap: warning: %s: only some of its %zu meshes have vertex colours; all are "
                 "written without\n",
                 path.c_str(), meshes.size());
  for (const ImportedMesh& m : meshes) {
    const std::uint32_t base = std::uint32_t(g.positions.size());
    if (g.positions.size() + m.positions.size() > 0xFFFFFFFFull)
      throw InputError(path, "",
                       "the file has more than 2^32 vertices in all, more than one glTF primitive can index");
    g.positions.insert(g.positions.end(), m.positions.begin(), m.positions.end());
    if (allNormals) g.normals.insert(g.normals.end(), m.normals.begin(), m.normals.end());
    if (allColors) g.colors.insert(g.colors.end(), m.colors.begin(), m.colors.end());
    for (std::uint32_t i : m.indices) g.indices.push_back(base + i);
  }
  return g;
}

void writeWithExternalBuffer(const std::string& path, const nlohmann::json& gltf) {
  const std::filesystem::path gltfPath(path);
  const std::string binName = gltfPath.stem().string() + ".bin";
  const std::string binPath = (gltfPath.parent_path() / binName).string();
  generate::GltfParts parts = generate::splitEmbeddedBuffer(gltf);
  parts.json["buffers"][0]["uri"] = binName;
  // The buffer first: a .gltf never names a .bin that is not there.
  writeFileAtomically(binPath, [&parts](const std::string& temporaryPath) {
    std::ofstream out(temporaryPath, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(parts.buffer.data()), std::streamsize(parts.buffer.size()));
    out.close();
    if (!out)
      throw InputError(temporaryPath, "", "cannot write the buffer file (disk full or not writable?)");
  });
  writeTextFileAtomically(path, parts.json.dump(1) + "\n");
  std::printf("shadelab scene wrap: wrote %s and %s\n", path.c_str(), binPath.c_str());
}

}  // namespace

void addSceneWrapCommand(CLI::App* scene, CommandResult& result) {
  auto args = std::make_shared<WrapArgs>();
  CLI::App* cmd = scene->add_subcommand(
      "wrap", std::string("A mesh file of yours (") + meshFileExtensions() +
                  "; docs/MESH_INPUT.md) in a scene with the options below: the mesh as the file has it");
  cmd->add_option("mesh", args->mesh, "The mesh file")->required();
  addSceneCommonOptions(cmd, args->flags, "one directional light, as every kind");
  cmd->add_flag(
      "--external-buffer", args->externalBuffer,
      "With a .gltf output: write the geometry beside it as NAME.bin, referenced by a relative URI, "
      "instead of embedding it");
  cmd->callback([args, &result] {
    const std::string& out = args->flags.output;
    checkSceneOutputPath(out);
    if (args->externalBuffer && out.size() > 4 && out.substr(out.size() - 4) == ".glb")
      throw InputError("", "--external-buffer",
                       "a .glb holds its buffer inside; drop the flag or write a .gltf");
    if (!isMeshFilePath(args->mesh))
      throw InputError(
          args->mesh, "",
          std::string("scene wrap reads ") + meshFileExtensions() +
              " meshes; a glTF scene is already a scene (load it with --scene-state to change its "
              "camera, lights and state)");
    const generate::CommonOptions common = generate::commonOptionsFrom(args->flags.common);
    stopAfterValidation();
    const ImportedFile file = importMeshFileWithWarnings(args->mesh);
    for (const std::string& w : file.warnings)
      std::fprintf(stderr, "shadelab scene wrap: warning: %s\n", w.c_str());
    const generate::MeshGeometry geometry = mergedGeometry(args->mesh, file.meshes);
    nlohmann::json gltf;
    try {
      gltf = generate::makeMeshScene(geometry, common);
    } catch (const InputError& e) {
      // Geometry errors name the array ("positions[3]"); they are the mesh file's. Option
      // errors name the option and stay the command line's.
      if (!e.file().empty() || e.where().rfind("-", 0) == 0) throw;
      throw InputError(args->mesh, e.where(), e.problem());
    }
    if (args->externalBuffer)
      writeWithExternalBuffer(out, gltf);
    else
      writeSceneFile("wrap", out, gltf);
    result.exitCode = int(ExitCode::Ok);
  });
}

}  // namespace shadelab::cli
