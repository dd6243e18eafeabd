// controller.json: the planned DMP controller as deformplan_optimize writes it and
// deformplan_simulate reads it back (docs/method.md §4).
#ifndef DEFORMPLAN_SOLVERS_CONTROLLER_JSON_H_
#define DEFORMPLAN_SOLVERS_CONTROLLER_JSON_H_

#include <string>

#include <Eigen/Core>

#include "core/base/status.h"
#include "core/control/dmp.h"

namespace deformplan {

// {kind, num_neurons, num_outputs, t_end, tau, layout, parameters}: the DMP's shape, its
// period τ (0: non-periodic) and the flat parameter vector W with its layout.
std::string ControllerToJson(const DmpShape& shape, double tau, const Eigen::VectorXd& parameters);

// W from controller.json text for a plan whose DMP is `shape`; `source` names the file in
// messages. Fails, naming the key and both values, on malformed JSON, a missing key, or a
// kind, neuron count, output count or parameter count that differs from the shape's.
StatusOr<Eigen::VectorXd> ControllerFromJson(const DmpShape& shape, const std::string& text,
                                             const std::string& source);

}  // namespace deformplan

#endif  // DEFORMPLAN_SOLVERS_CONTROLLER_JSON_H_
