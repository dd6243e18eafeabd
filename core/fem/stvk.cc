#include "core/fem/stvk.h"

#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

namespace deformplan {
namespace {

using Vector9d = Eigen::Matrix<double, 9, 1>;

Eigen::Matrix3d DeformationGradient(const FemModel& model, int tet, const Eigen::VectorXd& u) {
  const Vector9d vec_h = model.gradient_operators[tet] * GatherElement(model.mesh, tet, u);
  return Eigen::Matrix3d::Identity() + Eigen::Map<const Eigen::Matrix3d>(vec_h.data());
}

Eigen::Matrix3d GreenStrain(const Eigen::Matrix3d& f) {
  return 0.5 * (f.transpose() * f - Eigen::Matrix3d::Identity());
}

// S = 2μ E + λ tr(E) I; also the linear stress σ(X) when applied to sym X.
Eigen::Matrix3d SecondPiolaStress(const Material& material, const Eigen::Matrix3d& e) {
  return 2.0 * material.mu() * e + material.lambda() * e.trace() * Eigen::Matrix3d::Identity();
}

Eigen::Matrix3d Sym(const Eigen::Matrix3d& x) { return 0.5 * (x + x.transpose()); }

// Σ_e V_e G_eᵀ vec(P_e) for per-element 3 × 3 stresses given by `stress(t)`, scattered into 3V.
template <typename StressFn>
Eigen::VectorXd AssembleForce(const FemModel& model, const StressFn& stress) {
  Eigen::VectorXd force = Eigen::VectorXd::Zero(3 * model.num_vertices());
  // Elements are computed in parallel, scattered serially (vertices are shared).
  std::vector<Eigen::Matrix<double, 12, 1>> element_forces(model.num_tets());
  tbb::parallel_for(0, model.num_tets(), [&](int t) {
    const Eigen::Matrix3d p = stress(t);
    element_forces[t] = model.element_volumes(t) * model.gradient_operators[t].transpose() *
                        Eigen::Map<const Vector9d>(p.data());
  });
  for (int t = 0; t < model.num_tets(); ++t)
    for (int c = 0; c < 4; ++c) force.segment<3>(3 * model.mesh.tets(c, t)) += element_forces[t].segment<3>(3 * c);
  return force;
}

}  // namespace

Eigen::Matrix3d StvkStress(const Material& material, const Eigen::Matrix3d& f) {
  return f * SecondPiolaStress(material, GreenStrain(f));
}

Eigen::Matrix3d StvkStressDifferential(const Material& material, const Eigen::Matrix3d& f,
                                       const Eigen::Matrix3d& df) {
  const Eigen::Matrix3d d_strain = Sym(f.transpose() * df);
  return df * SecondPiolaStress(material, GreenStrain(f)) + f * SecondPiolaStress(material, d_strain);
}

Eigen::Matrix3d StvkRestStressSecondDifferential(const Material& material, const Eigen::Matrix3d& a,
                                                 const Eigen::Matrix3d& b) {
  return b * SecondPiolaStress(material, Sym(a)) + a * SecondPiolaStress(material, Sym(b)) +
         SecondPiolaStress(material, Sym(a.transpose() * b));
}

double StvkEnergy(const FemModel& model, const Eigen::VectorXd& displacement) {
  CHECK_EQ(displacement.size(), 3 * model.num_vertices());
  const Material& material = model.material;
  // A fixed split (deterministic reduce, grain independent of the thread count): the same sum
  // bit for bit on every run.
  return tbb::parallel_deterministic_reduce(
      tbb::blocked_range<int>(0, model.num_tets(), 256), 0.0,
      [&](const tbb::blocked_range<int>& range, double sum) {
        for (int t = range.begin(); t < range.end(); ++t) {
          const Eigen::Matrix3d e = GreenStrain(DeformationGradient(model, t, displacement));
          sum += model.element_volumes(t) *
                 (material.mu() * e.squaredNorm() + 0.5 * material.lambda() * e.trace() * e.trace());
        }
        return sum;
      },
      [](double a, double b) { return a + b; });
}

Eigen::VectorXd StvkInternalForce(const FemModel& model, const Eigen::VectorXd& displacement) {
  CHECK_EQ(displacement.size(), 3 * model.num_vertices());
  return AssembleForce(model, [&](int t) {
    return StvkStress(model.material, DeformationGradient(model, t, displacement));
  });
}

Eigen::SparseMatrix<double> StvkTangentStiffness(const FemModel& model,
                                                 const Eigen::VectorXd& displacement) {
  CHECK_EQ(displacement.size(), 3 * model.num_vertices());
  std::vector<ElementMatrix> element_matrices(model.num_tets());
  tbb::parallel_for(0, model.num_tets(), [&](int t) {
    const Eigen::Matrix3d f = DeformationGradient(model, t, displacement);
    // ∂vec(P)/∂vec(F), one column per unit direction of F.
    Eigen::Matrix<double, 9, 9> dp_df;
    for (int k = 0; k < 9; ++k) {
      Eigen::Matrix3d df = Eigen::Matrix3d::Zero();
      df(k % 3, k / 3) = 1.0;
      const Eigen::Matrix3d dp = StvkStressDifferential(model.material, f, df);
      dp_df.col(k) = Eigen::Map<const Vector9d>(dp.data());
    }
    const ElementGradientOperator& g = model.gradient_operators[t];
    element_matrices[t] = model.element_volumes(t) * g.transpose() * dp_df * g;
  });
  return AssembleElementMatrices(model.mesh, element_matrices);
}

Eigen::VectorXd StvkRestHessianContraction(const FemModel& model, const Eigen::VectorXd& a,
                                           const Eigen::VectorXd& b) {
  CHECK_EQ(a.size(), 3 * model.num_vertices());
  CHECK_EQ(b.size(), 3 * model.num_vertices());
  return AssembleForce(model, [&](int t) {
    const ElementGradientOperator& g = model.gradient_operators[t];
    const Vector9d vec_a = g * GatherElement(model.mesh, t, a);
    const Vector9d vec_b = g * GatherElement(model.mesh, t, b);
    return StvkRestStressSecondDifferential(model.material, Eigen::Map<const Eigen::Matrix3d>(vec_a.data()),
                                            Eigen::Map<const Eigen::Matrix3d>(vec_b.data()));
  });
}

}  // namespace deformplan
