// The artefact figures of a scene page, measured on the page's own renders (computation; the
// writers print them): the artefacts page's three measures, each where it applies to the scene.
//   silhouette   applies when the scene declares an exact surface: the Hausdorff distance
//                between the ground truth's coverage and the rasterizer's (Gouraud,
//                perspective-correct);
//   perspective  applies under a perspective camera (measured under any): |Gouraud screen-space
//                - Gouraud perspective-correct| with its heatmap;
//   highlight    applies when a specular term can light a pixel: the peaks Gouraud and Phong
//                keep of the ground truth's.
// A figure that does not apply says why in its note.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "src/core/image/image.h"
#include "src/core/scene/scene.h"

namespace shadelab::report {

// One artefact measure on a scene page.
struct SceneFigure {
  std::string id;     // "silhouette" | "perspective" | "highlight"
  std::string title;  // for people
  bool applies = false;
  std::string note;  // how it was measured, or why it does not apply
  // The numbers, in order (empty when it does not apply and nothing was measured).
  std::vector<std::pair<std::string, double>> values;
  std::string image;                           // a heatmap relative to the report folder, or empty
  double value(const std::string& key) const;  // NaN when absent
};

// truth: the tracer with the coverage AOV; gouraud: Gouraud perspective-correct, with coverage.
SceneFigure silhouetteFigure(const Scene& scene, const RenderOutput& truth, const RenderOutput& gouraud,
                             int referenceSpp);
// screen, perspective: Gouraud with either interpolation, with coverage. When the figure
// applies, writes its heatmap to dir/heatmap (heatmap relative to the report folder `dir`).
SceneFigure perspectiveFigure(const Scene& scene, const RenderOutput& screen, const RenderOutput& perspective,
                              const std::string& dir, const std::string& heatmap);
// gouraud, phong: perspective-correct.
SceneFigure highlightFigure(const Scene& scene, const RenderOutput& truth, const RenderOutput& gouraud,
                            const RenderOutput& phong);

}  // namespace shadelab::report
