#include "candela/job/render_job.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "candela/core/error.h"
#include "candela/core/log.h"
#include "candela/job/settings_check.h"
#include "candela/render/checkpoint.h"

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
    log_info("resuming from '{}': {} samples done", resume_checkpoint, info.samples);
  }
  if (control.spp <= 0)
    control.spp = scene.render.spp.value_or(control.time_budget_s ? kUnlimitedSpp
                                                                  : integrator->default_spp());
  result.spp = control.spp;

  const auto t0 = std::chrono::steady_clock::now();
  integrator->prepare(scene);
  const auto t1 = std::chrono::steady_clock::now();
  control.start = std::chrono::steady_clock::now();
  if (!control.cancel) integrator->render(*result.film, control);
  const auto t2 = std::chrono::steady_clock::now();
  result.prepare_s = std::chrono::duration<double>(t1 - t0).count();
  result.render_s = std::chrono::duration<double>(t2 - t1).count();
  result.interrupted = control.cancel.load();
  result.complete = result.film->total_samples() ==
                    static_cast<uint64_t>(scene.camera.width) * scene.camera.height * control.spp;
  result.display_referred = integrator->display_referred();
  result.prepared = std::move(integrator);
  return result;
}

double achieved_spp(const RenderResult& r) {
  return static_cast<double>(r.film->total_samples()) /
         (static_cast<double>(r.film->width()) * r.film->height());
}

}  // namespace candela
