// Tests of sph_interaction.h: artificial viscosity, signal velocity and the artificial stress of
// Gray, Monaghan & Swift (2001), against values worked out by hand from the formulas in the papers.
#include <algorithm>
#include <cmath>
#include <cstdlib>

#include <gtest/gtest.h>

#include "physics/kernel.h"
#include "physics/sph_interaction.h"

using namespace SPHImpact;

TEST(ArtificialViscosity, ZeroWhenReceding)
{
  ArtificialViscosity q;
  EXPECT_EQ(q.Pi(+1.0, 1.0, 1.0, 5000.0, 2700.0), 0.0);
  EXPECT_EQ(q.Pi(0.0, 1.0, 1.0, 5000.0, 2700.0), 0.0);
}

TEST(ArtificialViscosity, MonaghanGingoldValue)
{
  // h = 1, r^2 = 1, v.x = -100: mu = h v.x / (r^2 + 0.01 h^2) = -100 / 1.01,
  // Pi = (-alpha c mu + beta mu^2) / rho > 0
  ArtificialViscosity q;
  q.alpha = 1.0;
  q.beta = 2.0;
  const double mu = -100.0 / 1.01;
  const double expected = (-1.0 * 5000.0 * mu + 2.0 * mu * mu) / 2700.0;
  EXPECT_NEAR(q.Pi(-100.0, 1.0, 1.0, 5000.0, 2700.0), expected, 1e-12 * expected);
  EXPECT_GT(expected, 0.0);
}

TEST(SignalVelocity, ApproachAddsThreeTimesTheClosingSpeed)
{
  EXPECT_DOUBLE_EQ(signalVelocity(5000.0, 6000.0, -2.0 * 1000.0, 2.0), 11000.0 + 3000.0);
  EXPECT_DOUBLE_EQ(signalVelocity(5000.0, 6000.0, +2000.0, 2.0), 11000.0);
}

TEST(ArtificialStressFactor, EqualsPowerForIntegerExponents)
{
  for (int n = 1; n <= 6; ++n) {
    const double expected = std::pow(0.37 / 0.81, n);
    EXPECT_NEAR(artificialStressFactor(0.37, 0.81, n), expected, 1e-15 * expected) << "n = " << n;
  }
}

TEST(ArtificialStress, ZeroInCompressionExactly)
{
  // hydrostatic compression plus a small shear that leaves every principal stress negative
  Eigen::Matrix3d sigma = -1.0e9 * Eigen::Matrix3d::Identity();
  sigma(0, 1) = sigma(1, 0) = 2.0e8;
  double v[6];
  toVoigt(artificialStress(sigma, 2700.0, 0.3), v);
  EXPECT_TRUE(isZeroTensor(v));
}

TEST(ArtificialStress, UniaxialTensionGivesMinusEpsilonSigmaOverRhoSquared)
{
  // principal stresses (+2e8, -1e8, -1e8) rotated by 30 degrees about z: R = -eps * 2e8 / rho^2
  // along the rotated x axis and zero across it
  const double c = std::cos(M_PI / 6.0), s = std::sin(M_PI / 6.0);
  Eigen::Matrix3d Q;
  Q << c, -s, 0, s, c, 0, 0, 0, 1;
  const Eigen::Vector3d principal(2.0e8, -1.0e8, -1.0e8);
  const Eigen::Matrix3d sigma = Q * principal.asDiagonal() * Q.transpose();
  const double rho = 2700.0, eps = 0.3;
  const Eigen::Matrix3d R = artificialStress(sigma, rho, eps);
  const double r_tension = -eps * 2.0e8 / (rho * rho);
  const Eigen::Vector3d e1 = Q.col(0), e2 = Q.col(1);
  EXPECT_NEAR(e1.dot(R * e1), r_tension, 1e-9 * std::abs(r_tension));
  EXPECT_NEAR(e2.dot(R * e2), 0.0, 1e-9 * std::abs(r_tension));
  EXPECT_NEAR(R(2, 2), 0.0, 1e-9 * std::abs(r_tension));
  double v[6];
  toVoigt(R, v);
  EXPECT_FALSE(isZeroTensor(v));
}

