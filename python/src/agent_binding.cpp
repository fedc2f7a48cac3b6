// cac._cac.Agent: the learner of core/ (make_agent, the save format of policy.json) with the
// episode protocol of tasks::run_epoch, for a training loop over any Gymnasium-style env.
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "bindings.h"
#include "cac/base/error.h"
#include "cac/base/number.h"
#include "cac/base/params.h"
#include "cac/core/agent.h"
#include "cac/tasks/cartpole/cartpole_trial.h"
#include "cac/tasks/presets/preset_store.h"
#include "cac/tasks/presets/run_resolver.h"
#include "numpy_io.h"
#include "settings.h"

namespace cac::python {

namespace py = pybind11;

namespace {

class AgentHandle {
 public:
  explicit AgentHandle(std::unique_ptr<core::Agent> agent)
      : agent_(std::move(agent)),
        obs_(static_cast<std::size_t>(agent_->observation_dim())),
        action_(static_cast<std::size_t>(agent_->action_dim())) {}

  // The first act() of an episode begins it, as run_epoch does before its first step.
  py::array_t<double> act(py::handle obs, double reward) {
    read_numbers(obs, obs_, "obs");
    check_reward(reward);
    if (!in_episode_) {
      agent_->begin_episode();
      in_episode_ = true;
    }
    ++step_;
    agent_->act(obs_, reward, action_);
    for (const double a : action_) {
      if (!std::isfinite(a)) diverged("non-finite action");
    }
    // As run_epoch: a value beyond any possible return is a runaway critic, hundreds of episodes
    // before it overflows into NaN; the reward bound is the largest |reward| seen so far.
    const double v = agent_->value();
    if (!(std::abs(v) <= kValueDivergenceFactor * max_abs_reward_)) {
      diverged("value estimate " + format_double(v) + " beyond any possible return");
    }
    return to_numpy(action_);
  }

  // terminated: a failure (absorbing, V = 0); otherwise a truncation (bootstraps on V(obs)).
  void end_episode(py::handle obs, double reward, bool terminated) {
    read_numbers(obs, obs_, "obs");
    check_reward(reward);
    agent_->end_episode(obs_, reward,
                        terminated ? core::EpisodeEnd::Terminated : core::EpisodeEnd::Truncated);
    in_episode_ = false;
    if (!agent_->finite()) diverged("non-finite learner weights");
    ++episode_;
    step_ = 0;
  }

  void begin_episode() {
    agent_->begin_episode();
    in_episode_ = true;
  }

  core::Agent& agent() { return *agent_; }
  const core::Agent& agent() const { return *agent_; }
  double dt() const { return agent_->to_json().at("dt").get<double>(); }

 private:
  void check_reward(double r) {
    if (!std::isfinite(r)) throw UsageError("reward: " + format_double(r) + " is not finite");
    max_abs_reward_ = std::max(max_abs_reward_, std::abs(r));
  }
  // "learner diverged at episode E, step S: WHAT", as the CLI names the epoch and step.
  [[noreturn]] void diverged(const std::string& what) const {
    throw RuntimeFailure("learner diverged at episode " + std::to_string(episode_) + ", step " +
                         std::to_string(step_) + ": " + what);
  }

  // The CLI's factor (tasks/cartpole/cartpole_trial.cpp): a converged critic stays within
  // max|r| / (1 - gamma_c), orders of magnitude below this many times max|r|.
  static constexpr double kValueDivergenceFactor = 1e9;
  double max_abs_reward_ = 1.0;  // the bound's reward scale, at least 1 as the CLI's
  int episode_ = 1;              // episodes ended by end_episode() so far, plus one
  long long step_ = 0;           // act() calls in this episode

  std::unique_ptr<core::Agent> agent_;
  std::vector<double> obs_;
  std::vector<double> action_;
  bool in_episode_ = false;
};

// The learner preset on a task (for its tuned section), resolved by `cac train`'s resolver
// (None = the flag's default: the task's learner, paper2014), with `--set agent.*` keywords and
// dt: the same refusals as the CLI's, a learner other than the preset's among them.
AgentHandle make(const py::object& algo_arg, int obs_dim, int action_dim, const py::object& dt,
                 const py::object& seed, const py::object& task_arg, const py::kwargs& params) {
  tasks::RunRequest q;
  q.dt_name = "dt";
  q.seed_name = "seed";
  if (!task_arg.is_none()) q.task = task_arg.cast<std::string>();
  if (!algo_arg.is_none()) q.algo = algo_arg.cast<std::string>();
  q.dt = read_real(dt, "dt");
  q.sets = kwargs_as_sets(params, std::string(tasks::kAgentKey) + ".");
  const tasks::ResolvedRun run = tasks::resolve_run(q);
  const auto s = read_seed(seed);
  if (!s) throw UsageError("seed: the agent needs an integer seed >= 0");
  // The trial seed, as `cac train --seed`: the agent draws from its derived stream, so an agent
  // and an env both seeded with S reproduce that trial.
  return AgentHandle(
      core::make_agent(run.cfg().agent, run.dt, obs_dim, action_dim, tasks::agent_seed(*s)));
}

}  // namespace

void bind_agent(py::module_& m) {
  py::class_<AgentHandle>(m, "Agent", "The connectionist actor-critic learner (core::Agent)")
      .def(py::init(&make), py::arg("algo") = py::none(), py::arg("obs_dim"),
           py::arg("action_dim") = 1, py::arg("dt") = py::float_(0.01), py::arg("seed") = 1,
           py::arg("task") = py::none())
      .def("act", &AgentHandle::act, py::arg("obs"), py::arg("reward"))
      .def("end_episode", &AgentHandle::end_episode, py::arg("obs"), py::arg("reward"),
           py::arg("terminated"))
      .def("begin_episode", &AgentHandle::begin_episode)
      .def("value", [](const AgentHandle& a) { return a.agent().value(); })
      .def("intrinsic_reward", [](const AgentHandle& a) { return a.agent().intrinsic_reward(); })
      .def(
          "set_exploration", [](AgentHandle& a, bool on) { a.agent().set_exploration(on); },
          py::arg("on"))
      .def(
          "save",
          [](const AgentHandle& a, const std::string& path) { core::save_agent(a.agent(), path); },
          py::arg("path"))
      .def("to_json", [](const AgentHandle& a) { return a.agent().to_json().dump(); })
      .def("finite", [](const AgentHandle& a) { return a.agent().finite(); })
      .def_property_readonly("algo", [](const AgentHandle& a) { return a.agent().algo(); })
      .def_property_readonly("dt", &AgentHandle::dt)
      .def_property_readonly("obs_dim",
                             [](const AgentHandle& a) { return a.agent().observation_dim(); })
      .def_property_readonly("action_dim",
                             [](const AgentHandle& a) { return a.agent().action_dim(); });
  m.def(
      "load_agent", [](const std::string& path) { return AgentHandle(core::load_agent(path)); },
      py::arg("path"), "An agent saved by Agent.save or `cac train` (policy.json)");
}

// The trained agent of a trial, for experiment_binding.cpp.
py::object wrap_agent(std::unique_ptr<core::Agent> agent) {
  return py::cast(AgentHandle(std::move(agent)));
}

}  // namespace cac::python
