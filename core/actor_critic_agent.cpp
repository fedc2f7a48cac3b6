// The actor-critic agent: the step order of spec §4, the episode protocol, and the one writer
// and reader of the save format's "state".
#include "cac/core/actor_critic_agent.h"

#include <cmath>
#include <string>
#include <utility>

#include "cac/base/error.h"
#include "cac/base/params.h"
#include "cac/base/rng.h"
#include "cac/core/codes/registry.h"
#include "cac/core/json_eigen.h"

namespace cac::core {

namespace {

Actor make_seeded_actor(const ActorParams& p, int obs_dim, int action_dim, std::uint64_t seed) {
  Rng rng(derive_seed(seed, {hash_tag("actor")}));
  return Actor(p, obs_dim, action_dim, rng);
}

}  // namespace

ActorCriticAgent::ActorCriticAgent(const AgentConfig& cfg, const ActorSetup& actor,
                                   std::unique_ptr<ActorSignal> signal, const AgentShape& shape)
    : cfg_(cfg),
      dt_(shape.dt),
      obs_dim_(shape.obs_dim),
      action_dim_(shape.action_dim),
      seed_(shape.seed),
      signal_(std::move(signal)),
      code_(make_actor_code(actor.code, shape.obs_dim)),
      coded_(static_cast<std::size_t>(code_ ? code_->dim() : 0), 0.0),
      actor_(make_seeded_actor(effective_actor_params(actor.actor, shape.dt),
                               code_ ? code_->dim() : shape.obs_dim, shape.action_dim,
                               shape.seed)) {}

void ActorCriticAgent::check_obs(std::span<const double> obs) const {
  if (static_cast<int>(obs.size()) != obs_dim_) {
    throw RuntimeFailure("agent: got " + std::to_string(obs.size()) + " observations, expected " +
                         std::to_string(obs_dim_));
  }
}

void ActorCriticAgent::begin_episode() {
  signal_->begin_episode();
  actor_.reset_traces();
  first_step_ = true;
  r_int_ = 0.0;
  episode_return_ = 0.0;
}

void ActorCriticAgent::drive(double r_int, bool failure) {
  if (first_step_) {
    r_int_ = 0.0;  // no actor trace yet: nothing to learn
  } else {
    r_int_ = r_int;  // the signal as computed: f scales the actor's step, not what it read
    if (failure) {
      actor_.learn_at_failure(r_int_);
    } else {
      actor_.learn(r_int_);
    }
  }
}

// Spec §4 order: critic update with r(t) -> critic forward V(t) [-> critic trace update] ->
// r_int(t) -> actor update on traces up to t-1 -> actor forward, noise, a(t), actor trace.
// The critic's trace update happens inside the signal's step, before the actor runs; it touches
// no actor state, so this is the same computation as updating it last.
void ActorCriticAgent::act(std::span<const double> obs, double reward, std::span<double> action) {
  check_obs(obs);
  if (!first_step_) episode_return_ += reward;
  drive(signal_->step(obs, reward, first_step_));
  if (code_) {
    code_->encode(obs, coded_);
    actor_.act(coded_, action);
  } else {
    actor_.act(obs, action);
  }
  first_step_ = false;
}

void ActorCriticAgent::end_episode(std::span<const double> obs, double reward, EpisodeEnd end) {
  check_obs(obs);
  drive(signal_->end_episode(obs, reward, end, first_step_), end == EpisodeEnd::Terminated);
  if (!first_step_) episode_return_ += reward;
  actor_.end_of_episode(episode_return_);  // the step schedule: from the next update on
  actor_.reset_traces();
  first_step_ = true;
  episode_return_ = 0.0;
}

bool ActorCriticAgent::finite() const {
  return signal_->finite() && actor_.finite() && std::isfinite(r_int_);
}

nlohmann::json ActorCriticAgent::to_json() const {
  nlohmann::json j = {{"format", kAgentFormat},
                      {"format_version", kAgentFormatVersion},
                      {"algo", std::string(algo())},
                      {"obs_dim", obs_dim_},
                      {"action_dim", action_dim_},
                      {"dt", dt_},
                      {"seed", seed_},
                      {"config", params_to_json(cfg_)},
                      {"state",
                       {{"actor", actor_.to_json()},
                        {"episode", {{"first_step", first_step_}, {"r_int", r_int_}}}}}};
  if (actor_.params().step_schedule == ActorStepSchedule::Caught) {
    j["state"]["episode"]["return"] = episode_return_;  // only where a rule reads it
  }
  signal_->save(j);
  return j;
}

void ActorCriticAgent::restore_state(const nlohmann::json& state) {
  const std::string need(signal_->required_state());
  if (!state.is_object() || !state.contains("actor") || (!need.empty() && !state.contains(need))) {
    throw UsageError("state: missing " + (need.empty() ? "" : "'" + need + "' or ") + "'actor'");
  }
  signal_->restore(state);
  try {
    actor_.from_json(state["actor"]);
  } catch (const UsageError& e) {
    throw UsageError(std::string("state.actor: ") + e.what());
  }
  if (!state.contains("episode")) {
    begin_episode();
    return;
  }
  const auto& ep = state["episode"];
  if (!ep.is_object() || !ep.contains("first_step") || !ep["first_step"].is_boolean()) {
    throw UsageError("state.episode: malformed");
  }
  first_step_ = ep["first_step"].get<bool>();
  signal_->restore_episode(ep);
  r_int_ = number_from_json(ep, "r_int");
  episode_return_ = ep.contains("return") ? number_from_json(ep, "return") : 0.0;
}

}  // namespace cac::core
