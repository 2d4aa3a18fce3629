#include "model/generator.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <numeric>
#include <sstream>

#include "model/error.h"
#include "model/format.h"
#include "model/lists.h"
#include "model/random.h"

namespace dta {

namespace {

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

std::string upper(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return out;
}

// priority weights of the bell curve exp(-(p-3)^2/2), p = 1..5
std::array<double, 5> priority_weights() {
  std::array<double, 5> w{};
  for (int p = 1; p <= 5; ++p) w[static_cast<std::size_t>(p - 1)] = std::exp(-0.5 * (p - 3) * (p - 3));
  return w;
}

// capability weights: the survey counts n_c
std::array<double, kCapabilityCount> capability_weights(const CapabilityData& data) {
  std::array<double, kCapabilityCount> w{};
  for (Capability c : kAllCapabilities) w[static_cast<std::size_t>(index_of(c))] = data.count(c);
  return w;
}

Capability draw_capability(Rng& rng, const std::array<double, kCapabilityCount>& weights) {
  return kAllCapabilities[rng.discrete(weights)];
}

// two distinct capabilities: the second drawn from the rest, weights renormalised
CapabilitySet draw_two(Rng& rng, std::array<double, kCapabilityCount> weights) {
  const Capability first = draw_capability(rng, weights);
  weights[static_cast<std::size_t>(index_of(first))] = 0.0;
  double rest = 0.0;
  for (double w : weights) rest += w;
  if (rest <= 0.0) throw Error("MULTI needs at least two capabilities with a positive survey count");
  const Capability second = draw_capability(rng, weights);
  return CapabilitySet{first, second};
}

}  // namespace

// ---- families ----

std::string GeneratorFamily::name() const {
  std::string base;
  switch (mode) {
    case CapabilityMode::Single: base = lower(file_name(capability)); break;
    case CapabilityMode::Any: base = "any"; break;
    case CapabilityMode::Multi: base = "multi"; break;
  }
  return central ? base + "_central" : base;
}

std::uint64_t GeneratorFamily::code() const {
  // bits 0-3: mode, 4-7: capability (Single only), 8: central
  const std::uint64_t cap = mode == CapabilityMode::Single ? static_cast<std::uint64_t>(index_of(capability)) : 0;
  return static_cast<std::uint64_t>(mode) | (cap << 4) | (static_cast<std::uint64_t>(central) << 8);
}

GeneratorFamily parse_capability_mode(std::string_view text, bool central, Area area) {
  GeneratorFamily f;
  f.central = central;
  f.area = area;
  const std::string up = upper(text);
  if (up == "ANY") {
    f.mode = CapabilityMode::Any;
  } else if (up == "MULTI") {
    f.mode = CapabilityMode::Multi;
  } else if (auto c = parse_capability(up)) {
    f.mode = CapabilityMode::Single;
    f.capability = *c;
  } else {
    std::string valid = "ANY, MULTI";
    for (Capability c2 : kAllCapabilities) valid += ", " + std::string(file_name(c2));
    throw Error("capability mode '" + std::string(text) + "' is not one of " + valid +
                " (short names EO, IR, SAR, C, N, B, M also work)");
  }
  return f;
}

// ---- one scenario ----

std::uint64_t scenario_seed(const ScenarioKey& key, std::uint64_t base_seed) {
  return derive_seed(base_seed, {key.family.code(), static_cast<std::uint64_t>(key.tasks),
                                 static_cast<std::uint64_t>(key.robots), static_cast<std::uint64_t>(key.index)});
}

void check_appear_window(double window) {
  if (!(window > 0.0) || !(window <= kMaxScenarioTime)) {
    throw Error("generator: the appear window must be a positive number of cycles up to 1e15 (got " +
                number_g(window) + ")");
  }
}

Scenario generate_scenario(const ScenarioKey& key, std::uint64_t base_seed, const CapabilityData& data) {
  return generate_scenario_from_seed(key, scenario_seed(key, base_seed), data);
}

Scenario generate_scenario_from_seed(const ScenarioKey& key, std::uint64_t seed, const CapabilityData& data) {
  if (key.tasks < 1) throw Error("generator: tasks must be >= 1 (got " + std::to_string(key.tasks) + ")");
  if (key.robots < 1) throw Error("generator: robots must be >= 1 (got " + std::to_string(key.robots) + ")");
  if (key.index < 0) throw Error("generator: index must be >= 0 (got " + std::to_string(key.index) + ")");
  check_appear_window(key.family.appear_window);
  const GeneratorFamily& fam = key.family;
  const Area& area = fam.area;
  Rng rng(seed);
  const auto cap_w = capability_weights(data);
  const auto prio_w = priority_weights();

  // tasks, drawn in order; ids are given after sorting by appear time
  std::vector<Task> tasks(static_cast<std::size_t>(key.tasks));
  for (Task& t : tasks) {
    t.appear_time = rng.uniform(0.0, key.family.appear_window);
    t.position = {rng.uniform(0.0, area.width), rng.uniform(0.0, area.height)};
    if (fam.mode == CapabilityMode::Single) {
      t.priority = 1;
      t.required = CapabilitySet{fam.capability};
    } else {
      t.required = CapabilitySet{draw_capability(rng, cap_w)};
      t.priority = 1 + static_cast<int>(rng.discrete(prio_w));
    }
  }

  // robots, drawn in order
  std::vector<Robot> robots(static_cast<std::size_t>(key.robots));
  for (Robot& r : robots) {
    r.enter_time = rng.uniform(0.0, kRobotEnterWindow);
    if (fam.central) {
      r.position = area.centre();
    } else {
      r.position = {rng.uniform(0.0, area.width), rng.uniform(0.0, area.height)};
    }
    r.heading = rng.uniform(0.0, 360.0);
    r.speed = 1.0;
    switch (fam.mode) {
      case CapabilityMode::Single: r.capabilities = CapabilitySet{fam.capability}; break;
      case CapabilityMode::Any: r.capabilities = CapabilitySet{draw_capability(rng, cap_w)}; break;
      case CapabilityMode::Multi: r.capabilities = draw_two(rng, cap_w); break;
    }
  }

  // ids dense in order of introduction: sort by time (stable, so equal times keep draw order)
  std::stable_sort(tasks.begin(), tasks.end(),
                   [](const Task& a, const Task& b) { return a.appear_time < b.appear_time; });
  std::stable_sort(robots.begin(), robots.end(),
                   [](const Robot& a, const Robot& b) { return a.enter_time < b.enter_time; });
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    tasks[i].id = TaskId{static_cast<std::int32_t>(i)};
    tasks[i].label = static_cast<std::int64_t>(i);
  }
  // rank: order of entry among robots with the same capability set
  std::array<int, 128> seen{};
  for (std::size_t i = 0; i < robots.size(); ++i) {
    robots[i].id = RobotId{static_cast<std::int32_t>(i)};
    robots[i].label = static_cast<std::int64_t>(i);
    robots[i].rank = seen[robots[i].capabilities.bits()]++;
  }

