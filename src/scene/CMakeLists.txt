target_sources(shadelab_core PRIVATE scene.cpp scene_summary.cpp gltf_loader.cpp gltf_json.cpp
  gltf_accessor.cpp gltf_fixed_function.cpp gltf_polygon.cpp retessellate.cpp)
