#include "solvers/assignment_io.h"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <istream>
#include <ostream>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "model/error.h"
#include "model/file_io.h"

namespace dta::solvers {

namespace {

constexpr long long kMaxSide = kMaxFileSide;
constexpr long long kMaxCells = kMaxFileCells;
constexpr double kMaxAbsCost = 1e100;

bool is_space(char ch) { return ch == ' ' || ch == '\t' || ch == '\r' || ch == '\f' || ch == '\v'; }

// the whitespace-separated tokens of one line, walked one at a time
class Tokens {
 public:
  explicit Tokens(std::string_view line) : line_(line) {}
  // the next token, empty at the end of the line
  std::string_view next() {
    while (pos_ < line_.size() && is_space(line_[pos_])) ++pos_;
    const std::size_t begin = pos_;
    while (pos_ < line_.size() && !is_space(line_[pos_])) ++pos_;
    return line_.substr(begin, pos_ - begin);
  }

 private:
  std::string_view line_;
  std::size_t pos_ = 0;
};

// a line that carries data (not blank, not a comment)
bool is_record(std::string_view line) {
  for (char ch : line) {
    if (is_space(ch)) continue;
    return ch != '#';
  }
  return false;
}

std::string quoted(std::string_view token) {
  constexpr std::size_t kShown = 40;
  return "'" + std::string(token.substr(0, kShown)) + (token.size() > kShown ? "...'" : "'");
}

long long parse_size(std::string_view token, const std::string& where, const char* what) {
  long long value = 0;
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (token.empty() || ec != std::errc() || end != token.data() + token.size()) {
    throw Error(where + ": " + what + " must be an integer, got " + (token.empty() ? std::string("nothing") : quoted(token)));
  }
  if (value < 0 || value > kMaxSide) {
    throw Error(where + ": " + what + " must be in [0, " + std::to_string(kMaxSide) + "], got " + std::to_string(value));
  }
  return value;
}


}  // namespace

AssignmentInstance parse_assignment(std::istream& in, const std::string& name) {
  AssignmentInstance out;
  std::string line;
  long long line_number = 0;
  auto where = [&]() { return name + ":" + std::to_string(line_number); };
  auto next_record = [&]() -> bool {
    while (std::getline(in, line)) {
      ++line_number;
      if (is_record(line)) return true;
    }
    return false;
  };

  // the header: rows cols
  if (!next_record()) throw Error(name + ":" + std::to_string(line_number + 1) + ": expected `rows cols`, the file is empty");
  {
    Tokens tokens(line);
    const long long rows = parse_size(tokens.next(), where(), "rows");
    const long long cols = parse_size(tokens.next(), where(), "cols");
    if (const std::string_view extra = tokens.next(); !extra.empty()) {
      throw Error(where() + ": expected `rows cols` only, found also " + quoted(extra));
    }
    if (rows * cols > kMaxCells) {
      throw Error(where() + ": " + std::to_string(rows) + " x " + std::to_string(cols) + " is more than " +
                  std::to_string(kMaxCells) + " cells");
    }
    out.rows = static_cast<int>(rows);
    out.cols = static_cast<int>(cols);
  }

  // the rows of the matrix, stored cost by cost as they are read: memory follows the file, not
  // the header (a ten-byte file may claim 10^8 cells)
  const auto cols = static_cast<std::size_t>(out.cols);
  std::vector<bool> forbidden;
  bool any_forbidden = false;
  // (with 0 columns the rows are empty and take no lines)
  const int row_lines = out.cols == 0 ? 0 : out.rows;
  for (int r = 0; r < row_lines; ++r) {
    if (!next_record()) {
      throw Error(name + ":" + std::to_string(line_number) + ": the file ends after " + std::to_string(r) + " of " +
                  std::to_string(out.rows) + " rows of the matrix");
    }
    Tokens tokens(line);
    for (std::size_t k = 0; k < cols; ++k) {
      const std::string_view token = tokens.next();
      if (token.empty()) {
        throw Error(where() + ": row " + std::to_string(r) + " has " + std::to_string(k) + " costs, expected " +
                    std::to_string(cols));
      }
      // forbidden flags exist only once an `x` was seen: then one per cell read so far
      if (token == "x") {
        if (!any_forbidden) {
          forbidden.assign(out.cost.size(), false);
          any_forbidden = true;
        }
        forbidden.push_back(true);
        out.cost.push_back(0.0);
        continue;
      }
      double value = 0.0;
      const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
      if (ec != std::errc() || end != token.data() + token.size() || !std::isfinite(value) ||
          std::fabs(value) > kMaxAbsCost) {
        throw Error(where() + ": column " + std::to_string(k) + ": " + quoted(token) +
                    " is not a finite number (at most 1e100 in magnitude) or x");
      }
      if (any_forbidden) forbidden.push_back(false);
      out.cost.push_back(value);
    }
    if (const std::string_view extra = tokens.next(); !extra.empty()) {
      throw Error(where() + ": row " + std::to_string(r) + " has more than " + std::to_string(cols) + " costs (" +
                  quoted(extra) + ")");
    }
  }
  if (in.bad()) throw Error(name + ": read error");
  if (next_record()) {
    throw Error(where() + ": unexpected line after the " + std::to_string(row_lines) + " rows of the matrix");
  }
  out.forbidden = std::move(forbidden);
  return out;
}

AssignmentInstance read_assignment_file(const std::string& path) {
  std::istringstream in(read_input_text(path));
  return parse_assignment(in, input_name(path));
}

void write_assignment(std::ostream& out, const AssignmentInstance& instance) {
  const std::size_t cells = static_cast<std::size_t>(instance.rows) * static_cast<std::size_t>(instance.cols);
  if (instance.rows < 0 || instance.cols < 0 || instance.cost.size() != cells ||
      (!instance.forbidden.empty() && instance.forbidden.size() != cells)) {
    throw Error("write assignment: the cost matrix does not match its size " + std::to_string(instance.rows) + " x " +
                std::to_string(instance.cols));
  }
  out << instance.rows << ' ' << instance.cols << '\n';
  std::string buffer;
  char number[64];
  for (int r = 0; r < instance.rows && instance.cols > 0; ++r) {
    buffer.clear();
    for (int k = 0; k < instance.cols; ++k) {
      if (k > 0) buffer.push_back(' ');
      if (instance.is_forbidden(r, k)) {
        buffer.push_back('x');
        continue;
      }
      // shortest round-trip form: integers print as integers
      const auto [end, ec] = std::to_chars(number, number + sizeof number, instance.at(r, k));
      if (ec != std::errc()) throw Error("write assignment: cannot format a cost");
      buffer.append(number, end);
    }
    buffer.push_back('\n');
    out << buffer;
  }
}

void write_assignment_file(const std::string& path, const AssignmentInstance& instance) {
  std::ofstream out(path);
  if (!out) throw Error(path + ": cannot open the file for writing");
  write_assignment(out, instance);
  out.flush();
  if (!out) throw Error(path + ": writing failed");
}

}  // namespace dta::solvers
