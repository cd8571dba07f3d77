// The mesh-file path of loadScene (docs/MESH_INPUT.md): a user's .obj, .ply, .stl or .off
// through mesh_import.h, with the camera, lights, first material and scene state of a
// --scene-state file (read by a gltf::Loader without its meshes) or the page's defaults,
// flattened into eye space as the glTF path does (gltf::placeInEyeSpace).
//
// What this does not do: read the mesh file itself (mesh_import.cpp), or check the state
// file's JSON (the Loader does, as for any scene file).
#include "src/core/scene/mesh_scene.h"

#include <cmath>
#include <limits>
#include <optional>

#include "src/core/scene/gltf_loader_state.h"
#include "src/core/scene/mesh_import.h"
#include "src/core/util/error.h"

namespace shadelab {

namespace {

std::pair<glm::dvec3, glm::dvec3> boundsOf(const std::vector<ImportedMesh>& meshes) {
  glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
  for (const ImportedMesh& m : meshes)
    for (const glm::dvec3& p : m.positions) {
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
    }
  return {lo, hi};
}

// The light of a mesh without a scene state: the one `shadelab scene` gives its scenes by
// default (src/analysis/generate/scenes.cpp, defaultDirectionalLight): directional, shining
// along world (-1, -1, -1), ambient black, diffuse and specular white, GL's attenuation.
Light defaultMeshLight(const glm::dmat4& eyeFromWorld) {
  Light l;
  l.name = "default";
  l.type = LightType::Directional;
  const glm::dvec3 towardEye = normalizeOrZero(transformVector(eyeFromWorld, glm::dvec3(1.0, 1.0, 1.0)));
  l.positionEye = glm::dvec4(towardEye, 0.0);
  l.spotDirectionEye = -towardEye;
  l.ambient = {0.0, 0.0, 0.0, 1.0};
  l.diffuse = {1.0, 1.0, 1.0, 1.0};
  l.specular = {1.0, 1.0, 1.0, 1.0};
  l.attenuation = {1.0, 0.0, 0.0};
  return l;
}

}  // namespace

// The scene of a mesh file (mesh_scene.h).
Scene loadMeshScene(const std::string& path, const LoadOptions& options) {
  ImportedFile imported = importMeshFileWithWarnings(path);
  Scene scene;
  scene.sourceFile = path;
  scene.warnings = std::move(imported.warnings);
  const auto bounds = boundsOf(imported.meshes);
  std::optional<Material> stateMaterial;
  glm::dvec4 baseColor(1.0);
  if (!options.sceneStatePath.empty()) {
    gltf::Loader view(options.sceneStatePath, options);
    view.readStateFile();
    scene.state = view.scene().state;
    if (options.adjustState) options.adjustState(scene.state);
    view.placeView(bounds);
    scene.camera = view.scene().camera;
    scene.lights = view.scene().lights;
    scene.areaLights = view.scene().areaLights;
    if (!view.scene().materials.empty()) {
      stateMaterial = view.scene().materials.front();
      baseColor = view.baseColorFactor(0);
    }
    scene.warnings.insert(scene.warnings.end(), view.scene().warnings.begin(), view.scene().warnings.end());
  } else {
    if (!options.cameraName.empty())
      throw InputError(path, "--camera",
                       "'" + options.cameraName +
                           "': a mesh file has no cameras; give the camera in a --scene-state file "
                           "(docs/MESH_INPUT.md)");
    if (options.adjustState) options.adjustState(scene.state);
    std::string message;
    scene.camera = gltf::framingCamera(bounds.first, bounds.second, options.viewport, message);
    scene.lights.push_back(defaultMeshLight(glm::inverse(scene.camera.worldFromEye)));
    scene.warnings.push_back(path +
                             ": no --scene-state given, so the defaults of docs/MESH_INPUT.md apply: a "
                             "framing camera, one directional light along (-1, -1, -1), the GL default "
                             "material and the default scene state");
    scene.warnings.push_back(path + ": " + message);
  }
  if (stateMaterial) scene.materials.push_back(*stateMaterial);

  const glm::dmat4 eyeFromWorld = glm::inverse(scene.camera.worldFromEye);
  const glm::dmat3 normalEyeFromWorld = normalMatrix(eyeFromWorld);
  const bool first = scene.state.provokingVertex == ProvokingVertex::First;
  bool colorsHidden = false;
  for (std::size_t k = 0; k < imported.meshes.size(); ++k) {
    ImportedMesh& in = imported.meshes[k];
    Mesh mesh;
    mesh.name = in.name + " of " + path;
    mesh.meshIndex = int(k);
    mesh.eyeFromModel = eyeFromWorld;  // the import applied the file's node transforms
    mesh.normalEyeFromModel = normalEyeFromWorld;
    gltf::placeInEyeSpace(
        mesh, std::move(in.positions), std::move(in.normals), scene.state.normalize, path, in.name,
        "transforming its positions into eye space overflows to a non-finite number; reduce the "
        "positions");
    // As COLOR_0 of glTF: baseColorFactor * colour (a factor of 1 without a state material).
    mesh.colors.reserve(in.colors.size());
    for (const glm::dvec4& c : in.colors) mesh.colors.push_back(baseColor * c);
    mesh.triangles.reserve(in.indices.size() / 3);
    for (std::size_t i = 0; i + 2 < in.indices.size(); i += 3) {
      // An independent triangle's last or first corner, or a strip triangle's (mesh_import.h).
      const std::uint32_t provoking =
          in.provokingCorners.empty() ? (first ? 0u : 2u) : in.provokingCorners[i / 3][first ? 1 : 0];
      mesh.triangles.push_back({{in.indices[i], in.indices[i + 1], in.indices[i + 2]}, provoking});
    }
    mesh.computeFacetNormals();
    mesh.material = stateMaterial ? 0 : -1;
    // The plain-glTF rule of docs/SCENE_FORMAT.md §3, as for a primitive with COLOR_0.
    mesh.vertexColorDrivesMaterial = stateMaterial && !stateMaterial->hasExtension &&
                                     mesh.hasVertexColors() && !scene.state.colorMaterial.enabled;
    if (mesh.hasVertexColors() && scene.state.lighting && !scene.state.colorMaterial.enabled &&
        !mesh.vertexColorDrivesMaterial)
      colorsHidden = true;
    scene.meshes.push_back(std::move(mesh));
  }
  if (colorsHidden)
    scene.warnings.push_back(path +
                             ": the mesh has vertex colours, but with lighting on and colorMaterial off "
                             "they do not show (docs/SCENE_FORMAT.md §3); give a --scene-state with "
                             "colorMaterial enabled, or lighting off");
  return scene;
}

}  // namespace shadelab
