#include "core/cubature/cubature.h"

#include <glog/logging.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numeric>
#include <random>
#include <sstream>
#include <utility>

#include "core/math/nnls.h"

namespace deformplan {
namespace {

// The training problem scaled so that plain least squares measures the reported error: the rows
// of sample s are divided by |b_s| √S (b_s = Σ_k g_k(s)), hence |b − A w|² is the mean square
// relative error; then every column is scaled to unit norm, so one Lasso penalty fits all
// items whatever their size. Weights in these units are v_k = w_k · column_norms_k.
struct NormalizedProblem {
  Eigen::MatrixXd a;             // n × K, n = d·S, unit (or zero) columns.
  Eigen::VectorXd b;             // n, the scaled full sums; |b| = 1.
  Eigen::VectorXd column_norms;  // K norms of the scaled columns before normalization.
  std::vector<int> candidates;   // Items with a non-zero column, ascending.
};

// A support in normalized units with its training error |b − A_T v|.
struct Support {
  std::vector<int> items;
  Eigen::VectorXd v;
  double error = std::numeric_limits<double>::infinity();
  int iterations = 0;
};

std::string SampleName(const char* which, int sample) {
  std::ostringstream s;
  s << which << " sample " << sample;
  return s.str();
}

StatusOr<NormalizedProblem> BuildProblem(const CubatureSamples& samples) {
  const int k_items = samples.num_items(), d = samples.dimension(), s_count = samples.num_samples();
  NormalizedProblem problem;
  problem.a.resize(static_cast<Eigen::Index>(d) * s_count, k_items);
  tbb::parallel_for(0, s_count, [&](int s) {
    Eigen::MatrixXd g;
    samples.Contributions(s, &g);
    CHECK(g.rows() == d && g.cols() == k_items)
        << SampleName("training", s) << " has contributions of shape " << g.rows() << " × "
        << g.cols() << ", expected " << d << " × " << k_items;
    problem.a.middleRows(static_cast<Eigen::Index>(d) * s, d) = g;
  });
  for (int s = 0; s < s_count; ++s) {
    auto rows = problem.a.middleRows(static_cast<Eigen::Index>(d) * s, d);
    const double norm = rows.rowwise().sum().norm();
    if (!(norm > 0) || !std::isfinite(norm))
      return Status::Error("TrainCubature: " + SampleName("training", s) +
                           " has a zero or non-finite full sum |Σ_k g_k| = " +
                           std::to_string(norm) + "; its relative error is undefined");
    rows /= norm * std::sqrt(static_cast<double>(s_count));
  }
  problem.b = problem.a.rowwise().sum();
  problem.column_norms = problem.a.colwise().norm().transpose();
  for (int k = 0; k < k_items; ++k) {
    if (problem.column_norms(k) == 0) continue;
    problem.a.col(k) /= problem.column_norms(k);
    problem.candidates.push_back(k);
  }
  return problem;
}

// Aᵀr (K), the correlation of every item with the residual, over column blocks in parallel.
Eigen::VectorXd Correlations(const Eigen::MatrixXd& a, const Eigen::VectorXd& r) {
  Eigen::VectorXd c(a.cols());
  constexpr int kBlock = 512;
  const int blocks = static_cast<int>((a.cols() + kBlock - 1) / kBlock);
  tbb::parallel_for(0, blocks, [&](int block) {
    const Eigen::Index begin = static_cast<Eigen::Index>(block) * kBlock;
    const Eigen::Index size = std::min<Eigen::Index>(kBlock, a.cols() - begin);
    c.segment(begin, size).noalias() = a.middleCols(begin, size).transpose() * r;
  });
  return c;
}

Eigen::MatrixXd GatherColumns(const Eigen::MatrixXd& a, const std::vector<int>& items) {
  Eigen::MatrixXd out(a.rows(), static_cast<Eigen::Index>(items.size()));
  for (size_t i = 0; i < items.size(); ++i) out.col(i) = a.col(items[i]);
  return out;
}

// Drops the zero weights of a support.
void Compact(Support* support) {
  std::vector<int> items;
  std::vector<double> v;
  for (size_t i = 0; i < support->items.size(); ++i)
    if (support->v(i) > 0) items.push_back(support->items[i]), v.push_back(support->v(i));
  support->items = std::move(items);
  support->v = Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

// Best non-negative weights on a fixed set of items (the final refit of the Lasso path).
Support RefitSupport(const NormalizedProblem& problem, std::vector<int> items) {
  Support support;
  support.items = std::move(items);
  const Eigen::MatrixXd a_t = GatherColumns(problem.a, support.items);
  support.v = Eigen::VectorXd::Zero(a_t.cols());
  SolveNnlsNormal(a_t.transpose() * a_t, a_t.transpose() * problem.b, &support.v);
  support.error = (problem.b - a_t * support.v).norm();
  Compact(&support);
  return support;
}

Support TrainGreedy(const NormalizedProblem& problem, const CubatureOptions& options) {
  const int k_items = static_cast<int>(problem.a.cols());
  std::mt19937_64 rng(options.seed);
  std::vector<int> pool = problem.candidates;
  std::vector<bool> in_support(k_items, false);
  Support support;
  Eigen::MatrixXd gram(0, 0);  // A_Tᵀ A_T, grown and shrunk with the support.
  Eigen::VectorXd h(0);        // A_Tᵀ b.
  Eigen::VectorXd residual = problem.b;
  support.error = residual.norm();
  const bool sample_pool =
      options.greedy_candidates > 0 && options.greedy_candidates < static_cast<int>(pool.size());
  while (support.error > options.tolerance &&
         static_cast<int>(support.items.size()) < options.max_support) {
    // Score the candidates (all, or a random draw of them) by correlation with the residual.
    int best = -1;
    double best_score = 1e-12;  // Only an item that lowers the error is worth adding.
    if (sample_pool) {
      for (int i = 0; i < options.greedy_candidates; ++i) {
        std::uniform_int_distribution<int> pick(i, static_cast<int>(pool.size()) - 1);
        std::swap(pool[i], pool[pick(rng)]);
        const int k = pool[i];
        const double score = problem.a.col(k).dot(residual);
        if (!in_support[k] && score > best_score) best = k, best_score = score;
      }
    } else {
      const Eigen::VectorXd c = Correlations(problem.a, residual);
      for (const int k : pool)
        if (!in_support[k] && c(k) > best_score) best = k, best_score = c(k);
    }
    if (best < 0) break;

    // The new Gram column by one dot product per support item: gathering the support's
    // columns (d·S × |T|) to multiply them copied megabytes per step, most of the trainer's time.
    const int m = static_cast<int>(support.items.size());
    gram.conservativeResize(m + 1, m + 1);
    for (int i = 0; i < m; ++i)
      gram(i, m) = problem.a.col(support.items[i]).dot(problem.a.col(best));
    gram.row(m).head(m) = gram.col(m).head(m).transpose();
    gram(m, m) = 1.0;
    h.conservativeResize(m + 1);
    h(m) = problem.a.col(best).dot(problem.b);
    support.items.push_back(best);
    support.v.conservativeResize(m + 1);
    support.v(m) = 0.0;
    in_support[best] = true;
    SolveNnlsNormal(gram, h, &support.v);
    ++support.iterations;

    // Items whose weight dropped to zero leave the support (and may come back later).
    std::vector<int> keep;
    for (int i = 0; i <= m; ++i) {
      if (support.v(i) > 0)
        keep.push_back(i);
      else
        in_support[support.items[i]] = false;
    }
    const Eigen::VectorXi keep_index =
        Eigen::Map<const Eigen::VectorXi>(keep.data(), static_cast<Eigen::Index>(keep.size()));
    gram = Eigen::MatrixXd(gram(keep_index, keep_index));
    h = Eigen::VectorXd(h(keep_index));
    Compact(&support);
    residual = problem.b;
    for (size_t i = 0; i < support.items.size(); ++i)
      residual.noalias() -= support.v(i) * problem.a.col(support.items[i]);
    support.error = residual.norm();
    VLOG(2) << "cubature greedy: |T| = " << support.items.size() << ", error " << support.error;
  }
  return support;
}

// Solves the weighted non-negative Lasso on all items by coordinate descent on a working set:
// solve on the set, drop the items it zeroed, add the worst violators of optimality
// (Aᵀr > λ penalty at a zero weight) from a full correlation pass, until none is left. Adding a
// small batch per pass matters: neighbouring elements have nearly parallel columns, and adding
// all violators at once floods the set with items the next solve zeroes again. `x` (K) and
// `residual` = b − A x are warm starts and results; `working_set` holds the support on exit.
void SolveLassoOnWorkingSet(const NormalizedProblem& problem, double lambda,
                            const Eigen::VectorXd& penalty, const CubatureOptions& options,
                            std::vector<int>* working_set, Eigen::VectorXd* x,
                            Eigen::VectorXd* residual) {
  constexpr size_t kViolatorBatch = 32;
  const int k_items = static_cast<int>(problem.a.cols());
  const double step_tolerance = 1e-3 * options.tolerance;
  std::vector<bool> in_set(k_items, false);
  // Each pass costs one full correlation pass over A; the bound only guards against cycling.
  constexpr int kMaxPasses = 200;
  for (int pass = 0; pass < kMaxPasses; ++pass) {
    SolveNonNegativeLassoCd(problem.a, *working_set, lambda, penalty, options.max_sweeps,
                            step_tolerance, x, residual);
    std::fill(in_set.begin(), in_set.end(), false);
    working_set->erase(std::remove_if(working_set->begin(), working_set->end(),
                                      [x](int k) { return (*x)(k) <= 0; }),
                       working_set->end());
    for (const int k : *working_set) in_set[k] = true;
    const Eigen::VectorXd c = Correlations(problem.a, *residual);
    // With unit columns a zero item's coordinate step equals its excess, so items below the
    // step tolerance would not move (exact duplicates of support items sit at excess ≈ 0).
    std::vector<std::pair<double, int>> violators;
    for (const int k : problem.candidates) {
      const double excess = c(k) - lambda * penalty(k);
      if (!in_set[k] && excess > step_tolerance) violators.emplace_back(-excess, k);
    }
    if (violators.empty()) return;
    const size_t add = std::min(violators.size(), kViolatorBatch);
    std::partial_sort(violators.begin(), violators.begin() + add, violators.end());
    for (size_t i = 0; i < add; ++i) working_set->push_back(violators[i].second);
  }
}

Support TrainReweightedLasso(const NormalizedProblem& problem, const CubatureOptions& options) {
  const int k_items = static_cast<int>(problem.a.cols());
  Eigen::VectorXd x = Eigen::VectorXd::Zero(k_items);
  Eigen::VectorXd residual = problem.b;
  const Eigen::VectorXd c0 = Correlations(problem.a, residual);
  double lambda_max = 0.0;  // The smallest λ at which x = 0 is optimal.
  for (const int k : problem.candidates) lambda_max = std::max(lambda_max, c0(k));

  Support best;
  best.error = problem.b.norm();  // The empty support, until a refit does better.
  int iterations = 0;
  std::vector<int> working_set;
  for (int step = 1; step <= options.max_lambda_steps; ++step) {
    const double lambda = lambda_max * std::pow(options.lambda_decay, step);
    Eigen::VectorXd penalty = Eigen::VectorXd::Ones(k_items);
    for (int round = 0; round < options.reweighting_rounds; ++round) {
      if (round > 0) {
        const int nonzero = static_cast<int>((x.array() > 0).count());
        if (nonzero == 0) break;
        const double epsilon = options.reweight_epsilon * x.sum() / nonzero;
        penalty = epsilon / (x.array() + epsilon);
      }
      SolveLassoOnWorkingSet(problem, lambda, penalty, options, &working_set, &x, &residual);
      ++iterations;
    }
    std::vector<int> items = working_set;
    std::sort(items.begin(), items.end());
    if (static_cast<int>(items.size()) > options.max_support) break;  // Supports only grow.
    if (items.empty()) continue;
    Support refit = RefitSupport(problem, std::move(items));
    VLOG(1) << "cubature lasso: λ/λ_max = " << lambda / lambda_max << ", Lasso support "
            << working_set.size() << ", refit |T| = " << refit.items.size() << ", error "
            << refit.error;
    const bool reached = refit.error <= options.tolerance;
    if (reached || refit.error < best.error) best = std::move(refit);
    if (reached) break;
  }
  best.iterations = iterations;
  return best;
}

// Is `a` better than `b`: meeting the tolerance first, then fewer items, then lower error.
bool Better(const Support& a, const Support& b, double tolerance) {
  const bool a_ok = a.error <= tolerance, b_ok = b.error <= tolerance;
  if (a_ok != b_ok) return a_ok;
  if (!a_ok) return a.error < b.error;
  if (a.items.size() != b.items.size()) return a.items.size() < b.items.size();
  return a.error < b.error;
}

}  // namespace

DenseCubatureSamples::DenseCubatureSamples(std::vector<Eigen::MatrixXd> samples)
    : samples_(std::move(samples)) {
  CHECK(!samples_.empty()) << "DenseCubatureSamples needs at least one sample";
  CHECK(samples_.front().size() > 0) << "DenseCubatureSamples: empty contribution matrix";
  for (const Eigen::MatrixXd& s : samples_)
    CHECK(s.rows() == samples_.front().rows() && s.cols() == samples_.front().cols())
        << "DenseCubatureSamples: samples differ in shape";
}

void DenseCubatureSamples::Contributions(int sample, Eigen::MatrixXd* contributions) const {
  CHECK(sample >= 0 && sample < num_samples()) << "sample " << sample << " out of range";
  *contributions = samples_[sample];
}

RowScaledSamples::RowScaledSamples(const CubatureSamples& samples, Eigen::VectorXd row_scales)
    : samples_(samples), row_scales_(std::move(row_scales)) {
  CHECK_EQ(row_scales_.size(), samples_.dimension()) << "RowScaledSamples: one scale per row";
}

void RowScaledSamples::Contributions(int sample, Eigen::MatrixXd* contributions) const {
  samples_.Contributions(sample, contributions);
  *contributions = row_scales_.asDiagonal() * *contributions;
}

StatusOr<Eigen::VectorXd> BalancedRowScales(const CubatureSamples& samples,
                                            const std::vector<RowBlock>& blocks) {
  const int d = samples.dimension(), s_count = samples.num_samples();
  for (const RowBlock& block : blocks)
    if (block.begin < 0 || block.size < 1 || block.begin + block.size > d)
      return Status::Error("BalancedRowScales: block [" + std::to_string(block.begin) + ", " +
                           std::to_string(block.begin + block.size) + ") outside the " +
                           std::to_string(d) + " rows");
  Eigen::MatrixXd sums(d, s_count);  // Column s: the full sum b_s.
  tbb::parallel_for(0, s_count, [&](int s) {
    Eigen::MatrixXd g;
    samples.Contributions(s, &g);
    sums.col(s) = g.rowwise().sum();
  });
  Eigen::VectorXd scales = Eigen::VectorXd::Ones(d);
  for (const RowBlock& block : blocks) {
    const double rms =
        std::sqrt(sums.middleRows(block.begin, block.size).squaredNorm() / s_count);
    if (!(rms > 0) || !std::isfinite(rms))
      return Status::Error("BalancedRowScales: rows [" + std::to_string(block.begin) + ", " +
                           std::to_string(block.begin + block.size) +
                           ") have a zero or non-finite full sum in every sample");
    scales.segment(block.begin, block.size).setConstant(1.0 / rms);
  }
  return scales;
}

std::vector<RowBlock> FrameRowBlocks(int r) {
  CHECK_GE(r, 0);
  std::vector<RowBlock> blocks;
  if (r > 0) blocks.push_back({0, r});
  blocks.push_back({r, 3});
  blocks.push_back({r + 3, 3});
  return blocks;
}

const char* CubatureMethodName(CubatureMethod method) {
  switch (method) {
    case CubatureMethod::kReweightedLasso:
      return "ReweightedLasso";
    case CubatureMethod::kGreedyNnls:
      return "GreedyNnls";
    case CubatureMethod::kBestOfBoth:
      return "BestOfBoth";
  }
  LOG(FATAL) << "unknown CubatureMethod " << static_cast<int>(method);
  return "";
}

bool CubatureOptions::IsValid(std::string* why) const {
  auto fail = [why](const std::string& message) {
    if (why != nullptr) *why = "CubatureOptions." + message;
    return false;
  };
  if (!(tolerance > 0 && tolerance < 1))
    return fail("tolerance must be in (0, 1), got " + std::to_string(tolerance));
  if (max_support < 1) return fail("max_support must be ≥ 1, got " + std::to_string(max_support));
  if (max_lambda_steps < 1)
    return fail("max_lambda_steps must be ≥ 1, got " + std::to_string(max_lambda_steps));
  if (!(lambda_decay > 0 && lambda_decay < 1))
    return fail("lambda_decay must be in (0, 1), got " + std::to_string(lambda_decay));
  if (reweighting_rounds < 1)
    return fail("reweighting_rounds must be ≥ 1, got " + std::to_string(reweighting_rounds));
  if (!(reweight_epsilon > 0))
    return fail("reweight_epsilon must be > 0, got " + std::to_string(reweight_epsilon));
  if (max_sweeps < 1) return fail("max_sweeps must be ≥ 1, got " + std::to_string(max_sweeps));
  if (greedy_candidates < 0)
    return fail("greedy_candidates must be ≥ 0, got " + std::to_string(greedy_candidates));
  switch (method) {
    case CubatureMethod::kReweightedLasso:
    case CubatureMethod::kGreedyNnls:
    case CubatureMethod::kBestOfBoth:
      return true;
  }
  return fail("method has an unknown value " + std::to_string(static_cast<int>(method)));
}

StatusOr<CubatureResult> TrainCubature(const CubatureSamples& training,
                                       const CubatureSamples* heldout,
                                       const CubatureOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) return Status::Error("TrainCubature: " + why);
  if (training.num_items() < 1 || training.dimension() < 1 || training.num_samples() < 1)
    return Status::Error("TrainCubature: training samples must have K, d, S ≥ 1, got K = " +
                         std::to_string(training.num_items()) +
                         ", d = " + std::to_string(training.dimension()) +
                         ", S = " + std::to_string(training.num_samples()));
  if (heldout != nullptr && (heldout->num_items() != training.num_items() ||
                             heldout->dimension() != training.dimension()))
    return Status::Error(
        "TrainCubature: held-out samples have K = " + std::to_string(heldout->num_items()) +
        ", d = " + std::to_string(heldout->dimension()) + ", training has K = " +
        std::to_string(training.num_items()) + ", d = " + std::to_string(training.dimension()));
  // Balanced blocks: both sets scaled by the training set's scales.
  std::unique_ptr<RowScaledSamples> scaled_training, scaled_heldout;
  if (!options.balance_blocks.empty()) {
    StatusOr<Eigen::VectorXd> scales = BalancedRowScales(training, options.balance_blocks);
    if (!scales.ok()) return Status::Error("TrainCubature: " + scales.status().message());
    scaled_training = std::make_unique<RowScaledSamples>(training, scales.value());
    if (heldout != nullptr)
      scaled_heldout = std::make_unique<RowScaledSamples>(*heldout, std::move(scales).value());
  }
  const CubatureSamples& fitted = scaled_training ? *scaled_training : training;
  const CubatureSamples* measured = scaled_training ? scaled_heldout.get() : heldout;
  StatusOr<NormalizedProblem> problem = BuildProblem(fitted);
  if (!problem.ok()) return problem.status();

