# comparison: idiff-compatible statistics, perceptual metrics, masks, heatmaps
target_sources(shadelab_core PRIVATE
  idiff.cpp
  masks.cpp
  ciede2000.cpp
  ssim.cpp
  flip.cpp
  heatmap.cpp
  metrics.cpp)