TEST(ArtificialStress, ShortcutAgreesWithEigenDecompositionOnRandomStresses)
{
  // random symmetric stresses around a compressive mean: where every eigenvalue is negative R is
  // zero, otherwise R carries -eps * (positive eigenvalues) / rho^2 (checked through its trace)
  std::srand(12345);
  const double rho = 2700.0, eps = 0.3;
  int compressed = 0, tension = 0;
  for (int n = 0; n < 2000; ++n) {
    Eigen::Matrix3d a = Eigen::Matrix3d::Random() * 1.0e9;
    Eigen::Matrix3d sigma = 0.5 * (a + a.transpose()) - 0.8e9 * Eigen::Matrix3d::Identity();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(sigma);
    double positive_sum = 0.0;
    for (int k = 0; k < 3; ++k) positive_sum += std::max(es.eigenvalues()(k), 0.0);
    const Eigen::Matrix3d R = artificialStress(sigma, rho, eps);
    if (positive_sum == 0.0) {
      ++compressed;
      EXPECT_TRUE(R.isZero(0.0));
    } else {
      ++tension;
      EXPECT_NEAR(R.trace(), -eps * positive_sum / (rho * rho), 1e-9 * eps * positive_sum / (rho * rho));
    }
  }
  EXPECT_GT(compressed, 100);
  EXPECT_GT(tension, 100);
}

TEST(ArtificialStress, ClosedFormSolverMatchesConstructedPrincipalFramesNearDegeneracy)
{
  // R from stresses built as Q diag(lambda) Q^T with random rotations Q and principal stresses of
  // which two nearly or exactly coincide (uniaxial tension, or equal biaxial tension, as in spall
  // and in a bulging plate), against R = Q diag(-eps max(lambda, 0) / rho^2) Q^T of the
  // construction: the closed-form eigenvectors are the least accurate there
  std::srand(2024);
  const double rho = 2700.0, eps = 0.3;
  const double gaps[] = {0.0, 1e-14, 1e-10, 1e-6, 1e-2};
  double worst = 0.0;
  for (double gap : gaps)
    for (int n = 0; n < 200; ++n) {
      const Eigen::Quaterniond rotation = Eigen::Quaterniond(Eigen::Vector4d::Random()).normalized();
      const Eigen::Matrix3d Q = rotation.toRotationMatrix();
      const double a = 1.0e9 * (0.05 + std::rand() / (double) RAND_MAX);
      const double b = -1.0e9 * (0.05 + std::rand() / (double) RAND_MAX);
      // (a, b, b (1 + gap)): one tensile and two near-equal compressive; (a, a (1 + gap), b)
      const Eigen::Vector3d lambda = (n % 2) ? Eigen::Vector3d(a, b, b * (1.0 + gap))
                                             : Eigen::Vector3d(a, a * (1.0 + gap), b);
      const Eigen::Matrix3d sigma = Q * lambda.asDiagonal() * Q.transpose();
      const Eigen::Vector3d r = (-eps / (rho * rho)) * lambda.cwiseMax(0.0);
      const Eigen::Matrix3d expected = Q * r.asDiagonal() * Q.transpose();
      const Eigen::Matrix3d R = artificialStress(sigma, rho, eps);
      worst = std::max(worst, (R - expected).cwiseAbs().maxCoeff() / expected.cwiseAbs().maxCoeff());
    }
  // of the order of round-off times the stress's condition (|lambda| spread 20x)
  EXPECT_LT(worst, 1e-12);
}

