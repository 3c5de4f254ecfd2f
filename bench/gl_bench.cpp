// The viewer's OpenGL preview (docs/PERFORMANCE.md, "gl"): one frame = clear + draw the scene +
// glFinish, in a headless EGL context (Mesa llvmpipe), on bench/gl_preview_100k.json (a UV
// sphere of 158 stacks, 99,224 triangles, on a floor, under a point, a spot and a directional
// light), fixed-function and per-fragment, at 512x512 and 1280x720. A window adds the ImGui
// panels and the buffer swap (measure with `candela view ... --frames N`, which logs ms/frame).
#include <benchmark/benchmark.h>

#include "candela/gl/gl_api.h"
#include "candela/gl/gl_renderer.h"
#include "candela/gl/headless_context.h"
#include "candela/scene/scene_json.h"

namespace candela {
namespace {

void BM_GlPreviewFrame(benchmark::State& state) {
  Scene scene = load_scene(CANDELA_SOURCE_DIR "/bench/gl_preview_100k.json");
  scene.camera.width = static_cast<int>(state.range(0));
  scene.camera.height = static_cast<int>(state.range(1));
  GlSettings settings = read_gl_settings(scene);
  settings.per_pixel = state.range(2) != 0;
  HeadlessGlContext context(scene.camera.width, scene.camera.height,
                            HeadlessGlContext::Format::kRgba8);
  GlSceneRenderer renderer(scene, settings);
  const GlView view = make_gl_view(scene.camera, scene_bounds(scene));
  for (auto _ : state) {
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    renderer.draw(view);
    glFinish();
  }
  state.counters["triangles"] = static_cast<double>(renderer.triangle_count());
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.SetLabel(settings.per_pixel ? "per-fragment GLSL" : "fixed-function");
}
BENCHMARK(BM_GlPreviewFrame)
    ->ArgNames({"w", "h", "per_pixel"})
    ->Args({512, 512, 0})
    ->Args({512, 512, 1})
    ->Args({1280, 720, 0})
    ->Args({1280, 720, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace candela
