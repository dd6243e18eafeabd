#include "solvers/optimization_log_csv.h"

#include <cerrno>
#include <cstdlib>
#include <limits>
#include <sstream>

#include "solvers/plan_objective.h"

namespace deformplan {
namespace {

constexpr char kHeaderStart[] = "iteration,total,";
constexpr char kEventColumn[] = "event";

// CSV fields of one line; a field in double quotes (the event text) may hold commas.
std::vector<std::string> SplitCsvLine(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (const char ch : line) {
    if (ch == '"') {
      quoted = !quoted;
    } else if (ch == ',' && !quoted) {
      fields.emplace_back();
    } else {
      fields.back() += ch;
    }
  }
  return fields;
}

// A whole field as a double: NaN when empty, false when it is not a number.
bool ParseField(const std::string& field, double* value) {
  if (field.empty()) {
    *value = std::numeric_limits<double>::quiet_NaN();
    return true;
  }
  char* end = nullptr;
  errno = 0;
  *value = std::strtod(field.c_str(), &end);
  return end == field.c_str() + field.size() && errno != ERANGE;
}

}  // namespace

std::string OptimizationLogCsv(const std::vector<OuterIterationLog>& log, bool phases) {
  std::ostringstream csv;
  csv.precision(10);
  csv << "iteration,total";
  for (PlanTerm term : kAllPlanTerms) csv << "," << ToString(term);
  csv << ",dmp_cost,contacts,contacts_added,contacts_removed,self_contacts,candidates,tau,"
         "qcqp_failures,seconds_controller,seconds_forces,seconds_trajectory,seconds_total,"
      << kEventColumn << "\n";
  for (const OuterIterationLog& e : log) {
    csv << e.iteration << "," << e.total_cost;
    for (PlanTerm term : kAllPlanTerms) {
      const auto it = e.terms.find(term);
      csv << "," << (it == e.terms.end() ? 0.0 : it->second);
    }
    csv << "," << e.dmp_cost << "," << e.contacts << "," << e.contacts_added << ","
        << e.contacts_removed << "," << e.self_contacts << ",";
    if (phases) csv << e.candidates;
    csv << "," << e.tau << ",";
    if (phases)
      csv << e.qcqp_failures << "," << e.seconds_controller << "," << e.seconds_forces << ","
          << e.seconds_trajectory;
    else
      csv << ",,,";
    csv << "," << e.seconds_total << ",\"" << e.event << "\"\n";
  }
  return csv.str();
}

StatusOr<OptimizationLogColumns> ParseOptimizationLogCsv(const std::string& text,
                                                         const std::string& source) {
  std::istringstream lines(text);
  std::string line;
  if (!std::getline(lines, line) || line.rfind(kHeaderStart, 0) != 0)
    return Status::Error(source + ": not a deformplan_optimize log.csv (header '" +
                         line.substr(0, 80) + "')");
  const std::vector<std::string> header = SplitCsvLine(line);
  OptimizationLogColumns columns;
  for (const std::string& name : header) {
    if (name != kEventColumn) columns[name];
  }
  for (int row = 2; std::getline(lines, line); ++row) {
    if (line.empty()) continue;
    const std::vector<std::string> fields = SplitCsvLine(line);
    if (fields.size() != header.size())
      return Status::Error(source + ":" + std::to_string(row) + ": " +
                           std::to_string(fields.size()) + " fields, the header has " +
                           std::to_string(header.size()));
    for (size_t c = 0; c < header.size(); ++c) {
      if (header[c] == kEventColumn) continue;
      double value = 0;
      if (!ParseField(fields[c], &value))
        return Status::Error(source + ":" + std::to_string(row) + ": column " + header[c] +
                             ": not a number: '" + fields[c].substr(0, 40) + "'");
      columns[header[c]].push_back(value);
    }
  }
  return columns;
}

}  // namespace deformplan
