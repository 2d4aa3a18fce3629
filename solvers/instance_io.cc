// Reading and writing knapsack and multiple knapsack instance files.
#include "solvers/instance_io.h"

#include <charconv>
#include <filesystem>
#include <fstream>
#include <istream>
#include <ostream>
#include <sstream>
#include <string_view>
#include <vector>

#include "model/error.h"
#include "model/file_io.h"

namespace dta::solvers {

namespace {

constexpr std::int64_t kMaxItems = kMaxFileItems;
constexpr std::int64_t kMaxKnapsacks = kMaxFileKnapsacks;
constexpr std::int64_t kMaxAllowedEntries = kMaxFileAllowEntries;

// reads the meaningful lines of a file one by one, splitting them into tokens
class LineReader {
 public:
  LineReader(std::istream& in, const std::string& name) : in_(in), name_(name) {}

  // the next non-blank, non-comment line's tokens; false at the end of the file
  bool next(std::vector<std::string_view>& tokens) {
    tokens.clear();
    while (std::getline(in_, line_)) {
      ++line_number_;
      if (!line_.empty() && line_.back() == '\r') line_.pop_back();
      std::size_t q = 0;
      while (q < line_.size() && is_blank(line_[q])) ++q;
      if (q == line_.size() || line_[q] == '#') continue;
      split(tokens);
      return true;
    }
    if (in_.bad()) throw Error(name_ + ": read error");
    ++line_number_;  // errors at the end name the line after the last one
    return false;
  }

  [[noreturn]] void fail(const std::string& what) const {
    throw Error(name_ + ":" + std::to_string(line_number_) + ": " + what);
  }

  // a non-negative integer token; `what()` names it in the message, built only on an error (a
  // string per number read made reading a large file, and every fuzz input, allocate per item)
  template <typename What>
  std::int64_t integer(std::string_view token, What&& what) const {
    std::int64_t v = 0;
    if (!token.empty() && token[0] == '-') fail(what() + " must be >= 0, got '" + std::string(token) + "'");
    const char* end = token.data() + token.size();
    const auto [ptr, ec] = std::from_chars(token.data(), end, v);
    if (ec == std::errc::result_out_of_range) fail(what() + " '" + std::string(token) + "' is out of range (above 2^63 - 1)");
    if (ec != std::errc() || ptr != end) fail(what() + " must be an integer, got '" + std::string(token) + "'");
    return v;
  }
  std::int64_t integer(std::string_view token, const char* what) const {
    return integer(token, [what] { return std::string(what); });
  }

 private:
  static bool is_blank(char ch) { return ch == ' ' || ch == '\t'; }

  void split(std::vector<std::string_view>& tokens) const {
    const std::string_view s(line_);
    std::size_t q = 0;
    while (q < s.size()) {
      while (q < s.size() && is_blank(s[q])) ++q;
      const std::size_t start = q;
      while (q < s.size() && !is_blank(s[q])) ++q;
      if (q > start) tokens.push_back(s.substr(start, q - start));
    }
  }

