// Runs the real `dta` binary for end-to-end tests and captures its exit code and output.
//
// Every CommandResult alive when an assertion fails is described in the failure output (its
// command line, exit code and the first lines of its stdout and stderr), once per test, by a
// listener that run_dta.cc installs: a failing check on a result then always shows what the
// program said, not just the one field the check looked at. `<< r` adds the same description
// to a single assertion's message.
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace dta::testing {

struct CommandResult {
  int exit_code = -1;   // the process's exit status (128 + n if killed by signal n)
  std::string out;      // standard output
  std::string err;      // standard error
  std::string command;  // the command line, shell-quoted

  CommandResult();
  CommandResult(const CommandResult& other);
  CommandResult(CommandResult&& other) noexcept;
  CommandResult& operator=(const CommandResult& other);
  CommandResult& operator=(CommandResult&& other) noexcept;
  ~CommandResult();

  // the command line, the exit code, and the first `lines` lines of stdout and of stderr
  std::string describe(int lines = 20) const;
};

std::ostream& operator<<(std::ostream& os, const CommandResult& r);

// Runs `dta args...` (each argument shell-quoted), optionally with `stdin_text` as input.
CommandResult run_dta(const std::vector<std::string>& args, const std::string& stdin_text = "");
// The same with environment settings ("NAME=value") added for the program.
CommandResult run_dta_with_env(const std::vector<std::string>& env, const std::vector<std::string>& args,
                               const std::string& stdin_text = "");

// Runs any program: `command_line` (the program, then its arguments, each shell-quoted) with
// environment settings ("NAME=value") added, optionally with `stdin_text` as input.
CommandResult run_program(const std::vector<std::string>& env,
                          const std::vector<std::string>& command_line,
                          const std::string& stdin_text = "");

// The first `lines` lines of `text`, each indented, and how many more there were.
std::string first_lines(const std::string& text, int lines);

// A fresh empty folder under the system temp dir, removed at process exit.
std::string temp_dir();
std::string read_file(const std::string& path);
void write_file(const std::string& path, const std::string& text);

}  // namespace dta::testing
