#include "src/analysis/report/requests.h"

#include "src/core/util/error.h"

namespace shadelab::report {

render::Request quietRequest(render::Method method, const Viewport& viewport, int spp, int threads) {
  render::Request r;
  r.method = method;
  r.viewport = viewport;
  r.spp = spp;
  r.threads = threads;
  r.progress = false;
  return r;
}

void validateRequest(const render::Request& request, const std::string& sppOption) {
  try {
    render::validate(request);
  } catch (const InputError& e) {
    if (e.where() != "--spp" || sppOption == "--spp") throw;
    throw InputError(e.file(), sppOption, e.problem());
  }
}

}  // namespace shadelab::report
