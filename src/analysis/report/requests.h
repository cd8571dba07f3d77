// The report's and the trade-off sweep's render requests are validated by the front door
// (src/render/render.h) before anything renders. The front door names the samples option
// --spp, as `shadelab render` spells it; the report and the sweep take samples from several
// options (--reference-spp, --sweep-spp), so a refusal here names the option the user set.
#pragma once

#include <string>

#include "src/render/render.h"

namespace shadelab::report {

// A render without a progress bar (the report and the sweep print their own) at `viewport`, spp
// and threads; callers add AOVs and method options.
render::Request quietRequest(render::Method method, const Viewport& viewport, int spp, int threads);

// render::validate(request); an InputError about the samples names `sppOption` instead of
// --spp. Every other refusal (--size, --threads, a method option) is passed on as it is.
void validateRequest(const render::Request& request, const std::string& sppOption);

}  // namespace shadelab::report
