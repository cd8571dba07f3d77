// What artefact_runs.h declares for every kind. Each kind's run lives in its own file
// (perspective.cpp, orientation.cpp, ...); the steps they share in run_support.h.
#include "src/analysis/artefacts/artefact_runs.h"

#include "src/analysis/artefacts/run_support.h"
#include "src/render/render.h"

namespace shadelab::artefacts {

const std::vector<std::string>& artefactKinds() {
  static const std::vector<std::string> kinds{"perspective", "silhouette", "orientation",
                                              "tvertex",     "highlight",  "machband",
                                              "normals",     "fog",        "attenuation"};
  return kinds;
}

void validate(const RunContext& context) {
  render::validate(requestFor(context, render::Method::Trace));
  render::validate(requestFor(context, render::Method::Gouraud));
}

}  // namespace shadelab::artefacts
