// loadScene (gltf_loader.h): which path a file takes (a mesh file, a glTF file, either with a
// --scene-state file), the order of the glTF loader's steps, and the GL-limit warnings on the
// result. The steps themselves live by concept (gltf_loader_state.h lists the files).
//
// What this does not do: read bytes, check JSON, decode or place anything itself.
#include "src/core/scene/gltf_loader.h"

#include <string>
#include <utility>
#include <vector>

#include "src/core/scene/gltf_loader_state.h"
#include "src/core/scene/mesh_import.h"
#include "src/core/scene/mesh_scene.h"
#include "src/core/scene/scene_lint.h"
#include "src/core/util/error.h"

namespace shadelab {

namespace gltf {

// The whole scene of a glTF file. With a state file (readStateFile done), the file keeps its
// geometry and materials and takes the state file's camera, lights and scene state.
Scene Loader::load(Loader* view) {
  Document document = readDocument(true);
  const bool glb = document.glb;

  // 1. Everything the JSON alone can prove, each failure with its path: structure, types,
  //    index ranges, every byte range against the declared buffer lengths, all extensions.
  layout_ = gltf::parseBufferLayout(*root_);
  checkBufferUris(glb);
  scene_.state = gltf::readSceneState((*root_)["extensions"][gltf::kExtension], scene_.warnings);
  if (view) scene_.state = view->scene_.state;
  if (options_.adjustState) options_.adjustState(scene_.state);
  readMaterials();
  readCameras();
  readLights();
  readNodes();
  checkNoCycles();
  checkMeshes();
  const std::vector<std::size_t> roots = sceneRoots();

  // 2. The buffers' bytes (the GLB BIN chunk, data URIs, files), each decoded once.
  buffers_ = loadBuffers(file_, document, doc_, extracted_, layout_);
  for (const std::vector<unsigned char>& bytes : buffers_) bufferBytes_.push_back(bytes.data());

  // 3. The data: decode and check it, then flatten into eye space.
  traverse(roots);
  if (instances_.empty())
    throw InputError(file_, sceneWhere_,
                     "the scene has no node with a mesh, so there is nothing to render; add a "
                     "mesh node to the scene's node tree");
  decodeAll();
  warnNonFiniteInUndrawnMeshes();
  // Every accessor is decoded: the buffers' bytes are no longer needed.
  bufferBytes_.clear();
  buffers_.clear();
  if (view) {
    view->placeView(worldBounds());
    scene_.camera = view->scene_.camera;
    eyeFromWorld_ = view->eyeFromWorld_;
  } else {
    chooseCamera();
  }
  buildMeshes();
  if (view) {
    scene_.lights = view->scene_.lights;
    scene_.areaLights = view->scene_.areaLights;
    scene_.warnings.insert(scene_.warnings.end(), view->scene_.warnings.begin(), view->scene_.warnings.end());
  } else {
    placeLights();
  }
  return std::move(scene_);
}

// A scene-state file (--scene-state), first step: its scene state, materials, cameras,
// lights and node tree, checked as in load(). Its meshes are not read (nor its buffers).
void Loader::readStateFile() {
  readDocument(false);
  scene_.state = gltf::readSceneState((*root_)["extensions"][gltf::kExtension], scene_.warnings);
  readMaterials();
  readCameras();
  readLights();
  readNodes();
  checkNoCycles();
  traverse(sceneRoots());
}

// Second step: the camera (by --camera name, the first, or the framing default around the
// geometry it is applied to, given by its world bounds) and the lights in its eye space.
void Loader::placeView(const std::pair<glm::dvec3, glm::dvec3>& bounds) {
  externalBounds_ = bounds;
  chooseCamera();
  placeLights();
}

// The file, its JSON parsed (gltf_container.h), and the asset checked.
Document Loader::readDocument(bool withBin) {
  ParsedDocument parsed = gltf::readDocument(file_, withBin);
  doc_ = std::move(parsed.json);
  extracted_ = std::move(parsed.extracted);
  root_.emplace(&doc_, "", &file_);
  scene_.sourceFile = file_;
  checkAsset();
  return std::move(parsed.container);
}

}  // namespace gltf

namespace {

// A state file without lights leaves a lit scene only the light-model ambient: say so.
void warnIfUnlit(Scene& scene, const std::string& statePath) {
  if (scene.state.lighting && scene.lights.empty() && scene.areaLights.empty())
    scene.warnings.push_back(statePath +
                             ": the scene-state file has no lights and lighting is on, so only the "
                             "light-model ambient lights the scene; add lights to it, or turn lighting off");
}

// Every path of loadScene: the scene as read, then the GL-limit warnings (scene_lint.h).
Scene readScene(const std::string& path, const LoadOptions& options) {
  if (isMeshFilePath(path)) {
    Scene scene = loadMeshScene(path, options);
    if (!options.sceneStatePath.empty()) warnIfUnlit(scene, options.sceneStatePath);
    return scene;
  }
  if (options.sceneStatePath.empty()) {
    gltf::Loader loader(path, options);
    return loader.load();
  }
  gltf::Loader view(options.sceneStatePath, options);
  view.readStateFile();
  gltf::Loader loader(path, options);
  Scene scene = loader.load(&view);
  warnIfUnlit(scene, options.sceneStatePath);
  return scene;
}

}  // namespace

Scene loadScene(const std::string& path, const LoadOptions& options) {
  Scene scene = readScene(path, options);
  for (std::string& w : lintScene(scene, path, options.viewport)) scene.warnings.push_back(std::move(w));
  return scene;
}

}  // namespace shadelab
