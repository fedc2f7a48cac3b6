// The validation cases: Bullet against the exact equations (same integrator, convergence order,
// RK4 mode), energy and momentum invariants, prescribed-acceleration dynamics, pendulum period.
#include "cac/sim/validation.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "cac/base/rng.h"
#include "cac/sim/analytic_cartpole.h"
#include "cac/sim/bullet_cartpole.h"

namespace cac::sim {

namespace {

// --- Tolerances, with the reason for each value ------------------------------------------------

// Bullet's multibody and the closed form are the same semi-implicit Euler map computed by
// different arithmetic (articulated-body algorithm vs. closed form): they differ by rounding,
// ~1e-14 over 2 s. 1e-9 leaves room for rounding growth while catching any modelling
// difference (a wrong inertia, damping, or sign shows up at >= 1e-4).
constexpr double kSameIntegratorTol = 1e-9;
// First-order global error: |theta error| <= K h. Measured K = 1.96 rad/s on this trajectory
// at every h; 5 rad/s bounds it with margin while a modelling error (O(1), not O(h)) breaks it.
constexpr double kFirstOrderErrorPerStep = 5.0;  // [rad/s]
// Fitted log-log slope of error against step for a first-order method.
constexpr double kFirstOrderSlope = 1.0;
constexpr double kSlopeTol = 0.2;
// Bullet's RK4 mode at 1 ms: fourth order, measured ~5e-12 rad; the brief's bound is 1e-8.
constexpr double kRk4AngleTol = 1e-8;  // [rad]
// Semi-implicit Euler is not symplectic here (the mass matrix depends on theta), so it loses
// energy linearly in time and step: measured 1.6% of m g l over 60 s at 1 ms, 16.5% at 10 ms,
// i.e. drift = K h with K = 16.3 per second of step. The bound is 3x that K: it admits the
// integrator's own first-order loss, not an extra one (Bullet's default damping, a wrong mass).
constexpr double kSemiImplicitDriftPerStep = 50.0;  // [fraction of m g l per second of step]
// RK4 at 1 ms: energy error per step O(h^5), measured ~3e-12 J over 60 s; 1e-9 J of margin.
constexpr double kRk4EnergyTol = 1e-9;  // [J]
// Momentum: semi-implicit Euler conserves it to O(h) globally (the O(h) terms of the velocity
// and position updates cancel within a step); measured 2.0e-3 kg m/s at 1 ms over 10 s, so
// K = 2.0; bound at 2.5x. RK4: O(h^4), measured ~4e-12.
constexpr double kSemiImplicitMomentumPerStep = 5.0;  // [kg m/s per second of step]
constexpr double kRk4MomentumTol = 1e-9;              // [kg m/s]
constexpr double kFirstOrderRatioTol = 0.2;           // log2(e(2h)/e(h)) within 1 +- this
// Acceleration actuation is exact up to rounding.
constexpr double kAccelTol = 1e-9;  // [m/s^2] and [rad/s^2]
// Pendulum period within 0.5%: the semi-implicit step error (~(w h)^2/24) and the amplitude
// correction (theta0^2/16) are both below 1e-3 at the amplitude and step used.
constexpr double kPeriodRelTol = 0.005;

// --- Case setup -------------------------------------------------------------------------------

constexpr std::uint64_t kSeed = 20140601;  // any fixed seed: the force sequences are fixed
constexpr double kComparisonStep = 0.01;   // [s], the paper's nominal control step
constexpr double kComparisonSeconds = 2.0;
constexpr double kForceAmplitude = 10.0;  // [N], the classic bang-bang magnitude
constexpr double kForceFrequency = 0.5;   // [Hz]
constexpr double kForceNoise = 5.0;       // [N], uniform +- on top of the sine
constexpr double kAccelAmplitude = 5.0;   // [m/s^2]

constexpr std::array<double, 5> kConvergenceSteps = {0.001, 0.002, 0.005, 0.01, 0.02};  // [s]
constexpr double kConvergenceSeconds = 2.0;
constexpr double kSampleEvery = 0.02;    // [s], a multiple of every step above
constexpr double kReferenceStep = 1e-5;  // [s], RK4 error ~1e-16: an exact reference
constexpr double kEnergySeconds = 60.0;
constexpr double kMomentumSeconds = 10.0;
constexpr double kFineStep = 0.001;        // [s]
constexpr double kPeriodAmplitude = 0.05;  // [rad] about the hanging position
constexpr int kPeriodsMeasured = 5;

const CartPoleState kFallState{0.0, 0.3, 2.0, 1.0};  // a large swing with the cart moving
const CartPoleState kMomentumState{0.0, 0.5, 1.0, -2.0};

long steps_for(double seconds, double h) { return std::lround(seconds / h); }

ValidationRow row(std::string case_name, std::string quantity, double value, double error,
                  double tolerance) {
  const bool pass = std::isfinite(error) && error <= tolerance;
  return {std::move(case_name), std::move(quantity), value, error, tolerance, pass};
}
ValidationRow error_row(std::string case_name, std::string quantity, double error,
                        double tolerance) {
  return row(std::move(case_name), std::move(quantity), error, error, tolerance);
}

std::string ms(double h) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "h=%gms", h * 1000.0);
  return buf;
}

