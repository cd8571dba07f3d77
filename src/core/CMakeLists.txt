# shadelab::core: what both renderers share, and all they read. Nothing here knows that a
# renderer exists. Inside it, each folder may include only itself and the folders before it:
#   util -> math -> camera -> image -> scene -> shading
# and the lighting model header (shading/lighting_model.h) includes math alone.
# User meshes (.obj, .ply, .stl, .off: scene/mesh_import.h) come in through the Open Asset
# Import Library, Debian 12's libassimp-dev (5.2).
find_package(assimp 5.2 REQUIRED)
add_library(shadelab_core STATIC
  util/error.cpp util/atomic_file.cpp util/progress.cpp util/frame_times.cpp
  camera/camera.cpp
  image/image.cpp image/image_io.cpp image/aov.cpp
  scene/scene.cpp scene/gltf_loader.cpp scene/gltf_json.cpp
  scene/gltf_accessor.cpp scene/gltf_fixed_function.cpp scene/gltf_polygon.cpp
  scene/retessellate.cpp scene/scene_lint.cpp scene/mesh_import.cpp
  shading/features.cpp)
add_library(shadelab::core ALIAS shadelab_core)
target_link_libraries(shadelab_core
  PUBLIC shadelab_root shadelab_fp glm::glm TBB::tbb nlohmann_json::nlohmann_json PkgConfig::OIIO
  PRIVATE shadelab_warnings TinyGLTF::TinyGLTF assimp::assimp)
