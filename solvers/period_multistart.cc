#include "solvers/period_multistart.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <glog/logging.h>

#include "solvers/dmp_fit.h"

namespace deformplan {

bool PeriodMultiStartOptions::IsValid(std::string* why) const {
  std::ostringstream s;
  std::string lbfgs_why;
  if (!(min_frequency > 0.0) || !std::isfinite(min_frequency)) {
    s << "PeriodMultiStartOptions.min_frequency = " << min_frequency << " must be finite, > 0";
  } else if (!(frequency_step > 0.0) || !std::isfinite(frequency_step)) {
    s << "PeriodMultiStartOptions.frequency_step = " << frequency_step << " must be finite, > 0";
  } else if (num_candidates < 1) {
    s << "PeriodMultiStartOptions.num_candidates = " << num_candidates << " must be >= 1";
  } else if (restart_interval < 1) {
    s << "PeriodMultiStartOptions.restart_interval = " << restart_interval << " must be >= 1";
  } else if (prune_window < 1) {
    s << "PeriodMultiStartOptions.prune_window = " << prune_window << " must be >= 1";
  } else if (!(merge_tolerance >= 0.0) || !std::isfinite(merge_tolerance)) {
    s << "PeriodMultiStartOptions.merge_tolerance = " << merge_tolerance << " must be finite, >= 0";
  } else if (!(initial_position >= 0.0 && initial_position <= 1.0)) {
    s << "PeriodMultiStartOptions.initial_position = " << initial_position << " must be in [0, 1]";
  } else if (first_step_iterations < 1) {
    s << "PeriodMultiStartOptions.first_step_iterations = " << first_step_iterations
      << " must be >= 1";
  } else if (!lbfgs.IsValid(&lbfgs_why)) {
    s << "PeriodMultiStartOptions.lbfgs: " << lbfgs_why;
  } else {
    return true;
  }
  if (why != nullptr) *why = s.str();
  return false;
}

bool ShouldMerge(double tau_a, double tau_b, double relative_tolerance) {
  return std::abs(tau_a - tau_b) <= relative_tolerance * std::max(tau_a, tau_b);
}

bool ShouldPrune(const PeriodCandidate& candidate, int outer_iteration, int prune_window) {
  return outer_iteration - candidate.last_chosen >= prune_window;
}

PeriodMultiStart::PeriodMultiStart(const Dmp& dmp, const PeriodMultiStartOptions& options,
                                   const Eigen::VectorXd& initial_w)
    : dmp_(dmp), options_(options) {
  CHECK(dmp_.periodic()) << "the period multi-start needs a periodic DMP";
  std::string why;
  CHECK(options_.IsValid(&why)) << why;
  CHECK_EQ(initial_w.size(), dmp_.num_parameters());
  candidates_.resize(options_.num_candidates);
  for (int k = 0; k < options_.num_candidates; ++k) {
    const double frequency = options_.min_frequency + k * options_.frequency_step;
    candidates_[k].w = initial_w;
    dmp_.SetTau(2.0 * M_PI / frequency, &candidates_[k].w);
  }
  const int first =
      static_cast<int>(std::lround(options_.initial_position * (options_.num_candidates - 1)));
  std::rotate(candidates_.begin(), candidates_.begin() + first, candidates_.begin() + first + 1);
}

Status PeriodMultiStart::Restore(const std::vector<PeriodCandidate>& candidates,
                                 int last_iteration) {
  if (candidates.empty()) return Status::Error("no period candidates");
  for (const PeriodCandidate& candidate : candidates)
    if (candidate.w.size() != dmp_.num_parameters())
      return Status::Error("a period candidate has " + std::to_string(candidate.w.size()) +
                           " DMP parameters, expected " + std::to_string(dmp_.num_parameters()));
  candidates_ = candidates;
  last_iteration_ = last_iteration;
  return Status::Ok();
}

Status PeriodMultiStart::Step(int outer_iteration, const Eigen::MatrixXd& targets,
                              const Eigen::VectorXd& times) {
  CHECK_GT(outer_iteration, last_iteration_) << "outer iterations must increase";
  const bool first_step = last_iteration_ == std::numeric_limits<int>::min();
  if (first_step) {
    for (PeriodCandidate& candidate : candidates_) candidate.last_chosen = outer_iteration;
  }
  last_iteration_ = outer_iteration;
  if (!first_step && outer_iteration % options_.restart_interval != 0) {
    return Run(targets, times, options_.lbfgs.max_iterations, &candidates_.front());
  }
  const int iterations =
      first_step ? options_.first_step_iterations : options_.lbfgs.max_iterations;
  for (PeriodCandidate& candidate : candidates_) {
    const Status status = Run(targets, times, iterations, &candidate);
    if (!status.ok()) return status;
  }
  ChooseBest(outer_iteration);
  MergeDuplicates();
  PruneStale(outer_iteration);
  LOG(INFO) << "period multi-start, outer iteration " << outer_iteration << ": " << num_candidates()
            << " candidates remain; best tau = " << dmp_.Tau(best())
            << " s, C_DMP = " << best_cost();
  return Status::Ok();
}

Status PeriodMultiStart::Run(const Eigen::MatrixXd& targets, const Eigen::VectorXd& times,
                             int iterations, PeriodCandidate* candidate) const {
  LbfgsOptions lbfgs = options_.lbfgs;
  lbfgs.max_iterations = iterations;
  // Every L-BFGS outcome leaves the best point found in w, so only bad input is an error.
  StatusOr<MinimizerSummary> summary = FitDmp(dmp_, targets, times, lbfgs, &candidate->w);
  if (!summary.ok()) return summary.status();
  candidate->cost = summary.value().final_cost;
  return Status::Ok();
}

void PeriodMultiStart::ChooseBest(int outer_iteration) {
  std::stable_sort(
      candidates_.begin(), candidates_.end(),
      [](const PeriodCandidate& a, const PeriodCandidate& b) { return a.cost < b.cost; });
  candidates_.front().last_chosen = outer_iteration;
}

void PeriodMultiStart::MergeDuplicates() {
  // In cost order, so the cheaper of two duplicates survives and inherits the later choice.
  std::vector<PeriodCandidate> kept;
  for (PeriodCandidate& candidate : candidates_) {
    const double tau = dmp_.Tau(candidate.w);
    auto duplicate = std::find_if(kept.begin(), kept.end(), [&](const PeriodCandidate& k) {
      return ShouldMerge(dmp_.Tau(k.w), tau, options_.merge_tolerance);
    });
    if (duplicate == kept.end()) {
      kept.push_back(std::move(candidate));
    } else {
      duplicate->last_chosen = std::max(duplicate->last_chosen, candidate.last_chosen);
    }
  }
  candidates_ = std::move(kept);
}

void PeriodMultiStart::PruneStale(int outer_iteration) {
  // The front was just chosen, so it always survives.
  candidates_.erase(std::remove_if(candidates_.begin() + 1, candidates_.end(),
                                   [&](const PeriodCandidate& candidate) {
                                     return ShouldPrune(candidate, outer_iteration,
                                                        options_.prune_window);
                                   }),
                    candidates_.end());
}

}  // namespace deformplan
