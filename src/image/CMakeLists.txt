target_sources(shadelab_core PRIVATE image.cpp image_io.cpp aov.cpp)
