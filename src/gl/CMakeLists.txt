# The GL layer: a scene drawn through a real OpenGL driver.
#   shadelab_gl_draw  the scene -> GL 2.1 fixed-function calls (scene_draw.h), shared by
#                     shadelab-gl (EGL) and the Mesa oracle (OSMesa, tests/oracle). It links no GL
#                     library: each program links the one its context comes from (libOpenGL for
#                     EGL, libOSMesa alone for OSMesa, never both).
#   shadelab-gl       the headless EGL harness (egl_context.h loads libEGL at run time).
find_path(SHADELAB_GL_INCLUDE_DIR GL/gl.h)
find_path(SHADELAB_EGL_INCLUDE_DIR EGL/egl.h)
find_library(SHADELAB_OPENGL_LIB OpenGL)
if(NOT SHADELAB_GL_INCLUDE_DIR OR NOT SHADELAB_EGL_INCLUDE_DIR OR NOT SHADELAB_OPENGL_LIB)
  message(FATAL_ERROR "OpenGL/EGL development files not found: install libgl-dev, libegl-dev and libopengl-dev "
                      "(.ci/install-deps does), or configure with -DSHADELAB_BUILD_GL=OFF (no shadelab-gl, no Mesa oracle)")
endif()

add_library(shadelab_gl_draw STATIC scene_draw.cpp)
target_include_directories(shadelab_gl_draw PUBLIC ${SHADELAB_GL_INCLUDE_DIR})
target_link_libraries(shadelab_gl_draw PUBLIC shadelab::core PRIVATE shadelab_warnings)

# Beside the shadelab executable, where `shadelab suite run --renderer gl` looks for it.
add_executable(shadelab-gl shadelab_gl_main.cpp egl_context.cpp)
target_include_directories(shadelab-gl PRIVATE ${SHADELAB_EGL_INCLUDE_DIR})
target_link_libraries(shadelab-gl PRIVATE shadelab_gl_draw ${SHADELAB_OPENGL_LIB} ${CMAKE_DL_LIBS} CLI11::CLI11
                                          shadelab_warnings)
set_target_properties(shadelab-gl PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/src/cli)