  Support support;
  CubatureMethod used = options.method;
  switch (options.method) {
    case CubatureMethod::kReweightedLasso:
      support = TrainReweightedLasso(problem.value(), options);
      break;
    case CubatureMethod::kGreedyNnls:
      support = TrainGreedy(problem.value(), options);
      break;
    case CubatureMethod::kBestOfBoth: {
      Support lasso = TrainReweightedLasso(problem.value(), options);
      Support greedy = TrainGreedy(problem.value(), options);
      const bool lasso_better = Better(lasso, greedy, options.tolerance);
      used = lasso_better ? CubatureMethod::kReweightedLasso : CubatureMethod::kGreedyNnls;
      const int iterations = lasso.iterations + greedy.iterations;
      support = lasso_better ? std::move(lasso) : std::move(greedy);
      support.iterations = iterations;
      break;
    }
    default:
      LOG(FATAL) << "unhandled CubatureMethod " << static_cast<int>(options.method);
  }

  // Back to the caller's units, items ascending.
  std::vector<int> order(support.items.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](int i, int j) { return support.items[i] < support.items[j]; });
  CubatureResult result;
  result.weights.resize(static_cast<Eigen::Index>(order.size()));
  for (size_t i = 0; i < order.size(); ++i) {
    const int k = support.items[order[i]];
    result.indices.push_back(k);
    result.weights(i) = support.v(order[i]) / problem.value().column_norms(k);
  }
  result.fraction = static_cast<double>(result.indices.size()) / training.num_items();
  result.train_error = support.error;
  result.iterations = support.iterations;
  result.reached_tolerance = support.error <= options.tolerance;
  result.method = used;
  result.heldout_error = std::numeric_limits<double>::quiet_NaN();
  if (measured != nullptr) {
    StatusOr<double> error = CubatureRelativeError(*measured, result.indices, result.weights);
    if (!error.ok()) return error.status();
    result.heldout_error = error.value();
  }
  return result;
}