// Maximum over the run of |a - b| per state variable.
struct StateErrors {
  std::array<double, 4> max_abs{};
  void add(const CartPoleState& a, const CartPoleState& b) {
    const std::array<double, 4> d = {a.x - b.x, a.x_dot - b.x_dot, a.theta - b.theta,
                                     a.theta_dot - b.theta_dot};
    for (std::size_t i = 0; i < d.size(); ++i) {
      max_abs[i] = std::max(max_abs[i], std::abs(d[i]));
    }
  }
};

void add_state_rows(std::vector<ValidationRow>& rows, const std::string& name, const StateErrors& e,
                    double tolerance) {
  rows.push_back(error_row(name, "max |x error| [m]", e.max_abs[0], tolerance));
  rows.push_back(error_row(name, "max |x_dot error| [m/s]", e.max_abs[1], tolerance));
  rows.push_back(error_row(name, "max |theta error| [rad]", e.max_abs[2], tolerance));
  rows.push_back(error_row(name, "max |theta_dot error| [rad/s]", e.max_abs[3], tolerance));
}

std::vector<double> force_sequence(double h, double seconds) {
  Rng rng(kSeed);
  std::vector<double> f(static_cast<std::size_t>(steps_for(seconds, h)));
  for (std::size_t i = 0; i < f.size(); ++i) {
    const double t = static_cast<double>(i) * h;
    f[i] = kForceAmplitude * std::sin(2.0 * std::numbers::pi * kForceFrequency * t) +
           rng.uniform(-kForceNoise, kForceNoise);
  }
  return f;
}

void case_same_integrator(std::vector<ValidationRow>& rows, const std::string& name,
                          const CartPoleParams& p, const BulletOptions& options = {}) {
  BulletCartPole bullet(p, options);
  AnalyticCartPole analytic(p, Integrator::SemiImplicitEuler);
  const CartPoleState s0{0.1, -0.2, 0.2, 0.5};
  bullet.reset(s0);
  analytic.reset(s0);
  StateErrors e;
  for (double f : force_sequence(kComparisonStep, kComparisonSeconds)) {
    bullet.step_force(f, kComparisonStep);
    analytic.step_force(f, kComparisonStep);
    e.add(bullet.state(), analytic.state());
  }
  add_state_rows(rows, name, e, kSameIntegratorTol);
}

