target_sources(shadelab_core PRIVATE features.cpp)
