#include "core/cubature/cubature.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <set>

#include "core/mesh/box_tet_mesh.h"

namespace deformplan {
namespace {

using ::testing::HasSubstr;

Eigen::MatrixXd RandomMatrix(int rows, int cols, std::mt19937_64* rng) {
  std::normal_distribution<double> normal;
  Eigen::MatrixXd m(rows, cols);
  for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = normal(*rng);
  return m;
}

// Invariants every trained cubature must satisfy, checked against an independent evaluation.
void ExpectWellFormed(const CubatureResult& result, const CubatureSamples& training) {
  ASSERT_EQ(result.weights.size(), static_cast<Eigen::Index>(result.indices.size()));
  EXPECT_TRUE((result.weights.array() > 0).all()) << result.weights.transpose();
  std::set<int> unique(result.indices.begin(), result.indices.end());
  EXPECT_EQ(unique.size(), result.indices.size());
  EXPECT_TRUE(std::is_sorted(result.indices.begin(), result.indices.end()));
  EXPECT_DOUBLE_EQ(result.fraction,
                   static_cast<double>(result.indices.size()) / training.num_items());
  const StatusOr<double> error = CubatureRelativeError(training, result.indices, result.weights);
  ASSERT_TRUE(error.ok()) << error.status().message();
  EXPECT_NEAR(error.value(), result.train_error, 1e-9 + 1e-6 * result.train_error);
}

// K items, each a positive multiple of one of `basis` random contributions: the full sum is
// exactly Σ_b (Σ_{k of b} c_k) g_b, so one item per basis vector represents it.
std::vector<Eigen::MatrixXd> ScaledCopies(int basis, int items, int d, int samples, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> scale(0.1, 3.0);
  std::vector<int> owner(items);
  std::vector<double> factor(items);
  for (int k = 0; k < items; ++k) owner[k] = k % basis, factor[k] = scale(rng);
  std::vector<Eigen::MatrixXd> out;
  for (int s = 0; s < samples; ++s) {
    const Eigen::MatrixXd g = RandomMatrix(d, basis, &rng);
    Eigen::MatrixXd contributions(d, items);
    for (int k = 0; k < items; ++k) contributions.col(k) = factor[k] * g.col(owner[k]);
    out.push_back(contributions);
  }
  return out;
}

class CubatureMethodTest : public ::testing::TestWithParam<CubatureMethod> {};

TEST_P(CubatureMethodTest, RecoversAnExactlyRepresentableSum) {
  const DenseCubatureSamples training(ScaledCopies(4, 300, 6, 20, 1));
  CubatureOptions options;
  options.method = GetParam();
  options.tolerance = 1e-8;
  const StatusOr<CubatureResult> result = TrainCubature(training, nullptr, options);
  ASSERT_TRUE(result.ok()) << result.status().message();
  ExpectWellFormed(result.value(), training);
  EXPECT_TRUE(result.value().reached_tolerance);
  EXPECT_LT(result.value().train_error, 1e-8);
  // Four basis vectors in general position: at least four items, and an exact fit needs no more.
  EXPECT_EQ(result.value().indices.size(), 4u);
  std::set<int> owners;
  for (const int k : result.value().indices) owners.insert(k % 4);
  EXPECT_EQ(owners.size(), 4u);
  EXPECT_TRUE(std::isnan(result.value().heldout_error));
}

// Items g_k(s) = Φ_k c(s) with a latent c ∈ R^q: every sample lies in the same q-dimensional
// family, so weights that fit the training samples carry over to unseen c.
std::vector<Eigen::MatrixXd> LatentSamples(const std::vector<Eigen::MatrixXd>& phi, int samples,
                                           std::mt19937_64* rng) {
  const int d = static_cast<int>(phi.front().rows()), q = static_cast<int>(phi.front().cols());
  std::vector<Eigen::MatrixXd> out;
  for (int s = 0; s < samples; ++s) {
    const Eigen::VectorXd c = RandomMatrix(q, 1, rng);
    Eigen::MatrixXd contributions(d, static_cast<Eigen::Index>(phi.size()));
    for (size_t k = 0; k < phi.size(); ++k) contributions.col(k) = phi[k] * c;
    out.push_back(contributions);
  }
  return out;
}

// Items of rank J: Φ_k = Σ_j α_kj Ψ_j with α ≥ 0 and J = 5 random prototypes Ψ_j (8 × 4), so
// the contribution matrix has rank 5 whatever the samples. Once the training samples determine
// the 5 coefficients (d·S ≥ J), a training fit is a fit of Σ_k Φ_k itself and must hold for every
// unseen c; a trainer that fits the training samples by other means fails on the held-out set.
std::vector<Eigen::MatrixXd> RankJItems(int items, int rank, std::mt19937_64* rng) {
  std::vector<Eigen::MatrixXd> prototypes;
  for (int j = 0; j < rank; ++j) prototypes.push_back(RandomMatrix(8, 4, rng));
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::vector<Eigen::MatrixXd> phi;
  for (int k = 0; k < items; ++k) {
    Eigen::MatrixXd p = Eigen::MatrixXd::Zero(8, 4);
    for (int j = 0; j < rank; ++j) p += uniform(*rng) * prototypes[j];
    phi.push_back(p);
  }
  return phi;
}

TEST_P(CubatureMethodTest, GeneralizesOnARandomLowRankProblem) {
  std::mt19937_64 rng(23);
  const std::vector<Eigen::MatrixXd> phi = RankJItems(800, 5, &rng);
  const DenseCubatureSamples training(LatentSamples(phi, 40, &rng));
  const DenseCubatureSamples heldout(LatentSamples(phi, 40, &rng));
  CubatureOptions options;
  options.method = GetParam();
  options.tolerance = 1e-3;
  const StatusOr<CubatureResult> result = TrainCubature(training, &heldout, options);
  ASSERT_TRUE(result.ok()) << result.status().message();
  ExpectWellFormed(result.value(), training);
  EXPECT_TRUE(result.value().reached_tolerance);
  EXPECT_LE(result.value().heldout_error, options.tolerance);
  EXPECT_LE(result.value().indices.size(), 5u);  // Carathéodory in the 5-dimensional span.
}

// The contrast: items of full rank (8 × 4 = 32 independent directions) trained on a single
// sample, which 8 equations pin down, fit that sample but not the latent family.
TEST(Cubature, HeldOutErrorExposesTooFewTrainingSamples) {
  std::mt19937_64 rng(29);
  std::vector<Eigen::MatrixXd> phi;
  for (int k = 0; k < 300; ++k)
    phi.push_back(Eigen::MatrixXd::Ones(8, 4) + 0.5 * RandomMatrix(8, 4, &rng));
  const DenseCubatureSamples training(LatentSamples(phi, 1, &rng));
  const DenseCubatureSamples heldout(LatentSamples(phi, 40, &rng));
  CubatureOptions options;
  options.tolerance = 1e-3;
  const StatusOr<CubatureResult> result = TrainCubature(training, &heldout, options);
  ASSERT_TRUE(result.ok()) << result.status().message();
  EXPECT_TRUE(result.value().reached_tolerance);
  EXPECT_LE(result.value().indices.size(), 8u);
  EXPECT_GT(result.value().heldout_error, 10 * options.tolerance);
}

// Element contributions V_e f(x_e) of a random cubic vector field f: R^3 → R^3 at the
// element centroids of a box mesh. Σ_e V_e f(x_e) is a linear function of the 20 moments
// Σ_e V_e m(x_e) of the cubic monomials m, so a rule matching those moments with non-negative
// weights (Tchakaloff: ≤ 20 points suffice) integrates every such field exactly.
class PolynomialIntegrand : public CubatureSamples {
 public:
  PolynomialIntegrand(const TetMesh& mesh, int samples, uint64_t seed) {
    volumes_.resize(mesh.num_tets());
    centroids_.resize(3, mesh.num_tets());
    for (int e = 0; e < mesh.num_tets(); ++e) {
      Eigen::Matrix3d edges;
      for (int c = 0; c < 3; ++c)
        edges.col(c) = mesh.rest.col(mesh.tets(c + 1, e)) - mesh.rest.col(mesh.tets(0, e));
      volumes_(e) = edges.determinant() / 6.0;
      centroids_.col(e).setZero();
      for (int c = 0; c < 4; ++c) centroids_.col(e) += 0.25 * mesh.rest.col(mesh.tets(c, e));
    }
    std::mt19937_64 rng(seed);
    for (int s = 0; s < samples; ++s) coefficients_.push_back(RandomMatrix(3, 20, &rng));
  }
  int num_items() const override { return static_cast<int>(volumes_.size()); }
  int num_samples() const override { return static_cast<int>(coefficients_.size()); }
  int dimension() const override { return 3; }
  void Contributions(int sample, Eigen::MatrixXd* contributions) const override {
    contributions->resize(3, num_items());
    for (int e = 0; e < num_items(); ++e)
      contributions->col(e) = volumes_(e) * coefficients_[sample] * Monomials(centroids_.col(e));
  }

