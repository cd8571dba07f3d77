target_sources(shadelab_core PRIVATE camera.cpp)
