// dta.Allocator: allocators written in Python, run by the simulator as robot policies
// (docs/model.md#robot-policies, docs/python.md#writing-an-allocator-in-python). Every decision
// calls the instance's decide(view) with the GIL held; ids in and out are the file's numbers
// (UAV<n>, T<n>), as everywhere in the module.
#include <pybind11/eval.h>
#include <pybind11/stl.h>

#include <string>
#include <utility>
#include <vector>

#include "model/error.h"
#include "python/bindings.h"
#include "sim/robot_policy.h"

namespace dta::python {

namespace {

std::string party_name(Party p) {
  switch (p) {
    case Party::Robot:
      return "robot";
    case Party::AllRobots:
      return "all_robots";
    case Party::Broadcaster:
      return "broadcaster";
    case Party::Contractor:
      return "contractor";
    case Party::Oracle:
      return "oracle";
    case Party::User:
      return "user";
    case Party::Planner:
      return "planner";
  }
  return "?";
}

// the names of the message types a decision may send (docs/model.md#robot-policies)
const std::vector<std::pair<std::string, MessageType>>& sendable_types() {
  static const std::vector<std::pair<std::string, MessageType>> t = {
      {"task_announce", MessageType::TaskAnnounce},
      {"task_completed", MessageType::TaskCompleted},
      {"bid", MessageType::Bid},
      {"intent", MessageType::Intent},
  };
  return t;
}

// an integer (int, numpy integer: anything with __index__) that is not a bool, or nullopt
std::optional<std::int64_t> as_index(const py::handle& h) {
  if (py::isinstance<py::bool_>(h) || !PyIndex_Check(h.ptr())) return std::nullopt;
  return py::int_(py::reinterpret_borrow<py::object>(h)).cast<std::int64_t>();
}

std::string type_name(const py::handle& h) {
  return py::str(py::type::of(h).attr("__name__")).cast<std::string>();
}

class PyPolicy final : public RobotPolicy {
 public:
  PyPolicy(const PyScenario& scenario, py::object allocator, std::string label)
      : scenario_(*scenario.scenario),
        allocator_(std::move(allocator)),
        decide_(allocator_.attr("decide")),
        context_("dta.run: allocator '" + label + "' on scenario '" + scenario.name + "'") {
    neighbours_ = py::bool_(py::getattr(allocator_, "neighbours", py::bool_(false))).cast<bool>();
    for (const char* s : {"active", "completed", "gone"}) status_.push_back(py::str(s));
    cache_.resize(scenario_.robots().size());
    const py::module_ dta = py::module_::import("dta");
    view_task_ = dta.attr("ViewTask");
    view_message_ = dta.attr("ViewMessage");
    robot_view_ = dta.attr("RobotView");
    for (int t = 0; t < kMessageTypeCount; ++t)
      type_names_.push_back(py::str(std::string(to_string(MessageType(t)))));
  }

  bool wants_neighbours() const override { return neighbours_; }

  PolicyDecision decide(const PolicyView& v) override {
    robot_ = v.robot;
    cycle_ = v.self.cycle;
    const py::object view = make_view(v);
    py::object result;
    try {
      result = decide_(view);
    } catch (...) {
      view.attr("_open") = false;
      throw;
    }
    view.attr("_open") = false;
    PolicyDecision d;
    for (const py::handle m : py::list(view.attr("_sent"))) {
      d.messages.push_back(message(v, py::reinterpret_borrow<py::tuple>(m)));
    }
    if (result.is_none()) return d;
    const std::optional<std::int64_t> label = as_index(result);
    if (!label) {
      throw py::type_error(where() + "decide() returned a " + type_name(result) +
                           ", not a task number (int) or None");
    }
    const std::optional<TaskId> id = scenario_.find_task(*label);
    const PolicyTask* known = id ? find(v, *id) : nullptr;
    if (known == nullptr || known->status != PolicyTaskStatus::Active) {
      std::string active;
      for (const PolicyTask& t : v.tasks) {
        if (t.status == PolicyTaskStatus::Active) {
          active += (active.empty() ? "" : ", ") + std::to_string(scenario_.task(t.info.id).label);
        }
      }
      throw py::value_error(where() + "decide() returned task " + std::to_string(*label) +
                            ", which is not an active task of its view (active: " +
                            (active.empty() ? "none" : active) + ")");
    }
    d.target = *id;
    return d;
  }