TEST(ArtificialStress, FiniteAndExactForTinyAndHugeStresses)
{
  // the stresses that round-off leaves ahead of the waves (measured: 1e-160 to 1e-164 Pa in the
  // axisymmetric impact deck, with a hoop component): products of two of them underflow. R scales
  // with sigma, so R(s sigma) = s R(sigma) for every scale s.
  const double c = std::cos(0.3), s = std::sin(0.3);
  Eigen::Matrix3d Q;
  Q << c, -s, 0, s, c, 0, 0, 0, 1;
  // an r-z block with a tensile and a compressive principal stress and a tensile hoop stress,
  // within 1 % of the r-z tensile one (as in the deck's case)
  const Eigen::Vector3d lambda(1.0, -2.0, 1.01);
  const Eigen::Matrix3d unit = Q * lambda.asDiagonal() * Q.transpose();
  const double rho = 2700.0, eps = 0.3;
  const Eigen::Matrix3d reference = artificialStress(unit, rho, eps);
  const Eigen::Vector3d r = (-eps / (rho * rho)) * lambda.cwiseMax(0.0);
  EXPECT_LT((reference - Q * r.asDiagonal() * Q.transpose()).cwiseAbs().maxCoeff(), 1e-15 * eps / (rho * rho));
  for (double scale : {1e-300, 1e-163, 1e-160, 1e-20, 1e9, 1e150, 1e300}) {
    const Eigen::Matrix3d R = artificialStress(scale * unit, rho, eps);
    ASSERT_TRUE(R.allFinite()) << "scale " << scale;
    EXPECT_LT((R / scale - reference).cwiseAbs().maxCoeff(), 1e-14 * reference.cwiseAbs().maxCoeff())
        << "scale " << scale;
  }
}

// --- no tension across a failed pair (issue 11) ---------------------------------------------

// a random symmetric stress about a mean of -0.5 GPa (entries up to 1 GPa): about half of them
// have a tensile principal stress (std::rand, seeded by the test)
static Eigen::Matrix3d randomStress()
{
  const Eigen::Matrix3d a = Eigen::Matrix3d::Random() * 1.0e9;
  return 0.5 * (a + a.transpose()) - 0.5e9 * Eigen::Matrix3d::Identity();
}

TEST(CompressivePart, DropsExactlyThePositivePrincipalStresses)
{
  // random symmetric tensors, half of them with tension: the result has the eigenvectors of the
  // input and eigenvalues min(lambda, 0), worked out here by the eigen decomposition
  std::srand(777);
  int unchanged = 0, clipped = 0;
  for (int n = 0; n < 2000; ++n) {
    const Eigen::Matrix3d sigma = randomStress();
    double v[6], c[6];
    toVoigt(sigma, v);
    compressivePart(v, c);
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(sigma);
    const Eigen::Matrix3d expected =
        es.eigenvectors() * es.eigenvalues().cwiseMin(0.0).asDiagonal() * es.eigenvectors().transpose();
    const Eigen::Matrix3d got = fromVoigt(c);
    EXPECT_LT((got - expected).norm(), 1e-6 * sigma.norm());
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eg(got);
    EXPECT_LE(eg.eigenvalues().maxCoeff(), 1e-6 * sigma.norm());
    (es.eigenvalues().maxCoeff() < 0.0 ? unchanged : clipped)++;
  }
  EXPECT_GT(unchanged, 100);
  EXPECT_GT(clipped, 100);
  // pure tension: nothing is left; pure compression: all of it
  const double tension[6] = {1e8, 2e8, 3e8, 0, 0, 0}, compression[6] = {-1e8, -2e8, -3e8, 1e7, 0, 0};
  double out[6];
  compressivePart(tension, out);
  for (double x : out) EXPECT_NEAR(x, 0.0, 1e-6);
  compressivePart(compression, out);
  for (int k = 0; k < 6; ++k) EXPECT_EQ(out[k], compression[k]);
  const double zero[6] = {0, 0, 0, 0, 0, 0};
  compressivePart(zero, out);
  for (double x : out) EXPECT_EQ(x, 0.0);
}

