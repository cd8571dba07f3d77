# shadelab::core — everything both renderers share. Each subfolder adds its own sources.
add_library(shadelab_core STATIC)
add_library(shadelab::core ALIAS shadelab_core)
target_include_directories(shadelab_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(shadelab_core
  PUBLIC shadelab_fp glm::glm TBB::tbb nlohmann_json::nlohmann_json PkgConfig::OIIO
  PRIVATE shadelab_warnings TinyGLTF::TinyGLTF)

add_subdirectory(util)
add_subdirectory(scene)
add_subdirectory(shading)
add_subdirectory(camera)
add_subdirectory(image)
add_subdirectory(generate)
add_subdirectory(compare)
add_subdirectory(report)
add_subdirectory(artefacts)
