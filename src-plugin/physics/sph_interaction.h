// SPDX-License-Identifier: GPL-2.0-only
/* SPH equations for solids: the pair terms of the momentum, energy and velocity-gradient sums.
 *
 * Updated-Lagrangian SPH for elastic-plastic solids as in Libersky & Petschek (1991) and
 * Gray, Monaghan & Swift, Comput. Methods Appl. Mech. Engrg. 190 (2001) 6641, with the stress
 * sigma = -P I + S (positive in tension), symmetric pair forces and h_ij = (h_i + h_j)/2:
 *
 *   dv_i/dt   = sum_j m_j ( sigma_i/rho_i^2 + sigma_j/rho_j^2 + (R_i + R_j) f_ij^n - Pi_ij I ) . grad_i W_ij
 *   L_i       = -(1/rho_i) sum_j m_j (v_i - v_j) (x) grad_i W_ij          (velocity gradient dv_a/dx_b)
 *   drho_i/dt = -rho_i tr(L_i)                                            (continuity equation)
 *   de_i/dt   = -sum_j m_j v_ij . (sigma_i/rho_i^2) . grad_i W_ij          (= sigma_i : L_i / rho_i)
 *               + 1/2 sum_j m_j ( Pi_ij I - (R_i + R_j) f_ij^n ) : (v_ij (x) grad_i W_ij)
 *
 * The energy equation makes kinetic + internal energy exactly conserved by the semi-discrete
 * equations: each pair's stress power is what its force takes from the motion, and the dissipative
 * and artificial-stress terms put back as heat what they take. The pair style sums the energy
 * equation in the force pass (same stresses and velocities as the forces) and L in a separate pass
 * with the half-step velocities, for the update of density and stress.
 *
 * Pi_ij is the Monaghan & Gingold (1983) artificial viscosity,
 *   Pi_ij = (-alpha c_ij mu_ij + beta mu_ij^2) / rho_ij  if v_ij . x_ij < 0, else 0,
 *   mu_ij = h_ij v_ij . x_ij / (r_ij^2 + eta^2 h_ij^2),  eta = 0.1,
 * with c_ij, rho_ij the pair means. R_i is the artificial stress of Monaghan (2000) / Gray et al.
 * (2001) against the tensile instability: in the principal frame of sigma_i,
 *   R_i^aa = -epsilon sigma_i^aa / rho_i^2  where sigma_i^aa > 0 (tension), else 0,
 * rotated back, and f_ij = W(r_ij, h_ij) / W(dp0, h_ij) with dp0 the INITIAL particle spacing
 * (m/rho0)^(1/3) (Monaghan 2000; Gray et al. 2001 use the initial spacing): with the current
 * spacing (m/rho)^(1/3) f would grow without bound as the material expands, and W(dp) = 0 below
 * about rho0/27 would make it infinite.
 *
 * Failed particles (fix sph/damage) carry no tension, and none may cross a pair that contains
 * one. For the intact side such a pair is a contact across a crack: it transmits only the
 * compressive normal traction along the line of centres n = x_ij / r_ij, the intact side's
 * sigma/rho^2 replaced by
 *   A^c = min(n . A . n, 0) n (x) n,      so  A^c . grad W = min(n . A . n, 0) (n . grad W) n
 * (grad W is parallel to n). The failed side acts with the compressive part of its own stress
 * (-P I, or with a frictional deviator; its tensile principal stresses, if any, dropped). The
 * artificial stress, which exists only for tension, is left out. An intact particle keeps a failed
 * neighbour in its velocity gradient exactly when its normal stress along the pair is compressive
 * (n . sigma . n <= 0: the pair does work on it), with the normal relative velocity (v_ij . n) n in
 * place of v_ij, and leaves it out when that normal stress is tensile (the pair does no work on it:
 * the crack opens). Then the pair's stress power on the intact side,
 * -m_j min(n.A.n, 0) (n . grad W)(v_ij . n), is its share of sigma : L / rho, pair by pair: the
 * intact particle's energy follows the deformation its density and stress see, and debris sliding
 * along a crack face neither shears it nor is pushed by its shear stress. The failed particle
 * counts all its neighbours with their full relative velocity (it deforms with the rubble around
 * it). The rule does not depend on the pair's motion. Compression and the viscosity still act, so
 * failed material is still pushed, never pulled.
 */