  std::istream& in_;
  const std::string& name_;
  std::string line_;
  int line_number_ = 0;
};

std::string count_text(std::size_t k, const char* one, const char* many) {
  return std::to_string(k) + " " + (k == 1 ? one : many);
}


}  // namespace

namespace {

// the instance, and whether the file had any `allow` line (a table allowing everything is
// dropped so that equal instances have one form: no table means no restriction)
MkpInstance read_mkp(std::istream& in, const std::string& name, bool& had_allow_lines) {
  LineReader reader(in, name);
  std::vector<std::string_view> t;
  MkpInstance out;

  // header: n m
  if (!reader.next(t)) reader.fail("empty file: expected the header line 'n m'");
  if (t.size() != 2) reader.fail("the header must be 'n m' (two integers), got " + count_text(t.size(), "token", "tokens"));
  const std::int64_t n = reader.integer(t[0], "the number of items n");
  const std::int64_t m = reader.integer(t[1], "the number of knapsacks m");
  if (n > kMaxItems) reader.fail("n = " + std::to_string(n) + " is above the limit of " + std::to_string(kMaxItems) + " items");
  if (m < 1) reader.fail("m must be >= 1, got 0");
  if (m > kMaxKnapsacks) reader.fail("m = " + std::to_string(m) + " is above the limit of " + std::to_string(kMaxKnapsacks) + " knapsacks");

  // items: p w, grown as read so a lying header cannot allocate much
  std::int64_t psum = 0;
  std::int64_t wsum = 0;
  for (std::int64_t i = 0; i < n; ++i) {
    if (!reader.next(t)) {
      reader.fail("the file ends after " + count_text(static_cast<std::size_t>(i), "item", "items") + " of " + std::to_string(n));
    }
    const auto item = [i] { return "item " + std::to_string(i); };
    if (t.size() != 2) reader.fail(item() + ": expected 'profit weight', got " + count_text(t.size(), "token", "tokens"));
    const std::int64_t p = reader.integer(t[0], [&] { return item() + ": the profit"; });
    const std::int64_t w = reader.integer(t[1], [&] { return item() + ": the weight"; });
    if (__builtin_add_overflow(psum, p, &psum)) reader.fail("the total profit overflows 64-bit integers");
    if (__builtin_add_overflow(wsum, w, &wsum)) reader.fail("the total weight overflows 64-bit integers");
    out.profits.push_back(p);
    out.weights.push_back(w);
  }

  // capacities: one line of m numbers
  if (!reader.next(t)) reader.fail("the file ends before the line of " + std::to_string(m) + " capacities");
  if (static_cast<std::int64_t>(t.size()) != m) {
    reader.fail("expected " + count_text(static_cast<std::size_t>(m), "capacity", "capacities") + " on this line, got " +
                count_text(t.size(), "number", "numbers"));
  }
  std::int64_t csum = 0;
  for (std::size_t j = 0; j < t.size(); ++j) {
    const std::int64_t c = reader.integer(t[j], [j] { return "capacity " + std::to_string(j); });
    if (__builtin_add_overflow(csum, c, &csum)) reader.fail("the total capacity overflows 64-bit integers");
    out.capacities.push_back(c);
  }

  // optional restrictions: allow i: j1 j2 ...
  std::vector<bool> seen;
  bool any_restriction = false;
  while (reader.next(t)) {
    if (t[0] != "allow") reader.fail("expected an 'allow ITEM: KNAPSACK...' line or the end of the file, got '" + std::string(t[0]) + "'");
    if (t.size() < 2 || t[1].empty() || t[1].back() != ':') reader.fail("expected 'allow ITEM: KNAPSACK...' (the item number ends with ':')");
    const std::int64_t i = reader.integer(t[1].substr(0, t[1].size() - 1), "the item of an allow line");
    if (i >= n) reader.fail("allow: item " + std::to_string(i) + " does not exist (n = " + std::to_string(n) + ")");
    if (out.allowed.empty()) {
      if (n * m > kMaxAllowedEntries) {
        reader.fail("restrictions on " + std::to_string(n) + " x " + std::to_string(m) + " pairs are above the limit of " +
                    std::to_string(kMaxAllowedEntries));
      }
      out.allowed.assign(static_cast<std::size_t>(n), std::vector<bool>(static_cast<std::size_t>(m), true));
      seen.assign(static_cast<std::size_t>(n), false);
    }
    const auto row = static_cast<std::size_t>(i);
    if (seen[row]) reader.fail("allow: a second line for item " + std::to_string(i));
    seen[row] = true;
    std::vector<bool> allowed(static_cast<std::size_t>(m), false);
    for (std::size_t q = 2; q < t.size(); ++q) {
      const std::int64_t j = reader.integer(t[q], "allow: a knapsack");
      if (j >= m) reader.fail("allow: knapsack " + std::to_string(j) + " does not exist (m = " + std::to_string(m) + ")");
      if (allowed[static_cast<std::size_t>(j)]) reader.fail("allow: knapsack " + std::to_string(j) + " listed twice");
      allowed[static_cast<std::size_t>(j)] = true;
    }
    out.allowed[row] = std::move(allowed);
    // (knapsacks are distinct and exist, so a line listing m of them allows every one)
    any_restriction = any_restriction || static_cast<std::int64_t>(t.size() - 2) < m;
  }
  had_allow_lines = !out.allowed.empty();
  if (!any_restriction) out.allowed.clear();
  return out;
}

}  // namespace

MkpInstance parse_mkp(std::istream& in, const std::string& name) {
  bool had_allow_lines = false;
  return read_mkp(in, name, had_allow_lines);
}

KnapsackInstance parse_knapsack(std::istream& in, const std::string& name) {
  bool had_allow_lines = false;
  MkpInstance mkp = read_mkp(in, name, had_allow_lines);
  if (mkp.knapsacks() != 1) {
    throw Error(name + ": the header says m = " + std::to_string(mkp.knapsacks()) + "; a single knapsack file has m = 1");
  }
  if (had_allow_lines) throw Error(name + ": a single knapsack file has no 'allow' lines");
  KnapsackInstance out;
  out.profits = std::move(mkp.profits);
  out.weights = std::move(mkp.weights);
  out.capacity = mkp.capacities[0];
  return out;
}

MkpInstance read_mkp_file(const std::string& path) {
  std::istringstream in(read_input_text(path));
  return parse_mkp(in, input_name(path));
}

KnapsackInstance read_knapsack_file(const std::string& path) {
  std::istringstream in(read_input_text(path));
  return parse_knapsack(in, input_name(path));
}

void write_mkp(std::ostream& out, const MkpInstance& instance) {
  if (instance.profits.size() != instance.weights.size()) throw Error("write_mkp: profits and weights differ in size");
  if (instance.capacities.empty()) throw Error("write_mkp: no knapsacks");
  out << instance.items() << ' ' << instance.knapsacks() << '\n';
  for (std::size_t i = 0; i < instance.profits.size(); ++i) out << instance.profits[i] << ' ' << instance.weights[i] << '\n';
  for (std::size_t j = 0; j < instance.capacities.size(); ++j) out << (j ? " " : "") << instance.capacities[j];
  out << '\n';
  // only the restricted items get a line
  for (std::size_t i = 0; i < instance.allowed.size(); ++i) {
    const std::vector<bool>& row = instance.allowed[i];
    bool all = true;
    for (bool a : row) all = all && a;
    if (all) continue;
    out << "allow " << i << ':';
    for (std::size_t j = 0; j < row.size(); ++j) {
      if (row[j]) out << ' ' << j;
    }
    out << '\n';
  }
}

void write_knapsack(std::ostream& out, const KnapsackInstance& instance) {
  MkpInstance mkp;
  mkp.profits = instance.profits;
  mkp.weights = instance.weights;
  mkp.capacities = {instance.capacity};
  write_mkp(out, mkp);
}

namespace {
template <typename Writer>
void write_to(const std::string& path, Writer&& writer) {
  std::ofstream out(path);
  if (!out) throw Error(path + ": cannot open the file for writing");
  writer(out);
  out.flush();
  if (!out) throw Error(path + ": writing failed");
}
}  // namespace

void write_mkp_file(const std::string& path, const MkpInstance& instance) {
  write_to(path, [&](std::ostream& out) { write_mkp(out, instance); });
}

void write_knapsack_file(const std::string& path, const KnapsackInstance& instance) {
  write_to(path, [&](std::ostream& out) { write_knapsack(out, instance); });
}

}  // namespace dta::solvers
