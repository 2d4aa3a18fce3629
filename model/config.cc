// Configuration files of docs/model.md#configuration-files. Format:
//   - one `key = value` a line; spaces around both are dropped; `#` starts a comment anywhere
//     on a line; blank lines are ignored;
//   - `name.N` keys (N = 0, 1, 2, ...) form the lists MobileRobotType, ScenarioFileName and
//     PlotMethodNames; indices may come in any order but must run from 0 without gaps;
//   - a key given twice is an error (so is an index given twice);
//   - keys starting with `App` (other than AppMaxCycles) and MobileRobotClassPath are the
//     study's GUI/logging keys: accepted, recorded in ignored_keys, otherwise unused;
//     PlotMethodNames.N is kept in plot_methods for the plotting commands;
//   - any other key is an error naming its line.
#include "model/config.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "model/error.h"
#include "model/file_io.h"
#include "model/format.h"
#include "model/hash.h"
#include "model/scenario.h"

namespace dta {

namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r'))
    s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

// one `key = value` line
struct Entry {
  std::string key;
  std::string value;
  int line = 0;
};

// the entries of one `name.N` list, by index
using ListEntries = std::map<long long, Entry>;

class ConfigReader {
 public:
  ConfigReader(const std::string& source, const ConfigOptions& options)
      : source_(source), options_(options) {}

  StudyConfig read(std::string_view text) {
    // split into entries, lists apart
    int number = 0;
    std::size_t start = 0;
    while (start < text.size()) {
      std::size_t end = text.find('\n', start);
      if (end == std::string_view::npos) end = text.size();
      ++number;
      read_line(text.substr(start, end - start), number);
      start = end + 1;
    }
    apply_lists();
    finish_weights();
    return config_;
  }

 private:
  [[noreturn]] void fail(int line, const std::string& message) const {
    throw Error(source_ + ":" + std::to_string(line) + ": " + message);
  }
  std::string where(int line) const { return source_ + ":" + std::to_string(line); }

  void read_line(std::string_view raw, int line) {
    std::size_t hash = raw.find('#');
    std::string_view s = trim(hash == std::string_view::npos ? raw : raw.substr(0, hash));
    if (s.empty()) return;
    for (char c : s) {
      const auto u = static_cast<unsigned char>(c);
      if ((u < 0x20 && c != '\t') || u == 0x7f)
        fail(line, "unexpected control byte in the line (not a text file?)");
    }
    std::size_t eq = s.find('=');
    if (eq == std::string_view::npos) fail(line, "expected `key = value`, found no '='");
    Entry e{std::string(trim(s.substr(0, eq))), std::string(trim(s.substr(eq + 1))), line};
    if (e.key.empty()) fail(line, "expected `key = value`, found no key before '='");
    if (auto [it, inserted] = seen_.emplace(e.key, line); !inserted) {
      fail(line,
           "key '" + e.key + "' is given twice (first at line " + std::to_string(it->second) + ")");
    }
    // a list entry `name.N`?
    for (const char* list : {"MobileRobotType", "ScenarioFileName", "PlotMethodNames"}) {
      const std::string prefix = std::string(list) + ".";
      if (e.key.rfind(prefix, 0) == 0) {
        std::string_view index = std::string_view(e.key).substr(prefix.size());
        long long n = -1;
        auto [ptr, ec] = std::from_chars(index.data(), index.data() + index.size(), n);
        if (index.empty() || ec != std::errc() || ptr != index.data() + index.size() || n < 0 ||
            index[0] == '+') {
          fail(line, "list key '" + e.key + "' needs a non-negative integer index (" + list +
                         ".0, " + list + ".1, ...)");
        }
        lists_[list][n] = std::move(e);
        return;
      }
    }
    apply(e);
  }

  double real(const Entry& e) const {
    double v = 0.0;
    auto [ptr, ec] = std::from_chars(e.value.data(), e.value.data() + e.value.size(), v);
    if (e.value.empty() || ec != std::errc() || ptr != e.value.data() + e.value.size() ||
        !std::isfinite(v)) {
      fail(e.line, e.key + ": '" + e.value + "' is not a finite number");
    }
    return v;
  }
  double positive(const Entry& e) const {
    double v = real(e);
    if (v <= 0.0) fail(e.line, e.key + ": " + e.value + " must be > 0");
    return v;
  }
  // a value in [lo, hi]: the limits a scenario's numbers obey (model/scenario.h)
  double within(const Entry& e, double lo, double hi) const {
    const double v = real(e);
    if (!(v >= lo && v <= hi)) outside(e, lo, hi);
    return v;
  }
  // a value in (0, hi]: "must be > 0" at or below 0, "is outside [0, hi]" above hi
  double positive_within(const Entry& e, double hi) const {
    const double v = positive(e);
    if (v > hi) outside(e, 0.0, hi);
    return v;
  }
  [[noreturn]] void outside(const Entry& e, double lo, double hi) const {
    fail(e.line, e.key + ": " + e.value + " is outside [" + number_g(lo) + ", " + number_g(hi) + "]");
  }
  double weight(const Entry& e) {
    double v = real(e);
    if (v < 0.0)
      fail(e.line, e.key + ": weight " + e.value + " is negative (weights are >= 0 and sum to 1)");
    weight_lines_.push_back(e.line);
    return v;
  }
  template <typename Parse>
  auto kind(const Entry& e, Parse parse) const {
    try {
      return parse(e.value);
    } catch (const Error& err) {
      fail(e.line, e.key + ": " + err.what());
    }
  }

