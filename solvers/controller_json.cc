#include "solvers/controller_json.h"

#include <cmath>
#include <sstream>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace deformplan {
namespace {

const char* KindName(DmpKind kind) {
  return kind == DmpKind::kPeriodic ? "periodic" : "non_periodic";
}

}  // namespace

std::string ControllerToJson(const DmpShape& shape, double tau, const Eigen::VectorXd& parameters) {
  nlohmann::ordered_json json;
  json["kind"] = KindName(shape.kind);
  json["num_neurons"] = shape.num_neurons;
  json["num_outputs"] = shape.num_outputs;
  json["t_end"] = shape.t_end;
  json["tau"] = tau;
  json["layout"] = "W = [log alpha (N) | mu (N) | beta neuron-major (N r) | log tau (periodic)]";
  json["parameters"] =
      std::vector<double>(parameters.data(), parameters.data() + parameters.size());
  return json.dump(2) + "\n";
}

StatusOr<Eigen::VectorXd> ControllerFromJson(const DmpShape& shape, const std::string& text,
                                             const std::string& source) {
  const nlohmann::json json = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (json.is_discarded() || !json.is_object())
    return Status::Error(source + ": not a JSON object");
  const auto mismatch = [&](const std::string& key, const std::string& found,
                            const std::string& expected) {
    return Status::Error(source + ": " + key + " = " + found + ", but the scene's controller has " +
                         expected);
  };
  if (!json.contains("kind") || !json["kind"].is_string())
    return Status::Error(source + ": kind: missing or not a string");
  if (json["kind"].get<std::string>() != KindName(shape.kind))
    return mismatch("kind", json["kind"].get<std::string>(), KindName(shape.kind));
  for (const auto& [key, expected] :
       {std::pair<const char*, int>{"num_neurons", shape.num_neurons},
        std::pair<const char*, int>{"num_outputs", shape.num_outputs}}) {
    if (!json.contains(key) || !json[key].is_number_integer())
      return Status::Error(source + ": " + key + ": missing or not an integer");
    if (json[key].get<long long>() != expected)
      return mismatch(key, std::to_string(json[key].get<long long>()), std::to_string(expected));
  }
  if (!json.contains("parameters") || !json["parameters"].is_array())
    return Status::Error(source + ": parameters: missing or not an array");
  const nlohmann::json& values = json["parameters"];
  const int expected = Dmp(shape).num_parameters();
  if (static_cast<int>(values.size()) != expected)
    return mismatch("parameters (count)", std::to_string(values.size()), std::to_string(expected));
  Eigen::VectorXd parameters(expected);
  for (int k = 0; k < expected; ++k) {
    if (!values[k].is_number() || !std::isfinite(values[k].get<double>()))
      return Status::Error(source + ": parameters[" + std::to_string(k) + "] = " +
                           values[k].dump() + ": expected a finite number");
    parameters[k] = values[k].get<double>();
  }
  return parameters;
}

}  // namespace deformplan
