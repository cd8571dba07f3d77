#include "src/analysis/report/requests.h"

#include "src/core/util/error.h"

namespace shadelab::report {

void validateRequest(const render::Request& request, const std::string& sppOption) {
  try {
    render::validate(request);
  } catch (const InputError& e) {
    if (e.where() != "--spp" || sppOption == "--spp") throw;
    throw InputError(e.file(), sppOption, e.problem());
  }
}

}  // namespace shadelab::report