  // one (type, task, to, value) of view.send, checked against the view it was sent from
  PolicySend message(const PolicyView& v, const py::tuple& m) const {
    const py::object type = m[0], task = m[1], to = m[2], value = m[3];
    if (!py::isinstance<py::str>(type))
      throw py::type_error(where() + "send: type must be a str, not a " + type_name(type));
    std::optional<MessageType> t;
    std::string names;
    for (const auto& [name, kind] : sendable_types()) {
      names += (names.empty() ? "" : ", ") + name;
      if (name == type.cast<std::string>()) t = kind;
    }
    if (!t) {
      throw py::value_error(where() + "send: unknown message type '" + type.cast<std::string>() +
                            "' (valid: " + names + ")");
    }
    const std::optional<std::int64_t> task_label = as_index(task);
    if (!task_label)
      throw py::type_error(where() + "send: task must be a task number (int), not a " +
                           type_name(task));
    const std::optional<TaskId> task_id = scenario_.find_task(*task_label);
    if (!task_id || find(v, *task_id) == nullptr) {
      throw py::value_error(where() + "send: task " + std::to_string(*task_label) +
                            " is not in its view");
    }
    if (py::isinstance<py::bool_>(value) ||
        !(PyFloat_Check(value.ptr()) || PyIndex_Check(value.ptr()))) {
      throw py::type_error(where() + "send: value must be a number, not a " + type_name(value));
    }
    PolicySend s{*t, std::nullopt, *task_id, py::float_(value).cast<double>()};
    if (!to.is_none()) {
      const std::optional<std::int64_t> robot_label = as_index(to);
      if (!robot_label)
        throw py::type_error(where() + "send: to must be a robot number (int) or None, not a " +
                             type_name(to));
      const std::optional<RobotId> robot_id = scenario_.find_robot(*robot_label);
      if (!robot_id || *robot_id == robot_) {
        throw py::value_error(where() + "send: to = " + std::to_string(*robot_label) +
                              " is not another robot of the scenario");
      }
      s.to = *robot_id;
    }
    return s;
  }

  const std::string& context() const { return context_; }
  // "dta.run: allocator 'X' on scenario 'Y': robot UAV<n> at cycle C: "
  std::string where() const {
    return context_ + ": robot " + std::to_string(scenario_.robot(robot_).label) + " at cycle " +
           std::to_string(cycle_) + ": ";
  }

 private:
  static const PolicyTask* find(const PolicyView& v, TaskId id) {
    auto it = std::lower_bound(v.tasks.begin(), v.tasks.end(), id,
                               [](const PolicyTask& t, TaskId x) { return t.info.id < x; });
    return it != v.tasks.end() && it->info.id == id ? &*it : nullptr;
  }

