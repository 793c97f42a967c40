#include "measure/rtde_log.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/text.hpp"
#include "io/csv.hpp"
#include "io/read_file.hpp"
#include "path/pose_csv.hpp"

namespace wearplace {

namespace {

std::string column_name(const RtdeReadOptions& o, const std::string& field, int j) { return rtde_column_name(o.columns, field, j); }

// every joint's column of a vector field, or an empty list when its first joint's is missing
std::vector<std::size_t> vector_columns(const io::CsvTable& t, const RtdeReadOptions& o, const std::string& field, int n) {
  std::vector<std::size_t> columns;
  if (t.column(column_name(o, field, 0)) < 0) return columns;
  for (int j = 0; j < n; ++j) {
    const std::string name = column_name(o, field, j);
    const int c = t.column(name);
    if (c < 0) {
      int found = j;
      throw InputError(Problem{{t.file, 1, 0, name},
                               fmt::format("missing column '{}': the log has {} joints of {} ({} to {}), the robot {}", name, found, field,
                                           column_name(o, field, 0), column_name(o, field, found - 1), n),
                               "record the robot the study models, or map the columns with measurement.rtde_columns"});
    }
    columns.push_back(static_cast<std::size_t>(c));
  }
  if (o.columns.find(field) == o.columns.end() && t.column(column_name(o, field, n)) >= 0) {
    int found = n;
    while (t.column(column_name(o, field, found)) >= 0) ++found;
    throw InputError(Problem{{t.file, 1, 0, column_name(o, field, n)},
                             fmt::format("the log has {} joints of {} ({} to {}), the robot {}", found, field, column_name(o, field, 0),
                                         column_name(o, field, found - 1), n),
                             "compare a log of the robot the study models"});
  }
  return columns;
}

// the first of `fields` the log has, with its columns; an InputError naming them when it has none
std::pair<std::string, std::vector<std::size_t>> first_field(const io::CsvTable& t, const RtdeReadOptions& o, const std::vector<std::string>& fields,
                                                             int n, const std::string& hint) {
  std::vector<std::string> wanted;
  for (const std::string& f : fields) {
    std::vector<std::size_t> c = vector_columns(t, o, f, n);
    if (!c.empty()) return {f, std::move(c)};
    wanted.push_back(column_name(o, f, 0));
  }
  throw InputError(Problem{{t.file, 1, 0, wanted.front()},
                           fmt::format("missing column {}{}", quoted_list(wanted), did_you_mean(wanted.front(), t.header)),
                           hint + "; columns found: " + quoted_list(t.header, 12)});
}

VectorX row_values(const std::vector<double>& row, const std::vector<std::size_t>& columns) {
  VectorX v(static_cast<Eigen::Index>(columns.size()));
  for (std::size_t j = 0; j < columns.size(); ++j) v[static_cast<Eigen::Index>(j)] = row[columns[j]];
  return v;
}

}  // namespace

const char* to_string(TorqueSource source) { return source == TorqueSource::kCurrent ? "current" : "target_moment"; }

double RtdeLog::median_step() const {
  std::vector<double> steps;
  for (std::size_t k = 1; k < t.size(); ++k) steps.push_back(t[k] - t[k - 1]);
  if (steps.empty()) return 0.0;
  std::nth_element(steps.begin(), steps.begin() + static_cast<std::ptrdiff_t>(steps.size() / 2), steps.end());
  return steps[steps.size() / 2];
}

RtdeLog parse_rtde_log(const std::string& text, const std::string& name, const RtdeReadOptions& o) {
  const io::CsvTable table = io::parse_numeric_csv(text, name, io::CsvDelimiter::kCommaOrWhitespace);
  RtdeLog log;
  log.file = name;
  const int n = o.dof;
  const std::string time_name = column_name(o, "timestamp", -1);
  if (table.column(time_name) < 0)
    throw InputError(Problem{{name, 1, 0, time_name}, fmt::format("missing column '{}'{}", time_name, did_you_mean(time_name, table.header)),
                             "RTDE logs start with the controller's timestamp; map another name with measurement.rtde_columns: {timestamp: NAME}"});
  const std::size_t time_column = table.require_column(time_name);
  const auto [q_field, q_columns] = first_field(table, o, {"actual_q", "target_q"}, n, "record actual_q (or target_q)");
  const auto [qd_field, qd_columns] = first_field(table, o, {"actual_qd", "target_qd"}, n, "record actual_qd (or target_qd)");
  const bool current = o.torque == TorqueSource::kCurrent;
  const auto [tau_field, tau_columns] = first_field(table, o, {current ? "actual_current" : "target_moment"}, n,
                                                    current ? "record actual_current, or compare with --torque target_moment"
                                                            : "record target_moment, or compare with --torque current");
  if (current && static_cast<int>(o.torque_constants.size()) != n)
    throw InputError(Problem{o.columns_where.file.empty() ? SourceLocation{"", 0, 0, "--torque"} : o.columns_where,
                             fmt::format("--torque current needs {} torque constants (N m per A), one per joint; the study gives {}", n,
                                         o.torque_constants.size()),
                             "give measurement.torque_constants_Nm_per_A in the study, or compare with --torque target_moment"});
  log.q_field = q_field;
  log.qd_field = qd_field;
  log.tau_field = tau_field;
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    const std::vector<double>& row = table.rows[r];
    const double t = row[time_column];
    if (!log.t.empty() && !(t > log.t.back()))
      throw InputError(Problem{{name, table.lines[r], 0, time_name},
                               fmt::format("time {} s is not after the row before's {} s (line {}): the times go back", t, log.t.back(), log.lines.back()),
                               "a log is one recording in time order; compare each recording on its own"});
    log.t.push_back(t);
    log.lines.push_back(table.lines[r]);
    log.q.push_back(row_values(row, q_columns));
    log.qd.push_back(row_values(row, qd_columns));
    VectorX tau = row_values(row, tau_columns);
    if (current)
      for (int j = 0; j < n; ++j) tau[j] *= o.torque_constants[static_cast<std::size_t>(j)];
    log.tau.push_back(std::move(tau));
  }
  if (log.t.size() < 2)
    throw InputError(Problem{{name, 0, 0, {}}, fmt::format("the log has {} samples", log.t.size()), "record the trajectory's whole run"});
  return log;
}

RtdeLog read_rtde_log(const std::string& file, const RtdeReadOptions& options) {
  const std::optional<std::string> text = io::read_file(file);
  if (!text) throw InputError(Problem{{file, 0, 0, {}}, "cannot open the log", "check the path and its permissions"});
  return parse_rtde_log(*text, file, options);
}

}  // namespace wearplace
