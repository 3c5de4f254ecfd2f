// One render from a loaded Scene to a Film: checks the integrators' settings, picks the
// integrator (scene or override), resolves the sample budget and runs prepare + render. Used by
// the CLI, the tests and the benchmarks.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "candela/core/render_control.h"
#include "candela/film/film.h"
#include "candela/integrators/integrator.h"
#include "candela/job/registry.h"
#include "candela/scene/scene.h"

namespace candela {

struct RenderResult {
  std::unique_ptr<Film> film;
  // The prepared integrator, for explain_pixel(); it refers to the Scene, which must outlive it.
  std::unique_ptr<Integrator> prepared;
  std::string integrator;
  int spp = 0;                      // the budget asked for
  bool interrupted = false;         // cancelled before the budget was met
  bool out_of_time = false;         // the time budget ended (not interrupted)
  bool stopped_in_prepare = false;  // stopped before the first pass: the film has only what it
                                    // was resumed with (render/render_loop.h)
  bool complete = false;            // every pixel has (at least) spp samples
  // Side outputs that failed (e.g. radiosity.export), each one line: the caller reports them
  // after writing the image and exits non-zero (core/render_control.h, record_output_failure).
  std::vector<std::string> output_failures;
  bool display_referred = false;  // see Integrator::display_referred
  double prepare_s = 0.0;
  double render_s = 0.0;
};

// The samples per pixel the render took: spp, or fewer within a time budget or when interrupted.
double achieved_spp(const RenderResult& r);

// The integrator the scene asks for; an unknown name throws InputError naming the file and JSON
// pointer it came from (if it came from the file) and the known names.
const IntegratorInfo& resolve_integrator(const Scene& scene);

// The sample budget of a render with a time budget and no sample count: until time runs out.
inline constexpr int kUnlimitedSpp = 1 << 30;

// Throws InputError for settings that fail their schemas (check_integrator_settings,
// job/settings_check.h), an unknown integrator (naming where its name came from and the known
// ones) or settings the integrator cannot honour. `control.spp` is set, if it is 0, from the
// checkpoint, else from the scene, else kUnlimitedSpp under a time budget, else the
// integrator's default. A non-empty `resume_checkpoint` (render/checkpoint.h) is loaded into the
// film first and the render continues from it. The time budget counts from the start of
// prepare(); Ctrl-C (control.cancel) or the end of the budget during prepare() skips the passes
// (stopped_in_prepare), during the passes keeps every finished one (core/render_control.h).
RenderResult render_scene(const Scene& scene, RenderControl& control,
                          const std::string& resume_checkpoint = "");

}  // namespace candela
