#include "solvers/result_format.h"

#include <cstdint>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "model/format.h"

namespace dta::solvers {

namespace {

// the shared form of the two knapsack problems
struct Report {
  std::string problem;
  SolveStatus status = SolveStatus::Optimal;
  std::int64_t value = 0;
  std::int64_t bound = 0;
  std::string solution_name;  // "selected" (item indices) or "assignment" (knapsack per item)
  const std::vector<int>& solution;
  std::int64_t nodes = 0;
  double seconds = 0.0;
};

std::string time_line(double seconds) {
  char time[64];
  std::snprintf(time, sizeof time, "time: %.6f s\n", seconds);
  return time;
}

std::string format(const Report& r, bool json) {
  if (json) {
    nlohmann::json j;
    j["problem"] = r.problem;
    j["status"] = std::string(to_string(r.status));
    j["value"] = r.value;
    j["bound"] = r.bound;
    j[r.solution_name] = r.solution;
    j["nodes"] = r.nodes;
    j["seconds"] = r.seconds;
    return j.dump(2) + "\n";
  }
  std::ostringstream out;
  out << "problem: " << r.problem << "\n"
      << "status: " << std::string(to_string(r.status)) << "\n"
      << "value: " << r.value << "\n"
      << "bound: " << r.bound << "\n"
      << r.solution_name << ":";
  for (int v : r.solution) out << ' ' << v;
  out << "\n"
      << "nodes: " << r.nodes << "\n"
      << time_line(r.seconds);
  return out.str();
}

}  // namespace

std::string format_knapsack_result(const KnapsackResult& r, bool json) {
  return format({"kp", r.status, r.value, r.upper_bound, "selected", r.selected, r.nodes, r.seconds}, json);
}

std::string format_mkp_result(const MkpResult& r, bool json) {
  return format({"mkp", r.status, r.value, r.upper_bound, "assignment", r.assignment, r.nodes, r.seconds}, json);
}

std::string format_assignment_result(const AssignmentResult& r, bool json) {
  // an assignment exists (proven optimal, or not certified); its bound holds in exact arithmetic
  const bool assigned = r.status != SolveStatus::Infeasible;
  if (json) {
    nlohmann::json j;
    j["problem"] = "lap";
    j["status"] = std::string(to_string(r.status));
    j["value"] = assigned ? nlohmann::json(r.total_cost) : nlohmann::json(nullptr);
    j["bound"] = assigned ? nlohmann::json(r.dual_bound) : nlohmann::json(nullptr);
    j["assignment"] = r.row_to_col;
    j["seconds"] = r.seconds;
    return j.dump(2) + "\n";
  }
  std::ostringstream out;
  out << "problem: lap\nstatus: " << std::string(to_string(r.status)) << "\n";
  if (assigned) {
    out << "value: " << shortest_number(r.total_cost) << "\nbound: " << shortest_number(r.dual_bound) << "\nassignment:";
    for (int c : r.row_to_col) out << ' ' << c;
    out << "\n";
  }
  out << time_line(r.seconds);
  return out.str();
}

}  // namespace dta::solvers
