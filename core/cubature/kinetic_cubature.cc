#include "core/cubature/kinetic_cubature.h"

#include <glog/logging.h>

#include <random>
#include <sstream>
#include <utility>

namespace deformplan {

KineticCubatureSamples::KineticCubatureSamples(const ReducedModel& model,
                                               std::vector<Eigen::MatrixXd> triples)
    : model_(model), triples_(std::move(triples)), vertices_(model.num_vertices()) {
  CHECK(!triples_.empty());
  for (const Eigen::MatrixXd& triple : triples_) {
    CHECK_EQ(triple.rows(), model_.dof());
    CHECK_EQ(triple.cols(), 3);
  }
  for (int j = 0; j < model_.num_vertices(); ++j) vertices_[j] = j;
}

void KineticCubatureSamples::Contributions(int sample, Eigen::MatrixXd* contributions) const {
  const Eigen::MatrixXd& p = triples_[sample];
  VertexEvaluation previous, current, next;
  model_.EvaluateVertices(p.col(0), vertices_, Derivatives::kNone, &previous);
  model_.EvaluateVertices(p.col(1), vertices_, Derivatives::kNone, &current);
  model_.EvaluateVertices(p.col(2), vertices_, Derivatives::kFirst, &next);
  const Eigen::Matrix3Xd acceleration =
      next.positions - 2.0 * current.positions + previous.positions;
  const Eigen::VectorXd& masses = model_.vertex_masses();
  contributions->resize(dimension(), num_items());
  for (int j = 0; j < num_items(); ++j) {
    contributions->col(j) = masses(j) * next.jacobians[j].transpose() * acceleration.col(j);
  }
}

bool KineticFrameSampling::IsValid(std::string* why) const {
  std::ostringstream error;
  if (num_samples < 1) {
    error << "num_samples must be >= 1, got " << num_samples;
  } else if (!(modal_scale > 0)) {
    error << "modal_scale must be > 0, got " << modal_scale;
  } else if (!(translation >= 0)) {
    error << "translation must be >= 0, got " << translation;
  } else if (!(rotation >= 0)) {
    error << "rotation must be >= 0, got " << rotation;
  } else if (!(step > 0 && step <= 1)) {
    error << "step must be in (0, 1], got " << step;
  }
  if (why != nullptr) *why = error.str();
  return error.str().empty();
}

StatusOr<std::vector<Eigen::MatrixXd>> SampleKineticFrames(const Eigen::VectorXd& frequencies,
                                                           const KineticFrameSampling& sampling) {
  std::string why;
  if (!sampling.IsValid(&why)) return Status::Error("KineticFrameSampling: " + why);
  const int r = static_cast<int>(frequencies.size()), samples = sampling.num_samples;
  // Three independent modal draws: the poses and the two steps to their neighbours.
  std::vector<Eigen::MatrixXd> modal;
  for (uint64_t draw = 0; draw < 3; ++draw) {
    StatusOr<Eigen::MatrixXd> u =
        SampleModalCoordinates(frequencies, sampling.modal_scale, samples, sampling.seed + draw);
    if (!u.ok()) return u.status();
    modal.push_back(std::move(u).value());
  }
  std::mt19937_64 rng(sampling.seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  auto rigid = [&](double scale) {
    Eigen::VectorXd cw(6);
    for (int k = 0; k < 3; ++k) cw(k) = scale * sampling.translation * uniform(rng);
    for (int k = 3; k < 6; ++k) cw(k) = scale * sampling.rotation * uniform(rng);
    return cw;
  };
  std::vector<Eigen::MatrixXd> triples;
  triples.reserve(samples);
  for (int s = 0; s < samples; ++s) {
    Eigen::VectorXd p(r + 6), back(r + 6), ahead(r + 6);
    p << modal[0].col(s), rigid(1.0);
    back << sampling.step * modal[1].col(s), rigid(sampling.step);
    ahead << sampling.step * modal[2].col(s), rigid(sampling.step);
    Eigen::MatrixXd triple(r + 6, 3);
    triple << p - back, p, p + ahead;
    triples.push_back(std::move(triple));
  }
  return triples;
}

}  // namespace deformplan
