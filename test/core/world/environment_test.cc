#include "core/world/environment.h"

#include <random>
#include <vector>

#include <gtest/gtest.h>
#include <tbb/parallel_for.h>

#include <Eigen/Geometry>

#include "test/testing/test_meshes.h"

namespace deformplan {
namespace {

using testing_meshes::BruteMeshDistance;
using testing_meshes::MakeBoxSurface;
using testing_meshes::MakeLumpySphere;
using testing_meshes::WindingNumber;

// Three random lumpy spheres with random poses, and a box.
std::vector<StaticMesh> RandomObstacles(std::mt19937* rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<StaticMesh> obstacles;
  for (int k = 0; k < 3; ++k) {
    StaticMesh s;
    s.mesh = MakeLumpySphere(24, 12, 0.5, rng);
    s.pose.translation = Eigen::Vector3d(2 * k - 2, u(*rng), u(*rng));
    s.pose.rotation = Eigen::Vector3d(u(*rng), u(*rng), u(*rng));
    s.pose.scale = Eigen::Vector3d(1 + 0.3 * u(*rng), 1 + 0.3 * u(*rng), 1 + 0.3 * u(*rng));
    obstacles.push_back(s);
  }
  obstacles.push_back({MakeBoxSurface({-3, -3, -2}, {3, 3, -1.5}), MeshPose()});
  return obstacles;
}

// Brute-force signed distance: minimum over meshes, inside by winding number.
double BruteSignedDistance(const Environment& env, const Eigen::Vector3d& x) {
  double unsigned_distance = std::numeric_limits<double>::infinity();
  bool inside = false;
  for (int k = 0; k < env.num_meshes(); ++k) {
    unsigned_distance = std::min(unsigned_distance, BruteMeshDistance(x, env.world_mesh(k)));
    inside = inside || WindingNumber(x, env.world_mesh(k)) > 0.5;
  }
  return inside ? -unsigned_distance : unsigned_distance;
}

TEST(Environment, QueriesMatchBruteForceOnRandomObstacles) {
  std::mt19937 rng(7);
  StatusOr<Environment> env = Environment::Create(std::nullopt, RandomObstacles(&rng));
  ASSERT_TRUE(env.ok()) << env.status().message();
  std::uniform_real_distribution<double> u(-1, 1);
  int inside_count = 0;
  for (int n = 0; n < 300; ++n) {
    const Eigen::Vector3d x(3.5 * u(rng), 1.6 * u(rng), -1.0 + 1.6 * u(rng));
    const double expected = BruteSignedDistance(env.value(), x);
    const std::optional<EnvironmentPoint> p = env.value().Query(x);
    ASSERT_TRUE(p.has_value());
    EXPECT_NEAR(p->signed_distance, expected, 1e-12) << "point " << x.transpose();
    EXPECT_NEAR((x - p->closest_point).norm(), std::abs(expected), 1e-12);
    EXPECT_NEAR(p->normal.norm(), 1.0, 1e-12);
    // The normal is the signed-distance gradient: x = closest + sd · n.
    EXPECT_LT((p->closest_point + p->signed_distance * p->normal - x).norm(), 1e-9);
    EXPECT_EQ(env.value().IsInside(x), expected < 0);
    inside_count += expected < 0;
  }
  EXPECT_GT(inside_count, 20);  // The sample exercises both signs.
  EXPECT_LT(inside_count, 280);
}

TEST(Environment, BoundedQueryReportsExactlyThePointsWithinTheBound) {
  std::mt19937 rng(11);
  StatusOr<Environment> env = Environment::Create(std::nullopt, RandomObstacles(&rng));
  ASSERT_TRUE(env.ok()) << env.status().message();
  std::uniform_real_distribution<double> u(-1, 1);
  const double bound = 0.1;
  int reported = 0;
  for (int n = 0; n < 300; ++n) {
    const Eigen::Vector3d x(3.5 * u(rng), 1.6 * u(rng), -1.0 + 1.6 * u(rng));
    const double expected = BruteSignedDistance(env.value(), x);
    const std::optional<EnvironmentPoint> p = env.value().Query(x, bound);
    EXPECT_EQ(p.has_value(), expected <= bound) << "sd " << expected;
    if (p) {
      EXPECT_NEAR(p->signed_distance, expected, 1e-12);
    }
    reported += p.has_value();
  }
  EXPECT_GT(reported, 20);
}

TEST(Environment, GroundFastPathEqualsMeshPathOnABigSlab) {
  const Eigen::Vector3d normal = Eigen::Vector3d(0.2, -0.1, 1.0).normalized();
  const double height = 0.3;
  // A slab 2 km wide whose top face is the ground plane, rotated so its +z is the normal.
  StaticMesh slab{MakeBoxSurface({-1000, -1000, -50}, {1000, 1000, 0}), MeshPose()};
  const Eigen::AngleAxisd tilt(Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), normal));
  slab.pose.rotation = tilt.angle() * tilt.axis();
  slab.pose.translation = height * normal;
  StatusOr<Environment> ground =
      Environment::Create(GroundPlane{Eigen::Vector3d(0.4, -0.2, 2.0), height}, {});
  StatusOr<Environment> mesh = Environment::Create(std::nullopt, {slab});
  ASSERT_TRUE(ground.ok()) << ground.status().message();
  ASSERT_TRUE(mesh.ok()) << mesh.status().message();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int n = 0; n < 200; ++n) {
    const Eigen::Vector3d x(5 * u(rng), 5 * u(rng), 2 * u(rng));
    const std::optional<EnvironmentPoint> a = ground.value().Query(x);
    const std::optional<EnvironmentPoint> b = mesh.value().Query(x);
    ASSERT_TRUE(a && b);
    EXPECT_NEAR(a->signed_distance, b->signed_distance, 1e-9) << x.transpose();
    EXPECT_LT((a->closest_point - b->closest_point).norm(), 1e-9);
    EXPECT_LT((a->normal - b->normal).norm(), 1e-9);
    EXPECT_EQ(ground.value().IsInside(x), mesh.value().IsInside(x));
  }
}

