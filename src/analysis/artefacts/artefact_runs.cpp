// What artefact_runs.h declares for every kind. Each kind's run lives in its own file
// (perspective.cpp, orientation.cpp, ...); the steps they share in run_support.h.
#include "src/analysis/artefacts/artefact_runs.h"

namespace shadelab::artefacts {

const std::vector<std::string>& artefactKinds() {
  static const std::vector<std::string> kinds{"perspective", "silhouette", "orientation",
                                              "tvertex",     "highlight",  "machband",
                                              "normals",     "fog",        "attenuation"};
  return kinds;
}

}  // namespace shadelab::artefacts
