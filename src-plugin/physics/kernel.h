// SPDX-License-Identifier: GPL-2.0-only
// SPH smoothing kernels in 3D and in 2D (the meridian plane of an axisymmetric model).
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
// With dimension = 2 the same shapes are normalised in 2D (integral over R^2 is 1): cubic spline
// 10/(7 pi h^2) (Monaghan & Lattanzio 1985), Wendland C2 7/(4 pi h^2) (Dehnen & Aly 2012, table 1:
// 7/(pi H^2) with H = 2h); the derivatives then scale with 1/h^3 instead of 1/h^4.
// dW/dr is the radial derivative (<= 0); the SPH gradient is grad_i W_ij = dW/dr(r_ij) x_ij / r_ij
// with x_ij = x_i - x_j.
#pragma once

#include <Eigen/Dense>

#include <algorithm>
#include <type_traits>

namespace SPHImpact {

enum class KernelType { CubicSpline, WendlandC2 };

struct Kernel {
  KernelType type = KernelType::CubicSpline;
  int dimension = 3;    // 3 (3D models) or 2 (the r-z plane of an axisymmetric model)

  // Compact support radius in units of h (both kernels): W(r, h) = 0 for r >= support * h.
  static constexpr double support = 2.0;

  static constexpr double pi = 3.14159265358979323846;

  inline double supportRadius(double h) const { return support * h; }

  template <KernelType T, int D>
  static constexpr double normalisationOf()
  {
    if constexpr (T == KernelType::WendlandC2) return D == 2 ? 7.0 / (4.0 * pi) : 21.0 / (16.0 * pi);
    return D == 2 ? 10.0 / (7.0 * pi) : 1.0 / pi;
  }
  // f(KernelType constant, dimension constant) for this kernel's type and dimension: one branch
  // here, so that what f instantiates (a pair loop, a kernel function) has none
  template <class F>
  inline auto dispatch(F &&f) const
  {
    using Cubic = std::integral_constant<KernelType, KernelType::CubicSpline>;
    using Wendland = std::integral_constant<KernelType, KernelType::WendlandC2>;
    using Two = std::integral_constant<int, 2>;
    using Three = std::integral_constant<int, 3>;
    if (type == KernelType::WendlandC2)
      return dimension == 2 ? f(Wendland(), Two()) : f(Wendland(), Three());
    return dimension == 2 ? f(Cubic(), Two()) : f(Cubic(), Three());
  }
  // the normalisation constant sigma_d of W = sigma_d / h^d f(q): 1/pi and 21/(16 pi) in 3D,
  // 10/(7 pi) and 7/(4 pi) in 2D
  inline double normalisation() const
  {
    return dispatch([](auto kernel_type, auto d) { return normalisationOf<kernel_type, d>(); });
  }
  // 1/h^d from 1/h
  inline double inversePowerD(double inv_h) const
  {
    return dimension == 2 ? inv_h * inv_h : inv_h * inv_h * inv_h;
  }

  // W(r, h), normalised in `dimension` dimensions [1/m^d].
  inline double W(double r, double h) const
  {
    const double q = r / h;
    if (q >= support) return 0.0;
    const double sigma = normalisation() * inversePowerD(1.0 / h);
    switch (type) {
      case KernelType::WendlandC2: {
        const double t = 1.0 - 0.5 * q;
        return sigma * (t * t) * (t * t) * (2.0 * q + 1.0);
      }
      case KernelType::CubicSpline:
      default: {
        if (q < 1.0) return sigma * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
        const double t = 2.0 - q;
        return sigma * 0.25 * t * t * t;
      }
    }
  }

  // dW/dr (r, h) [1/m^(d+1)], <= 0.
  inline double dWdr(double r, double h) const
  {
    const double q = r / h;
    if (q >= support) return 0.0;
    const double sigma = normalisation() * inversePowerD(1.0 / h) / h;
    switch (type) {
      case KernelType::WendlandC2: {
        // d/dq [(1 - q/2)^4 (2q + 1)] = -5 q (1 - q/2)^3
        const double t = 1.0 - 0.5 * q;
        return -5.0 * sigma * q * t * t * t;
      }
      case KernelType::CubicSpline:
      default: {
        if (q < 1.0) return sigma * (-3.0 * q + 2.25 * q * q);
        const double t = 2.0 - q;
        return sigma * (-0.75 * t * t);
      }
    }
  }

  // W and dW/dr from q = r / h and 1/h: the same functions, for the pair loops, which compute 1/h_ij
  // once per pair (the forms above divide twice per call). They agree with W(r, h) and dWdr(r, h)
  // to rounding (the unit tests check 1e-14 relative).
  // Both are branch-free (in the pair loops q < 1 of the cubic spline is a near-random branch):
  // each piece is evaluated and the one of q selected, and the outer piece takes max(2 - q, 0) so
  // that it vanishes at and beyond the support. The arithmetic of each piece is that of W and
  // dWdr, so within the support the value is the same to the bit as a branch would give.
  inline double Wq(double q, double inv_h) const
  {
    const double sigma = normalisation() * inversePowerD(inv_h);
    switch (type) {
      case KernelType::WendlandC2: {
        const double t = std::max(1.0 - 0.5 * q, 0.0);
        return sigma * (t * t) * (t * t) * (2.0 * q + 1.0);
      }
      case KernelType::CubicSpline:
      default: {
        const double inner = sigma * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
        const double t = std::max(2.0 - q, 0.0);
        const double outer = sigma * 0.25 * t * t * t;
        return q < 1.0 ? inner : outer;
      }
    }
  }
  inline double dWdrq(double q, double inv_h) const
  {
    return dispatch([&](auto kernel_type, auto d) { return dWdrqOf<kernel_type, d>(q, inv_h); });
  }
  // dWdrq of kernel T in D dimensions: no branch at all, for the loops the compiler vectorises
  template <KernelType T, int D>
  static inline double dWdrqOf(double q, double inv_h)
  {
    static_assert(D == 2 || D == 3, "the kernels are normalised in 2D and 3D");
    const double inv_h2 = inv_h * inv_h;
    const double inv_hd1 = D == 2 ? inv_h2 * inv_h : inv_h2 * inv_h2;    // 1/h^(d+1)
    if constexpr (T == KernelType::WendlandC2) {
      const double t = std::max(1.0 - 0.5 * q, 0.0);
      // -5 sigma_d: -105/(16 pi) in 3D, -35/(4 pi) in 2D
      const double c = D == 2 ? -35.0 / (4.0 * pi) : -105.0 / (16.0 * pi);
      return c * inv_hd1 * q * t * t * t;
    } else {
      const double sigma = normalisationOf<T, D>() * inv_hd1;
      const double inner = sigma * (-3.0 * q + 2.25 * q * q);
      const double t = std::max(2.0 - q, 0.0);
      const double outer = sigma * (-0.75 * t * t);
      return q < 1.0 ? inner : outer;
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
