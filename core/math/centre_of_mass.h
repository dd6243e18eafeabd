// Centre-of-mass normalizations shared by the reduced models: they hold the body-frame shape's
// centre of mass at the origin so that the translation c of p is the centre of mass.
#ifndef DEFORMPLAN_CORE_MATH_CENTRE_OF_MASS_H_
#define DEFORMPLAN_CORE_MATH_CENTRE_OF_MASS_H_

#include <Eigen/Core>

namespace deformplan {

// Σ_j m_j x_j / Σ_j m_j for 3 × V positions and V masses.
Eigen::Vector3d CentreOfMass(const Eigen::Matrix3Xd& positions, const Eigen::VectorXd& masses);

// Subtracts from every column of a 3V × m basis (x, y, z interleaved per vertex) its
// mass-weighted mean displacement, so the basis moves no mass centre.
void RemoveMassWeightedMean(const Eigen::VectorXd& masses, Eigen::MatrixXd* basis);

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_MATH_CENTRE_OF_MASS_H_
