// The analytic vector env's loops over many environments, compiled for each SIMD kernel
// (vector_simd.h): the opt-in fast step (precision="fast": the physics of sim/fast_cartpole.h
// and the task's rules fused in one loop; every kernel gives the same bits: all fuse the same
// multiply-adds, the generic one through libm's fma, which rounds once as the instruction does),
// and for both precisions
// the restarts' draws and the actions' copy (bit for bit what the scalar code gives, on any
// kernel).
#pragma once

#include <cstddef>
#include <cstdint>

#include "cac/sim/fast_cartpole.h"
#include "vector_simd.h"

namespace cac::python {

// What the fused loop needs of the task, by value; rules as AnalyticBatch's exact pass.
struct FastTask {
  sim::fast::Coefficients k;
  double h;            // physics step [s]
  double input_max;    // [N] or [m/s^2] at action +-1
  bool semi_implicit;  // else explicit Euler (RK4 has no fast kernel)
  bool force;          // else a prescribed acceleration
  bool observe_cart;   // observation (x - origin, x_dot, theta, theta_dot), else (theta, ...)
  bool relative;       // the track's origin is the episode's start x (else x = 0)
  double fail_theta;   // [rad], +inf with a free joint
  double fail_x;       // [m]
  double success_steps;
  double reward_fail;
  double reward_step;
  double inv_x_scale;
  double inv_x_dot_scale;
  double inv_theta_scale;
  double inv_theta_dot_scale;
};

// m environments' arrays, from one environment on. The step reads actions and ended (0 running,
// else the episode ended at the previous step) and writes the state, steps, ended (0, 1 failed,
// 2 timed out), restart (1 if the episode had ended: this step restarts it, its results are
// replaced), obs (m rows), rewards and the flags.
struct FastBlock {
  std::size_t m;
  double* x;
  double* x_dot;
  double* theta;
  double* theta_dot;
  const double* start_x;
  const double* actions;
  double* steps;
  double* ended;
  double* restart;
  double* obs;
  double* rewards;
  bool* terminated;
  bool* truncated;
};

// One control step of the environments [0, m) of `b` with `substeps` physics steps of t.h:
// each block of them is checked for an angle beyond sim::fast::kSinCosMaxArg first, whose sine
// and cosine then come from libm (so each environment's arithmetic depends on its own state
// alone, never on its neighbours or the chunking). may_be_far false: the caller knows that no
// angle of `b` is beyond it (nor NaN), and the first substep skips the check. not_finite: an
// environment that did not restart may have a state that is no longer finite (or one whose
// components sum beyond the largest double); far: an angle after the step (before the
// restarts replace theirs) may be beyond kSinCosMaxArg or NaN.
struct FastResult {
  bool not_finite;
  bool far;
};
FastResult fast_step(Simd simd, const FastTask& t, int substeps, const FastBlock& b,
                     bool may_be_far);

// What CartPoleTask::reset draws an episode's start from, and how it observes it.
struct RestartDraws {
  double theta_mean;       // [rad]
  double theta_range;      // [rad]: theta = theta_mean + uniform(-theta_range, theta_range)
  double x_range;          // [m]
  double x_dot_range;      // [m/s]
  double theta_dot_range;  // [rad/s]
  bool observe_cart;
  bool relative;  // the track's origin is the start x (so the observed x is 0)
  double x_scale;
  double x_dot_scale;
  double theta_scale;
  double theta_dot_scale;
};

// The part of tasks::epoch_seed(root, episode) that depends on the root alone (derive_seed's
// value after the epoch tag), computed once per root: an episode's seed is then one splitmix64
// step of it and the episode number (epoch_seed_of).
std::uint64_t epoch_prefix(std::uint64_t root);
std::uint64_t epoch_seed_of(std::uint64_t prefix, std::uint64_t episode);

// r restarts at once: restart j starts episode episode[j] of the root whose epoch_prefix is
// prefix[j]. Writes the generator's four words after its four draws (words[k][j]; not if
// words[0] is null), the start state and its observation without noise (component k in
// obs[k][j]): each bit for bit what Rng(tasks::epoch_seed(root, episode)) and
// CartPoleTask::reset give (the same integer and floating-point operations, none fused), in
// lanes of the kernel's vector width. One array per component, so that each is stored a vector
// at a time (not interleaved lane by lane, nor scattered: GCC 12 does not vectorize the loop
// with scattered stores).
struct RestartBlock {
  std::size_t r;
  const std::uint64_t* prefix;
  const std::uint64_t* episode;
  std::uint64_t* words[4];
  double* x;
  double* x_dot;
  double* theta;
  double* theta_dot;
  double* obs[4];
};
void restart_draws(Simd simd, const RestartDraws& d, const RestartBlock& b);  // vector_draws.cpp

// words[w] gets bit k set for restart[64 w + k] != 0, k < 64, over [0, m): which environments
// restart, found without a branch per environment.
void restart_words(Simd simd, std::size_t m, const double* restart, std::uint64_t* words);

// Copies n numbers and returns how many of them are not finite.
std::size_t copy_finite(Simd simd, std::size_t n, const double* from, double* to);

}  // namespace cac::python
