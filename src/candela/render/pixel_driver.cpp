#include "candela/render/pixel_driver.h"

#include "candela/core/log.h"

namespace candela {

void report_invalid_samples(const char* integrator, uint64_t invalid) {
  if (invalid)
    log_warning(
        "{}: {} sample(s) were NaN, infinite, negative or above 1e18; they were replaced by black",
        integrator, invalid);
}

}  // namespace candela