TEST(ContactAcrossACrack, OnlyTheCompressiveNormalTractionAlongThePair)
{
  // random stresses and pair directions: the contact force A^c . g is min(n.A.n, 0) (n.g) n with
  // n.A.n written out here as n^T A n with Eigen, g = -|g| n
  std::srand(99);
  int pushed = 0, free_ = 0;
  for (int k = 0; k < 2000; ++k) {
    const Eigen::Matrix3d sigma = randomStress();
    const Eigen::Vector3d n = Eigen::Vector3d::Random().normalized();
    const Eigen::Vector3d g = -0.7 * n;
    double v[6], out[3];
    toVoigt(sigma, v);
    contactTimesGradient(v, n.data(), g.data(), out);
    const double snn = n.dot(sigma * n);
    EXPECT_NEAR(normalComponent(v, n.data()), snn, 1e-6 * sigma.norm());
    const Eigen::Vector3d expected = std::min(snn, 0.0) * n.dot(g) * n;
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(out[a], expected(a), 1e-6 * sigma.norm());
    // central: along the line of centres
    EXPECT_NEAR(Eigen::Vector3d(out[0], out[1], out[2]).cross(n).norm(), 0.0, 1e-6 * sigma.norm());
    (snn < 0.0 ? pushed : free_)++;
  }
  EXPECT_GT(pushed, 100);
  EXPECT_GT(free_, 100);
  // an isotropic stress -P I (a failed particle) acts in full: -P g
  const double failed[6] = {-2e9, -2e9, -2e9, 0, 0, 0};
  const double n[3] = {0.6, 0.0, 0.8}, g[3] = {-0.3, 0.0, -0.4};
  double out[3];
  contactTimesGradient(failed, n, g, out);
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(out[a], -2e9 * g[a], 1e-3);
}

TEST(ContactAcrossACrack, APureShearGivesNoNormalPushAcrossItsPlanesOfMaximumShear)
{
  // sigma = tau (e_x e_z + e_z e_x), principal stresses +-tau along (e_x +- e_z)/sqrt(2): on the
  // planes of maximum shear (normals e_x and e_z) the normal traction is zero and the shear
  // traction tau, so a frictionless contact across a crack on such a plane transmits nothing. The
  // spectral compressive part of sigma (its tensile principal stress dropped: the rule before this
  // one) pushes across it with a normal traction of -tau/2, computed here with Eigen.
  const double tau = 1.0e8;
  const double shear[6] = {0, 0, 0, 0, tau, 0};
  for (const Eigen::Vector3d &n : {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 0, 1)}) {
    const Eigen::Vector3d g = -n;
    double out[3];
    contactTimesGradient(shear, n.data(), g.data(), out);
    for (double x : out) EXPECT_EQ(x, 0.0);
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(fromVoigt(shear));
    const Eigen::Matrix3d spectral_compressive =
        es.eigenvectors() * es.eigenvalues().cwiseMin(0.0).asDiagonal() * es.eigenvectors().transpose();
    EXPECT_NEAR(n.dot(spectral_compressive * n), -0.5 * tau, 1e-6 * tau);
  }
  // along the compressive principal direction the contact carries the full -tau
  const Eigen::Vector3d n = Eigen::Vector3d(1, 0, -1).normalized();
  double out[3];
  contactTimesGradient(shear, n.data(), n.data(), out);
  EXPECT_NEAR(Eigen::Vector3d(out[0], out[1], out[2]).dot(n), -tau, 1e-6 * tau);
}

