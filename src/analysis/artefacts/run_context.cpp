// The check of the render parameters every kind shares (run_context.h).
#include "src/analysis/artefacts/run_context.h"

#include "src/analysis/artefacts/run_support.h"
#include "src/render/render.h"

namespace shadelab::artefacts {

void validate(const RunContext& context) {
  render::validate(requestFor(context, render::Method::Trace));
  render::validate(requestFor(context, render::Method::Gouraud));
}

}  // namespace shadelab::artefacts