// theta of the exact solution from kFallState at every kSampleEvery, by RK4 at a tiny step.
std::vector<double> reference_samples(const CartPoleParams& p) {
  AnalyticCartPole ref(p, Integrator::RK4);
  ref.reset(kFallState);
  const long per_sample = steps_for(kSampleEvery, kReferenceStep);
  const long samples = steps_for(kConvergenceSeconds, kSampleEvery);
  std::vector<double> out;
  for (long s = 0; s < samples; ++s) {
    for (long i = 0; i < per_sample; ++i) ref.step_force(0.0, kReferenceStep);
    out.push_back(ref.state().theta);
  }
  return out;
}

double max_sample_error(CartPoleEngine& engine, double h, const std::vector<double>& ref) {
  engine.reset(kFallState);
  const long per_sample = steps_for(kSampleEvery, h);
  double err = 0.0;
  for (double theta_ref : ref) {
    for (long i = 0; i < per_sample; ++i) engine.step_force(0.0, h);
    err = std::max(err, std::abs(engine.state().theta - theta_ref));
  }
  return err;
}

void case_convergence(std::vector<ValidationRow>& rows, const CartPoleParams& p,
                      const std::vector<double>& ref) {
  BulletCartPole bullet(p);
  std::vector<double> log_h;
  std::vector<double> log_e;
  for (double h : kConvergenceSteps) {
    const double e = max_sample_error(bullet, h, ref);
    rows.push_back(error_row("bullet_first_order", "max |theta error| [rad] " + ms(h), e,
                             kFirstOrderErrorPerStep * h));
    log_h.push_back(std::log(h));
    log_e.push_back(std::log(e));
  }
  // Least-squares slope of log(error) against log(h).
  const double n = static_cast<double>(log_h.size());
  double sx = 0.0, sy = 0.0, sxx = 0.0, sxy = 0.0;
  for (std::size_t i = 0; i < log_h.size(); ++i) {
    sx += log_h[i];
    sy += log_e[i];
    sxx += log_h[i] * log_h[i];
    sxy += log_h[i] * log_e[i];
  }
  const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  rows.push_back(row("bullet_first_order", "log-log slope of error vs h", slope,
                     std::abs(slope - kFirstOrderSlope), kSlopeTol));
}

void case_rk4(std::vector<ValidationRow>& rows, const CartPoleParams& p,
              const std::vector<double>& ref) {
  BulletOptions o;
  o.rk4 = true;
  BulletCartPole bullet(p, o);
  rows.push_back(error_row("bullet_rk4", "max |theta error| [rad] " + ms(kFineStep),
                           max_sample_error(bullet, kFineStep, ref), kRk4AngleTol));
}

// Largest |Q(t) - Q(0)| over `seconds` of free motion (F = 0) from `start`, Q a conserved
// quantity of the frictionless cart-pole.
double max_drift(CartPoleEngine& engine, double h, double seconds, const CartPoleState& start,
                 double (*quantity)(const CartPoleState&, const CartPoleParams&)) {
  engine.reset(start);
  const double q0 = quantity(start, engine.params());
  double drift = 0.0;
  for (long i = 0, n = steps_for(seconds, h); i < n; ++i) {
    engine.step_force(0.0, h);
    drift = std::max(drift, std::abs(quantity(engine.state(), engine.params()) - q0));
  }
  return drift;
}

// Largest |E(t) - E(0)| [J] over `seconds` of free motion from theta = 1 rad.
double energy_drift(CartPoleEngine& engine, double h, double seconds) {
  return max_drift(engine, h, seconds, CartPoleState{0.0, 0.0, 1.0, 0.0}, total_energy);
}

void case_energy(std::vector<ValidationRow>& rows, const CartPoleParams& p) {
  const double mgl = p.pole_mass * p.gravity * p.pole_half_length;
  BulletCartPole semi(p);
  for (double h : {kFineStep, kComparisonStep}) {
    const double drift = energy_drift(semi, h, kEnergySeconds) / mgl;
    rows.push_back(error_row("energy_semi_implicit", "max |dE| / (m g l) over 60 s, F=0, " + ms(h),
                             drift, kSemiImplicitDriftPerStep * h));
  }
  BulletOptions o;
  o.rk4 = true;
  BulletCartPole rk4(p, o);
  rows.push_back(error_row("energy_rk4", "max |dE| [J] over 60 s, F=0, " + ms(kFineStep),
                           energy_drift(rk4, kFineStep, kEnergySeconds), kRk4EnergyTol));
}

