#include "benchmarks/result_schema.h"

#include <charconv>

#include "model/error.h"
#include "model/format.h"
#include "sim/run.h"

namespace dta {

namespace {


}  // namespace

// docs/model.md#result-schema: the headline metrics in the order of the bench tables, then the
// counts, then the deliveries per message type
std::vector<MetricColumn> run_metric_columns() {
  std::vector<MetricColumn> c = {
      {"reactivity", "reactivity (cycles)", 1, true},
      {"pct_complete", "% complete", 1, false},
      {"distance_per_task", "distance per completed task", 1, true},
      {"fleet_distance_per_task", "fleet distance per task", 1, true},
      {"utility_achieved", "utility achieved", 4, true},
      {"messages", "communications", 1, false},
      {"fairness", "fairness", 3, false},
      {"tasks_completed", "", 0, false},
      {"cycles_run", "", 0, false},
      {"messages_dropped", "", 0, false},
      {"messages_out_of_range", "", 0, false},
  };
  for (int t = 0; t < kMessageTypeCount; ++t) {
    c.push_back({"msg_" + std::string(to_string(static_cast<MessageType>(t))), "", 0, false});
  }
  return c;
}

std::vector<std::optional<double>> run_metric_values(const RunResult& result) {
  const Metrics& m = result.metrics;
  std::vector<std::optional<double>> v = {
      m.reactivity,
      m.pct_complete,
      m.distance_per_task,
      m.fleet_distance_per_task,
      m.utility_achieved,
      static_cast<double>(m.messages),
      m.fairness,
      static_cast<double>(m.tasks_completed),
      static_cast<double>(m.cycles_run),
      static_cast<double>(m.messages_dropped),
      static_cast<double>(m.messages_out_of_range),
  };
  for (int t = 0; t < kMessageTypeCount; ++t) v.push_back(static_cast<double>(m.messages_by_type[static_cast<std::size_t>(t)]));
  return v;
}

std::string run_columns_header(const std::vector<MetricColumn>& metrics) {
  std::string h;
  for (std::string_view k : kRunKeyColumns) h += (h.empty() ? "" : ",") + std::string(k);
  for (const MetricColumn& m : metrics) h += "," + m.name;
  return h;
}

std::string format_value(const std::optional<double>& value) { return value ? shortest_number(*value) : std::string(); }

std::string format_run_fields(const RunKey& key, const std::vector<std::optional<double>>& values) {
  std::string s;
  s.reserve(64 + 20 * values.size());
  s += csv_field(key.scenario);
  s += ',';
  s += key.allocator;
  s += ',';
  s += std::to_string(key.run_seed);
  s += ',';
  s += std::to_string(key.tasks);
  s += ',';
  s += std::to_string(key.robots);
  for (const auto& v : values) {
    s += ',';
    if (v) s += shortest_number(*v);
  }
  return s;
}

void parse_run_fields(const std::vector<std::string>& fields, std::size_t first,
                      const std::vector<MetricColumn>& columns, RunKey& key,
                      std::vector<std::optional<double>>& values, const std::string& where) {
  const std::size_t expected = first + kRunKeyColumns.size() + columns.size();
  if (fields.size() != expected) {
    throw Error(where + ": expected " + std::to_string(expected) + " fields, found " + std::to_string(fields.size()));
  }
  auto bad = [&](std::string_view column, const std::string& v) {
    return Error(where + ": " + std::string(column) + " '" + v + "' is not valid");
  };
  const std::string* f = fields.data() + first;
  key.scenario = f[0];
  key.allocator = f[1];
  if (key.allocator.empty()) throw bad("allocator", f[1]);
  if (!parse_number(f[2], key.run_seed)) throw bad("run_seed", f[2]);
  if (!parse_number(f[3], key.tasks) || key.tasks < 0) throw bad("tasks", f[3]);
  if (!parse_number(f[4], key.robots) || key.robots < 0) throw bad("robots", f[4]);
  values.assign(columns.size(), std::nullopt);
  for (std::size_t m = 0; m < columns.size(); ++m) {
    const std::string& v = f[kRunKeyColumns.size() + m];
    if (v.empty()) continue;
    double x = 0.0;
    if (!parse_number(v, x)) throw bad(columns[m].name, v);
    values[m] = x;
  }
}

std::string csv_field(std::string_view text) {
  if (text.find_first_of(",\"\n\r") == std::string_view::npos) return std::string(text);
  std::string q = "\"";
  for (char c : text) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::vector<std::string> split_csv_line(std::string_view line, const std::string& where) {
  std::vector<std::string> out(1);
  std::size_t i = 0;
  while (i < line.size()) {
    const char c = line[i];
    if (c == ',') {
      out.emplace_back();
      ++i;
    } else if (c == '"' && out.back().empty()) {
      // a quoted field: up to the quote that is not doubled, then a comma or the end
      ++i;
      while (true) {
        if (i >= line.size()) throw Error(where + ": a quoted field is not closed");
        if (line[i] == '"') {
          if (i + 1 < line.size() && line[i + 1] == '"') {
            out.back() += '"';
            i += 2;
            continue;
          }
          ++i;
          break;
        }
        out.back() += line[i++];
      }
      if (i < line.size() && line[i] != ',') throw Error(where + ": text after a quoted field");
    } else {
      out.back() += c;
      ++i;
    }
  }
  return out;
}

}  // namespace dta