TEST(Environment, ConcurrentQueriesEqualSerialOnes) {
  std::mt19937 rng(5);
  StatusOr<Environment> env = Environment::Create(GroundPlane{}, RandomObstacles(&rng));
  ASSERT_TRUE(env.ok()) << env.status().message();
  std::uniform_real_distribution<double> u(-2, 2);
  const int n = 2000;
  Eigen::Matrix3Xd points(3, n);
  for (int k = 0; k < n; ++k) points.col(k) = Eigen::Vector3d(u(rng), u(rng), u(rng));
  Eigen::VectorXd serial(n), parallel(n);
  for (int k = 0; k < n; ++k) serial[k] = env.value().SignedDistance(points.col(k));
  tbb::parallel_for(0, n, [&](int k) { parallel[k] = env.value().SignedDistance(points.col(k)); });
  EXPECT_EQ(serial, parallel);
}

TEST(Environment, CreateRejectsBadInput) {
  SurfaceMesh open = MakeBoxSurface({0, 0, 0}, {1, 1, 1});
  open.triangles.conservativeResize(3, 11);
  StatusOr<Environment> a = Environment::Create(std::nullopt, {{open, MeshPose()}});
  ASSERT_FALSE(a.ok());
  EXPECT_NE(a.status().message().find("environment mesh 0 is not closed"), std::string::npos)
      << a.status().message();

  SurfaceMesh inverted = MakeBoxSurface({0, 0, 0}, {1, 1, 1});
  inverted.triangles.row(1).swap(inverted.triangles.row(2));
  StatusOr<Environment> b = Environment::Create(
      std::nullopt, {{MakeBoxSurface({0, 0, 0}, {1, 1, 1}), MeshPose()}, {inverted, MeshPose()}});
  ASSERT_FALSE(b.ok());
  EXPECT_NE(b.status().message().find("environment mesh 1 encloses volume -1"), std::string::npos)
      << b.status().message();

  MeshPose flat;
  flat.scale = Eigen::Vector3d(1, 0, 1);
  EXPECT_FALSE(Environment::Create(std::nullopt, {{MakeBoxSurface({0, 0, 0}, {1, 1, 1}), flat}}).ok());
  EXPECT_FALSE(Environment::Create(GroundPlane{Eigen::Vector3d::Zero(), 0}, {}).ok());
}

TEST(Environment, EmptyEnvironmentIsInfinitelyFar) {
  StatusOr<Environment> env = Environment::Create(std::nullopt, {});
  ASSERT_TRUE(env.ok());
  EXPECT_FALSE(env.value().Query(Eigen::Vector3d::Zero()).has_value());
  EXPECT_TRUE(std::isinf(env.value().SignedDistance(Eigen::Vector3d::Zero())));
}

}  // namespace
}  // namespace deformplan
