target_sources(shadelab_core PRIVATE error.cpp atomic_file.cpp progress.cpp)
