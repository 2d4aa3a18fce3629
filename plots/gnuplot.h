// Pieces shared by the chart writers (plots.h, figures.h): strings in gnuplot's
// syntax, the terminal line of an output format, and running gnuplot on a generated script.
//
//   std::string s = dta::gnuplot::terminal(options) + "set output " + dta::gnuplot::quoted("a.png") + "\n...";
//   dta::gnuplot::run(program, out_dir, "plots.gp", {out_dir + "/a.png"});
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "plots/plots.h"

namespace dta::gnuplot {

// a gnuplot double-quoted string (a line break becomes \n)
std::string quoted(std::string_view text);
// a file-name-safe version of a name (letters, digits, '-', '.', others as '_')
std::string safe_name(std::string_view name);
// "set terminal ..." for the format and size of the options, with a line break
std::string terminal(const PlotOptions& options);
// the full path of options.gnuplot; throws dta::Error naming the package when it is missing
std::string program(const PlotOptions& options);
// Runs `gnuplot SCRIPT` inside `dir` (the script names its files relative), its messages in
// dir/gnuplot.log; throws dta::Error with them when it fails, or when one of `images` is
// missing or empty afterwards.
void run(const std::string& gnuplot, const std::string& dir, const std::string& script_name,
         const std::vector<std::string>& images);

}  // namespace dta::gnuplot
