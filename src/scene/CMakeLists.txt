target_sources(shadelab_core PRIVATE scene.cpp scene_summary.cpp gltf_loader.cpp)
