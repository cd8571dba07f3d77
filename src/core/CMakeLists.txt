# shadelab::core: what both renderers share, and all they read. Nothing here knows that a
# renderer exists. Inside it, each folder may include only itself and the folders before it:
#   util -> math -> camera -> image -> scene -> shading
# and the lighting model header (shading/lighting_model.h) includes math alone.
# User meshes (.obj, .ply, .stl, .off: scene/mesh_import.h) come in through the Open Asset
# Import Library, Debian 12's libassimp-dev (5.2).
find_package(assimp 5.2 REQUIRED)
add_library(shadelab_core STATIC
  util/error.cpp util/atomic_file.cpp util/large_allocator.cpp util/progress.cpp util/frame_times.cpp
  camera/camera.cpp camera/float_pipeline.cpp
  image/image.cpp image/image_io.cpp image/aov.cpp image/png_writer.cpp image/exr_writer.cpp
  image/png_reader.cpp image/exr_reader.cpp
  image/oiio_module_loader.cpp
  scene/scene.cpp scene/gltf_loader.cpp scene/gltf_container.cpp scene/gltf_validate.cpp
  scene/gltf_decode.cpp scene/gltf_assemble.cpp scene/mesh_scene.cpp scene/gltf_json.cpp
  scene/gltf_accessor.cpp scene/gltf_fixed_function.cpp scene/gltf_polygon.cpp
  scene/retessellate.cpp scene/scene_lint.cpp scene/float_precision.cpp scene/mesh_import.cpp
  scene/caselist.cpp
  shading/features.cpp)
add_library(shadelab::core ALIAS shadelab_core)
target_link_libraries(shadelab_core
  PUBLIC shadelab_root shadelab_fp glm::glm TBB::tbb nlohmann_json::nlohmann_json
  PRIVATE shadelab_warnings TinyGLTF::TinyGLTF assimp::assimp PNG::PNG OpenEXR::OpenEXR ${CMAKE_DL_LIBS})

# Image files: the core writes and reads PNG (libpng) and OpenEXR (OpenEXR) itself,
# image/png_writer.h, image/png_reader.h, image/exr_writer.h and image/exr_reader.h. OpenImageIO,
# for any other format, is not linked into the core: linking it costs every process ~0.35 s of
# dynamic loading and static initialisers (image/oiio_module_abi.h). It is the module
# libshadelab_oiio.so, loaded with dlopen on first use and found at $SHADELAB_OIIO_MODULE, beside
# the executable, or at its build-tree path (image/oiio_module_loader.h). Whatever links the core
# builds the module too.
add_library(shadelab_oiio MODULE image/oiio_module.cpp)
target_link_libraries(shadelab_oiio PRIVATE shadelab_root shadelab_fp shadelab_warnings PkgConfig::OIIO)
set_target_properties(shadelab_oiio PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_compile_definitions(shadelab_core PRIVATE SHADELAB_OIIO_MODULE_BUILD_PATH="$<TARGET_FILE:shadelab_oiio>")
add_dependencies(shadelab_core shadelab_oiio)