StatusOr<double> CubatureRelativeError(const CubatureSamples& samples,
                                       const std::vector<int>& indices,
                                       const Eigen::VectorXd& weights) {
  if (static_cast<Eigen::Index>(indices.size()) != weights.size())
    return Status::Error("CubatureRelativeError: " + std::to_string(indices.size()) +
                         " indices but " + std::to_string(weights.size()) + " weights");
  for (const int k : indices)
    if (k < 0 || k >= samples.num_items())
      return Status::Error("CubatureRelativeError: index " + std::to_string(k) + " outside [0, " +
                           std::to_string(samples.num_items()) + ")");
  const int s_count = samples.num_samples();
  if (s_count < 1) return Status::Error("CubatureRelativeError: no samples");
  std::vector<double> relative(s_count);
  tbb::parallel_for(0, s_count, [&](int s) {
    Eigen::MatrixXd g;
    samples.Contributions(s, &g);
    CHECK(g.rows() == samples.dimension() && g.cols() == samples.num_items())
        << SampleName("evaluated", s) << " has contributions of the wrong shape";
    Eigen::VectorXd difference = g.rowwise().sum();
    const double norm = difference.norm();
    for (size_t i = 0; i < indices.size(); ++i) difference -= weights(i) * g.col(indices[i]);
    relative[s] = norm > 0 ? difference.norm() / norm : std::numeric_limits<double>::quiet_NaN();
  });
  double sum_squares = 0.0;
  for (int s = 0; s < s_count; ++s) {
    if (std::isnan(relative[s]))
      return Status::Error("CubatureRelativeError: " + SampleName("evaluated", s) +
                           " has a zero full sum; its relative error is undefined");
    sum_squares += relative[s] * relative[s];
  }
  return std::sqrt(sum_squares / s_count);
}

