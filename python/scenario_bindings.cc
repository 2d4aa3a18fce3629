// dta.Scenario and dta.generate: scenario files (docs/model.md#scenario-files) read, parsed and
// written by the library's reader and writer, and the study's families drawn by the generator of
// `dta generate` (docs/model.md#scenario-generation).
#include <pybind11/stl.h>

#include <cmath>
#include <limits>
#include <optional>
#include <utility>

#include "model/capability.h"
#include "model/file_io.h"
#include "model/format.h"
#include "model/generator.h"
#include "python/bindings.h"

namespace dta::python {

namespace {

// (width, height) of an optional area argument; none: the default 800 x 600
Area area_of(const std::optional<std::pair<double, double>>& area) {
  if (!area) return Area{};
  return Area{.width = area->first, .height = area->second};
}

PyScenario make(Scenario s, std::string name) {
  return PyScenario{std::make_shared<const Scenario>(std::move(s)), std::move(name)};
}

// the robots as columns (docs/python.md#scenarios)
py::dict robot_columns(const Scenario& s) {
  std::vector<std::int64_t> id, rank;
  std::vector<double> x, y, heading, speed, enter_time;
  std::vector<std::uint8_t> caps;
  for (const Robot& r : s.robots()) {
    id.push_back(r.label);
    x.push_back(r.position.x);
    y.push_back(r.position.y);
    heading.push_back(r.heading);
    speed.push_back(r.speed ? *r.speed : std::numeric_limits<double>::quiet_NaN());
    caps.push_back(r.capabilities.bits());
    rank.push_back(r.rank);
    enter_time.push_back(r.enter_time);
  }
  py::dict d;
  d["id"] = readonly_array(id);
  d["x"] = readonly_array(x);
  d["y"] = readonly_array(y);
  d["heading"] = readonly_array(heading);
  d["speed"] = readonly_array(speed);
  d["capabilities"] = readonly_array(caps);
  d["rank"] = readonly_array(rank);
  d["enter_time"] = readonly_array(enter_time);
  return d;
}

// the tasks as columns (docs/python.md#scenarios)
py::dict task_columns(const Scenario& s) {
  std::vector<std::int64_t> id, priority;
  std::vector<double> x, y, appear_time;
  std::vector<std::uint8_t> caps;
  for (const Task& t : s.tasks()) {
    id.push_back(t.label);
    x.push_back(t.position.x);
    y.push_back(t.position.y);
    priority.push_back(t.priority);
    caps.push_back(t.required.bits());
    appear_time.push_back(t.appear_time);
  }
  py::dict d;
  d["id"] = readonly_array(id);
  d["x"] = readonly_array(x);
  d["y"] = readonly_array(y);
  d["priority"] = readonly_array(priority);
  d["capabilities"] = readonly_array(caps);
  d["appear_time"] = readonly_array(appear_time);
  return d;
}

// a list of counts as `dta generate` reads it: "1,2,5" or a sequence of integers
std::string count_list(const py::handle& counts) {
  if (py::isinstance<py::str>(counts)) return counts.cast<std::string>();
  if (py::isinstance<py::int_>(counts)) return std::to_string(counts.cast<long long>());
  std::string out;
  for (const py::handle& c : counts) {
    if (!py::isinstance<py::int_>(c)) throw py::type_error("counts must be integers, a sequence of them or a string like \"1,2,5\"");
    out += (out.empty() ? "" : ",") + std::to_string(c.cast<long long>());
  }
  return out;
}

}  // namespace

void bind_scenarios(py::module_& m) {
  py::class_<PyScenario>(m, "Scenario",
                         "An immutable scenario (docs/model.md#scenario-files): robots that enter, tasks that\n"
                         "appear, are generated or transmitted, robots that fail; and the area. Made by\n"
                         "Scenario.load, Scenario.parse or dta.generate; `name` is what runs report as their\n"
                         "`scenario` column.")
      .def_static(
          "load",
          [](const std::string& path, std::optional<std::pair<double, double>> area) {
            return make(read_scenario_file(path, area_of(area)), path);
          },
          py::arg("path"), py::arg("area") = py::none(),
          "Reads a scenario file, as `dta run FILE` does; its name is `path` as given.\n\n"
          "area: (width, height) for a file without an `area<w,h>.` command (default 800 x 600).\n"
          "Raises ValueError with the reader's `file:line:column: ...` message on a bad file.")
      .def_static(
          "parse",
          [](const std::string& text, const std::string& name, std::optional<std::pair<double, double>> area) {
            return make(parse_scenario(text, name, area_of(area)), name);
          },
          py::arg("text"), py::arg("name") = "<string>", py::arg("area") = py::none(),
          "Parses scenario text; `name` names it in error messages and in run results.\n\n"
          "area: (width, height) for text without an `area<w,h>.` command (default 800 x 600).")
      .def(
          "to_text", [](const PyScenario& s) { return write_scenario(*s.scenario, Area{}); },
          "The canonical text form, as `dta scenario show` prints it (an `area` command first unless\n"
          "the area is the default 800 x 600).")
      .def(
          "write",
          [](const PyScenario& s, const std::string& path) { write_file_atomically(path, write_scenario(*s.scenario, Area{})); },
          py::arg("path"), "Writes the canonical text form to `path` (atomically: a temporary file renamed).")
      .def_property_readonly(
          "name", [](const PyScenario& s) { return s.name; },
          "The file as given to load, the name given to parse, or the file name `dta generate` gives\n"
          "a generated scenario (\"any_t10_r5_i007_s1.txt\").")
      .def_property_readonly(
          "area", [](const PyScenario& s) { return std::make_pair(s.scenario->area().width, s.scenario->area().height); },
          "(width, height) of the area.")
      .def_property_readonly(
          "robots", [](const PyScenario& s) { return robot_columns(*s.scenario); },
          "The robots in ascending id order, as a dict of read-only numpy arrays (pandas.DataFrame\n"
          "accepts it): id (int64, n of UAV<n>), x, y (float64, where it enters), heading (float64,\n"
          "degrees), speed (float64, NaN: the configured default), capabilities (uint8 bit set, see\n"
          "capability_names), rank (int64), enter_time (float64, cycles).")
      .def_property_readonly(
          "tasks", [](const PyScenario& s) { return task_columns(*s.scenario); },
          "The tasks in ascending id order, as a dict of read-only numpy arrays: id (int64, n of\n"
          "T<n>), x, y (float64), priority (int64, 1..5, 1 the most important), capabilities (uint8\n"
          "bit set of the required ones), appear_time (float64, cycles: when the task is introduced).")
      .def_property_readonly(
          "num_robots", [](const PyScenario& s) { return s.scenario->robots().size(); }, "The number of robots.")
      .def_property_readonly(
          "num_tasks", [](const PyScenario& s) { return s.scenario->tasks().size(); },
          "The number of tasks, all sources (the `tasks` column of a run).")
      .def(
          "__eq__", [](const PyScenario& a, const PyScenario& b) { return *a.scenario == *b.scenario; },
          py::arg("other"), "Whether two scenarios hold the same commands and area (names are not compared).")
      .def("__repr__", [](const PyScenario& s) {
        return "<dta.Scenario '" + s.name + "': " + std::to_string(s.scenario->robots().size()) + " robots, " +
               std::to_string(s.scenario->tasks().size()) + " tasks, area " + shortest_number(s.scenario->area().width) +
               "x" + shortest_number(s.scenario->area().height) + ">";
      }, "The name, the robot and task counts and the area.");

  m.def(
      "capability_names",
      [](std::uint8_t bits) { return to_file_list(CapabilitySet::from_bits(bits)); }, py::arg("bits"),
      "The capabilities of a bit set (the `capabilities` columns) as scenario files write them,\n"
      "comma separated in bit order: capability_names(0b0110000) == \"RADIATION,BOMB\".");
  std::vector<std::string> names;
  for (Capability c : kAllCapabilities) names.emplace_back(file_name(c));
  m.attr("CAPABILITIES") = py::tuple(py::cast(names));

  m.def(
      "generate",
      [](const py::object& tasks, const py::object& robots, const std::string& family, bool central, int count,
         std::uint64_t seed, std::optional<std::pair<double, double>> area) {
        GenerateFlags flags;
        flags.tasks = count_list(tasks);
        flags.robots = count_list(robots);
        flags.caps = family;
        flags.central = central;
        flags.count = count;
        flags.seed = seed;
        GeneratorOptions options = generator_options_of(flags);
        if (area) {
          options.family.area = area_of(area);
          options.validate();
        }
        py::list out;
        const CapabilityData& data = capability_data();
        for (const ScenarioKey& key : scenario_keys(options)) {
          Scenario s = generate_scenario_from_seed(key, scenario_seed(key, options.seed), data);
          out.append(py::cast(make(std::move(s), scenario_file_name(key, options.seed))));
        }
        return out;
      },
      py::arg("tasks"), py::arg("robots"), py::arg("family"), py::kw_only(), py::arg("central") = false,
      py::arg("count") = 50, py::arg("seed") = 1, py::arg("area") = py::none(),
      "The scenarios `dta generate --tasks T --robots R --family F [--central] --count N --seed S`\n"
      "writes (docs/model.md#scenario-generation), in its order (tasks, then robots, then index),\n"
      "each named by its file name; their to_text() is the files' content.\n\n"
      "tasks, robots: counts, a sequence of them or a string \"1,2,5\".\n"
      "family: BOMB (or any capability name), ANY or MULTI, case-insensitive.\n"
      "area: (width, height), default 800 x 600.");
}

}  // namespace dta::python