  // a dta.RobotView of v; its ViewTasks are reused while their status and claim stay the same
  py::object make_view(const PolicyView& v) {
    std::vector<Cached>& cache = cache_[static_cast<std::size_t>(v.robot.value)];
    if (cache.size() != v.tasks.size()) {
      // tasks heard of since the last view: merged in by id (a view's list only grows)
      std::vector<Cached> next;
      next.reserve(v.tasks.size());
      std::size_t j = 0;
      for (const PolicyTask& t : v.tasks) {
        if (j < cache.size() && cache[j].id == t.info.id) {
          next.push_back(std::move(cache[j++]));
        } else {
          next.push_back(Cached{t.info.id, t.status, t.claimed_by, py::object()});
        }
      }
      cache = std::move(next);
    }
    py::list tasks(v.tasks.size());
    py::list active;
    for (std::size_t i = 0; i < v.tasks.size(); ++i) {
      const PolicyTask& t = v.tasks[i];
      Cached& c = cache[i];
      if (!c.object || c.status != t.status || c.claimed_by != t.claimed_by) {
        c.status = t.status;
        c.claimed_by = t.claimed_by;
        c.object =
            view_task_(scenario_.task(t.info.id).label, t.info.position.x, t.info.position.y,
                       t.info.priority, t.info.required.bits(), t.info.appear_time, t.suitable,
                       status_[static_cast<std::size_t>(t.status)],
                       t.claimed_by ? py::object(py::int_(scenario_.robot(*t.claimed_by).label))
                                    : py::object(py::none()));
      }
      PyList_SET_ITEM(tasks.ptr(), static_cast<py::ssize_t>(i), c.object.inc_ref().ptr());
      if (t.status == PolicyTaskStatus::Active) active.append(c.object);
    }
    py::list inbox;
    for (const PolicyMessage& m : v.inbox) {
      inbox.append(view_message_(
          type_names_[static_cast<std::size_t>(index_of(m.type))],
          m.from.party == Party::Robot ? py::object(py::int_(scenario_.robot(m.from.robot).label))
                                       : py::object(py::str(party_name(m.from.party))),
          m.task.value >= 0 ? py::object(py::int_(scenario_.task(m.task).label))
                            : py::object(py::none()),
          m.value));
    }
    py::list neighbours;
    for (RobotId r : v.self.neighbours) neighbours.append(py::int_(scenario_.robot(r).label));
    return robot_view_(
        scenario_.robot(v.robot).label, v.self.cycle, v.self.position.x, v.self.position.y,
        v.self.energy, v.self.speed, v.capabilities.bits(),
        v.target ? py::object(py::int_(scenario_.task(*v.target).label)) : py::object(py::none()),
        tasks, active, inbox, neighbours);
  }

  const Scenario& scenario_;
  py::object allocator_;
  py::object decide_;
  std::string context_;
  bool neighbours_ = false;
  // one robot's last view of a task, to reuse its ViewTask while status and claim are the same
  struct Cached {
    TaskId id;
    PolicyTaskStatus status = PolicyTaskStatus::Active;
    std::optional<RobotId> claimed_by;
    py::object object;
  };
  std::vector<std::vector<Cached>> cache_;  // by robot, sorted by task id
  py::object view_task_;                    // dta.ViewTask
  py::object view_message_;                 // dta.ViewMessage
  py::object robot_view_;                   // dta.RobotView
  std::vector<py::object> status_;          // by PolicyTaskStatus
  std::vector<py::object> type_names_;      // by MessageType
  RobotId robot_;                           // the decision being made
  int cycle_ = 0;
};

// the allocator's `name`, else its class name
std::string label_of(const py::object& allocator) {
  const py::object name = py::getattr(allocator, "name", py::none());
  if (name.is_none()) return type_name(allocator);
  if (!py::isinstance<py::str>(name)) {
    throw py::type_error("dta.run: the allocator's name must be a str, not a " + type_name(name));
  }
  return name.cast<std::string>();
}

// what start(run) is told
struct PyRunInfo {
  PyScenario scenario;
  PyOptions options;
  std::uint64_t run_seed = 0;
};

py::array_t<double> suitability_table() {
  const CapabilityData& data = capability_data();
  py::array_t<double> out({kCapabilityCount, kCapabilityCount});
  for (int r = 0; r < kCapabilityCount; ++r) {
    for (int t = 0; t < kCapabilityCount; ++t) {
      out.mutable_at(r, t) = data.suitability(kAllCapabilities[static_cast<std::size_t>(r)],
                                              kAllCapabilities[static_cast<std::size_t>(t)]);
    }
  }
  out.attr("setflags")(py::arg("write") = false);
  return out;
}

py::array_t<double> rarity_table() {
  std::vector<double> r;
  for (Capability c : kAllCapabilities) r.push_back(capability_data().rarity(c));
  return readonly_array(r);
}

constexpr const char* kAllocatorSource = R"(
class Allocator:
    """Base class of allocators written in Python (docs/python.md#writing-an-allocator-in-python).

    Subclass it and define decide(view); pass an instance to dta.run(scenario, allocator=...).
    The simulator runs it as it runs the built-in allocators (docs/model.md#robot-policies): the
    broadcaster announces tasks, robots tell completions, messages are counted; the subclass
    only chooses each robot's target, and may send messages with view.send. One instance makes
    every robot's decisions of a run, in cycle order and then robot id order, with the GIL held.

    Optional class attributes: `name` (str), the result's allocator column (default: the class
    name); `neighbours` (bool), whether views list the working robots within comm range.
    """

