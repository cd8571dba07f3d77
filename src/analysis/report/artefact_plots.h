// The report's artefacts section: runs three of `shadelab artefacts`' kinds (perspective,
// orientation, silhouette; artefacts/artefact_runs.h) into DIR/artefacts and turns their
// results into plots (svg_plot.h):
//   - perspective: measured max screen-space error against the depth ratio r (log x), with the
//     analytic (sqrt(r) - 1) / (sqrt(r) + 1) dashed;
//   - orientation: the value at the quad's centre against the rotation angle, one series per
//     method, each method's centre spread in its legend entry;
//   - silhouette: Hausdorff distance (px) against tessellation N (log x) for the rasterizer and
//     the tracer on the mesh, with R (1 - cos(pi / N)) dashed and the hull inset (the
//     prediction at the run's finite camera distance) dashed as a second curve.
// The *Plot functions give the Plot (tests read its data); the *Svg functions render it.
//
// What it does not do: write HTML or Markdown (report_html.cpp and report_markdown.cpp do, from these
// results), run the other artefact kinds, or judge the numbers.
#pragma once

#include <string>

#include "src/analysis/artefacts/artefact_runs.h"
#include "src/analysis/report/svg_plot.h"

namespace shadelab::report {

struct ArtefactSectionOptions {
  Viewport viewport{256, 256};
  artefacts::PerspectiveOptions perspective;
  artefacts::OrientationOptions orientation;
  artefacts::SilhouetteOptions silhouette;
};

// Where the section's files are, relative to the report folder.
struct ArtefactSection {
  std::string folder = "artefacts";  // the runs' scenes, images and KIND.json
  std::string html = "artefacts.html";
  std::string perspectiveSvg = "artefacts/perspective.svg";
  std::string orientationSvg = "artefacts/orientation.svg";
  std::string silhouetteSvg = "artefacts/silhouette.svg";
  artefacts::PerspectiveResult perspective;
  artefacts::OrientationResult orientation;
  artefacts::SilhouetteResult silhouette;
  Viewport viewport;
  std::vector<double> orientationValues;  // the quad's four vertex values, for the page
  double seconds = 0;                     // wall time of the three runs and their plots
  bool ran = false;
};

// Runs the three kinds into DIR/artefacts (created) and writes the three SVGs and KIND.json
// there. Throws InputError on bad options (as the runs do).
ArtefactSection runArtefactSection(const std::string& dir, const ArtefactSectionOptions& options);

// Points of the analytic curves drawn between the measured points' extremes.
constexpr int kAnalyticSamples = 64;

Plot perspectivePlot(const artefacts::PerspectiveResult& result);
Plot orientationPlot(const artefacts::OrientationResult& result);
Plot silhouettePlot(const artefacts::SilhouetteResult& result);
inline std::string perspectiveSvg(const artefacts::PerspectiveResult& r) {
  return renderSvg(perspectivePlot(r));
}
inline std::string orientationSvg(const artefacts::OrientationResult& r) {
  return renderSvg(orientationPlot(r));
}
inline std::string silhouetteSvg(const artefacts::SilhouetteResult& r) {
  return renderSvg(silhouettePlot(r));
}

// The file names the runs give their images (artefact_runs.cpp), relative to the section's
// folder: the report links only those that exist.
std::string perspectiveImageStem(double length);   // "perspective_L2"
std::string orientationImageStem(int angleIndex);  // "orientation_3"
std::string silhouetteImageStem(int segments);     // "silhouette_N8"

}  // namespace shadelab::report
