# Procedural scenes for `shadelab scene KIND` (glTF writer, one function per kind, option parsing).
target_sources(shadelab_core PRIVATE gltf_writer.cpp scenes.cpp options.cpp)