double momentum_drift(CartPoleEngine& engine, double h) {
  return max_drift(engine, h, kMomentumSeconds, kMomentumState, horizontal_momentum);
}

void case_momentum(std::vector<ValidationRow>& rows, const CartPoleParams& p) {
  BulletCartPole semi(p);
  const double e1 = momentum_drift(semi, kFineStep);
  const double e2 = momentum_drift(semi, 2.0 * kFineStep);
  rows.push_back(error_row("momentum_semi_implicit",
                           "max |dp| [kg m/s] over 10 s, F=0, " + ms(kFineStep), e1,
                           kSemiImplicitMomentumPerStep * kFineStep));
  const double order = std::log2(e2 / e1);
  rows.push_back(row("momentum_semi_implicit", "order log2(dp(2h)/dp(h))", order,
                     std::abs(order - 1.0), kFirstOrderRatioTol));
  BulletOptions o;
  o.rk4 = true;
  BulletCartPole rk4(p, o);
  rows.push_back(error_row("momentum_rk4", "max |dp| [kg m/s] over 10 s, F=0, " + ms(kFineStep),
                           momentum_drift(rk4, kFineStep), kRk4MomentumTol));
}

void case_acceleration(std::vector<ValidationRow>& rows, const std::string& name,
                       const CartPoleParams& p, AccelerationMethod method) {
  BulletOptions o;
  o.acceleration = method;
  BulletCartPole bullet(p, o);
  AnalyticCartPole analytic(p, Integrator::SemiImplicitEuler);
  const CartPoleState s0{0.0, 0.1, 0.1, -0.3};
  bullet.reset(s0);
  analytic.reset(s0);
  Rng rng(kSeed);
  const double h = kComparisonStep;
  double cart_err = 0.0;
  double pole_err = 0.0;
  StateErrors traj;
  for (long i = 0, n = steps_for(kComparisonSeconds, h); i < n; ++i) {
    const double a = rng.uniform(-kAccelAmplitude, kAccelAmplitude);
    const CartPoleState before = bullet.state();
    bullet.step_acceleration(a, h);
    analytic.step_acceleration(a, h);
    const CartPoleState after = bullet.state();
    cart_err = std::max(cart_err, std::abs((after.x_dot - before.x_dot) / h - a));
    const double theta_ddot = 3.0 / (4.0 * p.pole_half_length) *
                              (p.gravity * std::sin(before.theta) - a * std::cos(before.theta));
    pole_err = std::max(pole_err, std::abs((after.theta_dot - before.theta_dot) / h - theta_ddot));
    traj.add(after, analytic.state());
  }
  rows.push_back(error_row(name, "max |x_ddot - a| [m/s^2]", cart_err, kAccelTol));
  rows.push_back(
      error_row(name, "max |theta_ddot - 3/(4l)(g sin - a cos)| [rad/s^2]", pole_err, kAccelTol));
  rows.push_back(error_row(name, "max |theta - analytic prescribed| [rad]", traj.max_abs[2],
                           kSameIntegratorTol));
}