#ifndef SPH_IMPACT_SPH_INTERACTION_H
#define SPH_IMPACT_SPH_INTERACTION_H

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace SPHImpact {

struct ArtificialViscosity {
  double alpha = 1.0;    // linear (bulk) coefficient
  double beta = 2.0;     // quadratic (von Neumann-Richtmyer) coefficient
  static constexpr double eta2 = 0.01;

  // Pi_ij in units of specific stress (Pa m^3/kg). vx = v_ij . x_ij. Branch-free (whether a pair
  // approaches is a near-random branch in the pair loops): mu is zero for a receding pair, through
  // min(vx, 0), and so is Pi.
  inline double Pi(double vx, double r2, double h, double c_mean, double rho_mean) const
  {
    const double mu = h * std::min(vx, 0.0) / (r2 + eta2 * h * h);
    return (-alpha * c_mean * mu + beta * mu * mu) / rho_mean;
  }
};

// Monaghan (1997) signal velocity of a pair, used for the time step: c_i + c_j - 3 w_ij, w_ij the
// approach speed along the line of centres (only when approaching: min(vx, 0), branch-free).
inline double signalVelocity(double c_i, double c_j, double vx, double r)
{
  const double w = r > 0.0 ? std::min(vx, 0.0) / r : 0.0;
  return c_i + c_j - 3.0 * w;
}

// Artificial stress tensor R of one particle from its Cauchy stress (Gray, Monaghan & Swift 2001),
// R^aa = -epsilon sigma^aa / rho_product in the principal frame where sigma^aa > 0: rho_product is
// rho^2 in 3D, rho eta (eta = 2 pi r rho) in the r-z plane of an axisymmetric model, the same
// density factors as the particle's sigma / (rho rho_sph) in the momentum equation.
inline Eigen::Matrix3d artificialStressOver(const Eigen::Matrix3d &sigma, double rho_product,
                                            double epsilon)
{
  if (epsilon <= 0.0) return Eigen::Matrix3d::Zero();
  // no tension, no R: most particles are unstressed or compressed on all axes, and -sigma positive
  // definite (Sylvester's criterion: all leading principal minors > 0) proves every principal stress
  // negative without the eigen decomposition
  const Eigen::Matrix3d c = -sigma;
  if (sigma.isZero(0.0) || (c(0, 0) > 0.0 && c(0, 0) * c(1, 1) - c(0, 1) * c(1, 0) > 0.0 &&
                            c.determinant() > 0.0))
    return Eigen::Matrix3d::Zero();
  // The tensile part sum_a max(lambda_a, 0) P_a from the eigenvalues only, with the spectral
  // projector P_k of the eigenvalue of the sign that occurs once, by Sylvester's formula
  //   P_k = (sigma - lambda_i I)(sigma - lambda_j I) / ((lambda_k - lambda_i)(lambda_k - lambda_j)):
  // one tensile principal stress: lambda_k P_k; two: sigma - lambda_k P_k with the compressive one.
  // The eigenvalues come from the closed-form 3x3 solver (Eigen's computeDirect), about 4x cheaper
  // than the iterative QL decomposition with its eigenvectors; unlike the closed-form eigenvectors
  // (errors of 1e-8 |sigma| where two principal stresses coincide), the projector of the isolated
  // eigenvalue stays accurate to round-off: its denominators are at least its own |lambda_k| apart,
  // and an error in the two coinciding eigenvalues enters it only to second order. The projector
  // is formed from sigma / max |sigma_ab|: its products of two stresses would underflow for the
  // stresses of order 1e-160 Pa that round-off leaves ahead of the waves (0/0 in the projector).
  const double size = sigma.cwiseAbs().maxCoeff();
  const Eigen::Matrix3d unit = sigma / size;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> principal;
  principal.computeDirect(unit, Eigen::EigenvaluesOnly);
  const Eigen::Vector3d &lambda = principal.eigenvalues();    // ascending, of sigma / size
  const int tensile = (lambda(0) > 0.0) + (lambda(1) > 0.0) + (lambda(2) > 0.0);
  if (tensile == 0) return Eigen::Matrix3d::Zero();
  const double scale = -epsilon / rho_product;
  if (tensile == 3) return scale * sigma;
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  if (tensile == 1) {
    const Eigen::Matrix3d P = (unit - lambda(0) * I) * (unit - lambda(1) * I) /
        ((lambda(2) - lambda(0)) * (lambda(2) - lambda(1)));
    return (scale * size * lambda(2)) * P;
  }
  const Eigen::Matrix3d P = (unit - lambda(1) * I) * (unit - lambda(2) * I) /
      ((lambda(0) - lambda(1)) * (lambda(0) - lambda(2)));
  return scale * (sigma - (size * lambda(0)) * P);
}
// R of a 3D particle of density rho: R^aa = -epsilon sigma^aa / rho^2
inline Eigen::Matrix3d artificialStress(const Eigen::Matrix3d &sigma, double rho, double epsilon)
{
  return artificialStressOver(sigma, rho * rho, epsilon);
}

// f_ij^n = (W(r_ij, h_ij) / W(dp, h_ij))^n for the integer exponent n >= 1 of the artificial
// stress, by repeated multiplication (std::pow with a double exponent costs ~10x more per pair).
inline double artificialStressFactor(double w_r, double w_dp, int n)
{
  if (!(w_dp > 0.0)) return 0.0;    // dp0 outside the support (h below dp0/2): no correction
  const double f = w_r / w_dp;
  double fn = f;
  for (int k = 1; k < n; ++k) fn *= f;
  return fn;
}

// A symmetric tensor in Voigt order whose six components are all exactly zero.
inline bool isZeroTensor(const double *v)
{
  return v[0] == 0.0 && v[1] == 0.0 && v[2] == 0.0 && v[3] == 0.0 && v[4] == 0.0 && v[5] == 0.0;
}

// Symmetric 3x3 tensors travel as 6 numbers: xx yy zz xy xz yz.
inline Eigen::Matrix3d fromVoigt(const double *v)
{
  Eigen::Matrix3d m;
  m << v[0], v[3], v[4], v[3], v[1], v[5], v[4], v[5], v[2];
  return m;
}
inline void toVoigt(const Eigen::Matrix3d &m, double *v)
{
  v[0] = m(0, 0);
  v[1] = m(1, 1);
  v[2] = m(2, 2);
  v[3] = 0.5 * (m(0, 1) + m(1, 0));
  v[4] = 0.5 * (m(0, 2) + m(2, 0));
  v[5] = 0.5 * (m(1, 2) + m(2, 1));
}

// True when a symmetric tensor (Voigt order xx yy zz xy xz yz) is negative definite: its negative
// is positive definite (Sylvester's criterion on the leading minors), all compression. Decides
// most particles without an eigen decomposition.
inline bool isNegativeDefinite(const double *v)
{
  const double m11 = -v[0], m22 = -v[1], m33 = -v[2], m12 = -v[3], m13 = -v[4], m23 = -v[5];
  const double minor2 = m11 * m22 - m12 * m12;
  const double det = m11 * (m22 * m33 - m23 * m23) - m12 * (m12 * m33 - m23 * m13) +
      m13 * (m12 * m23 - m22 * m13);
  return m11 > 0.0 && minor2 > 0.0 && det > 0.0;
}

// The compressive part of a symmetric tensor (Voigt order xx yy zz xy xz yz): the tensor with its
// positive principal values set to zero, Q min(lambda, 0) Q^T. A zero or negative definite tensor
// (a failed particle's -P I, the common case) is returned unchanged without the eigen decomposition.
inline void compressivePart(const double *v, double *out)
{
  if (isZeroTensor(v) || isNegativeDefinite(v)) {
    for (int k = 0; k < 6; ++k) out[k] = v[k];
    return;
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> principal(fromVoigt(v));
  const Eigen::Vector3d lambda = principal.eigenvalues().cwiseMin(0.0);
  const Eigen::Matrix3d &Q = principal.eigenvectors();
  toVoigt(Q * lambda.asDiagonal() * Q.transpose(), out);
}

// Failure (fix sph/damage): true when sigma (Voigt, xx yy zz xy xz yz) has no tensile principal
// value (all eigenvalues <= 0). A negative definite sigma is decided without the eigen
// decomposition.
inline bool hasNoTension(const double *sigma)
{
  if (isNegativeDefinite(sigma)) return true;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> principal;
  principal.computeDirect(fromVoigt(sigma), Eigen::EigenvaluesOnly);
  return principal.eigenvalues().maxCoeff() <= 0.0;
}

// n . A . n of a symmetric tensor A (Voigt order xx yy zz xy xz yz) along the unit vector n
inline double normalComponent(const double *A, const double *n)
{
  return A[0] * n[0] * n[0] + A[1] * n[1] * n[1] + A[2] * n[2] * n[2] +
         2.0 * (A[3] * n[0] * n[1] + A[4] * n[0] * n[2] + A[5] * n[1] * n[2]);
}

// The contact form of A . g in a pair with a failed particle: min(n . A . n, 0) (n . g) n, the
// compressive normal traction along the line of centres n (unit) only; g parallel to n.
inline void contactTimesGradient(const double *A, const double *n, const double *g, double *out)
{
  const double scale = std::min(normalComponent(A, n), 0.0) * (n[0] * g[0] + n[1] * g[1] + n[2] * g[2]);
  for (int k = 0; k < 3; k++) out[k] = scale * n[k];
}

// Failure: does particle a leave its neighbour b out of its velocity gradient? An intact particle
// leaves out a failed neighbour where its normal stress along the pair, n . sigma_a . n, is
// tensile: a crack opens there, the pair does no work on a (contactTimesGradient), and a failed
// neighbour does not stretch it. Where that normal stress is compressive (or zero) it keeps the
// neighbour, so that its density sees the pair work its energy is summed over. Failed particles
// count all their neighbours. The rule does not depend on the pair's motion (a rule that kept
// approaching and left out receding neighbours compressed intact particles embedded in debris step
// after step, a ratchet).
inline bool leavesOutOfGradient(bool a_failed, double a_normal_stress, bool b_failed)
{
  return b_failed && !a_failed && a_normal_stress > 0.0;
}
// Can particle a leave out any neighbour? Only an intact particle with a tensile principal stress
// (a normal stress n . sigma . n > 0 along some n); only such a particle needs LV and M summed for
// its renormalised gradient.
inline bool canLeaveOutNeighbours(bool a_failed, bool a_has_no_tension)
{
  return !a_failed && !a_has_no_tension;
}

}    // namespace SPHImpact

#endif