  // events: merge by time; at equal times robots enter before tasks appear
  std::vector<Event> events;
  events.reserve(tasks.size() + robots.size());
  std::size_t ri = 0, ti = 0;
  while (ri < robots.size() || ti < tasks.size()) {
    const bool robot_next =
        ti == tasks.size() || (ri < robots.size() && robots[ri].enter_time <= tasks[ti].appear_time);
    if (robot_next) {
      events.push_back(Event{robots[ri].enter_time, RobotEnters{robots[ri].id}});
      ++ri;
    } else {
      events.push_back(Event{tasks[ti].appear_time, TaskAppears{tasks[ti].id}});
      ++ti;
    }
  }
  return Scenario(area, std::move(robots), std::move(tasks), std::move(events));
}

std::string scenario_file_name(const ScenarioKey& key, std::uint64_t base_seed) {
  char idx[16];
  std::snprintf(idx, sizeof idx, "%03d", key.index);
  return key.family.name() + "_t" + std::to_string(key.tasks) + "_r" + std::to_string(key.robots) + "_i" + idx +
         "_s" + std::to_string(base_seed) + ".txt";
}

// ---- sets of scenarios ----

void GeneratorOptions::validate() const {
  if (task_counts.empty()) throw Error("generator: task_counts is empty");
  if (robot_counts.empty()) throw Error("generator: robot_counts is empty");
  for (int t : task_counts) {
    if (t < 1) throw Error("generator: task_counts: " + std::to_string(t) + " is not >= 1");
  }
  for (int r : robot_counts) {
    if (r < 1) throw Error("generator: robot_counts: " + std::to_string(r) + " is not >= 1");
  }
  if (count < 1) throw Error("generator: count must be >= 1 (got " + std::to_string(count) + ")");
  if (count > 999999) throw Error("generator: count must be at most 999999 (got " + std::to_string(count) + ")");
  const Area& a = family.area;
  if (!std::isfinite(a.width) || !std::isfinite(a.height) || a.width <= 0.0 || a.height <= 0.0) {
    throw Error("generator: area must have a finite, positive width and height");
  }
  check_appear_window(family.appear_window);
}

std::vector<ScenarioKey> scenario_keys(const GeneratorOptions& options) {
  options.validate();
  std::vector<ScenarioKey> keys;
  for (int t : options.task_counts) {
    for (int r : options.robot_counts) {
      for (int i = 0; i < options.count; ++i) keys.push_back(ScenarioKey{options.family, t, r, i});
    }
  }
  return keys;
}