void case_period(std::vector<ValidationRow>& rows, const CartPoleParams& p) {
  BulletCartPole bullet(p);
  const double h = kFineStep;
  const double hanging = std::numbers::pi;
  bullet.reset({0.0, 0.0, hanging + kPeriodAmplitude, 0.0});
  // Times of upward zero crossings of theta - pi, linearly interpolated within the step.
  std::vector<double> crossings;
  double prev = kPeriodAmplitude;
  const double expected = hanging_period(p);
  const long max_steps = steps_for((kPeriodsMeasured + 2) * expected, h);
  for (long i = 1; i <= max_steps && crossings.size() <= kPeriodsMeasured; ++i) {
    bullet.step_acceleration(0.0, h);
    const double cur = bullet.state().theta - hanging;
    if (prev < 0.0 && cur >= 0.0) {
      crossings.push_back((static_cast<double>(i) - cur / (cur - prev)) * h);
    }
    prev = cur;
  }
  double period = 0.0;
  if (crossings.size() > kPeriodsMeasured) {
    period = (crossings.back() - crossings.front()) / kPeriodsMeasured;
  }
  rows.push_back(row("hanging_period",
                     "period [s], expected 2 pi sqrt(4l/(3g)) = " + std::to_string(expected),
                     period, std::abs(period - expected) / expected, kPeriodRelTol));
}

}  // namespace

std::vector<ValidationRow> run_validation() {
  const CartPoleParams p;  // the validated defaults
  std::vector<ValidationRow> rows;
  case_same_integrator(rows, "bullet_vs_semi_implicit", p);
  CartPoleParams with_friction = p;
  with_friction.cart_friction = 0.5;   // [N s/m]
  with_friction.pole_friction = 0.01;  // [N m s/rad]
  case_same_integrator(rows, "bullet_vs_semi_implicit_friction", with_friction);
  BulletOptions world_step;
  world_step.world_step = true;  // the full btMultiBodyDynamicsWorld step, not the direct one
  case_same_integrator(rows, "bullet_world_step_vs_semi_implicit", p, world_step);
  const std::vector<double> ref = reference_samples(p);
  case_convergence(rows, p, ref);
  case_rk4(rows, p, ref);
  case_energy(rows, p);
  case_momentum(rows, p);
  case_acceleration(rows, "acceleration_inverse_dynamics", p, AccelerationMethod::InverseDynamics);
  case_acceleration(rows, "acceleration_joint_motor", p, AccelerationMethod::JointMotor);
  case_period(rows, p);
  return rows;
}

bool all_pass(const std::vector<ValidationRow>& rows) {
  return std::all_of(rows.begin(), rows.end(), [](const ValidationRow& r) { return r.pass; });
}

std::string validation_csv(const std::vector<ValidationRow>& rows) {
  std::string out = "case,quantity,value,error,tolerance,ok\n";
  char buf[128];
  for (const auto& r : rows) {
    // Quantities are free text (commas, parentheses): always quote them, RFC 4180 style.
    std::string quoted = "\"";
    for (char c : r.quantity) {
      if (c == '"') quoted += '"';
      quoted += c;
    }
    quoted += '"';
    std::snprintf(buf, sizeof buf, ",%.17g,%.17g,%.17g,%d\n", r.value, r.error, r.tolerance,
                  r.pass ? 1 : 0);
    out += r.case_name + "," + quoted + buf;
  }
  return out;
}

std::string validation_table(const std::vector<ValidationRow>& rows) {
  std::size_t wc = 4;
  std::size_t wq = 8;
  for (const auto& r : rows) {
    wc = std::max(wc, r.case_name.size());
    wq = std::max(wq, r.quantity.size());
  }
  std::string out;
  char buf[512];
  std::snprintf(buf, sizeof buf, "%-*s  %-*s  %12s  %10s  %10s  %s\n", static_cast<int>(wc), "case",
                static_cast<int>(wq), "quantity", "value", "error", "tolerance", "ok");
  out += buf;
  for (const auto& r : rows) {
    std::snprintf(buf, sizeof buf, "%-*s  %-*s  %12.7g  %10.3g  %10.3g  %s\n", static_cast<int>(wc),
                  r.case_name.c_str(), static_cast<int>(wq), r.quantity.c_str(), r.value, r.error,
                  r.tolerance, r.pass ? "ok" : "FAIL");
    out += buf;
  }
  return out;
}

}  // namespace cac::sim
