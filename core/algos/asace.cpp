// The ASE/ACE agent: the step order of the 1983 paper, the episode protocol, its state in the
// one save format (core/agent.h), and the registration.
#include "cac/core/algos/asace.h"

#include <cmath>
#include <string>

#include "cac/base/error.h"
#include "cac/base/params.h"
#include "cac/core/algos/registry.h"
#include "cac/core/json_eigen.h"

namespace cac::core {

AseAceAgent::AseAceAgent(const AgentConfig& cfg, const AgentShape& shape)
    : cfg_(cfg),
      q_(cfg.algo.as<AsaceParams>().asace),
      dt_(shape.dt),
      seed_(shape.seed),
      w_(Eigen::VectorXd::Zero(shape.obs_dim)),
      e_(Eigen::VectorXd::Zero(shape.obs_dim)),
      v_(Eigen::VectorXd::Zero(shape.obs_dim)),
      xbar_(Eigen::VectorXd::Zero(shape.obs_dim)),
      noise_rng_(derive_seed(shape.seed, {hash_tag("ase")})) {
  if (shape.action_dim != 1) {
    throw UsageError("agent: asace has one bang-bang output, got action dimension " +
                     std::to_string(shape.action_dim));
  }
}

void AseAceAgent::check_obs(std::span<const double> obs) const {
  if (static_cast<Eigen::Index>(obs.size()) != w_.size()) {
    throw RuntimeFailure("agent: got " + std::to_string(obs.size()) + " observations, expected " +
                         std::to_string(w_.size()));
  }
}

void AseAceAgent::begin_episode() {
  e_.setZero();
  xbar_.setZero();
  first_step_ = true;
  p_ = 0.0;
  p_prev_ = 0.0;
  r_hat_ = 0.0;
}

void AseAceAgent::learn(double reward, double p) {
  p_ = p;
  if (first_step_) {
    r_hat_ = 0.0;  // no previous prediction and empty traces: nothing to learn
    return;
  }
  const AseAceParams& q = q_;
  r_hat_ = reward + q.gamma * p - p_prev_;
  w_ += (q.alpha * r_hat_) * e_;
  v_ += (q.beta * r_hat_) * xbar_;
}

void AseAceAgent::act(std::span<const double> obs, double reward, std::span<double> action) {
  check_obs(obs);
  const Eigen::Map<const Eigen::VectorXd> x(obs.data(), static_cast<Eigen::Index>(obs.size()));
  const AseAceParams& q = q_;
  learn(reward, v_.dot(x));
  const double noise = explore_ ? q.noise_std * noise_rng_.normal() : 0.0;
  const double y = (w_.dot(x) + noise >= 0.0) ? 1.0 : -1.0;
  action[0] = y;
  if (explore_) e_ = q.delta * e_ + ((1.0 - q.delta) * y) * x;
  xbar_ = q.lambda * xbar_ + (1.0 - q.lambda) * x;
  p_prev_ = v_.dot(x);  // with the weights just updated (see the class comment)
  first_step_ = false;
}

void AseAceAgent::end_episode(std::span<const double> obs, double reward, EpisodeEnd end) {
  check_obs(obs);
  const Eigen::Map<const Eigen::VectorXd> x(obs.data(), static_cast<Eigen::Index>(obs.size()));
  // A failure is absorbing: p = 0. A time-out bootstraps on the prediction of x(T).
  learn(reward, end == EpisodeEnd::Terminated ? 0.0 : v_.dot(x));
  e_.setZero();
  xbar_.setZero();
  first_step_ = true;
}

bool AseAceAgent::finite() const {
  return w_.allFinite() && e_.allFinite() && v_.allFinite() && xbar_.allFinite() &&
         std::isfinite(p_) && std::isfinite(p_prev_) && std::isfinite(r_hat_);
}

nlohmann::json AseAceAgent::to_json() const {
  return {{"format", kAgentFormat},
          {"format_version", kAgentFormatVersion},
          {"algo", std::string(algo())},
          {"obs_dim", observation_dim()},
          {"action_dim", 1},
          {"dt", dt_},
          {"seed", seed_},
          {"config", params_to_json(cfg_)},
          {"state",
           {{"ase", {{"w", vector_to_json(w_)}, {"e", vector_to_json(e_)}}},
            {"ace", {{"v", vector_to_json(v_)}, {"xbar", vector_to_json(xbar_)}}},
            {"noise_rng", rng_to_json(noise_rng_)},
            {"episode",
             {{"first_step", first_step_}, {"p", p_}, {"p_prev", p_prev_}, {"r_hat", r_hat_}}}}}};
}

void AseAceAgent::restore_state(const nlohmann::json& state) {
  if (!state.is_object() || !state.contains("ase") || !state.contains("ace") ||
      !state.contains("noise_rng") || !state.contains("episode")) {
    throw UsageError("state: missing 'ase', 'ace', 'noise_rng' or 'episode'");
  }
  try {
    vector_from_json(state["ase"], "w", w_);
    vector_from_json(state["ase"], "e", e_);
  } catch (const UsageError& err) {
    throw UsageError(std::string("state.ase: ") + err.what());
  }
  try {
    vector_from_json(state["ace"], "v", v_);
    vector_from_json(state["ace"], "xbar", xbar_);
  } catch (const UsageError& err) {
    throw UsageError(std::string("state.ace: ") + err.what());
  }
  noise_rng_.set_state(rng_from_json(state["noise_rng"], "noise_rng"));
  const auto& ep = state["episode"];
  if (!ep.is_object() || !ep.contains("first_step") || !ep["first_step"].is_boolean()) {
    throw UsageError("state.episode: malformed");
  }
  first_step_ = ep["first_step"].get<bool>();
  p_ = number_from_json(ep, "p");
  p_prev_ = number_from_json(ep, "p_prev");
  r_hat_ = number_from_json(ep, "r_hat");
}

AlgorithmPart asace_algorithm_part() {
  return {"asace", "Barto, Sutton & Anderson (1983): ASE actor and ACE critic, a pair of its own",
          [] { return make_params_box<AsaceParams>(); },
          [](const AgentConfig& cfg, const AgentShape& s) -> std::unique_ptr<Agent> {
            return std::make_unique<AseAceAgent>(cfg, s);
          }};
}

}  // namespace cac::core