TEST(HasNoTension, AgreesWithTheLargestPrincipalStress)
{
  // random symmetric tensors about a mean of -0.5 GPa: the answer is the sign of the largest
  // eigenvalue, worked out here with Eigen's iterative solver (the code uses a shortcut and the
  // direct solver)
  std::srand(4242);
  int compressed = 0, tensile = 0;
  for (int n = 0; n < 4000; ++n) {
    const Eigen::Matrix3d sigma = randomStress();
    double v[6];
    toVoigt(sigma, v);
    const double lambda_max = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(sigma).eigenvalues().maxCoeff();
    if (std::abs(lambda_max) < 1e-6 * sigma.norm()) continue;    // too close to call
    EXPECT_EQ(hasNoTension(v), lambda_max < 0.0) << "largest principal stress " << lambda_max;
    (lambda_max < 0.0 ? compressed : tensile)++;
  }
  EXPECT_GT(compressed, 500);
  EXPECT_GT(tensile, 500);
  // uniaxial strain of a solid: compressive mean stress with one principal stress in tension
  const double shear_tension[6] = {-1e8, -1e8, 2e7, 0, 0, 0};
  EXPECT_FALSE(hasNoTension(shear_tension));
  const double hydrostatic_zero[6] = {0, 0, 0, 0, 0, 0};
  EXPECT_TRUE(hasNoTension(hydrostatic_zero));
  const double isotropic_tension[6] = {1e6, 1e6, 1e6, 0, 0, 0};
  EXPECT_FALSE(hasNoTension(isotropic_tension));
}

TEST(LeavesOutOfGradient, AnIntactParticleLeavesOutAFailedNeighbourWhereItsNormalStressIsTensile)
{
  // (a failed, a's normal stress n.sigma.n along the pair, b failed) -> a leaves b out
  EXPECT_TRUE(leavesOutOfGradient(false, 1e6, true));      // tensile along the pair: crack opens
  EXPECT_FALSE(leavesOutOfGradient(false, -1e6, true));    // compressive: contact, keeps it
  EXPECT_FALSE(leavesOutOfGradient(false, 0.0, true));     // unstressed: keeps it
  EXPECT_FALSE(leavesOutOfGradient(false, 1e6, false));    // intact neighbour
  EXPECT_FALSE(leavesOutOfGradient(true, 1e6, true));      // failed particles count everything
  // a particle without a tensile principal stress has n.sigma.n <= 0 along every n, so it never
  // leaves one out: only the others need LV and M
  std::srand(5);
  for (int k = 0; k < 500; ++k) {
    const Eigen::Matrix3d sigma = randomStress();
    const Eigen::Vector3d n = Eigen::Vector3d::Random().normalized();
    double v[6];
    toVoigt(sigma, v);
    if (hasNoTension(v)) {
      EXPECT_FALSE(leavesOutOfGradient(false, normalComponent(v, n.data()), true));
      EXPECT_FALSE(canLeaveOutNeighbours(false, true));
    }
  }
  EXPECT_TRUE(canLeaveOutNeighbours(false, false));
  EXPECT_FALSE(canLeaveOutNeighbours(true, false));
}

TEST(ArtificialStressFactor, FiniteForMaterialExpandedFiftyTimes)
{
  // a tensile particle at rho0/50 with h at hmax = 1.25 h0, h0 = 1.2 dp0: the pair weight must be
  // finite. With the current spacing dp = (m/rho)^(1/3) = 50^(1/3) dp0 = 3.68 dp0 > 2 h the old
  // weight W(r)/W(dp) divided by zero.
  Kernel kernel;
  const double dp0 = 1.0e-4, h = 1.25 * 1.2 * dp0;
  const double dp_current = std::cbrt(50.0) * dp0;
  ASSERT_EQ(kernel.W(dp_current, h), 0.0);
  ASSERT_TRUE(std::isinf(kernel.W(0.5 * dp0, h) / kernel.W(dp_current, h)));
  for (double r : {0.1 * dp0, 0.5 * dp0, dp0, 2.0 * dp0, 2.9 * dp0}) {
    const double f = artificialStressFactor(kernel.W(r, h), kernel.W(dp0, h), 4);
    EXPECT_TRUE(std::isfinite(f)) << r;
    EXPECT_NEAR(f, std::pow(kernel.W(r, h) / kernel.W(dp0, h), 4), 1e-12 * f + 1e-300);
  }
  // dp0 beyond the support (h < dp0/2): no correction rather than infinity
  EXPECT_EQ(artificialStressFactor(kernel.W(0.1 * dp0, 0.4 * dp0), kernel.W(dp0, 0.4 * dp0), 4), 0.0);
}