    def start(self, run):
        """Called once before a run with a dta.RunInfo (scenario, options, run_seed, suitability,
        rarity); the default does nothing."""

    def decide(self, view):
        """The decision of robot view.robot at cycle view.cycle (a dta.RobotView): return the
        number of an active task of view.tasks to pursue, or None to stay still."""
        raise NotImplementedError(type(self).__name__ + ".decide(view) is not defined")

class RobotView:
    """What one decision sees (docs/model.md#robot-policies): the deciding robot's own state, the
    tasks it heard of and the messages delivered to it since its previous decision."""

    __slots__ = {
        "robot": "The deciding robot's number (UAV<n>).",
        "cycle": "The current cycle.",
        "x": "The robot's position.",
        "y": "The robot's position.",
        "energy": "The distance it may still travel.",
        "speed": "Its distance per cycle.",
        "capabilities": "What it carries, as capability bits.",
        "target": "The task it pursued after its previous decision, or None.",
        "tasks": "Every task it heard of (dta.ViewTask), by number, whatever its status.",
        "active": "The tasks of `tasks` whose status is 'active' (the same objects), by number.",
        "inbox": "The messages (dta.ViewMessage) delivered since its previous decision, in order.",
        "neighbours": "The working robots within comm range, if the allocator sets `neighbours`.",
        "_sent": "The messages of send(), delivered when the decision returns.",
        "_open": "Whether the decision is still running.",
    }

    def __init__(self, robot, cycle, x, y, energy, speed, capabilities, target, tasks, active,
                 inbox, neighbours):
        """Made by the simulator for each decision."""
        self.robot, self.cycle, self.x, self.y = robot, cycle, x, y
        self.energy, self.speed, self.capabilities = energy, speed, capabilities
        self.target = target
        self.tasks, self.active, self.inbox, self.neighbours = tasks, active, inbox, neighbours
        self._sent, self._open = [], True

    def send(self, type, task, to=None, value=0.0):
        """Sends a message when the decision returns: type 'task_announce', 'task_completed',
        'bid' or 'intent', about task number `task` of the view, to robot number `to` (None: every
        other robot present), carrying the number `value`. Counted and delivered as every message
        (docs/model.md#messages); a bad one raises ValueError or TypeError when the decision
        returns."""
        if not self._open:
            raise ValueError("RobotView.send: this view's decision is over")
        self._sent.append((type, task, to, value))

    def __repr__(self):
        """The robot and the cycle."""
        return f"<dta.RobotView robot {self.robot} cycle {self.cycle}>"


class ViewTask:
    """A task as the deciding robot knows it (docs/model.md#robot-policies). The objects of one
    robot's views are shared from decision to decision while the task's status and claim stay
    the same; treat them as read-only."""

    __slots__ = {
        "id": "The task's number (T<n>).",
        "x": "Its position.",
        "y": "Its position.",
        "priority": "1..5, 1 the most important.",
        "capabilities": "What it requires, as capability bits (dta.capability_names names them).",
        "appear_time": "When it appeared (cycles).",
        "suitable": "Whether the robot suits it: S(a,t) > 0 (docs/model.md#suitability).",
        "status": "'active'; 'completed' (it completed it or heard so); 'gone' (found absent).",
        "claimed_by": "The robot whose latest intent message named it, or None.",
    }

