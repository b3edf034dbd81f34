// SPH smoothing kernels in 3D.
//
//  * Cubic B-spline: J.J. Monaghan & J.C. Lattanzio, "A refined particle method for astrophysical
//    problems", Astron. Astrophys. 149 (1985) 135; LS-DYNA's default SPH kernel.
//        W(r, h) = 1/(pi h^3) * { 1 - 3/2 q^2 + 3/4 q^3     0 <= q < 1
//                               { 1/4 (2 - q)^3             1 <= q < 2
//                               { 0                         q >= 2,          q = r / h
//  * Wendland C2: H. Wendland, Adv. Comput. Math. 4 (1995) 389; normalisation and support 2h as in
//    W. Dehnen & H. Aly, MNRAS 425 (2012) 1068 (their support radius H = 2h):
//        W(r, h) = 21/(16 pi h^3) (1 - q/2)^4 (2 q + 1)    for q < 2, else 0.
//
// Both kernels are normalised in 3D (integral of W over R^3 is 1) and have compact support 2h.
// dW/dr is the radial derivative (<= 0); the SPH gradient is grad_i W_ij = dW/dr(r_ij) x_ij / r_ij
// with x_ij = x_i - x_j.
#pragma once

#include <Eigen/Dense>

namespace SPHImpact {

enum class KernelType { CubicSpline, WendlandC2 };

struct Kernel {
  KernelType type = KernelType::CubicSpline;

  // Compact support radius in units of h (both kernels): W(r, h) = 0 for r >= support * h.
  static constexpr double support = 2.0;

  static constexpr double pi = 3.14159265358979323846;

  inline double supportRadius(double h) const { return support * h; }

  // W(r, h), 3D normalised [1/m^3].
  inline double W(double r, double h) const
  {
    const double q = r / h;
    if (q >= support) return 0.0;
    const double h3 = h * h * h;
    switch (type) {
      case KernelType::WendlandC2: {
        const double t = 1.0 - 0.5 * q;
        return 21.0 / (16.0 * pi * h3) * (t * t) * (t * t) * (2.0 * q + 1.0);
      }
      case KernelType::CubicSpline:
      default: {
        const double sigma = 1.0 / (pi * h3);
        if (q < 1.0) return sigma * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
        const double t = 2.0 - q;
        return sigma * 0.25 * t * t * t;
      }
    }
  }

  // dW/dr (r, h) [1/m^4], <= 0.
  inline double dWdr(double r, double h) const
  {
    const double q = r / h;
    if (q >= support) return 0.0;
    const double h4 = h * h * h * h;
    switch (type) {
      case KernelType::WendlandC2: {
        // d/dq [(1 - q/2)^4 (2q + 1)] = -5 q (1 - q/2)^3
        const double t = 1.0 - 0.5 * q;
        return -105.0 / (16.0 * pi * h4) * q * t * t * t;
      }
      case KernelType::CubicSpline:
      default: {
        const double sigma = 1.0 / (pi * h4);
        if (q < 1.0) return sigma * (-3.0 * q + 2.25 * q * q);
        const double t = 2.0 - q;
        return sigma * (-0.75 * t * t);
      }
    }
  }

  // W and dW/dr from q = r / h and 1/h: the same functions, for the pair loops, which compute 1/h_ij
  // once per pair (the forms above divide twice per call). They agree with W(r, h) and dWdr(r, h)
  // to rounding (the unit tests check 1e-14 relative).
  inline double Wq(double q, double inv_h) const
  {
    if (q >= support) return 0.0;
    const double inv_h3 = inv_h * inv_h * inv_h;
    switch (type) {
      case KernelType::WendlandC2: {
        const double t = 1.0 - 0.5 * q;
        return (21.0 / (16.0 * pi)) * inv_h3 * (t * t) * (t * t) * (2.0 * q + 1.0);
      }
      case KernelType::CubicSpline:
      default: {
        const double sigma = (1.0 / pi) * inv_h3;
        if (q < 1.0) return sigma * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
        const double t = 2.0 - q;
        return sigma * 0.25 * t * t * t;
      }
    }
  }
  inline double dWdrq(double q, double inv_h) const
  {
    if (q >= support) return 0.0;
    const double inv_h2 = inv_h * inv_h;
    const double inv_h4 = inv_h2 * inv_h2;
    switch (type) {
      case KernelType::WendlandC2: {
        const double t = 1.0 - 0.5 * q;
        return (-105.0 / (16.0 * pi)) * inv_h4 * q * t * t * t;
      }
      case KernelType::CubicSpline:
      default: {
        const double sigma = (1.0 / pi) * inv_h4;
        if (q < 1.0) return sigma * (-3.0 * q + 2.25 * q * q);
        const double t = 2.0 - q;
        return sigma * (-0.75 * t * t);
      }
    }
  }

  // grad_i W(|x_ij|, h) for x_ij = x_i - x_j, r = |x_ij| (> 0; returns 0 at r = 0).
  inline Eigen::Vector3d gradW(const Eigen::Vector3d& x_ij, double r, double h) const
  {
    if (r <= 0.0) return Eigen::Vector3d::Zero();
    return (dWdr(r, h) / r) * x_ij;
  }
};

}  // namespace SPHImpact
