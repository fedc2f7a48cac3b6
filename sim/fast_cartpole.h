// The cart-pole equations of analytic_cartpole.cpp in a form a loop over many cart-poles
// compiles to SIMD code: a polynomial sine and cosine instead of libm's calls, reciprocals of
// the constants instead of divisions (one division per step is left), optional fused
// multiply-adds (the vector env takes them in every SIMD kernel: std::fma rounds once whether
// it is an instruction or libm's software, so every kernel gives the same bits).
// For opt-in fast batched stepping only: the results are not AnalyticCartPole's bits, but
// within the bounds stated here (tests/sim/fast_cartpole_test.cpp), some 10^12 times below the
// Euler integrators' own error per step.
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>

#include "cac/sim/analytic_cartpole.h"
#include "cac/sim/cartpole_types.h"

namespace cac::sim::fast {

// a * b + c, rounded once (kFma) or twice. The two forms give different last bits; a loop
// compiled with FMA instructions and one without agree only if both use the same form.
template <bool kFma>
[[gnu::always_inline]] inline double mul_add(double a, double b, double c) {
  if constexpr (kFma) {
    return std::fma(a, b, c);
  } else {
    return a * b + c;
  }
}

// The largest |angle| [rad] sincos takes (about 159,000 turns): below it k = round(t 2/pi) stays
// under 2^20, so k times the 33-bit leading part of pi/2 is exact.
inline constexpr double kSinCosMaxArg = 1.0e6;

struct SinCos {
  double sin;
  double cos;
};

// sin(t) and cos(t) for |t| <= kSinCosMaxArg, each within 2^-52 (2.2e-16) of the exact value,
// sin(-t) = -sin(t) and cos(-t) = cos(t) exactly; NaN for a NaN or infinite t. The reduction
// r = t - k pi/2 (k the integer nearest t 2/pi, or next to it) takes pi/2 in three parts (Cody
// and Waite): the first two have 33 significant bits, so k C1 and k C2 are exact and r carries
// at most one rounding of its own size; on |r| <= pi/4 the polynomials of degree 13 (sine) and
// 14 (cosine), minimax of the relative error (scripts/minimax_sincos.py, Remez's algorithm in
// 60-digit arithmetic), are within 3.7e-18 and 3.9e-20 of sin r / r and cos r (2^-58 and
// 2^-64, where the Taylor series of those degrees would be 3e-14 and 1e-15 away), and their
// evaluation (Estrin's scheme: pairs of terms first, a shorter chain of dependent operations
// than Horner's, which the loop's latency shows) adds below an ulp; the quadrant
// k mod 4 picks the signs and which of the two is which. No branch, no table, no call: the
// compiler vectorizes a loop of it.
template <bool kFma>
[[gnu::always_inline]] inline SinCos sincos(double t) {
  constexpr double kTwoOverPi = 0x1.45f306dc9c883p-1;
  constexpr double kC1 = 0x1.921fb544p+0;  // pi/2 = kC1 + kC2 + kC3 + O(1e-37)
  constexpr double kC2 = 0x1.0b4611a6p-34;
  constexpr double kC3 = 0x1.3198a2e037073p-69;
  // t 2/pi + kRound rounds to the integer k + 1.5 2^52, exactly: its low mantissa bits are k's
  // (two's complement), and subtracting kRound again leaves k.
  constexpr double kRound = 0x1.8p52;
  const double shifted = mul_add<kFma>(t, kTwoOverPi, kRound);
  const double k = shifted - kRound;
  const double r = mul_add<kFma>(-k, kC3, mul_add<kFma>(-k, kC2, mul_add<kFma>(-k, kC1, t)));
  const double z = r * r;
  // sin r = r + r z S(z), S of degree 5; cos r = 1 + z C(z), C of degree 6 (its first
  // coefficient is -1/2 exactly). Each near its Taylor series' -1/3!, 1/5!, ... and 1/4!, ...
  const double z2 = z * z;
  const double z4 = z2 * z2;
  const double s12 = mul_add<kFma>(z, 0x1.111111110f7d0p-7, -0x1.5555555555548p-3);
  const double s34 = mul_add<kFma>(z, 0x1.71de3567d4988p-19, -0x1.a01a019bfdf04p-13);
  const double s56 = mul_add<kFma>(z, 0x1.5d8fd1ff72e95p-33, -0x1.ae5e5a929b86cp-26);
  const double sp = mul_add<kFma>(z4, s56, mul_add<kFma>(z2, s34, s12));
  const double s = mul_add<kFma>(r * z, sp, r);
  const double c12 = mul_add<kFma>(z, 0x1.5555555555539p-5, -0.5);
  const double c34 = mul_add<kFma>(z, 0x1.a01a019b2d86ap-16, -0x1.6c16c16c13ba6p-10);
  const double c56 = mul_add<kFma>(z, 0x1.1ee96cc718639p-29, -0x1.27e4f72b745e1p-22);
  const double c57 = mul_add<kFma>(z2, -0x1.8f75443645acdp-37, c56);
  const double cp = mul_add<kFma>(z4, c57, mul_add<kFma>(z2, c34, c12));
  const double c = mul_add<kFma>(z, cp, 1.0);
  // The quadrant q = k mod 4: 0 (sin r, cos r), 1 (cos r, -sin r), 2 (-sin r, -cos r), 3 (-cos
  // r, sin r), chosen and signed by bit masks (SSE2 has no 64-bit comparison to select by).
  const auto q = std::bit_cast<std::uint64_t>(shifted);
  const std::uint64_t swap = 0U - (q & 1U);  // all ones in quadrants 1 and 3
  const auto sb = std::bit_cast<std::uint64_t>(s);
  const auto cb = std::bit_cast<std::uint64_t>(c);
  const std::uint64_t sin_sign = (q & 2U) << 62U;
  const std::uint64_t cos_sign = ((q + 1U) & 2U) << 62U;
  return {std::bit_cast<double>(((cb & swap) | (sb & ~swap)) ^ sin_sign),
          std::bit_cast<double>(((sb & swap) | (cb & ~swap)) ^ cos_sign)};
}

// The constants of the equations of motion, computed once per batch.
struct Coefficients {
  double inv_total_mass;    // 1 / (M + m)
  double ml;                // m l
  double ml_over_total;     // m l / (M + m)
  double pole_friction_ml;  // b_p / (m l)
  double den_base;          // 4/3 l
  double den_cos2;          // l m / (M + m)
  double inv_prescribed;    // 1 / (4/3 l)
  double gravity;
  double cart_friction;

