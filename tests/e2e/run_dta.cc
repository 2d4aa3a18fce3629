#include "tests/e2e/run_dta.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace dta::testing {

namespace {

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) {
    if (c == '\'') q += "'\\''";
    else q += c;
  }
  return q + "'";
}

struct TempRoot {
  std::filesystem::path path;
  TempRoot() {
    std::string templ = (std::filesystem::temp_directory_path() / "dta-test-XXXXXX").string();
    if (mkdtemp(templ.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
    path = templ;
  }
  ~TempRoot() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
};

TempRoot& temp_root() {
  static TempRoot root;
  return root;
}

// the results alive now, in the order they were made, and whether a failure has shown each
struct Live {
  const CommandResult* result;
  bool shown;
};

std::vector<Live>& live_results() {
  static std::vector<Live> live;
  return live;
}

void enlist(const CommandResult* r) { live_results().push_back({r, false}); }

// a result given a new command is news to the next failure again
void unshow(const CommandResult* r) {
  for (Live& l : live_results()) {
    if (l.result == r) l.shown = false;
  }
}

void delist(const CommandResult* r) {
  auto& live = live_results();
  live.erase(std::remove_if(live.begin(), live.end(), [r](const Live& l) { return l.result == r; }), live.end());
}

// on a failed assertion, the results in scope that no earlier failure of the test has shown
class DescribeOnFailure : public ::testing::EmptyTestEventListener {
  void OnTestPartResult(const ::testing::TestPartResult& part) override {
    if (!part.failed()) return;
    for (Live& l : live_results()) {
      if (l.shown) continue;
      l.shown = true;
      std::printf("dta run in scope of the failure above:\n%s", l.result->describe().c_str());
    }
    std::fflush(stdout);
  }
};

[[maybe_unused]] const bool listener_installed = [] {
  ::testing::UnitTest::GetInstance()->listeners().Append(new DescribeOnFailure);
  return true;
}();

}  // namespace

CommandResult::CommandResult() { enlist(this); }
CommandResult::CommandResult(const CommandResult& other)
    : exit_code(other.exit_code), out(other.out), err(other.err), command(other.command) {
  enlist(this);
}
CommandResult::CommandResult(CommandResult&& other) noexcept
    : exit_code(other.exit_code), out(std::move(other.out)), err(std::move(other.err)), command(std::move(other.command)) {
  enlist(this);
}
CommandResult& CommandResult::operator=(const CommandResult& other) {
  exit_code = other.exit_code;
  out = other.out;
  err = other.err;
  command = other.command;
  unshow(this);
  return *this;
}
CommandResult& CommandResult::operator=(CommandResult&& other) noexcept {
  exit_code = other.exit_code;
  out = std::move(other.out);
  err = std::move(other.err);
  command = std::move(other.command);
  unshow(this);
  return *this;
}
CommandResult::~CommandResult() { delist(this); }

std::string first_lines(const std::string& text, int lines) {
  std::string s;
  std::size_t pos = 0;
  int n = 0;
  while (pos < text.size() && n < lines) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    s += "    " + text.substr(pos, end - pos) + "\n";
    pos = end + 1;
    ++n;
  }
  if (pos < text.size()) {
    const auto more = std::count(text.begin() + static_cast<std::ptrdiff_t>(pos), text.end(), '\n') +
                      (text.back() == '\n' ? 0 : 1);
    s += "    ... (" + std::to_string(more) + " more lines)\n";
  }
  return s;
}

std::string CommandResult::describe(int lines) const {
  std::string s = "  command: " + command + "\n";
  s += "  exit code: " + std::to_string(exit_code) + "\n";
  s += "  stdout (first " + std::to_string(lines) + " lines):\n" + first_lines(out, lines);
  s += "  stderr (first " + std::to_string(lines) + " lines):\n" + first_lines(err, lines);
  return s;
}

std::ostream& operator<<(std::ostream& os, const CommandResult& r) { return os << "\n" << r.describe(); }

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path);
}

std::string temp_dir() {
  static int counter = 0;
  std::filesystem::path p = temp_root().path / ("d" + std::to_string(counter++));
  std::filesystem::create_directories(p);
  return p.string();
}

CommandResult run_dta(const std::vector<std::string>& args, const std::string& stdin_text) {
  return run_dta_with_env({}, args, stdin_text);
}

CommandResult run_dta_with_env(const std::vector<std::string>& env, const std::vector<std::string>& args,
                               const std::string& stdin_text) {
  std::vector<std::string> command_line{DTA_BINARY};
  command_line.insert(command_line.end(), args.begin(), args.end());
  return run_program(env, command_line, stdin_text);
}

CommandResult run_program(const std::vector<std::string>& env,
                          const std::vector<std::string>& command_line,
                          const std::string& stdin_text) {
  std::string dir = temp_dir();
  std::string in_path = dir + "/stdin", out_path = dir + "/stdout", err_path = dir + "/stderr";
  write_file(in_path, stdin_text);
  std::string line;
  if (!env.empty()) {
    line = "env";
    for (const std::string& e : env) line += " " + shell_quote(e);
    line += " ";
  }
  for (std::size_t i = 0; i < command_line.size(); ++i)
    line += (i ? " " : "") + shell_quote(command_line[i]);
  std::string cmd = line + " <" + shell_quote(in_path) + " >" + shell_quote(out_path) + " 2>" + shell_quote(err_path);
  int status = std::system(cmd.c_str());
  CommandResult r;
  r.command = line;
  if (!stdin_text.empty()) r.command += " (with " + std::to_string(stdin_text.size()) + " bytes on stdin)";
  if (WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
  else if (WIFSIGNALED(status)) r.exit_code = 128 + WTERMSIG(status);
  r.out = read_file(out_path);
  r.err = read_file(err_path);
  return r;
}

}  // namespace dta::testing