  // a single key
  void apply(const Entry& e) {
    const std::string& k = e.key;
    UtilityParams& u = config_.utility;
    if (k == "MobileRobot.ProximityWeight")
      u.weights.proximity = weight(e);
    else if (k == "MobileRobot.PriorityWeight")
      u.weights.priority = weight(e);
    else if (k == "MobileRobot.SuitabilityWeight")
      u.weights.suitability = weight(e);
    else if (k == "MobileRobot.RarityWeight")
      u.weights.rarity = weight(e);
    else if (k == "MobileRobot.ProximityCalculatorClassName")
      u.proximity = kind(e, parse_proximity_kind);
    else if (k == "MobileRobot.PriorityCalculatorClassName")
      u.priority = kind(e, parse_priority_kind);
    else if (k == "MobileRobot.SuitabilityCalculatorClassName")
      u.suitability = kind(e, parse_suitability_kind);
    else if (k == "MobileRobot.RarityCalculatorClassName")
      u.rarity = kind(e, parse_rarity_kind);
    else if (k == "MobileRobot.SigmoidProximityMValue")
      u.sigmoid_m = real(e);
    else if (k == "MobileRobot.SigmoidProximitySValue")
      u.sigmoid_s = positive(e);
    else if (k == "MobileRobot.MaxTaskRange")
      u.d_max = positive(e);
    else if (k == "MobileRobot.Speed")
      config_.default_speed = within(e, kMinSpeed, kMaxSpeed);
    else if (k == "MobileRobot.Endurance")
      config_.endurance = positive_within(e, kMaxEndurance);
    else if (k == "World.Width")
      config_.area.width = within(e, kMinAreaSide, kMaxAreaSide);
    else if (k == "World.Height")
      config_.area.height = within(e, kMinAreaSide, kMaxAreaSide);
    else if (k == "AppMaxCycles")
      config_.max_cycles = cycles(e);
    else if (k == "ContractNet.AuctionPeriod")
      config_.cnp_auction_period = cycles(e);
    else if (k == "MobileRobotClassPath" || k.rfind("App", 0) == 0)
      config_.ignored_keys.push_back(k);
    else
      fail(e.line,
           "unknown key '" + k + "' (see docs/model.md#configuration-files for the keys; a typo would silently run defaults)");
  }

  int cycles(const Entry& e) const {
    long long v = 0;
    auto [ptr, ec] = std::from_chars(e.value.data(), e.value.data() + e.value.size(), v);
    if (e.value.empty() || ec != std::errc() || ptr != e.value.data() + e.value.size()) {
      fail(e.line, e.key + ": '" + e.value + "' is not an integer");
    }
    if (v < 1 || v > 2147483647LL)
      fail(e.line, e.key + ": " + e.value + " must be in 1..2147483647");
    return static_cast<int>(v);
  }

  // the lists, checked for gaps, in index order
  void apply_lists() {
    const std::filesystem::path folder = std::filesystem::path(source_).parent_path();
    for (const auto& [name, entries] : lists_) {
      long long expected = 0;
      for (const auto& [index, e] : entries) {
        if (index != expected) {
          fail(e.line, "list " + name + " has a gap: " + name + "." + std::to_string(expected) +
                           " is missing before " + e.key + " (indices run from 0 without gaps)");
        }
        ++expected;
        if (e.value.empty()) fail(e.line, e.key + ": empty value");
        if (name == "MobileRobotType") {
          config_.allocators.push_back({e.value, where(e.line)});
        } else if (name == "ScenarioFileName") {
          // relative to the configuration file's folder, made absolute so that it opens from
          // anywhere (and stays right if a caller joins it to that folder again)
          std::filesystem::path p(e.value);
          config_.scenario_files.push_back(
              p.is_absolute() || folder.empty()
                  ? p.string()
                  : std::filesystem::absolute(folder / p).lexically_normal().string());
        } else {
          config_.plot_methods.push_back(e.value);
        }
      }
    }
  }

  // weights sum to 1, or are scaled to (on request)
  void finish_weights() {
    UtilityParams& u = config_.utility;
    const double sum = u.weights.sum();
    if (std::fabs(sum - 1.0) > 1e-6) {
      if (options_.normalize_weights) {
        u.weights = u.weights.normalized();
      } else {
        std::string lines;
        for (int l : weight_lines_) lines += (lines.empty() ? "" : ", ") + std::to_string(l);
        const int line = weight_lines_.empty() ? 1 : weight_lines_.back();
        fail(line, "the utility weights sum to " + number_6g(sum) + ", not 1 (proximity " +
                       number_6g(u.weights.proximity) + " + priority " + number_6g(u.weights.priority) +
                       " + suitability " + number_6g(u.weights.suitability) + " + rarity " +
                       number_6g(u.weights.rarity) + (lines.empty() ? "" : "; set at lines " + lines) +
                       "): correct them, or ask for normalisation (--normalize-weights) to scale "
                       "them to sum to 1");
      }
    }
    try {
      u.validate();
    } catch (const Error& err) {
      throw Error(source_ + ": " + err.what());
    }
  }

  const std::string& source_;
  const ConfigOptions& options_;
  StudyConfig config_;
  std::map<std::string, int> seen_;           // key -> line, to reject repeats
  std::map<std::string, ListEntries> lists_;  // list name -> entries by index
  std::vector<int> weight_lines_;             // where the weights were set
};

}  // namespace

StudyConfig parse_config(std::string_view text, const std::string& source,
                         const ConfigOptions& options) {
  return ConfigReader(source, options).read(text);
}

ConfigFile load_config_file(const std::string& path, const ConfigOptions& options) {
  if (path != "-" && !std::ifstream(path, std::ios::binary)) throw Error(path + ": cannot open configuration file");
  const std::string text = read_input_text(path);
  return ConfigFile{parse_config(text, input_name(path), options), hex64(fnv1a(text))};
}

StudyConfig read_config_file(const std::string& path, const ConfigOptions& options) {
  return load_config_file(path, options).config;
}

}  // namespace dta
