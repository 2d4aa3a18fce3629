// dta.Options, dta.run and dta.run_many: the simulator (docs/model.md#simulation) with any
// allocator of the registry, its options set in the order of `dta run` (configuration file,
// then --set, then --normalize-weights, then the run and allocator flags:
// docs/model.md#one-setting-on-every-command), and the results in the one result schema of
// `dta run` (docs/model.md#result-schema).
#include <pybind11/stl.h>

#include <cmath>
#include <optional>
#include <sstream>
#include <utility>

#include "benchmarks/result_schema.h"
#include "model/error.h"
#include "model/format.h"
#include "python/bindings.h"
#include "sim/allocator_registry.h"
#include "sim/parallel.h"
#include "sim/run.h"
#include "sim/sim_setup.h"

namespace dta::python {

namespace {

// "NAME=VALUE" as --set reads it; 17 digits read back to the same double
std::string assignment(const std::string& name, double value) { return name + "=" + number_17g(value); }

// an allocator option's value of the option's type, from a Python value
OptionValue option_value(const AllocatorOption& o, const py::handle& value) {
  const std::string flag = "allocator option '" + std::string(o.flag) + "'";
  switch (o.type) {
    case OptionType::Integer:
      if (!py::isinstance<py::int_>(value) || py::isinstance<py::bool_>(value)) throw py::type_error(flag + " takes an integer");
      return value.cast<int>();
    case OptionType::Real:
      if (!py::isinstance<py::int_>(value) && !py::isinstance<py::float_>(value)) throw py::type_error(flag + " takes a number");
      return value.cast<double>();
    case OptionType::Name:
      if (!py::isinstance<py::str>(value)) throw py::type_error(flag + " takes a name (a string)");
      return value.cast<std::string>();
  }
  throw py::type_error(flag + ": unknown type");
}

// sets one allocator option by its flag ("auction-period"; "auction_period" too), as `dta run
// --auction-period` does
void set_allocator_option(SimOptions& options, std::string flag, const py::handle& value) {
  for (char& c : flag) {
    if (c == '_') c = '-';
  }
  if (flag.rfind("--", 0) == 0) flag.erase(0, 2);
  std::string known;
  for (const AllocatorInfo& a : allocators()) {
    for (const AllocatorOption& o : a.options) {
      known += (known.empty() ? "" : ", ") + std::string(o.flag);
      if (o.flag != flag) continue;
      try {
        o.set(options, option_value(o, value));
      } catch (const Error& e) {
        throw Error("--" + flag + ": " + e.what());
      }
      return;
    }
  }
  throw Error("unknown allocator option '" + flag + "' (valid: " + known + ")");
}

PyOptions make_options(const std::optional<std::string>& config, const std::optional<py::dict>& sets,
                       const std::optional<std::vector<double>>& weights, std::optional<double> m,
                       std::optional<double> s, std::optional<double> d_max, bool normalize_weights,
                       std::optional<int> max_cycles, std::optional<double> endurance,
                       std::optional<double> message_loss, bool private_transmissions, bool early_stop,
                       std::optional<double> comm_range, std::optional<double> central_range,
                       const std::optional<py::dict>& allocator_options) {
  SimSetupFlags flags;
  if (config) flags.config = *config;
  if (sets) {
    for (const auto& [name, value] : *sets) {
      if (!py::isinstance<py::int_>(value) && !py::isinstance<py::float_>(value)) {
        throw py::type_error("set: the value of '" + py::str(name).cast<std::string>() + "' must be a number");
      }
      flags.sets.push_back(assignment(py::str(name).cast<std::string>(), value.cast<double>()));
    }
  }
  if (weights) {
    if (weights->size() != 4) throw py::value_error("weights: expected 4 numbers (w_d, w_p, w_s, w_r), got " + std::to_string(weights->size()));
    const char* names[] = {"w_d", "w_p", "w_s", "w_r"};
    for (std::size_t i = 0; i < 4; ++i) flags.sets.push_back(assignment(names[i], (*weights)[i]));
  }
  if (m) flags.sets.push_back(assignment("m", *m));
  if (s) flags.sets.push_back(assignment("s", *s));
  if (d_max) flags.sets.push_back(assignment("d_max", *d_max));
  flags.normalize_weights = normalize_weights;
  flags.max_cycles = max_cycles;
  flags.endurance = endurance;
  flags.message_loss = message_loss;
  flags.private_transmissions = private_transmissions;
  flags.no_early_stop = !early_stop;
  std::ostringstream notes;
  SimSetup setup = read_sim_setup(flags, notes);
  if (!notes.str().empty()) {
    if (PyErr_WarnEx(PyExc_UserWarning, notes.str().c_str(), 1) != 0) throw py::error_already_set();
  }
  if (comm_range) setup.options.comm_range = *comm_range;
  if (central_range) setup.options.central_range = *central_range;
  if (allocator_options) {
    for (const auto& [name, value] : *allocator_options) {
      set_allocator_option(setup.options, py::str(name).cast<std::string>(), value);
    }
  }
  setup.options.validate();
  return PyOptions{setup.options};
}

// the options of a run call: `options`, or Options(**kwargs), not both
SimOptions options_of(const std::optional<PyOptions>& options, const py::kwargs& kwargs) {
  if (options && !kwargs.empty()) throw py::type_error("give either options or keyword options, not both");
  if (options) return options->options;
  py::object made = py::type::of<PyOptions>()(**kwargs);
  return made.cast<PyOptions>().options;
}

// the optional ints of the records: -1 for none
template <typename T>
std::int64_t or_minus_one(const std::optional<T>& v) {
  return v ? static_cast<std::int64_t>(*v) : -1;
}

}  // namespace

// one run in the result schema: the key and metric columns of its CSV row, then its task and
// robot records (files' ids) as columns, as `dta run --format json` writes them
py::dict result_dict(const PyScenario& ps, const std::string& label, std::uint64_t seed,
                     const RunResult& r) {
  const Scenario& s = *ps.scenario;
  py::dict d;
  d["scenario"] = ps.name;
  d["allocator"] = label;
  d["run_seed"] = seed;
  d["tasks"] = s.tasks().size();
  d["robots"] = s.robots().size();
  const std::vector<MetricColumn> columns = run_metric_columns();
  const std::vector<std::optional<double>> values = run_metric_values(r);
  for (std::size_t c = 0; c < columns.size(); ++c) {
    d[py::str(columns[c].name)] = values[c] ? py::object(py::float_(*values[c])) : py::object(py::none());
  }
  std::vector<std::int64_t> id, priority, appear_cycle, start_cycle, completion_cycle, completed_by;
  std::vector<double> appear_time, distance;
  for (const TaskRecord& t : r.tasks) {
    id.push_back(s.task(t.id).label);
    priority.push_back(t.priority);
    appear_time.push_back(t.appear_time);
    appear_cycle.push_back(or_minus_one(t.appear_cycle));
    start_cycle.push_back(or_minus_one(t.start_cycle));
    completion_cycle.push_back(or_minus_one(t.completion_cycle));
    completed_by.push_back(t.completed_by ? s.robot(*t.completed_by).label : -1);
    distance.push_back(t.distance);
  }
  py::dict tasks;
  tasks["id"] = readonly_array(id);
  tasks["priority"] = readonly_array(priority);
  tasks["appear_time"] = readonly_array(appear_time);
  tasks["appear_cycle"] = readonly_array(appear_cycle);
  tasks["start_cycle"] = readonly_array(start_cycle);
  tasks["completion_cycle"] = readonly_array(completion_cycle);
  tasks["completed_by"] = readonly_array(completed_by);
  tasks["distance"] = readonly_array(distance);
  d["task_records"] = tasks;
  std::vector<std::int64_t> rid, tasks_completed;
  std::vector<bool> entered, failed;
  std::vector<double> distance_moved, energy_left;
  for (const RobotRecord& rr : r.robots) {
    rid.push_back(s.robot(rr.id).label);
    entered.push_back(rr.entered);
    distance_moved.push_back(rr.distance_moved);
    energy_left.push_back(rr.energy_left);
    tasks_completed.push_back(rr.tasks_completed);
    failed.push_back(rr.failed);
  }
  const auto bools = [](const std::vector<bool>& v) {
    py::array_t<bool> out(static_cast<py::ssize_t>(v.size()));
    for (std::size_t i = 0; i < v.size(); ++i) out.mutable_data()[i] = v[i];
    out.attr("setflags")(py::arg("write") = false);
    return out;
  };
  py::dict robots;
  robots["id"] = readonly_array(rid);
  robots["entered"] = bools(entered);
  robots["distance_moved"] = readonly_array(distance_moved);
  robots["energy_left"] = readonly_array(energy_left);
  robots["tasks_completed"] = readonly_array(tasks_completed);
  robots["failed"] = bools(failed);
  d["robot_records"] = robots;
  return d;
}

namespace {

py::dict result_dict(const PyScenario& ps, AllocatorKind kind, std::uint64_t seed,
                     const RunResult& r) {
  return result_dict(ps, std::string(allocator_info(kind).label), seed, r);
}

constexpr const char* kOptionsDoc =
    "The simulator's options for runs, set in the order of `dta run`\n"
    "(docs/model.md#one-setting-on-every-command): the configuration file, then `set` (the --set\n"
    "assignments, in order), then weights, m, s, d_max (as --set w_d=.. w_p=.. w_s=.. w_r=.., m=..,\n"
    "s=.., d_max=..), then normalize_weights, then the run options and the allocators' own options.\n"
    "Validated when made: a bad value raises ValueError with the program's message.\n\n"
    "config: a study configuration file (docs/model.md#configuration-files); its area and\n"
    "  allocator and scenario lists do not apply here (give the area to Scenario.load).\n"
    "set: {name: number} for w_d, w_p, w_s, w_r, m, s, d_max, cnp_period.\n"
    "weights: (w_d, w_p, w_s, w_r); m, s: the sigmoid's midpoint and spread; d_max: D_max.\n"
    "max_cycles, endurance, message_loss, private_transmissions, early_stop (False: as\n"
    "  --no-early-stop), comm_range, central_range (None: unlimited): the flags of `dta run`.\n"
    "allocator_options: {flag: value} of the allocators' own flags, e.g. {\"auction-period\": 4}\n"
    "  (underscores may stand for hyphens; see allocator_names).";

constexpr const char* kRunDoc =
    "Runs `scenario` with one allocator (by name or alias, as `dta run --allocator` reads it:\n"
    "\"uf\", \"cnp\", \"UtilityMobileRobot\", ...) and returns its result in the schema of `dta run`\n"
    "(docs/model.md#result-schema): a dict whose first keys are run_columns() -- scenario (the\n"
    "scenario's name), allocator (the label, \"UF\"), run_seed, tasks, robots, then every metric as\n"
    "a float (None: undefined, an empty CSV field) -- and then task_records and robot_records, dicts\n"
    "of read-only numpy arrays (docs/python.md#runs; -1 stands for none in the int64 columns).\n\n"
    "options: an Options, or its keyword arguments given here directly (not both).\n"
    "run_seed: the run's seed (docs/model.md#seed-streams), as --run-seed.\n"
    "Raises ValueError on an unknown allocator or bad options.\n\n"
    "allocator may also be an instance of a dta.Allocator subclass: its decide(view) makes every\n"
    "robot's decision, with the GIL held (docs/python.md#writing-an-allocator-in-python); its\n"
    "`name` attribute (default: the class name) fills the allocator column. An exception in it\n"
    "raises dta.AllocatorError naming the scenario, allocator, robot and cycle (the original as\n"
    "its __cause__); a bad decision raises ValueError or TypeError.";

constexpr const char* kRunManyDoc =
    "Runs every (scenario, allocator) pair of `jobs` with the same options and run seed on\n"
    "`threads` worker threads (0: one per core) with the GIL released, as `dta run --threads` does,\n"
    "and returns the results in job order, each as run() returns it; the results do not depend on\n"
    "the thread count.\n\n"
    "options: an Options, or its keyword arguments given here directly (not both).";

}  // namespace

void bind_runs(py::module_& m) {
  py::class_<PyOptions>(m, "Options", kOptionsDoc)
      .def(py::init(&make_options), py::kw_only(), py::arg("config") = py::none(), py::arg("set") = py::none(),
           py::arg("weights") = py::none(), py::arg("m") = py::none(), py::arg("s") = py::none(),
           py::arg("d_max") = py::none(), py::arg("normalize_weights") = false, py::arg("max_cycles") = py::none(),
           py::arg("endurance") = py::none(), py::arg("message_loss") = py::none(),
           py::arg("private_transmissions") = false, py::arg("early_stop") = true, py::arg("comm_range") = py::none(),
           py::arg("central_range") = py::none(), py::arg("allocator_options") = py::none(), kOptionsDoc)
      .def_property_readonly(
          "weights",
          [](const PyOptions& o) {
            const UtilityWeights& w = o.options.utility.weights;
            return py::make_tuple(w.proximity, w.priority, w.suitability, w.rarity);
          },
          "(w_d, w_p, w_s, w_r): the utility function's weights (docs/model.md#utility-function).")
      .def_property_readonly(
          "m", [](const PyOptions& o) { return o.options.utility.sigmoid_m; }, "m: the sigmoid's midpoint offset.")
      .def_property_readonly(
          "s", [](const PyOptions& o) { return o.options.utility.sigmoid_s; }, "s: the sigmoid's spread.")
      .def_property_readonly(
          "proximity",
          [](const PyOptions& o) { return std::string(to_string(o.options.utility.proximity)); },
          "The proximity term D(d): \"sigmoid\" or \"linear\" (docs/model.md#utility-function).")
      .def_property_readonly(
          "d_max", [](const PyOptions& o) { return o.options.utility.d_max; }, "D_max: the farthest a robot responds to a task.")
      .def_property_readonly(
          "max_cycles", [](const PyOptions& o) { return o.options.max_cycles; }, "Cycles simulated: 0 .. max_cycles - 1.")
      .def_property_readonly(
          "endurance", [](const PyOptions& o) { return o.options.endurance; }, "E: every robot's travel budget.")
      .def_property_readonly(
          "message_loss", [](const PyOptions& o) { return o.options.message_loss; },
          "The probability that one delivery is dropped.")
      .def_property_readonly(
          "early_stop", [](const PyOptions& o) { return o.options.early_stop; },
          "Whether cycles that provably change nothing are skipped (docs/model.md#ending-a-run).")
      .def_property_readonly(
          "comm_range", [](const PyOptions& o) { return o.options.comm_range; },
          "Robot-to-robot delivery radius (inf: unlimited).")
      .def_property_readonly(
          "central_range", [](const PyOptions& o) { return o.options.central_range; },
          "Delivery radius around the area's centre for the central parties (inf: unlimited).")
      .def("__repr__", [](const PyOptions& o) {
        const UtilityWeights& w = o.options.utility.weights;
        return "<dta.Options weights=(" + shortest_number(w.proximity) + ", " + shortest_number(w.priority) + ", " +
               shortest_number(w.suitability) + ", " + shortest_number(w.rarity) + ") m=" +
               shortest_number(o.options.utility.sigmoid_m) + " s=" + shortest_number(o.options.utility.sigmoid_s) +
               " max_cycles=" + std::to_string(o.options.max_cycles) + " endurance=" +
               shortest_number(o.options.endurance) + ">";
      }, "The utility parameters, the horizon and the endurance.");

  m.def(
      "run",
      [](const PyScenario& scenario, const py::object& allocator, std::optional<PyOptions> options,
         std::uint64_t run_seed, const py::kwargs& kwargs) {
        if (!py::isinstance<py::str>(allocator)) {
          const py::object base = py::module_::import("dta").attr("Allocator");
          if (py::isinstance<py::type>(allocator) &&
              PyObject_IsSubclass(allocator.ptr(), base.ptr()) == 1) {
            const std::string cls = py::str(allocator.attr("__name__")).cast<std::string>();
            throw py::type_error("run: allocator is the class " + cls + "; pass an instance, " +
                                 cls + "()");
          }
          if (!py::isinstance(allocator, base)) {
            throw py::type_error(
                "run: allocator must be a name (str) or a dta.Allocator instance, not " +
                py::str(py::type::of(allocator).attr("__name__")).cast<std::string>());
          }
          const PyOptions o{options_of(options, kwargs)};
          return run_python_allocator(scenario, allocator, o, run_seed);
        }
        const AllocatorKind kind = parse_allocator(allocator.cast<std::string>());
        const SimOptions o = options_of(options, kwargs);
        RunResult r;
        {
          py::gil_scoped_release release;
          r = run(*scenario.scenario, capability_data(), kind, o, run_seed);
        }
        return result_dict(scenario, kind, run_seed, r);
      },
      py::arg("scenario"), py::arg("allocator") = "uf", py::arg("options") = py::none(), py::kw_only(),
      py::arg("run_seed") = 1, kRunDoc);

  m.def(
      "run_many",
      [](const std::vector<std::pair<PyScenario, py::object>>& jobs, std::optional<PyOptions> options,
         std::uint64_t run_seed, int threads, const py::kwargs& kwargs) {
        std::vector<AllocatorKind> kinds;
        for (const auto& job : jobs) {
          // a Python allocator needs the GIL, which the workers run without
          if (!py::isinstance<py::str>(job.second)) {
            throw py::type_error(
                "run_many: allocators are given by name (str), not " +
                py::str(py::type::of(job.second).attr("__name__")).cast<std::string>() +
                "; run a dta.Allocator with dta.run");
          }
          kinds.push_back(parse_allocator(job.second.cast<std::string>()));
        }
        const SimOptions o = options_of(options, kwargs);
        const CapabilityData& data = capability_data();
        std::vector<RunResult> results(jobs.size());
        {
          // every job writes only its own slot, so the thread count does not change the results
          py::gil_scoped_release release;
          parallel_for(jobs.size(), threads, [&](std::size_t j) {
            results[j] = run(*jobs[j].first.scenario, data, kinds[j], o, run_seed);
          });
        }
        py::list out;
        for (std::size_t j = 0; j < jobs.size(); ++j) out.append(result_dict(jobs[j].first, kinds[j], run_seed, results[j]));
        return out;
      },
      py::arg("jobs"), py::arg("options") = py::none(), py::kw_only(), py::arg("run_seed") = 1,
      py::arg("threads") = 0, kRunManyDoc);

  m.def(
      "run_columns",
      [] {
        std::vector<std::string> names(kRunKeyColumns.begin(), kRunKeyColumns.end());
        for (const MetricColumn& c : run_metric_columns()) names.push_back(c.name);
        return names;
      },
      "The columns of `dta run --format csv` in order (docs/model.md#result-schema): the key columns\n"
      "scenario, allocator, run_seed, tasks, robots, then the metrics; the first keys of run()'s dict.");

  m.def(
      "allocator_names",
      [] {
        py::dict out;
        for (const AllocatorInfo& a : allocators()) {
          py::dict info;
          info["label"] = std::string(a.label);
          info["aliases"] = py::cast(std::vector<std::string>(a.aliases.begin(), a.aliases.end()));
          info["description"] = std::string(a.description);
          info["reference"] = std::string(a.reference);
          std::vector<std::string> flags;
          for (const AllocatorOption& o : a.options) flags.emplace_back(o.flag);
          info["options"] = flags;
          out[py::str(std::string(a.name))] = info;
        }
        return out;
      },
      "Every allocator run() accepts, by name (\"uf\", ...), in the registry's order: its label, aliases,\n"
      "one-line description, the docs/model.md section describing it and its own option flags.");
}

}  // namespace dta::python
