#include "plots/gnuplot.h"

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>

#include "model/error.h"
#include "model/file_io.h"
#include "model/format.h"

namespace dta::gnuplot {

namespace {

std::string shell_quoted(const std::string& text) {
  std::string s = "'";
  for (char c : text) {
    if (c == '\'') {
      s += "'\\''";
    } else {
      s += c;
    }
  }
  return s + "'";
}

}  // namespace

std::string quoted(std::string_view text) {
  std::string s = "\"";
  for (char c : text) {
    if (c == '\n') {
      s += "\\n";  // a line break of a title
      continue;
    }
    if (c == '"' || c == '\\') s += '\\';
    s += c;
  }
  return s + "\"";
}

std::string safe_name(std::string_view name) {
  std::string s;
  for (char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' || c == '.';
    s += ok ? c : '_';
  }
  return s.empty() ? std::string("_") : s;
}

std::string terminal(const PlotOptions& options) {
  switch (options.format) {
    case PlotFormat::png:
      return "set terminal pngcairo size " + std::to_string(options.width) + "," + std::to_string(options.height) +
             " noenhanced font \"sans,10\"\n";
    case PlotFormat::svg:
      return "set terminal svg size " + std::to_string(options.width) + "," + std::to_string(options.height) +
             " noenhanced font \"sans,10\"\n";
    case PlotFormat::pdf:
      return "set terminal pdfcairo size " + shortest_number(options.width / 100.0) + "in," + shortest_number(options.height / 100.0) +
             "in noenhanced font \"sans,8\"\n";
  }
  return {};
}

std::string program(const PlotOptions& options) {
  const std::string found = find_program(options.gnuplot);
  if (found.empty()) {
    throw Error("gnuplot not found ('" + options.gnuplot +
                "' is not in PATH); install it with `apt-get install gnuplot-nox`");
  }
  return found;
}

void run(const std::string& gnuplot, const std::string& dir, const std::string& script_name,
         const std::vector<std::string>& images) {
  namespace fs = std::filesystem;
  const std::string log = (fs::path(dir) / "gnuplot.log").string();
  const std::string cmd = "cd " + shell_quoted(dir) + " && " + shell_quoted(gnuplot) + " " + shell_quoted(script_name) +
                          " > gnuplot.log 2>&1";
  const int status = std::system(cmd.c_str());
  if (status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::string msg;
    try {
      msg = read_file_text(log);
    } catch (const Error&) {
    }
    if (msg.size() > 2000) msg = msg.substr(0, 2000) + "...";
    throw Error("gnuplot failed on " + (fs::path(dir) / script_name).string() + (msg.empty() ? std::string() : ":\n" + msg));
  }
  std::error_code ec;
  for (const std::string& img : images) {
    if (!fs::exists(img, ec) || fs::file_size(img, ec) == 0) throw Error(img + ": gnuplot wrote no chart (see " + log + ")");
  }
}

}  // namespace dta::gnuplot
