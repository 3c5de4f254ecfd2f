// candela: one scene file, every classic lighting algorithm.
#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include <csignal>
#include <cstdio>

#include "candela/core/error.h"
#include "candela/job/registry.h"
#include "commands.h"

int main(int argc, char** argv) {
  // A file over `ulimit -f` is a write error that candela reports (and rescues), not a kill.
  std::signal(SIGXFSZ, SIG_IGN);
  CLI::App app{
      fmt::format("candela: a renderer in which one scene renders with every classic "
                  "lighting algorithm.\nIntegrators: {}",
                  candela::known_integrator_names())};
  app.require_subcommand(1);
  candela::cli::RenderOptions render;
  if (argc > 0) render.program = argv[0];
  candela::cli::InfoOptions info;
  candela::cli::add_render_command(app, render);
  candela::cli::add_info_command(app, info);
  candela::cli::CompareOptions compare;
  candela::cli::add_compare_command(app, compare);
  candela::cli::ConvertOptions convert;
  candela::cli::add_convert_command(app, convert);
  candela::cli::ViewOptions view;
  candela::cli::add_view_command(app, view);
  bool names_only = false;
  CLI::App* list = app.add_subcommand("integrators", "list the integrators of this build");
  list->add_flag("--names", names_only, "names only, one per line");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version exit 0; every other usage error (an unknown option, a value that
    // fails its check, e.g. --time nan) exits 1 like every other bad input (README, "Errors"),
    // not with CLI11's own codes (105, 106, ...).
    const int status = app.exit(e);
    return status == 0 ? 0 : 1;
  }
  try {
    if (app.got_subcommand("render")) return candela::cli::run_render(render);
    if (app.got_subcommand("info")) return candela::cli::run_info(info);
    if (app.got_subcommand("compare")) return candela::cli::run_compare(compare);
    if (app.got_subcommand("convert")) return candela::cli::run_convert(convert);
    if (app.got_subcommand("view")) return candela::cli::run_view(view);
    if (app.got_subcommand("integrators")) {
      for (const auto& i : candela::integrator_registry())
        std::printf("%s\n", names_only ? i.name.c_str()
                                       : fmt::format("{:10} {}", i.name, i.summary).c_str());
    }
  } catch (const candela::InputError& e) {
    std::fprintf(stderr, "candela: error: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "candela: internal error: %s\n", e.what());
    return 3;
  }
  return 0;
}
