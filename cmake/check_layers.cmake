# The layer check, run as a script: cmake -DROOT=<tree> [-DSTAMP=<file>] -P check_layers.cmake
#
# Every file under src/, raster/ and tracer/ belongs to the most specific folder listed below,
# and may include (with #include "...") only the project paths that folder's line allows;
# includes without a folder (a sibling header) and system headers (<...>) are always allowed.
# A violation stops the build with the file, the line and the layer's rule. The rules are the
# architecture of docs/ARCHITECTURE.md, written once here.
#
#   folder (or file)                    may include
set(SHADELAB_LAYER_RULES
  "src/core/util|src/core/util"
  "src/core/math|src/core/math"
  "src/core/camera|src/core/util,src/core/math,src/core/camera"
  "src/core/image|src/core/util,src/core/math,src/core/camera,src/core/image"
  "src/core/scene|src/core/util,src/core/math,src/core/camera,src/core/image,src/core/scene"
  "src/core/shading|src/core/util,src/core/math,src/core/camera,src/core/image,src/core/scene,src/core/shading"
  "src/core/shading/lighting_model.h|src/core/math"
  "raster|src/core,raster"
  "tracer|src/core,tracer"
  "src/render|src/core,raster,tracer,src/render"
  "src/analysis/compare|src/core,src/analysis/compare"
  "src/analysis/generate|src/core,src/analysis/generate"
  "src/analysis/artefacts|src/core,src/render,src/analysis/compare,src/analysis/generate,src/analysis/artefacts"
  "src/analysis/verify|src/core,src/render,src/analysis/compare,src/analysis/verify"
  "src/analysis/report|src/core,src/render,src/analysis/compare,src/analysis/generate,src/analysis/artefacts,src/analysis/report"
  "src/analysis/suite|src/core,src/render,src/analysis/compare,src/analysis/generate,src/analysis/verify,src/analysis/suite"
  "src/gl|src/core,src/gl"
  "src/cli|src/core,src/render,src/analysis,src/cli")

if(NOT ROOT OR NOT IS_ABSOLUTE "${ROOT}" OR NOT IS_DIRECTORY "${ROOT}/src")
  message(FATAL_ERROR "check_layers.cmake: pass -DROOT=<the absolute path of a tree with a src/ folder> "
                      "(got '${ROOT}')")
endif()

# The rule of a path relative to ROOT: its longest listed prefix.
function(_layer_of rel out_folder out_allowed)
  set(best "")
  set(best_allowed "")
  foreach(rule IN LISTS SHADELAB_LAYER_RULES)
    string(REPLACE "|" ";" parts "${rule}")
    list(GET parts 0 folder)
    list(GET parts 1 allowed)
    string(REPLACE "," ";" allowed "${allowed}")
    string(LENGTH "${folder}" n)
    string(LENGTH "${best}" nb)
    if((rel STREQUAL folder OR rel MATCHES "^${folder}/") AND n GREATER nb)
      set(best "${folder}")
      set(best_allowed "${allowed}")
    endif()
  endforeach()
  set(${out_folder} "${best}" PARENT_SCOPE)
  set(${out_allowed} "${best_allowed}" PARENT_SCOPE)
endfunction()

file(GLOB_RECURSE files RELATIVE "${ROOT}"
  "${ROOT}/src/*.h" "${ROOT}/src/*.cpp" "${ROOT}/raster/*.h" "${ROOT}/raster/*.cpp"
  "${ROOT}/tracer/*.h" "${ROOT}/tracer/*.cpp")
list(SORT files)
set(errors "")
foreach(rel IN LISTS files)
  _layer_of("${rel}" folder allowed)
  if(folder STREQUAL "")
    string(APPEND errors "  ${rel}: in no layer; add its folder to SHADELAB_LAYER_RULES\n")
    continue()
  endif()
  file(STRINGS "${ROOT}/${rel}" lines REGEX "^[ \t]*#[ \t]*include[ \t]*\"")
  foreach(line IN LISTS lines)
    string(REGEX REPLACE "^[ \t]*#[ \t]*include[ \t]*\"([^\"]*)\".*" "\\1" target "${line}")
    if(NOT target MATCHES "/")
      continue()  # a sibling header
    endif()
    set(ok FALSE)
    foreach(prefix IN LISTS allowed)
      if(target MATCHES "^${prefix}/")
        set(ok TRUE)
      endif()
    endforeach()
    if(NOT ok)
      string(REPLACE ";" ", " allowed_text "${allowed}")
      string(APPEND errors "  ${rel} includes \"${target}\": ${folder} may include only ${allowed_text}\n")
    endif()
  endforeach()
endforeach()

if(NOT errors STREQUAL "")
  message(FATAL_ERROR "layer check failed (the layers are in docs/ARCHITECTURE.md; the rules in "
                      "cmake/check_layers.cmake):\n${errors}")
endif()
if(STAMP)
  file(TOUCH "${STAMP}")
endif()