 private:
  // The 20 monomials of total degree ≤ 3 in (x, y, z).
  static Eigen::VectorXd Monomials(const Eigen::Vector3d& p) {
    Eigen::VectorXd m(20);
    int n = 0;
    for (int i = 0; i <= 3; ++i)
      for (int j = 0; i + j <= 3; ++j)
        for (int k = 0; i + j + k <= 3; ++k)
          m(n++) = std::pow(p.x(), i) * std::pow(p.y(), j) * std::pow(p.z(), k);
    CHECK_EQ(n, 20);
    return m;
  }

  Eigen::VectorXd volumes_;                    // E
  Eigen::Matrix3Xd centroids_;                 // 3 × E
  std::vector<Eigen::MatrixXd> coefficients_;  // per sample 3 × 20
};

TEST_P(CubatureMethodTest, IntegratesSmoothFieldsOverABoxMeshWithFewElements) {
  const TetMesh mesh = MakeBoxTetMesh({8, 6, 5}, {2.0, 1.5, 1.0}, {-1.0, 0.0, 0.5});
  const PolynomialIntegrand training(mesh, 30, 31);
  const PolynomialIntegrand heldout(mesh, 30, 37);
  CubatureOptions options;
  options.method = GetParam();
  options.tolerance = 1e-6;
  const StatusOr<CubatureResult> result = TrainCubature(training, &heldout, options);
  ASSERT_TRUE(result.ok()) << result.status().message();
  ExpectWellFormed(result.value(), training);
  EXPECT_TRUE(result.value().reached_tolerance);
  EXPECT_LE(result.value().heldout_error, options.tolerance);
  EXPECT_LE(result.value().indices.size(), 20u);  // Of 1440 elements.
  EXPECT_LT(result.value().fraction, 0.015);
}

TEST_P(CubatureMethodTest, StopsAtMaxSupport) {
  const DenseCubatureSamples training(ScaledCopies(6, 60, 8, 10, 3));
  CubatureOptions options;
  options.method = GetParam();
  options.tolerance = 1e-6;
  options.max_support = 3;
  const StatusOr<CubatureResult> result = TrainCubature(training, nullptr, options);
  ASSERT_TRUE(result.ok()) << result.status().message();
  ExpectWellFormed(result.value(), training);
  EXPECT_LE(result.value().indices.size(), 3u);
  EXPECT_FALSE(result.value().reached_tolerance);
  EXPECT_GT(result.value().train_error, options.tolerance);
}

INSTANTIATE_TEST_SUITE_P(AllMethods, CubatureMethodTest,
                         ::testing::Values(CubatureMethod::kReweightedLasso,
                                           CubatureMethod::kGreedyNnls,
                                           CubatureMethod::kBestOfBoth),
                         [](const ::testing::TestParamInfo<CubatureMethod>& info) {
                           return std::string(CubatureMethodName(info.param));
                         });

TEST(Cubature, BestOfBothKeepsTheSmallerSupport) {
  std::mt19937_64 rng(41);
  std::vector<Eigen::MatrixXd> phi;
  for (int k = 0; k < 400; ++k)
    phi.push_back(Eigen::MatrixXd::Ones(6, 3) + 0.5 * RandomMatrix(6, 3, &rng));
  const DenseCubatureSamples training(LatentSamples(phi, 30, &rng));
  CubatureOptions options;
  options.tolerance = 1e-2;
  size_t smallest = std::numeric_limits<size_t>::max();
  for (const CubatureMethod method :
       {CubatureMethod::kReweightedLasso, CubatureMethod::kGreedyNnls}) {
    options.method = method;
    const StatusOr<CubatureResult> single = TrainCubature(training, nullptr, options);
    ASSERT_TRUE(single.ok());
    ASSERT_TRUE(single.value().reached_tolerance);
    smallest = std::min(smallest, single.value().indices.size());
  }
  options.method = CubatureMethod::kBestOfBoth;
  const StatusOr<CubatureResult> best = TrainCubature(training, nullptr, options);
  ASSERT_TRUE(best.ok());
  EXPECT_EQ(best.value().indices.size(), smallest);
}

TEST(Cubature, GreedyOnRandomCandidateSubsetsStillMeetsTheTolerance) {
  const TetMesh mesh = MakeBoxTetMesh({6, 6, 6}, {1.0, 1.0, 1.0});
  const PolynomialIntegrand training(mesh, 20, 43);
  CubatureOptions options;
  options.method = CubatureMethod::kGreedyNnls;
  options.tolerance = 1e-4;
  options.greedy_candidates = 100;  // Of 1296 elements per step.
  const StatusOr<CubatureResult> result = TrainCubature(training, nullptr, options);
  ASSERT_TRUE(result.ok()) << result.status().message();
  ExpectWellFormed(result.value(), training);
  EXPECT_TRUE(result.value().reached_tolerance);
}

TEST(Cubature, TrainingIsDeterministic) {
  const TetMesh mesh = MakeBoxTetMesh({12, 10, 10}, {1.0, 1.0, 1.0});  // 7200 elements
  const PolynomialIntegrand training(mesh, 20, 47);
  CubatureOptions options;
  options.method = CubatureMethod::kReweightedLasso;
  options.tolerance = 1e-4;
  const StatusOr<CubatureResult> first = TrainCubature(training, nullptr, options);
  const StatusOr<CubatureResult> second = TrainCubature(training, nullptr, options);
  ASSERT_TRUE(first.ok() && second.ok());
  EXPECT_EQ(first.value().indices, second.value().indices);
  EXPECT_EQ(first.value().weights, second.value().weights);
}

TEST(Cubature, RejectsInvalidOptions) {
  const DenseCubatureSamples training(ScaledCopies(2, 10, 3, 4, 5));
  struct Case {
    const char* field;
    void (*corrupt)(CubatureOptions*);
  };
  const Case cases[] = {
      {"tolerance", [](CubatureOptions* o) { o->tolerance = 0.0; }},
      {"tolerance", [](CubatureOptions* o) { o->tolerance = 1.5; }},
      {"max_support", [](CubatureOptions* o) { o->max_support = 0; }},
      {"max_lambda_steps", [](CubatureOptions* o) { o->max_lambda_steps = 0; }},
      {"lambda_decay", [](CubatureOptions* o) { o->lambda_decay = 1.0; }},
      {"reweighting_rounds", [](CubatureOptions* o) { o->reweighting_rounds = 0; }},
      {"reweight_epsilon", [](CubatureOptions* o) { o->reweight_epsilon = -1.0; }},
      {"max_sweeps", [](CubatureOptions* o) { o->max_sweeps = 0; }},
      {"greedy_candidates", [](CubatureOptions* o) { o->greedy_candidates = -2; }},
      {"method", [](CubatureOptions* o) { o->method = static_cast<CubatureMethod>(9); }},
  };
  EXPECT_TRUE(CubatureOptions().IsValid(nullptr));
  for (const Case& c : cases) {
    CubatureOptions options;
    c.corrupt(&options);
    std::string why;
    EXPECT_FALSE(options.IsValid(&why)) << c.field;
    EXPECT_THAT(why, HasSubstr(c.field));
    const StatusOr<CubatureResult> result = TrainCubature(training, nullptr, options);
    ASSERT_FALSE(result.ok()) << c.field;
    EXPECT_THAT(result.status().message(), HasSubstr(c.field));
  }
}

TEST(Cubature, RejectsASampleWithZeroFullSum) {
  std::vector<Eigen::MatrixXd> samples = ScaledCopies(2, 10, 3, 4, 5);
  samples[2].col(0).setOnes();
  samples[2].rightCols(9).setZero();
  samples[2].col(1).setConstant(-1.0);
  const StatusOr<CubatureResult> result =
      TrainCubature(DenseCubatureSamples(samples), nullptr, CubatureOptions());
  ASSERT_FALSE(result.ok());
  EXPECT_THAT(result.status().message(), HasSubstr("sample 2"));
}

TEST(Cubature, RejectsHeldOutSamplesOfAnotherShape) {
  const DenseCubatureSamples training(ScaledCopies(2, 10, 3, 4, 5));
  const DenseCubatureSamples heldout(ScaledCopies(2, 11, 3, 4, 5));
  const StatusOr<CubatureResult> result = TrainCubature(training, &heldout, CubatureOptions());
  ASSERT_FALSE(result.ok());
  EXPECT_THAT(result.status().message(), HasSubstr("held-out"));
}

TEST(Cubature, RelativeErrorOfTheFullRuleIsZeroAndOfTheEmptyRuleIsOne) {
  const DenseCubatureSamples samples(ScaledCopies(3, 12, 4, 5, 7));
  std::vector<int> all(12);
  std::iota(all.begin(), all.end(), 0);
  EXPECT_NEAR(CubatureRelativeError(samples, all, Eigen::VectorXd::Ones(12)).value(), 0.0, 1e-14);
  EXPECT_NEAR(CubatureRelativeError(samples, {}, Eigen::VectorXd()).value(), 1.0, 1e-14);
  EXPECT_FALSE(CubatureRelativeError(samples, {12}, Eigen::VectorXd::Ones(1)).ok());
  EXPECT_FALSE(CubatureRelativeError(samples, {0, 1}, Eigen::VectorXd::Ones(1)).ok());
}

TEST(SampleModalCoordinates, StandardDeviationsScaleInverselyWithFrequency) {
  const Eigen::VectorXd frequencies = (Eigen::VectorXd(4) << 4.0, 2.0, 8.0, 20.0).finished();
  const int n = 40000;
  const StatusOr<Eigen::MatrixXd> u = SampleModalCoordinates(frequencies, 0.3, n, 9);
  ASSERT_TRUE(u.ok()) << u.status().message();
  ASSERT_EQ(u.value().rows(), 4);
  ASSERT_EQ(u.value().cols(), n);
  for (int k = 0; k < 4; ++k) {
    const double sigma = 0.3 * 2.0 / frequencies(k);  // ω_min = 2.
    const double mean = u.value().row(k).mean();
    const double std = std::sqrt((u.value().row(k).array() - mean).square().mean());
    // Five standard errors of the estimates: mean σ/√n, standard deviation σ/√(2n).
    EXPECT_NEAR(mean, 0.0, 5 * sigma / std::sqrt(n)) << "mode " << k;
    EXPECT_NEAR(std, sigma, 5 * sigma / std::sqrt(2.0 * n)) << "mode " << k;
  }
  EXPECT_EQ(SampleModalCoordinates(frequencies, 0.3, 5, 9).value(),
            SampleModalCoordinates(frequencies, 0.3, 5, 9).value());
  EXPECT_NE(SampleModalCoordinates(frequencies, 0.3, 5, 9).value(),
            SampleModalCoordinates(frequencies, 0.3, 5, 10).value());
}

TEST(SampleModalCoordinates, RejectsBadInput) {
  const Eigen::VectorXd good = Eigen::VectorXd::Ones(3);
  EXPECT_THAT(SampleModalCoordinates(Eigen::VectorXd(), 1.0, 5, 1).status().message(),
              HasSubstr("frequencies"));
  EXPECT_THAT(SampleModalCoordinates(Eigen::Vector3d(1.0, 0.0, 2.0), 1.0, 5, 1).status().message(),
              HasSubstr("frequencies[1]"));
  EXPECT_THAT(SampleModalCoordinates(good, 0.0, 5, 1).status().message(), HasSubstr("scale"));
  EXPECT_THAT(SampleModalCoordinates(good, 1.0, 0, 1).status().message(), HasSubstr("num_samples"));
}

}  // namespace
}  // namespace deformplan

