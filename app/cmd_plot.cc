// `dta plot INPUT`: charts drawn by gnuplot of a `dta bench` output folder or a `dta run` CSV
// (the study's chart set), of `dta gap` / `dta hardness online` (gap per allocator and family,
// and against tasks per robot), of `dta hardness growth` (time and nodes against n) or of
// `dta tune` (the tuning trace).
#include <iostream>
#include <memory>

#include "app/commands.h"
#include "plots/figures.h"

namespace dta::app {

void add_plot_commands(CLI::App& root, const GlobalOptions& /*global*/) {
  auto args = std::make_shared<PlotCommand>();
  CLI::App* plot = root.add_subcommand(
      "plot", "draw charts with gnuplot: of `dta bench` or `dta run` results, `dta gap`, `dta hardness growth` or `dta tune` output");
  plot->add_option("input", args->inputs,
                   "an output folder (or its file) of dta bench (bench.json), a CSV of dta run, gap (gap.csv), hardness online (online.csv), "
                   "hardness growth (growth.csv) or tune (result.json); gap: several, their rows together")
      ->required();
  std::string kinds = "auto";
  for (const auto& k : plot_inputs()) kinds += ", " + std::string(k.names.front());
  plot->add_option("--kind", args->kind, "what the input is: " + kinds + " (auto: by its files or header)")
      ->default_val("auto");
  plot->add_option("--out", args->out, "folder for the charts, data files and the gnuplot script (default: INPUT/plots, or plots beside a file)");
  plot->add_option("--format", args->format, "png, svg or pdf")->default_val("png");
  plot->add_option("--method", args->methods,
                   "a study plot method selecting charts, e.g. createPercentTasksCompleteVsNumTasksChart (repeatable; default: all)");
  plot->add_option("--config", args->config, "a study configuration whose PlotMethodNames.N select the charts")
      ->check(CLI::ExistingFile);
  plot->add_option("--width", args->width, "chart width (pixels; pdf: 1/100 inch)")->default_val(900);
  plot->add_option("--height", args->height, "chart height (pixels; pdf: 1/100 inch)")->default_val(600);
  plot->callback([args] { run_plot_command(*args, std::cout, std::cerr); });
}

}  // namespace dta::app
