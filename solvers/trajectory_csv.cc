#include "solvers/trajectory_csv.h"

#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <glog/logging.h>

namespace deformplan {
namespace {

std::vector<std::string> Header(const PlanProblem& plan) {
  std::vector<std::string> names = {"frame", "t"};
  for (int k = 0; k < plan.model->num_modes(); ++k) names.push_back("u" + std::to_string(k));
  for (const char* name : {"c_x", "c_y", "c_z", "w_x", "w_y", "w_z"}) names.push_back(name);
  return names;
}

std::vector<std::string> SplitFields(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream stream(line);
  std::string field;
  while (std::getline(stream, field, ',')) fields.push_back(field);
  if (!line.empty() && line.back() == ',') fields.push_back("");
  return fields;
}

// Parses a whole field as a finite double.
bool ParseNumber(const std::string& field, double* value) {
  if (field.empty()) return false;
  char* end = nullptr;
  *value = std::strtod(field.c_str(), &end);
  return end == field.c_str() + field.size() && std::isfinite(*value);
}

// Every column's bound: far beyond any body's coordinates (m, rad, modal amplitudes), and small
// enough that the objective's squares and products of them stay inside double range.
constexpr double kMaxMagnitude = 1e6;

}  // namespace

std::string TrajectoryToCsv(const PlanProblem& plan, const Trajectory& frames,
                            const std::vector<double>& clearance) {
  CHECK_EQ(frames.rows(), plan.dof());
  CHECK(clearance.empty() || clearance.size() == static_cast<size_t>(frames.cols()));
  std::ostringstream csv;
  csv.precision(17);
  const std::vector<std::string> header = Header(plan);
  for (size_t k = 0; k < header.size(); ++k) csv << (k ? "," : "") << header[k];
  csv << (clearance.empty() ? "" : ",clearance") << "\n";
  for (int i = 0; i < frames.cols(); ++i) {
    csv << i << "," << i * plan.time_step;
    for (int k = 0; k < frames.rows(); ++k) csv << "," << frames(k, i);
    if (!clearance.empty()) csv << "," << clearance[i];
    csv << "\n";
  }
  return csv.str();
}

namespace {

// The rows of a trajectory file, as many as it has (none is not an error here); a file with
// more than `max_rows` (if ≥ 0) fails at the first row too many.
StatusOr<Trajectory> ReadRows(const PlanProblem& plan, const std::string& text,
                              const std::string& source, int max_rows) {
  const int n = plan.dof();
  std::stringstream lines(text);
  std::string line;
  const std::vector<std::string> expected = Header(plan);
  std::string wanted;
  for (size_t k = 0; k < expected.size(); ++k) wanted += (k ? "," : "") + expected[k];
  if (!std::getline(lines, line)) return Status::Error(source + ": empty file");
  std::vector<std::string> header = SplitFields(line);
  const bool clearance = header.size() == expected.size() + 1 && header.back() == "clearance";
  if (clearance) header.pop_back();
  if (header != expected) {
    return Status::Error(source + ": header '" + line + "' does not match the scene's body (" +
                         std::to_string(plan.model->num_modes()) + " modes): expected '" + wanted +
                         "'");
  }
  std::vector<Eigen::VectorXd> rows;
  for (int line_number = 2; std::getline(lines, line); ++line_number) {
    if (line.empty()) continue;
    const std::string where = source + ":" + std::to_string(line_number);
    if (max_rows >= 0 && static_cast<int>(rows.size()) >= max_rows) {
      return Status::Error(where + ": more rows than the scene's " + std::to_string(max_rows) +
                           " frames");
    }
    const std::vector<std::string> fields = SplitFields(line);
    if (fields.size() != expected.size() + (clearance ? 1 : 0)) {
      return Status::Error(where + ": " + std::to_string(fields.size()) + " fields, expected " +
                           std::to_string(expected.size() + (clearance ? 1 : 0)));
    }
    const int row = static_cast<int>(rows.size());
    double frame = 0;
    if (!ParseNumber(fields[0], &frame) || frame != row) {
      return Status::Error(where + ": frame = '" + fields[0] + "', expected " + std::to_string(row));
    }
    Eigen::VectorXd p(n);
    for (int k = 0; k < n; ++k) {
      if (!ParseNumber(fields[2 + k], &p[k])) {
        return Status::Error(where + ": " + expected[2 + k] + " = '" + fields[2 + k] +
                             "' is not a finite number");
      }
      if (std::abs(p[k]) > kMaxMagnitude) {
        return Status::Error(where + ": " + expected[2 + k] + " = " + fields[2 + k] +
                             " is outside [-1e6, 1e6]");
      }
    }
    rows.push_back(std::move(p));
  }
  Trajectory frames(n, static_cast<Eigen::Index>(rows.size()));
  for (size_t i = 0; i < rows.size(); ++i) frames.col(static_cast<Eigen::Index>(i)) = rows[i];
  return frames;
}

}  // namespace

StatusOr<Trajectory> TrajectoryFromCsv(const PlanProblem& plan, const std::string& text,
                                       const std::string& source) {
  StatusOr<Trajectory> read = ReadRows(plan, text, source, plan.num_frames + 1);
  if (!read.ok()) return read.status();
  const Trajectory& frames = read.value();
  if (frames.cols() != plan.num_frames + 1) {
    return Status::Error(source + ": " + std::to_string(frames.cols()) + " frames, the scene has " +
                         std::to_string(plan.num_frames + 1) + " (horizon.frames + 1)");
  }
  const double mismatch = (frames.col(0) - plan.initial).cwiseAbs().maxCoeff();
  if (mismatch > 1e-9 * (1 + plan.initial.cwiseAbs().maxCoeff())) {
    std::ostringstream message;
    message << source << ": frame 0 differs from the scene's initial pose by " << mismatch
            << " (largest coordinate difference); the start is given, not optimized";
    return Status::Error(message.str());
  }
  return frames;
}

StatusOr<Trajectory> TrajectoryOfAnyLengthFromCsv(const PlanProblem& plan,
                                                  const std::string& text,
                                                  const std::string& source) {
  StatusOr<Trajectory> read = ReadRows(plan, text, source, /*max_rows=*/-1);
  if (read.ok() && read.value().cols() == 0) return Status::Error(source + ": 0 frames");
  return read;
}

}  // namespace deformplan
