#include "solvers/contact_forces_csv.h"

#include <cmath>
#include <cstdlib>
#include <sstream>

#include <glog/logging.h>

namespace deformplan {
namespace {

constexpr char kHeader[] = "frame,vertex,f_x,f_y,f_z";

bool ParseInt(const std::string& field, int* value) {
  char* end = nullptr;
  const long parsed = std::strtol(field.c_str(), &end, 10);
  if (field.empty() || end != field.c_str() + field.size() || parsed < 0 || parsed > 1 << 30)
    return false;
  *value = static_cast<int>(parsed);
  return true;
}

bool ParseDouble(const std::string& field, double* value) {
  char* end = nullptr;
  *value = std::strtod(field.c_str(), &end);
  return !field.empty() && end == field.c_str() + field.size() && std::isfinite(*value);
}

}  // namespace

std::string ContactForcesToCsv(const PlanProblem& plan, const ContactForces& forces) {
  std::ostringstream csv;
  csv.precision(17);
  csv << kHeader << "\n";
  for (size_t i = 0; i < forces.size(); ++i) {
    CHECK_EQ(forces[i].cols(), static_cast<Eigen::Index>(plan.contact_candidates.size()));
    for (Eigen::Index j = 0; j < forces[i].cols(); ++j) {
      if (forces[i].col(j).isZero(0)) continue;
      csv << i + 1 << "," << plan.contact_candidates[j] << "," << forces[i](0, j) << ","
          << forces[i](1, j) << "," << forces[i](2, j) << "\n";
    }
  }
  return csv.str();
}

StatusOr<std::vector<ContactForceRow>> ContactForcesFromCsv(const std::string& text,
                                                           int num_vertices, int last_frame,
                                                           const std::string& source) {
  std::istringstream lines(text);
  std::string line;
  if (!std::getline(lines, line) || line != kHeader)
    return Status::Error(source + ": line 1: expected the header " + kHeader);
  std::vector<ContactForceRow> rows;
  for (int number = 2; std::getline(lines, line); ++number) {
    if (line.empty()) continue;
    std::vector<std::string> fields;
    std::istringstream stream(line);
    for (std::string field; std::getline(stream, field, ',');) fields.push_back(field);
    const std::string where = source + ": line " + std::to_string(number) + ": ";
    ContactForceRow row;
    if (fields.size() != 5) return Status::Error(where + "expected 5 fields, got '" + line + "'");
    if (!ParseInt(fields[0], &row.frame) || row.frame > last_frame)
      return Status::Error(where + "frame '" + fields[0] + "' is not in [0, " +
                           std::to_string(last_frame) + "]");
    if (!ParseInt(fields[1], &row.vertex) || row.vertex >= num_vertices)
      return Status::Error(where + "vertex '" + fields[1] + "' is not in [0, " +
                           std::to_string(num_vertices) + ")");
    for (int k = 0; k < 3; ++k)
      if (!ParseDouble(fields[2 + k], &row.force[k]))
        return Status::Error(where + "force component '" + fields[2 + k] + "' is not a finite number");
    rows.push_back(row);
  }
  return rows;
}

}  // namespace deformplan
