#include "tools/bench/bench_report.h"

#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <ctime>
#include <sstream>
#include <thread>

#include <glog/logging.h>

namespace deformplan {
namespace {

std::string CommandOutput(const std::string& command) {
  std::string out;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return out;
  std::array<char, 256> buffer;
  while (fgets(buffer.data(), buffer.size(), pipe) != nullptr) out += buffer.data();
  pclose(pipe);
  while (!out.empty() && (out.back() == '\n' || out.back() == ' ')) out.pop_back();
  return out;
}

std::string Fixed(double value, int digits) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(digits);
  s << value;
  return s.str();
}

// Seconds with a unit that keeps 3–4 significant digits.
std::string Duration(double seconds) {
  if (seconds < 1e-3) return Fixed(seconds * 1e6, 1) + " us";
  if (seconds < 1) return Fixed(seconds * 1e3, 2) + " ms";
  return Fixed(seconds, 3) + " s";
}

}  // namespace

double Median(std::vector<double> values) {
  CHECK(!values.empty());
  const size_t middle = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + middle, values.end());
  const double upper = values[middle];
  if (values.size() % 2 == 1) return upper;
  return 0.5 * (upper + *std::max_element(values.begin(), values.begin() + middle));
}

BenchMachine DescribeMachine(const std::string& source_dir) {
  BenchMachine machine;
  std::array<char, 256> host{};
  if (gethostname(host.data(), host.size() - 1) == 0) machine.hostname = host.data();
  machine.cores = static_cast<int>(std::thread::hardware_concurrency());
  double load[1] = {0};
  if (getloadavg(load, 1) == 1) machine.load_average = load[0];
  machine.commit = CommandOutput("git -C '" + source_dir + "' rev-parse --short HEAD 2>/dev/null");
  if (machine.commit.empty()) machine.commit = "unknown";
  const std::time_t now = std::time(nullptr);
  std::array<char, 32> date{};
  std::strftime(date.data(), date.size(), "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  machine.date = date.data();
  return machine;
}

std::string FormatBenchTable(const BenchMachine& machine, const std::vector<BenchCase>& cases) {
  std::ostringstream out;
  out << "deformplan_bench: " << machine.date << ", commit " << machine.commit << ", "
      << machine.hostname << ", " << machine.cores << " cores, load average "
      << Fixed(machine.load_average, 2) << " at the start\n";
  for (const BenchCase& c : cases) {
    out << "\n[" << c.suite << "] " << c.name << "\n  " << c.setup << "\n";
    for (const BenchVariant& v : c.variants) {
      out << "  " << v.name << ": median " << Duration(v.median_seconds);
      for (const auto& [key, value] : v.figures) out << ", " << key << " " << value;
      out << "\n";
    }
    for (const BenchRatio& r : c.ratios) {
      out << "  ratio " << r.name << " = " << Fixed(r.value, 2);
      if (r.goal)
        out << " (goal " << (r.at_most ? "<= " : ">= ") << Fixed(*r.goal, 2) << ": "
            << (r.met() ? "met" : "not met") << ")";
      out << "\n";
    }
  }
  return out.str();
}

nlohmann::json BenchJson(const BenchMachine& machine, const std::vector<BenchCase>& cases) {
  nlohmann::json json;
  json["machine"] = {{"hostname", machine.hostname},
                     {"cores", machine.cores},
                     {"load_average_at_start", machine.load_average}};
  json["commit"] = machine.commit;
  json["date"] = machine.date;
  json["cases"] = nlohmann::json::array();
  for (const BenchCase& c : cases) {
    nlohmann::json entry = {{"suite", c.suite}, {"name", c.name}, {"setup", c.setup}};
    entry["variants"] = nlohmann::json::array();
    for (const BenchVariant& v : c.variants)
      entry["variants"].push_back(
          {{"name", v.name}, {"median_seconds", v.median_seconds}, {"figures", v.figures}});
    entry["ratios"] = nlohmann::json::array();
    for (const BenchRatio& r : c.ratios) {
      nlohmann::json ratio = {{"name", r.name}, {"value", r.value}};
      if (r.goal) {
        ratio["goal"] = *r.goal;
        ratio["goal_is"] = r.at_most ? "at_most" : "at_least";
        ratio["met"] = r.met();
      }
      entry["ratios"].push_back(ratio);
    }
    json["cases"].push_back(entry);
  }
  return json;
}

}  // namespace deformplan