std::string write_manifest(const std::vector<ManifestEntry>& entries) {
  std::string out = "file,family,tasks,robots,index,seed\n";
  for (const ManifestEntry& e : entries) {
    out += e.file + "," + e.family + "," + std::to_string(e.tasks) + "," + std::to_string(e.robots) + "," +
           std::to_string(e.index) + "," + std::to_string(e.seed) + "\n";
  }
  return out;
}

std::vector<ManifestEntry> read_manifest(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot read the manifest");
  std::vector<ManifestEntry> out;
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    if (line_no == 1 || line.rfind("file,", 0) == 0) {
      if (line != "file,family,tasks,robots,index,seed") {
        throw Error(path + ":" + std::to_string(line_no) + ": expected the header file,family,tasks,robots,index,seed");
      }
      continue;
    }
    std::vector<std::string> f;
    std::stringstream ss(line);
    std::string field;
    while (std::getline(ss, field, ',')) f.push_back(field);
    if (f.size() != 6) {
      throw Error(path + ":" + std::to_string(line_no) + ": expected 6 fields, found " + std::to_string(f.size()));
    }
    ManifestEntry e;
    e.file = f[0];
    e.family = f[1];
    auto parse_int = [&](const std::string& s, const char* what) {
      std::size_t used = 0;
      long long v = 0;
      try {
        v = std::stoll(s, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != s.size() || s.empty() || v < 0 || v > 1000000000) {
        throw Error(path + ":" + std::to_string(line_no) + ": " + what + " '" + s + "' is not a non-negative integer");
      }
      return static_cast<int>(v);
    };
    e.tasks = parse_int(f[2], "tasks");
    e.robots = parse_int(f[3], "robots");
    e.index = parse_int(f[4], "index");
    std::size_t used = 0;
    try {
      e.seed = std::stoull(f[5], &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != f[5].size() || f[5].empty() || f[5][0] == '-') {
      throw Error(path + ":" + std::to_string(line_no) + ": seed '" + f[5] + "' is not an unsigned integer");
    }
    if (e.file.empty() || e.file.find('/') != std::string::npos) {
      throw Error(path + ":" + std::to_string(line_no) + ": file '" + e.file + "' must be a plain file name");
    }
    out.push_back(std::move(e));
  }
  return out;
}

std::vector<ManifestEntry> generate_to_directory(const GeneratorOptions& options, const CapabilityData& data,
                                                 const std::string& out_dir) {
  const std::vector<ScenarioKey> keys = scenario_keys(options);
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) throw Error(out_dir + ": cannot create the folder: " + ec.message());
  const Area default_area{};
  std::vector<ManifestEntry> entries;
  entries.reserve(keys.size());
  for (const ScenarioKey& key : keys) {
    const std::uint64_t seed = scenario_seed(key, options.seed);
    const Scenario s = generate_scenario_from_seed(key, seed, data);
    ManifestEntry e{scenario_file_name(key, options.seed), key.family.name(), key.tasks, key.robots, key.index, seed};
    write_file_atomically(out_dir + "/" + e.file, write_scenario(s, default_area), /*durable=*/false);
    entries.push_back(std::move(e));
  }
  write_file_atomically(out_dir + "/manifest.csv", write_manifest(entries));
  return entries;
}

GeneratorOptions generator_options_of(const GenerateFlags& a) {
  std::string tasks = a.tasks, robots = a.robots, caps = a.caps;
  bool central = a.central;
  if (!a.positional.empty()) {
    if (a.positional.size() != 4) {
      throw Error("generate: the positional form is TASKS ROBOTS CAPS CENTRAL, e.g. `dta generate 1,2,5 1,2 BOMB 0` (got " +
                  std::to_string(a.positional.size()) + " values)");
    }
    if (!tasks.empty() || !robots.empty() || !caps.empty() || central) {
      throw Error("generate: give either the positional form or --tasks/--robots/--family/--central, not both");
    }
    tasks = a.positional[0];
    robots = a.positional[1];
    caps = a.positional[2];
    if (a.positional[3] == "1") central = true;
    else if (a.positional[3] != "0") throw Error("generate: CENTRAL must be 0 or 1, got '" + a.positional[3] + "'");
  }
  if (tasks.empty()) tasks = "1,2,5,10,25,50,100";
  if (robots.empty()) robots = "1,2,5,10";
  if (caps.empty()) throw Error("generate: --family is required (BOMB or another capability, ANY, MULTI)");
  GeneratorOptions o;
  o.task_counts = parse_count_list(tasks, "tasks");
  o.robot_counts = parse_count_list(robots, "robots");
  o.family = parse_capability_mode(caps, central, a.area.empty() ? Area{} : parse_area(a.area));
  o.count = a.count;
  o.seed = a.seed;
  if (a.appear_window) {
    try {
      check_appear_window(*a.appear_window);
    } catch (const Error& e) {
      throw Error(std::string("--appear-window: ") + e.what());
    }
    o.family.appear_window = *a.appear_window;
  }
  o.validate();
  return o;
}

}  // namespace dta
