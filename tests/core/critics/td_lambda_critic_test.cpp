// Tests of the TD(lambda) critic against closed forms: TD(0) on a single tap, the exact fixed
// point on a deterministic chain, the delta it reports, and the critic protocol it shares.
#include "cac/core/critics/td_lambda_critic.h"

#include <array>
#include <cmath>
#include <span>

#include <gtest/gtest.h>

#include "cac/base/error.h"
#include "cac/core/tapped_delay_line.h"

namespace cac::core {
namespace {

std::span<const double> span_of(const Eigen::VectorXd& v) {
  return {v.data(), static_cast<std::size_t>(v.size())};
}

CriticSetup per_step(int n_inputs, double gamma = 0.98) { return {n_inputs, gamma, 0.0}; }

// One tap, lambda = 0: a stimulus at step 0 predicts a reward at step 1, then a long gap. The
// tap's weight follows w_n = (1-gamma) r (1 - (1-alpha)^n) exactly: only step 1 learns,
// with delta = (1-gamma) r - w and trace e = 1.
TEST(TdLambdaCritic, SingleTapLambdaZeroIsTd0ClosedForm) {
  TdLambdaParams p;
  p.lambda = 0.0;
  p.alpha = 0.1;
  const double gamma = 0.98;
  constexpr double kReward = 1.0;
  constexpr int kGap = 20;
  TappedDelayLine csc(1, 1);
  TdLambdaCritic td(p, per_step(csc.size(), gamma));
  const std::array<bool, 1> on{true};
  const std::array<bool, 1> off{false};
  for (int n = 1; n <= 50; ++n) {
    td.step(span_of(csc.step(on)), 0.0);
    td.step(span_of(csc.step(off)), kReward);
    for (int k = 0; k < kGap; ++k) td.step(span_of(csc.step(off)), 0.0);
    const double closed = (1.0 - gamma) * kReward * (1.0 - std::pow(1.0 - p.alpha, n));
    ASSERT_NEAR(td.weights()[0], closed, 1e-15) << "trial " << n;
  }
}

// Deterministic episodic chain: one-hot states s_0..s_{N-1}, reward R on termination after
// s_{N-1}. The fixed point is V(s_i) = (1-gamma) gamma^(N-1-i) R, for any lambda.
TEST(TdLambdaCritic, ConvergesToTheFixedPointOnADeterministicChain) {
  constexpr int kStates = 6;
  constexpr double kReward = 2.0;
  const double gamma = 0.98;
  for (double lambda : {0.0, 0.5, 0.9, 1.0}) {
    TdLambdaParams p;
    p.lambda = lambda;
    p.alpha = 0.2;
    TdLambdaCritic td(p, per_step(kStates, gamma));
    for (int episode = 0; episode < 3000; ++episode) {
      for (int i = 0; i < kStates; ++i) {
        Eigen::VectorXd phi = Eigen::VectorXd::Zero(kStates);
        phi[i] = 1.0;
        td.step(span_of(phi), 0.0);
      }
      td.terminate(kReward);
      EXPECT_EQ(td.value(), 0.0);
    }
    for (int i = 0; i < kStates; ++i) {
      const double exact = (1.0 - gamma) * std::pow(gamma, kStates - 1 - i) * kReward;
      EXPECT_NEAR(td.weights()[i], exact, 1e-12) << "lambda " << lambda << " state " << i;
    }
  }
}

TEST(TdLambdaCritic, ReportedDeltaIsTheOneRecomputedFromSuccessiveValues) {
  TdLambdaParams p;
  p.alpha = 0.05;
  const double gamma = 0.98;
  TappedDelayLine csc(1, 10);
  TdLambdaCritic td(p, per_step(csc.size(), gamma));
  double v_prev = 0.0;
  for (int t = 0; t < 300; ++t) {
    const std::array<bool, 1> on{t % 15 == 0};
    const double r = (t % 15 == 6) ? 1.0 : 0.0;
    const double v = td.step(span_of(csc.step(on)), r);
    EXPECT_DOUBLE_EQ(td.last_td(), (1.0 - gamma) * r + gamma * v - v_prev) << "t=" << t;
    EXPECT_EQ(td.last_td(), td.td_error(r, v, v_prev));
    v_prev = v;
  }
}

// A time-out clears the trace and learns nothing; the value is kept (the critic protocol).
TEST(TdLambdaCritic, TruncateClearsTheTraceWithoutLearning) {
  TdLambdaParams p;
  p.alpha = 0.5;
  TdLambdaCritic td(p, per_step(1));
  const double one[1] = {1.0};
  const double zero[1] = {0.0};
  const double v = td.step(one, 0.0);
  const Eigen::VectorXd w = td.weights();
  td.truncate();
  EXPECT_EQ(td.value(), v);
  td.step(zero, 1.0);  // the trace is empty: no credit to the old feature
  EXPECT_EQ(td.weights()[0], w[0]);
}

TEST(TdLambdaCritic, SaveRestoreAndCloneContinueExactly) {
  TdLambdaParams p;
  p.alpha = 0.3;
  TdLambdaCritic a(p, per_step(2));
  const double x[2] = {1.0, 0.5};
  for (int t = 0; t < 4; ++t) a.step(x, t == 2 ? 1.0 : 0.0);
  TdLambdaCritic b(p, per_step(2));
  b.from_json(nlohmann::json::parse(a.to_json().dump()));
  const auto c = a.clone();
  for (int t = 0; t < 4; ++t) {
    const double va = a.step(x, 0.25);
    EXPECT_EQ(b.step(x, 0.25), va);
    EXPECT_EQ(c->step(x, 0.25), va);
  }
  TdLambdaCritic wrong(p, per_step(3));
  EXPECT_THROW(wrong.from_json(a.to_json()), UsageError);
}

TEST(TdLambdaCritic, ValidateNamesTheBadField) {
  TdLambdaParams p;
  p.lambda = 1.5;
  EXPECT_THROW(p.validate(), UsageError);
  p = TdLambdaParams{};
  p.alpha = -1.0;
  try {
    p.validate("critic.");
    ADD_FAILURE();
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("critic.alpha"), std::string::npos);
  }
  EXPECT_THROW(TdLambdaCritic(TdLambdaParams{}, per_step(2, 1.0)), UsageError);
}

TEST(TdLambdaCritic, DivergenceIsARuntimeFailureNamingTheStep) {
  TdLambdaParams p;
  p.alpha = 1e300;
  p.lambda = 1.0;
  TdLambdaCritic td(p, per_step(1));
  const double big[1] = {1e300};
  td.step(big, 0.0);
  EXPECT_THROW(td.step(big, 1e300), RuntimeFailure);
}

}  // namespace
}  // namespace cac::core
