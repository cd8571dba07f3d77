#include "tracer/tracer.h"

#include "util/error.h"

namespace shadelab::tracer {

RenderOutput render(const Scene&, const TraceOptions&) {
  throw InputError("", "--method", "the tracer is not built yet (issue: the ground truth)");
}

std::string inspectPixel(const Scene&, const TraceOptions&, int, int) {
  throw InputError("", "--pixel", "the tracer is not built yet (issue: the ground truth)");
}

}  // namespace shadelab::tracer