    def __init__(self, id, x, y, priority, capabilities, appear_time, suitable, status, claimed_by):
        """Made by the simulator for each view."""
        self.id, self.x, self.y, self.priority = id, x, y, priority
        self.capabilities, self.appear_time, self.suitable = capabilities, appear_time, suitable
        self.status, self.claimed_by = status, claimed_by

    def __repr__(self):
        """The task's number and status."""
        return f"<dta.ViewTask {self.id} {self.status}>"


class ViewMessage:
    """A message delivered to the deciding robot since its previous decision."""

    __slots__ = {
        "type": "Its type: 'task_announce', 'intent', ... (docs/model.md#messages).",
        "sender": "The sending robot's number, or the central party's name ('broadcaster', ...).",
        "task": "The task it is about, or None.",
        "value": "Its number: a bid's utility, an intent's arrival, or what the sender put.",
    }

    def __init__(self, type, sender, task, value):
        """Made by the simulator for each delivery."""
        self.type, self.sender, self.task, self.value = type, sender, task, value

    def __repr__(self):
        """The message's type, sender and task."""
        return f"<dta.ViewMessage {self.type} from {self.sender} about {self.task}>"
)";

}  // namespace

py::dict run_python_allocator(const PyScenario& scenario, const py::object& allocator,
                              const PyOptions& options, std::uint64_t seed) {
  const std::string label = label_of(allocator);
  PyPolicy policy(scenario, allocator, label);
  const py::object error = py::module_::import("dta").attr("AllocatorError");
  try {
    allocator.attr("start")(py::cast(PyRunInfo{scenario, options, seed}));
  } catch (py::error_already_set& e) {
    py::raise_from(e, error.ptr(), (policy.context() + ": start: " + e.what()).c_str());
    throw py::error_already_set();
  }
  RunResult r;
  try {
    r = run_policy(*scenario.scenario, capability_data(), policy, options.options, seed);
  } catch (py::error_already_set& e) {
    // an exception of the allocator's own code: named with the run, the original as the cause
    py::raise_from(e, error.ptr(), (policy.where() + e.what()).c_str());
    throw py::error_already_set();
  }
  return result_dict(scenario, label, seed, r);
}

void bind_allocators(py::module_& m) {
  py::dict scope;
  scope["__name__"] = "dta";
  py::exec(kAllocatorSource, scope);
  for (const char* name : {"Allocator", "RobotView", "ViewTask", "ViewMessage"})
    m.attr(name) = scope[name];
  py::object error = py::reinterpret_steal<py::object>(PyErr_NewExceptionWithDoc(
      "dta.AllocatorError",
      "An exception raised by a dta.Allocator's own code during dta.run: the message "
      "names the scenario, the allocator, the robot and the cycle; __cause__ is the "
      "original exception.",
      PyExc_RuntimeError, nullptr));
  m.attr("AllocatorError") = error;

  py::class_<PyRunInfo>(m, "RunInfo",
                        "What Allocator.start(run) is told about the run about to start.")
      .def_property_readonly(
          "scenario", [](const PyRunInfo& r) { return r.scenario; }, "The dta.Scenario being run.")
      .def_property_readonly(
          "options", [](const PyRunInfo& r) { return r.options; },
          "The run's dta.Options (weights, m, s, d_max, proximity, endurance, ...).")
      .def_readonly("run_seed", &PyRunInfo::run_seed, "The run's seed.")
      .def_property_readonly(
          "suitability", [](const PyRunInfo&) { return suitability_table(); },
          "S[robot capability][task capability], a 7 x 7 read-only array in the bit order of\n"
          "dta.CAPABILITIES (docs/model.md#suitability).")
      .def_property_readonly(
          "rarity", [](const PyRunInfo&) { return rarity_table(); },
          "The rarity r_c of each capability in the bit order of dta.CAPABILITIES\n"
          "(docs/model.md#survey-and-rarity).");
}

}  // namespace dta::python
