// What every artefact kind shares: where and how a run renders (RunContext), the check of
// those render parameters, and the per-method error figure two kinds report. Each kind's own
// options and result are in its header (perspective.h, silhouette.h, orientation.h, tvertex.h,
// highlight.h, machband.h, normals.h, fog.h, attenuation.h); the list of kinds, their
// command-line options and exit rules is registry.h.
//
// Conventions: images are grey (every kind turns lighting off or uses a white light on a grey
// material), so channel 0 (R) is the value measured. Pixel positions are file pixels (x from
// the left, y from the top); "window" positions are GL's (y from the bottom), as camera.h.
//
// What this does not do: render or measure (the kinds' files and run_support.h do), or look at
// the output folder.
#pragma once

#include <string>

#include "src/core/camera/camera.h"

namespace shadelab::artefacts {

// Where and how every kind runs. viewport, threads and progress are the fields of every
// render::Request a run makes (src/render/render.h); each render goes through render::render.
struct RunContext {
  std::string outDir;  // must exist; scenes, images and KIND.json are written here
  Viewport viewport{256, 256};
  int threads = 0;          // 0: TBB's current limit; 1 .. render::kMaxThreads: that many
  bool progress = false;    // progress bars of the renderers
  bool writeImages = true;  // PNGs and heatmaps beside the JSON (tests may turn it off)
};

// Throws InputError, naming the option as the command line spells it (--size, --threads), for a
// context the renderers would refuse: render::validate of the trace and raster requests the
// runs make, so the limits and messages are those of `shadelab render`. The output folder is
// not looked at.
void validate(const RunContext& context);

// Each kind also has validate(options, context): everything its run would refuse before it
// writes or renders anything, its own options first, then validate(context). Every run calls it
// first; a command calls it before it creates the output folder.

// RMS and maximum error of one method's image against the truth.
struct MethodError {
  std::string name;
  double rms = 0, max = 0;
};

}  // namespace shadelab::artefacts