StatusOr<Eigen::MatrixXd> SampleModalCoordinates(const Eigen::VectorXd& frequencies, double scale,
                                                 int num_samples, uint64_t seed) {
  if (frequencies.size() < 1) return Status::Error("SampleModalCoordinates: frequencies is empty");
  for (Eigen::Index k = 0; k < frequencies.size(); ++k)
    if (!(frequencies(k) > 0) || !std::isfinite(frequencies(k)))
      return Status::Error("SampleModalCoordinates: frequencies[" + std::to_string(k) +
                           "] must be positive and finite, got " + std::to_string(frequencies(k)));
  if (!(scale > 0) || !std::isfinite(scale))
    return Status::Error("SampleModalCoordinates: scale must be positive, got " +
                         std::to_string(scale));
  if (num_samples < 1)
    return Status::Error("SampleModalCoordinates: num_samples must be ≥ 1, got " +
                         std::to_string(num_samples));
  const Eigen::VectorXd sigma = scale * frequencies.minCoeff() * frequencies.cwiseInverse();
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::MatrixXd u(frequencies.size(), num_samples);
  for (int s = 0; s < num_samples; ++s)
    for (Eigen::Index k = 0; k < frequencies.size(); ++k) u(k, s) = sigma(k) * normal(rng);
  return u;
}

}  // namespace deformplan
