target_sources(shadelab_core PRIVATE svg_plot.cpp pareto.cpp)