  static Coefficients of(const CartPoleParams& p) {
    const double total = p.cart_mass + p.pole_mass;
    const double ml = p.pole_mass * p.pole_half_length;
    return {1.0 / total,
            ml,
            ml / total,
            p.pole_friction / ml,
            4.0 / 3.0 * p.pole_half_length,
            p.pole_half_length * p.pole_mass / total,
            1.0 / (4.0 / 3.0 * p.pole_half_length),
            p.gravity,
            p.cart_friction};
  }
};

// accel_under_force's equations, the angle's sine and cosine given: 14 operations, one of them
// a division.
template <bool kFma>
[[gnu::always_inline]] inline CartPoleAccel accel_force(const Coefficients& k, double x_dot,
                                                        double theta_dot, double force_N,
                                                        SinCos sc) {
  const double temp = mul_add<kFma>(k.ml * theta_dot * theta_dot, sc.sin,
                                    mul_add<kFma>(-k.cart_friction, x_dot, force_N)) *
                      k.inv_total_mass;
  const double num =
      k.gravity * sc.sin - mul_add<kFma>(sc.cos, temp, k.pole_friction_ml * theta_dot);
  const double theta_ddot = num / mul_add<kFma>(-k.den_cos2 * sc.cos, sc.cos, k.den_base);
  return {mul_add<kFma>(-k.ml_over_total * theta_ddot, sc.cos, temp), theta_ddot};
}

// accel_prescribed's equation.
template <bool kFma>
[[gnu::always_inline]] inline CartPoleAccel accel_prescribed(const Coefficients& k,
                                                             double theta_dot, double accel_mps2,
                                                             SinCos sc) {
  const double num =
      k.gravity * sc.sin - mul_add<kFma>(accel_mps2, sc.cos, k.pole_friction_ml * theta_dot);
  return {accel_mps2, num * k.inv_prescribed};
}

// One explicit or semi-implicit Euler step of h seconds with the accelerations a held, as
// AnalyticCartPole's (positions from the new velocities with semi-implicit Euler).
template <bool kFma, bool kSemiImplicit>
[[gnu::always_inline]] inline CartPoleState euler(const CartPoleState& s, double h,
                                                  const CartPoleAccel& a) {
  const double x_dot = mul_add<kFma>(h, a.x_ddot, s.x_dot);
  const double theta_dot = mul_add<kFma>(h, a.theta_ddot, s.theta_dot);
  return {mul_add<kFma>(h, kSemiImplicit ? x_dot : s.x_dot, s.x), x_dot,
          mul_add<kFma>(h, kSemiImplicit ? theta_dot : s.theta_dot, s.theta), theta_dot};
}

}  // namespace cac::sim::fast
