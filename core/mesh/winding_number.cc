#include "core/mesh/winding_number.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <glog/logging.h>
#include <tbb/parallel_for.h>
#include <Eigen/Geometry>

namespace deformplan {
namespace {

constexpr int kLeafSize = 8;
constexpr double kFourPi = 4.0 * M_PI;

}  // namespace

WindingNumber::WindingNumber(const SurfaceMesh& surface, double far_field_ratio)
    : far_field_ratio_(far_field_ratio) {
  CHECK_GT(far_field_ratio, 1.0);
  const int num_triangles = surface.num_triangles();
  triangles_.resize(num_triangles);
  Eigen::Matrix3Xd centers(3, num_triangles);
  for (int f = 0; f < num_triangles; ++f) {
    for (int c = 0; c < 3; ++c) {
      const int v = surface.triangles(c, f);
      CHECK(v >= 0 && v < surface.num_vertices()) << "triangle " << f << " corner " << v;
      triangles_[f].col(c) = surface.vertices.col(v);
    }
    centers.col(f) = triangles_[f].rowwise().mean();
  }
  if (num_triangles > 0) {
    nodes_.reserve(2 * num_triangles / kLeafSize + 2);
    Build(0, num_triangles, &centers);
  }
}

// Splits [begin, end) at the median of the triangle centers along their widest axis.
// triangles_ and centers are permuted together.
int WindingNumber::Build(int begin, int end, Eigen::Matrix3Xd* centers_ptr) {
  Eigen::Matrix3Xd& centers = *centers_ptr;
  const int index = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  Node node;
  node.begin = begin;
  node.end = end;
  double area = 0;
  node.centroid.setZero();
  node.area_vector.setZero();
  for (int f = begin; f < end; ++f) {
    const Eigen::Matrix3d& t = triangles_[f];
    const Eigen::Vector3d n = 0.5 * (t.col(1) - t.col(0)).cross(t.col(2) - t.col(0));
    node.area_vector += n;
    area += n.norm();
    node.centroid += n.norm() * centers.col(f);
  }
  if (area > 0) {
    node.centroid /= area;
  } else {
    node.centroid = centers.middleCols(begin, end - begin).rowwise().mean();
  }
  for (int f = begin; f < end; ++f)
    for (int c = 0; c < 3; ++c)
      node.radius = std::max(node.radius, (triangles_[f].col(c) - node.centroid).norm());

  if (end - begin > kLeafSize) {
    const Eigen::Matrix3Xd block = centers.middleCols(begin, end - begin);
    int axis;
    (block.rowwise().maxCoeff() - block.rowwise().minCoeff()).maxCoeff(&axis);
    std::vector<int> order(end - begin);
    std::iota(order.begin(), order.end(), begin);
    const int mid = (end - begin) / 2;
    std::nth_element(order.begin(), order.begin() + mid, order.end(),
                     [&](int a, int b) { return centers(axis, a) < centers(axis, b); });
    std::vector<Eigen::Matrix3d> moved(end - begin);
    for (int k = 0; k < end - begin; ++k) moved[k] = triangles_[order[k]];
    for (int k = 0; k < end - begin; ++k) {
      triangles_[begin + k] = moved[k];
      centers.col(begin + k) = block.col(order[k] - begin);
    }
    node.left = Build(begin, begin + mid, centers_ptr);
    node.right = Build(begin + mid, end, centers_ptr);
  }
  nodes_[index] = node;
  return index;
}

// Van Oosterom & Strackee's formula for the signed solid angle of a triangle.
double WindingNumber::SolidAngle(int triangle, const Eigen::Vector3d& q) const {
  const Eigen::Matrix3d& t = triangles_[triangle];
  const Eigen::Vector3d a = t.col(0) - q, b = t.col(1) - q, c = t.col(2) - q;
  const double la = a.norm(), lb = b.norm(), lc = c.norm();
  const double numerator = a.dot(b.cross(c));
  const double denominator = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
  return 2.0 * std::atan2(numerator, denominator);
}

double WindingNumber::Evaluate(const Eigen::Vector3d& q) const {
  if (nodes_.empty()) return 0.0;
  double total = 0;
  int stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[stack[--top]];
    const Eigen::Vector3d d = node.centroid - q;
    const double distance = d.norm();
    if (distance > far_field_ratio_ * node.radius) {
      total += node.area_vector.dot(d) / (distance * distance * distance);
    } else if (node.left < 0) {
      for (int f = node.begin; f < node.end; ++f) total += SolidAngle(f, q);
    } else {
      CHECK_LT(top + 2, 128) << "tree deeper than the traversal stack";
      stack[top++] = node.left;
      stack[top++] = node.right;
    }
  }
  return total / kFourPi;
}

Eigen::VectorXd WindingNumber::Evaluate(const Eigen::Matrix3Xd& points) const {
  Eigen::VectorXd w(points.cols());
  tbb::parallel_for(Eigen::Index{0}, points.cols(),
                    [&](Eigen::Index i) { w[i] = Evaluate(Eigen::Vector3d(points.col(i))); });
  return w;
}

double WindingNumber::EvaluateExact(const Eigen::Vector3d& q) const {
  double total = 0;
  for (int f = 0; f < static_cast<int>(triangles_.size()); ++f) total += SolidAngle(f, q);
  return total / kFourPi;
}

}  // namespace deformplan
