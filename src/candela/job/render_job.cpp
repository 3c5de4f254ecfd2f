#include "candela/job/render_job.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "candela/core/error.h"
#include "candela/core/log.h"
#include "candela/job/settings_check.h"
#include "candela/render/checkpoint.h"
#include "candela/render/render_loop.h"

namespace candela {

const IntegratorInfo& resolve_integrator(const Scene& scene) {
  try {
    return find_integrator(scene.render.integrator);
  } catch (const InputError& e) {
    if (scene.render.integrator_pointer.empty()) throw;
    throw InputError(
        fmt::format("{}: {}: {}", scene.path, scene.render.integrator_pointer, e.what()));
  }
}

RenderResult render_scene(const Scene& scene, RenderControl& control,
                          const std::string& resume_checkpoint) {
  check_integrator_settings(scene);  // errors only: validate_integrator_settings logs warnings
  const IntegratorInfo* info = &resolve_integrator(scene);
  RenderResult result;
  result.integrator = info->name;
  std::unique_ptr<Integrator> integrator = info->create();
  if (!control.time_budget_s) control.time_budget_s = scene.render.time_budget_s;
  if ((!scene.render.paths.empty() || !scene.render.lpe_layers.empty()) && !info->supports_lpe) {
    std::vector<std::string> names;
    for (const IntegratorInfo& i : integrator_registry())
      if (i.supports_lpe) names.push_back(i.name);
    throw InputError(fmt::format(
        "integrator '{}' does not support light path expressions (--paths, --lpe); supported by: "
        "{}",
        info->name, fmt::join(names, ", ")));
  }
  result.film = std::make_unique<Film>(scene.camera.width, scene.camera.height,
                                       scene.path + ": /camera/resolution");
  // candela's own structures count their work per pixel (docs/ACCELERATION.md).
  if (scene.render.accel != "embree") result.film->enable_traversal();
  if (!scene.render.lpe_layers.empty()) {
    std::vector<std::string> names;
    for (const auto& [name, expression] : scene.render.lpe_layers) names.push_back(name);
    result.film->enable_layers(std::move(names));
  }
  if (!resume_checkpoint.empty() && !info->resumable)
    throw InputError(fmt::format(
        "integrator '{}' cannot resume from a checkpoint (its state is more than the image); "
        "render again without --resume",
        info->name));
  if (!resume_checkpoint.empty()) {
    const CheckpointInfo info = read_checkpoint(resume_checkpoint, scene, *result.film);
    if (control.spp <= 0) control.spp = info.spp;
  }
  if (control.spp <= 0)
    control.spp = scene.render.spp.value_or(control.time_budget_s ? kUnlimitedSpp
                                                                  : integrator->default_spp());
  result.spp = control.spp;
  if (!resume_checkpoint.empty())
    log_info("resuming from '{}': {}", resume_checkpoint,
             resume_summary(*result.film, control.spp, control.spp == kUnlimitedSpp,
                            control.time_budget_s));

  // The time budget counts from here: prepare (photon tracing, form factors) is part of it.
  control.start = std::chrono::steady_clock::now();
  const auto t0 = control.start;
  std::chrono::steady_clock::time_point t1, t2;
  {
    StopWatch watch(control);  // raises control.stop on Ctrl-C or at the end of the budget
    integrator->prepare(scene);
    t1 = std::chrono::steady_clock::now();
    result.stopped_in_prepare = control.stop || control.cancel;
    if (!result.stopped_in_prepare) integrator->render(*result.film, control);
    t2 = std::chrono::steady_clock::now();
    result.output_failures = std::move(control.output_failures);
  }
  result.prepare_s = std::chrono::duration<double>(t1 - t0).count();
  result.render_s = std::chrono::duration<double>(t2 - t1).count();
  result.interrupted = control.cancel.load();
  result.out_of_time = !result.interrupted && (control.stop || control.out_of_time());
  result.complete = min_sample_count(*result.film) >= static_cast<uint32_t>(control.spp);
  result.display_referred = integrator->display_referred();
  result.prepared = std::move(integrator);
  return result;
}

double achieved_spp(const RenderResult& r) {
  return static_cast<double>(r.film->total_samples()) /
         (static_cast<double>(r.film->width()) * r.film->height());
}

}  // namespace candela