namespace deformplan {
namespace {

// Row 0 is the same large value for every item (any one item, weighted K, sums it exactly);
// row 1 is small and random, so only many items fit it. Row k's relative error of a set:
Eigen::MatrixXd RowRelativeErrors(const DenseCubatureSamples& samples, const CubatureResult& r) {
  Eigen::MatrixXd errors(2, 1);
  for (int row = 0; row < 2; ++row) {
    std::vector<Eigen::MatrixXd> block;
    for (int s = 0; s < samples.num_samples(); ++s) {
      Eigen::MatrixXd g;
      samples.Contributions(s, &g);
      block.push_back(g.row(row));
    }
    errors(row) = CubatureRelativeError(DenseCubatureSamples(block), r.indices, r.weights).value();
  }
  return errors;
}

DenseCubatureSamples LargeAndSmallRows(int items, int samples, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::vector<Eigen::MatrixXd> all;
  for (int s = 0; s < samples; ++s) {
    Eigen::MatrixXd g(2, items);
    for (int k = 0; k < items; ++k) g.col(k) << 1e3, 1e-3 * uniform(rng);
    all.push_back(g);
  }
  return DenseCubatureSamples(all);
}

TEST(Cubature, BalancedBlocksFitASmallBlockTheWholeVectorErrorHides) {
  const DenseCubatureSamples training = LargeAndSmallRows(200, 10, 1);
  const DenseCubatureSamples heldout = LargeAndSmallRows(200, 10, 2);
  CubatureOptions options;
  options.method = CubatureMethod::kGreedyNnls;
  options.tolerance = 1e-2;
  const CubatureResult plain = TrainCubature(training, &heldout, options).value();
  options.balance_blocks = {{0, 1}, {1, 1}};
  const CubatureResult balanced = TrainCubature(training, &heldout, options).value();
  const Eigen::MatrixXd plain_errors = RowRelativeErrors(training, plain);
  const Eigen::MatrixXd balanced_errors = RowRelativeErrors(training, balanced);
  EXPECT_LE(plain.train_error, options.tolerance);
  EXPECT_GT(plain_errors(1), 0.1);  // The small row is missed...
  EXPECT_LE(balanced.train_error, options.tolerance);
  // ...unless balanced. The scaled rows have full sums of equal size (≈ 1 per sample), so
  // neither row error exceeds the combined one by more than √2.
  EXPECT_LE(balanced_errors.maxCoeff(), std::sqrt(2.0) * options.tolerance);
  EXPECT_GT(balanced.indices.size(), plain.indices.size());
}

TEST(Cubature, BalancedRowScalesEqualiseTheBlocksAndRejectBadBlocks) {
  const DenseCubatureSamples samples = LargeAndSmallRows(50, 4, 3);
  const Eigen::VectorXd scales = BalancedRowScales(samples, {{0, 1}, {1, 1}}).value();
  const RowScaledSamples scaled(samples, scales);
  Eigen::Vector2d rms = Eigen::Vector2d::Zero();
  for (int s = 0; s < scaled.num_samples(); ++s) {
    Eigen::MatrixXd g;
    scaled.Contributions(s, &g);
    rms += g.rowwise().sum().cwiseAbs2();
  }
  rms = (rms / scaled.num_samples()).cwiseSqrt();
  EXPECT_NEAR(rms(0), 1.0, 1e-12);
  EXPECT_NEAR(rms(1), 1.0, 1e-12);
  EXPECT_THAT(BalancedRowScales(samples, {{1, 2}}).status().message(), HasSubstr("outside"));
  const DenseCubatureSamples zero({Eigen::MatrixXd::Zero(2, 3)});
  EXPECT_THAT(BalancedRowScales(zero, {{0, 1}}).status().message(), HasSubstr("zero"));
}

TEST(Cubature, FrameRowBlocksAreTheUCWRows) {
  const std::vector<RowBlock> blocks = FrameRowBlocks(4);
  ASSERT_EQ(blocks.size(), 3u);
  EXPECT_EQ(blocks[0].begin, 0);
  EXPECT_EQ(blocks[0].size, 4);
  EXPECT_EQ(blocks[1].begin, 4);
  EXPECT_EQ(blocks[2].begin, 7);
  EXPECT_EQ(blocks[2].size, 3);
  EXPECT_EQ(FrameRowBlocks(0).size(), 2u);
}

}  // namespace
}  // namespace deformplan
