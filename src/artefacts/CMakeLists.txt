target_sources(shadelab_core PRIVATE measures.cpp)
