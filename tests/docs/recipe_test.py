#!/usr/bin/python3
"""ctest docs.recipes: follows docs/architecture.md's "How to add ..." recipes mechanically.

In a scratch copy of the source tree (its git-tracked files, under BUILD/test_out/recipe/), it
adds a throwaway part of each kind, each in the files and with the one registration line the
recipe names: an algorithm (core/algos/), a critic (core/critics/), an actor code (core/codes/),
an observation code (tasks/cartpole/observations/), a task (presets/tasks/ and a section of
cac.json) and a preset (presets/), with the unit test each recipe asks for. It builds the copy
(the main build's configuration, through the main build's compiler cache when it has one),
runs the new unit tests and the preset tests the recipes name, trains one epoch with every new
part, checks that the CLI's help, `cac presets`, `--list-params` and messages name them, and
removes the copy. Nothing is written into the source tree or the main build's files.
Usage: recipe_test.py SOURCE BUILD   (CAC_RECIPE_KEEP=1 keeps the copy; CAC_JOBS sets -j)
Debian's python3, stdlib only.
"""

import json
import os
import re
import shutil
import signal
import subprocess
import sys
import time

# The project's include style, in one place: a generated file includes header H as
# INCLUDE.format(H) (a rename of the include root changes this line only).
INCLUDE = '#include "cac/{}"'


def inc(*headers):
    return "\n".join(INCLUDE.format(h) for h in headers)


# --- The parts, as the recipes say to write them ------------------------------------------------

ALGO = "recipealgo"  # agent.algo
CRITIC = "recipecritic"  # agent.critic.kind, cac cues --critic
CODE = "recipecode"  # agent.actor_code.kind
OBS = "recipeobs"  # task.observation
TASK = "recipetask"  # --task
PRESET = "recipe-preset"  # --algo

ALGO_H = f"""// The algorithm {ALGO} (a throwaway of tests/docs/recipe_test.py): the actor-critic agent's
// actor driven by the reward itself times a gain, r_int = gain * r; no critic, no baseline.
#pragma once

#include <span>
#include <string_view>

{inc("core/actor_setup.h", "core/actor_signal.h")}

namespace cac::core {{

struct RecipeAlgoParams {{
  ActorSetup actor;
  double reward_gain = 1.0;  // [1]

  // Throws cac::UsageError naming prefix + the first bad key.
  void validate(std::string_view prefix = "") const;

  template <class V>
  void visit(V& v) {{
    actor.visit(v);
    v("reward_gain", reward_gain, "the actor learns from reward_gain * r [1]");
  }}
}};

// r_int = gain * r; no state.
class GainSignal final : public ActorSignal {{
 public:
  explicit GainSignal(double gain) : gain_(gain) {{}}

  void begin_episode() override {{}}
  double step(std::span<const double> /*obs*/, double reward, bool first) override {{
    return first ? 0.0 : gain_ * reward;
  }}
  double end_episode(std::span<const double> obs, double reward, EpisodeEnd /*end*/,
                     bool first) override {{
    return step(obs, reward, first);
  }}
  double value() const override {{ return 0.0; }}
  bool finite() const override {{ return true; }}
  void save(nlohmann::json& /*agent*/) const override {{}}
  std::string_view required_state() const override {{ return ""; }}
  void restore(const nlohmann::json& /*state*/) override {{}}
  void restore_episode(const nlohmann::json& /*episode*/) override {{}}

 private:
  double gain_;
}};

}}  // namespace cac::core
"""

ALGO_CPP = f"""// The algorithm {ALGO}: its parameters' check and its registration.
{inc(f"core/algos/{ALGO}.h")}

#include <cmath>
#include <memory>

{inc("base/number.h", "base/params.h", "core/actor_critic_agent.h", "core/algos/registry.h")}

namespace cac::core {{

void RecipeAlgoParams::validate(std::string_view prefix) const {{
  actor.validate(prefix);
  require_param(std::isfinite(reward_gain) && reward_gain > 0.0, prefix, "reward_gain",
                "must be finite and > 0, got " + format_double(reward_gain));
}}

AlgorithmPart {ALGO}_algorithm_part() {{
  return {{"{ALGO}", "the recipe test's throwaway: the actor learns from gain * r",
          [] {{ return make_params_box<RecipeAlgoParams>(); }},
          [](const AgentConfig& cfg, const AgentShape& s) -> std::unique_ptr<Agent> {{
            const RecipeAlgoParams& p = cfg.algo.as<RecipeAlgoParams>();
            return std::make_unique<ActorCriticAgent>(
                cfg, p.actor, std::make_unique<GainSignal>(p.reward_gain), s);
          }}}};
}}

}}  // namespace cac::core
"""

ALGO_TEST = f"""// Tests of the algorithm {ALGO}: r_int = gain * r, r(0) skipped; its key checked.
{inc(f"core/algos/{ALGO}.h")}

#include <array>

#include <gtest/gtest.h>

{inc("base/error.h")}

namespace cac::core {{
namespace {{

TEST(RecipeAlgo, ActorSignalIsTheGainTimesTheReward) {{
  GainSignal s(2.5);
  const std::array<double, 2> obs{{0.1, -0.2}};
  EXPECT_EQ(s.step(obs, 7.0, true), 0.0);
  EXPECT_EQ(s.step(obs, -0.4, false), 2.5 * -0.4);
  EXPECT_EQ(s.end_episode(obs, -1.0, EpisodeEnd::Terminated, false), -2.5);
  RecipeAlgoParams p;
  p.reward_gain = 0.0;
  EXPECT_THROW(p.validate(), UsageError);
}}

}}  // namespace
}}  // namespace cac::core
"""

CRITIC_H = f"""// The critic {CRITIC} (a throwaway of tests/docs/recipe_test.py): one supervised-trace
// unit on the constant input alone, V = w * bias_input, whatever the observation.
#pragma once

#include <memory>
#include <span>
#include <string_view>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

{inc("core/critic.h", "core/critics/trace_critic.h", "core/supervised_trace.h")}

namespace cac::core {{

struct RecipeCriticParams {{
  double output_step = 1e-3;  // epsilon of the unit [per step], fixed rule
  TraceCriticParams trace;    // the keys every trace critic has

  // Throws cac::UsageError naming the first bad field as prefix + name.
  void validate(std::string_view prefix = "") const;

  template <class V>
  void visit(V& v) {{
    trace.visit(v);
    if (trace.step_rule == StepRule::Fixed) {{
      v("output_step", output_step, "step size of the unit [per step]");
    }}
  }}
}};

class RecipeCritic final : public Critic {{
 public:
  RecipeCritic(const RecipeCriticParams& p, const CriticSetup& setup);

  double step(std::span<const double> x, double reward) override;
  void terminate(double reward) override;
  void truncate() override;
  double predict(std::span<const double> x) const override;
  void set_step_sizes(double hidden_step, double output_step) override;
  bool finite() const override;
  std::unique_ptr<Critic> clone() const override;
  nlohmann::json to_json() const override;
  void from_json(const nlohmann::json& j) override;
  nlohmann::json constants() const override;

  const SupervisedTrace& unit() const {{ return unit_; }}
  void set_weight(double w) {{ unit_.weights()[0] = w; }}

 private:
  RecipeCriticParams p_;
  TraceConstants c_;
  SupervisedTrace unit_;
  Eigen::VectorXd b_;  // [bias_input]
}};

}}  // namespace cac::core
"""

CRITIC_CPP = f"""// The critic {CRITIC}: y = w * b, one supervised-trace unit with gradient b.
{inc(f"core/critics/{CRITIC}_critic.h")}

#include <cmath>
#include <string>

{inc("base/error.h", "base/number.h", "base/params.h", "core/critics/part.h", "core/json_eigen.h")}

namespace cac::core {{

namespace {{

const RecipeCriticParams& validated(const RecipeCriticParams& p) {{
  p.validate();
  return p;
}}

}}  // namespace

void RecipeCriticParams::validate(std::string_view prefix) const {{
  trace.validate(prefix);
  if (trace.step_rule == StepRule::Fixed) {{
    require_param(std::isfinite(output_step) && output_step >= 0.0, prefix, "output_step",
                  "must be finite and >= 0, got " + format_double(output_step));
    check_ridge(trace.ridge, 0.0, output_step, prefix);
  }}
}}

RecipeCritic::RecipeCritic(const RecipeCriticParams& p, const CriticSetup& setup)
    : Critic("{CRITIC}", setup, p.trace.reward_units),
      p_(validated(p)),
      c_(trace_constants(p_.trace, setup, 0.0, p_.output_step)),
      unit_(1, c_.rule(p_.trace, p_.trace.readout_gain_max, TailRounding::StepGammaFirst),
            c_.readout_step),
      b_(Eigen::VectorXd::Constant(1, p_.trace.bias_input)) {{}}

double RecipeCritic::step(std::span<const double> x, double reward) {{
  check_inputs(x);
  unit_.learn(c_.target_scale * reward, unit_.bootstraps() ? unit_.net(b_) : 0.0);
  v_ = unit_.net(b_);
  unit_.accumulate(v_, 1.0, b_, b_.squaredNorm());
  return v_;
}}

void RecipeCritic::terminate(double reward) {{
  unit_.learn(c_.target_scale * reward, 0.0);  // the terminal state's value is 0
  unit_.apply_tail();
  truncate();
  v_ = 0.0;
}}

void RecipeCritic::truncate() {{ unit_.clear(); }}

double RecipeCritic::predict(std::span<const double> x) const {{
  check_inputs(x);
  return unit_.net(b_);
}}

void RecipeCritic::set_step_sizes(double /*hidden_step*/, double output_step) {{
  if (!std::isfinite(output_step) || output_step < 0.0) {{
    throw UsageError("{CRITIC} critic: step size must be finite and >= 0");
  }}
  unit_.set_step(output_step);
}}

bool RecipeCritic::finite() const {{ return unit_.finite() && std::isfinite(v_); }}

std::unique_ptr<Critic> RecipeCritic::clone() const {{
  return std::make_unique<RecipeCritic>(*this);
}}

nlohmann::json RecipeCritic::constants() const {{
  return {{{{"gamma", gamma()}}, {{"output_step", unit_.step()}}, {{"reward_units", reward_units()}}}};
}}

nlohmann::json RecipeCritic::to_json() const {{
  nlohmann::json j = kind_json();
  j["unit"] = unit_.state_json();
  j["value"] = v_;
  return j;
}}

void RecipeCritic::from_json(const nlohmann::json& j) {{
  require_kind(j);
  if (!j.contains("unit")) throw UsageError("unit: missing");
  SupervisedTrace loaded = unit_;
  try {{
    loaded.load_state(j["unit"]);
  }} catch (const UsageError& e) {{
    throw UsageError(std::string("unit: ") + e.what());
  }}
  const double v = number_from_json(j, "value");
  unit_ = std::move(loaded);
  v_ = v;
}}

CriticPart {CRITIC}_critic_part() {{
  return critic_part<RecipeCritic, RecipeCriticParams>(
      "{CRITIC}", "the recipe test's throwaway: one trace unit on the constant input");
}}

}}  // namespace cac::core
"""

CRITIC_TEST = f"""// Tests of the critic {CRITIC}: the trace identity; V ignores the observation; save/load.
{inc(f"core/critics/{CRITIC}_critic.h")}

#include <array>
#include <cmath>

#include <gtest/gtest.h>

{inc("base/rng.h")}

namespace cac::core {{
namespace {{

// With step 0: e1 - r e2 = sum_i gamma^(t-i) (w b - r) b, the gradient of
// 1/2 sum_i gamma^(t-i) (y(i) - r)^2 for the constant prediction y = w b.
TEST(RecipeCritic, TracesEqualGradientOfDiscountedSquaredError) {{
  RecipeCriticParams p;
  p.output_step = 0.0;
  p.trace.bias_input = 0.5;
  const double gamma = 0.9;
  CriticSetup setup;
  setup.n_inputs = 2;
  setup.gamma = gamma;
  RecipeCritic c(p, setup);
  const double w = 0.7;
  c.set_weight(w);
  Rng rng(3);
  const int steps = 20;
  for (int t = 0; t < steps; ++t) {{
    const std::array<double, 2> x{{rng.uniform(-2, 2), rng.uniform(-2, 2)}};
    EXPECT_EQ(c.step(x, rng.normal()), w * 0.5);
  }}
  const double r = -0.3;
  double grad = 0.0;
  for (int i = 0; i < steps; ++i) grad += std::pow(gamma, steps - 1 - i) * (w * 0.5 - r) * 0.5;
  const double got = c.unit().trace1()[0] - r * c.unit().trace2()[0];
  EXPECT_NEAR(got, grad, 1e-12 * std::abs(grad));
  RecipeCritic d(p, setup);
  d.from_json(c.to_json());
  EXPECT_EQ(d.value(), c.value());
  EXPECT_EQ(d.unit().trace1()[0], c.unit().trace1()[0]);
}}

}}  // namespace
}}  // namespace cac::core
"""

CODE_CPP = f"""// The actor code {CODE} (a throwaway of tests/docs/recipe_test.py): the observation times a
// gain (default one half).
#include <cmath>
#include <cstddef>
#include <memory>
#include <span>
#include <stdexcept>
#include <string_view>

{inc("base/number.h", "base/params.h", "core/codes/registry.h")}

namespace cac::core {{

namespace {{

struct RecipeCodeParams {{
  double gain = 0.5;  // [1]

  void validate(std::string_view prefix) const {{
    require_param(std::isfinite(gain), prefix, "gain",
                  "must be finite, got " + format_double(gain));
  }}
  template <class V>
  void visit(V& v) {{
    v("gain", gain, "the actor reads gain * observation [1]");
  }}
}};

class RecipeCode final : public ActorCode {{
 public:
  RecipeCode(const RecipeCodeParams& p, int obs_dim) : gain_(p.gain), dim_(obs_dim) {{}}
  int dim() const override {{ return dim_; }}
  void encode(std::span<const double> obs, std::span<double> out) const override {{
    if (obs.size() != static_cast<std::size_t>(dim_) || out.size() != obs.size()) {{
      throw std::invalid_argument("ActorCode::encode: wrong size");
    }}
    for (std::size_t i = 0; i < out.size(); ++i) {{
      if (!std::isfinite(obs[i])) throw std::invalid_argument("ActorCode::encode: not finite");
      out[i] = gain_ * obs[i];
    }}
  }}

 private:
  double gain_;
  int dim_;
}};

}}  // namespace

ActorCodePart {CODE}_code_part() {{
  return {{"{CODE}", "the recipe test's throwaway: the observation times a gain",
          [] {{ return make_params_box<RecipeCodeParams>(); }},
          [](const ParamsBox& p, int obs_dim) -> std::unique_ptr<ActorCode> {{
            return std::make_unique<RecipeCode>(p.as<RecipeCodeParams>(), obs_dim);
          }}}};
}}

}}  // namespace cac::core
"""

CODE_TEST = f"""// Tests of the actor code {CODE}, through the registry: half the observation.
#include <array>

#include <gtest/gtest.h>

{inc("base/params_box.h", "core/codes/registry.h")}

namespace cac::core {{
namespace {{

TEST(RecipeCode, IsHalfTheObservation) {{
  const Choice code{{actor_code_parts(), "{CODE}"}};
  const auto c = make_actor_code(code, 3);
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->dim(), 3);
  const std::array<double, 3> obs{{1.0, -3.0, 0.25}};
  std::array<double, 3> out{{}};
  c->encode(obs, out);
  for (std::size_t i = 0; i < obs.size(); ++i) EXPECT_EQ(out[i], 0.5 * obs[i]);
}}

}}  // namespace
}}  // namespace cac::core
"""

OBS_CPP = f"""// The observation code {OBS} (a throwaway of tests/docs/recipe_test.py): the scaled code's
// pole half, (theta, theta_dot) over their scales plus noise, whether the cart is observed or not.
#include <memory>
#include <span>

{inc("base/params.h", "tasks/cartpole/cartpole_task.h", "tasks/cartpole/observations/registry.h")}

namespace cac::tasks {{

namespace {{

class RecipeObs final : public ObservationCode {{
 public:
  explicit RecipeObs(const CartPoleTaskParams& p) : p_(p) {{}}
  int dim() const override {{ return 2; }}
  void observe(const ObservationInput& in, std::span<double> out) override {{
    out[0] = in.state.theta / p_.theta_scale;
    out[1] = in.state.theta_dot / p_.theta_dot_scale;
    if (p_.obs_noise_std > 0.0) {{
      for (double& o : out) o += p_.obs_noise_std * in.noise.normal();
    }}
  }}

 private:
  CartPoleTaskParams p_;
}};

}}  // namespace

ObservationPart {OBS}_observation_part() {{
  return {{"{OBS}", "the recipe test's throwaway: (theta, theta_dot) over their scales",
          [] {{ return make_params_box<NoParams>(); }},
          [](const CartPoleTaskParams& task) -> std::unique_ptr<ObservationCode> {{
            return std::make_unique<RecipeObs>(task);
          }}}};
}}

}}  // namespace cac::tasks
"""

OBS_TEST = f"""// Tests of the observation code {OBS}: without the cart it is the scaled code, bit for bit.
#include <array>
#include <cstddef>

#include <gtest/gtest.h>

{inc("base/params.h", "tasks/cartpole/cartpole_task.h")}

namespace cac::tasks {{
namespace {{

TEST(RecipeObs, IsTheScaledCodeWithoutTheCart) {{
  CartPoleTaskParams a;
  a.obs_noise_std = 0.1;
  CartPoleTaskParams b = a;
  set_param(b, "observation", "{OBS}");
  CartPoleTask ta(a, 0.01);
  CartPoleTask tb(b, 0.01);
  ta.reset(5);
  tb.reset(5);
  const std::array<double, 1> push{{0.3}};
  for (int t = 0; t < 50; ++t) {{
    const auto sa = ta.step(push);
    const auto sb = tb.step(push);
    ASSERT_EQ(sa.observation.size(), sb.observation.size());
    for (std::size_t i = 0; i < sa.observation.size(); ++i) {{
      EXPECT_EQ(sa.observation[i], sb.observation[i]);
    }}
    if (sa.terminated) break;
  }}
}}

}}  // namespace
}}  // namespace cac::tasks
"""

TASK_JSON = {
    "name": TASK,
    "summary": "the recipe test's throwaway: paper2014 with a gentler motor (a_max 2)",
    "default_dt": 0.02,
    "default_dts": [0.02, 0.01],
    "default_algo": "cac",
    "set": {"task.a_max": 2.0},
    "source": "tests/docs/recipe_test.py",
}

PRESET_JSON = {
    "name": PRESET,
    "extends": "cac",
    "summary": "the recipe test's throwaway: cac with a larger actor step",
    "provenance": {"tuned": False, "note": "a throwaway of the recipe test"},
    "set": {"agent.actor.learning_rate": 3.0},
}

ALGO_JSON = {
    "name": ALGO,
    "summary": "the recipe test's throwaway algorithm",
    "provenance": {"tuned": False, "note": "a throwaway of the recipe test"},
    "set": {"agent.algo": ALGO, "agent.reward_gain": 2.0},
    "tasks": {"paper2014": {}},
}

CRITIC_JSON = {
    "name": f"cac-{CRITIC}",
    "extends": "cac",
    "summary": "the recipe test's throwaway critic under cac",
    "provenance": {"tuned": False, "note": "a throwaway of the recipe test"},
    "set": {"agent.critic.kind": CRITIC},
}


def json_text(obj):
    return json.dumps(obj, indent=2) + "\n"


# Each recipe: (title, files to write {path: text}, registration (file, line, anchor)). The
# registration line goes above the anchor, the closing line of the registry's list.
def recipes():
    end = r"^  // \(end of the list"
    return [
        ("algorithm", {f"core/algos/{ALGO}.h": ALGO_H, f"core/algos/{ALGO}.cpp": ALGO_CPP,
                       f"tests/core/algos/{ALGO}_test.cpp": ALGO_TEST,
                       f"presets/{ALGO}.json": json_text(ALGO_JSON)},
         ("core/algos/registry.cpp", f"  ALGO({ALGO}_algorithm_part) \\", end)),
        ("critic", {f"core/critics/{CRITIC}_critic.h": CRITIC_H,
                    f"core/critics/{CRITIC}_critic.cpp": CRITIC_CPP,
                    f"tests/core/critics/{CRITIC}_critic_test.cpp": CRITIC_TEST,
                    f"presets/cac-{CRITIC}.json": json_text(CRITIC_JSON)},
         ("core/critics/registry.cpp", f"  CRITIC({CRITIC}_critic_part) \\", end)),
        ("actor code", {f"core/codes/{CODE}.cpp": CODE_CPP,
                        f"tests/core/codes/{CODE}_test.cpp": CODE_TEST},
         ("core/codes/registry.cpp", f"  CODE({CODE}_code_part) \\", end)),
        ("observation code", {f"tasks/cartpole/observations/{OBS}.cpp": OBS_CPP,
                              f"tests/tasks/cartpole/{OBS}_test.cpp": OBS_TEST},
         ("tasks/cartpole/observations/registry.cpp", f"  OBS({OBS}_observation_part) \\", end)),
        # A task: its file, and its section in the root preset cac (one line).
        ("task", {f"presets/tasks/{TASK}.json": json_text(TASK_JSON)},
         ("presets/cac.json", f'    "{TASK}": {{}},', r'^    "paper2014": \{\},$')),
        ("preset", {f"presets/{PRESET}.json": json_text(PRESET_JSON)}, None),
    ]


# --- Running ---------------------------------------------------------------------------------

class Failure(Exception):
    pass


def log(msg):
    print(f"recipe: {msg}", flush=True)


def run(cmd, *, cwd=None, env=None, expect=0, quiet=False):
    t0 = time.monotonic()
    p = subprocess.run(cmd, cwd=cwd, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       text=True, check=False)
    dt = time.monotonic() - t0
    if p.returncode != expect:
        sys.stdout.write(p.stdout[-6000:])
        raise Failure(f"exit {p.returncode} (expected {expect}) after {dt:.1f} s: {' '.join(cmd)}")
    if not quiet:
        log(f"{dt:6.1f} s  {' '.join(cmd)}")
    return p.stdout


def cache_value(build, key):
    path = os.path.join(build, "CMakeCache.txt")
    with open(path, encoding="utf-8") as f:
        for line in f:
            m = re.match(rf"^{re.escape(key)}:[A-Z]+=(.*)$", line.rstrip("\n"))
            if m:
                return m.group(1)
    return None


def ccache_stats(launcher, env):
    """ccache's counters (None without ccache): the hits and misses of the copy's build."""
    if "ccache" not in os.path.basename(launcher.split(";")[0]):
        return None
    p = subprocess.run([launcher.split(";")[0], "--print-stats"], env=env, text=True,
                       stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, check=False)
    if p.returncode != 0:
        return None
    stats = {}
    for line in p.stdout.splitlines():
        key, _, value = line.partition("\t")
        if value.isdigit():
            stats[key] = int(value)
    keys = ("direct_cache_hit", "preprocessed_cache_hit", "cache_miss")
    return stats if all(k in stats for k in keys) else None


def copy_tree(source, dest):
    """The git-tracked files of source (as they are in the work tree) into dest."""
    files = subprocess.run(["git", "-C", source, "ls-files", "-z"], stdout=subprocess.PIPE,
                           check=True).stdout.decode().split("\0")
    n = 0
    for rel in files:
        if not rel:
            continue
        src = os.path.join(source, rel)
        if not os.path.lexists(src):
            continue  # deleted in the work tree
        dst = os.path.join(dest, rel)
        os.makedirs(os.path.dirname(dst), exist_ok=True)
        if os.path.islink(src):
            os.symlink(os.readlink(src), dst)
        else:
            shutil.copyfile(src, dst)
            shutil.copymode(src, dst)
        n += 1
    return n


def register(root, path, line, anchor):
    """Adds `line` above the one line matching `anchor`: the recipe's one registration line."""
    full = os.path.join(root, path)
    with open(full, encoding="utf-8") as f:
        lines = f.read().split("\n")
    at = [i for i, s in enumerate(lines) if re.search(anchor, s)]
    if len(at) != 1:
        raise Failure(f"{path}: expected one line matching {anchor!r}, found {len(at)}")
    lines.insert(at[0], line)
    with open(full, "w", encoding="utf-8") as f:
        f.write("\n".join(lines))


def main():
    if len(sys.argv) != 3:
        print(__doc__.strip().split("\n")[-2], file=sys.stderr)
        return 2
    source, build = (os.path.abspath(a) for a in sys.argv[1:3])
    start = time.monotonic()
    if subprocess.run(["git", "-C", source, "ls-files", "--error-unmatch", "CMakeLists.txt"],
                      stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                      check=False).returncode != 0:
        log(f"skipped: {source} is not a git checkout (the copy is of its tracked files)")
        return 77
    work = os.path.join(build, "test_out", "recipe")
    shutil.rmtree(work, ignore_errors=True)
    src = os.path.join(work, "src")
    # The copy's build folder sits where the main one does relative to its source, so that the
    # compiler cache (base_dir) sees the same relative paths and hits.
    rel_build = os.path.relpath(build, source)
    sbuild = os.path.join(src, rel_build if not rel_build.startswith("..") else "build")
    os.makedirs(src)
    log(f"copied {copy_tree(source, src)} tracked files into {src}")
    try:
        ok = follow(source, build, src, sbuild, work)
    finally:
        if os.environ.get("CAC_RECIPE_KEEP") != "1":
            shutil.rmtree(work, ignore_errors=True)
    log(f"{'passed' if ok else 'FAILED'} in {time.monotonic() - start:.0f} s")
    return 0 if ok else 1


def follow(source, build, src, sbuild, work):
    # 1. The recipes: files and one registration line each.
    written = []
    for title, files, reg in recipes():
        for path, text in files.items():
            full = os.path.join(src, path)
            if os.path.exists(full):
                raise Failure(f"{path} exists already")
            os.makedirs(os.path.dirname(full), exist_ok=True)
            with open(full, "w", encoding="utf-8") as f:
                f.write(text)
            written.append(path)
        if reg:
            register(src, *reg)
            written.append(reg[0])
        log(f"{title}: wrote {', '.join(files)}" + (f"; one line in {reg[0]}" if reg else ""))
    # The recipes' C++ as clang-format-14 wants it (the registration line included: a new line
    # needs no realignment of its neighbours).
    fmt = shutil.which("clang-format-14")
    if fmt:
        cxx = [p for p in written if p.endswith((".h", ".cpp"))]
        run([fmt, "--dry-run", "--Werror", *cxx], cwd=src)

    # 2. Build it: the main build's configuration, its compiler cache (ccache) if it has one.
    env = dict(os.environ)
    # The copy's binaries find their data (presets/) in the tree they were built from, the copy.
    env.pop("CAC_DATA_DIR", None)
    config = []
    # Every option that changes a compile of the libraries (CAC_WITH_PYTHON: position-
    # independent code); the copy builds only the targets below, not the Python module.
    for key in ("CMAKE_BUILD_TYPE", "CMAKE_CXX_COMPILER", "CMAKE_CXX_FLAGS", "CAC_WERROR",
                "CAC_WITH_RENDER", "CAC_WITH_MPI", "CAC_WITH_PYTHON", "CAC_SANITIZE",
                "Python_EXECUTABLE"):
        value = cache_value(build, key)
        if value is not None:
            config.append(f"-D{key}={value}")
    launcher = cache_value(build, "CMAKE_CXX_COMPILER_LAUNCHER") or ""
    if not launcher and shutil.which("ccache"):
        launcher = "ccache"
    if launcher:
        config.append(f"-DCMAKE_CXX_COMPILER_LAUNCHER={launcher}")
        # Paths relative to a base folder that holds both trees, so the copy's compiles hit.
        env.setdefault("CCACHE_BASEDIR", os.path.commonpath([source, build]))
    run(["cmake", "-S", src, "-B", sbuild, "-DCAC_BUILD_BENCH=OFF", *config], env=env)
    jobs = os.environ.get("CAC_JOBS", str(os.cpu_count() or 2))
    t0 = time.monotonic()
    before = ccache_stats(launcher, env)
    run(["cmake", "--build", sbuild, "-j", jobs, "--target", "cac", "core_tests", "tasks_tests"],
        env=env)
    after = ccache_stats(launcher, env)
    took = f"built cac and the core and tasks tests in {time.monotonic() - t0:.0f} s"
    if before is None or after is None:
        log(f"{took} (no compiler cache: the copy compiled the whole tree)")
    else:
        hits = sum(after[k] - before[k] for k in ("direct_cache_hit", "preprocessed_cache_hit"))
        misses = after["cache_miss"] - before["cache_miss"]
        log(f"{took} (ccache: about {hits} hits, {misses} misses; other builds count too)")
        if misses > 40:
            log("note: most compiles missed the cache: was the main build compiled through ccache "
                "with this CCACHE_DIR? (scripts/build.sh: ccache with paths relative to the "
                "source folder)")

    # 3. The tests the recipes name: the new unit tests; then every unit test of core and tasks
    # but the slow ones (PresetStore|RunResolver: every shipped preset, the new ones too, on
    # every task, the new one too, trains or is refused; and no test may pin a list of parts).
    for exe, pattern, count in (("core_tests", "RecipeAlgo.*:RecipeCritic.*:RecipeCode.*", 3),
                                ("tasks_tests", "RecipeObs.*", 1)):
        out = run([os.path.join(sbuild, "tests", exe), f"--gtest_filter={pattern}"], env=env)
        m = re.search(r"\[  PASSED  \] (\d+) test", out)
        expect(m and int(m.group(1)) == count, f"{exe}: the {count} new unit tests pass")
    for exe in ("core_tests", "tasks_tests"):
        run([os.path.join(sbuild, "tests", exe), "--gtest_filter=-*_slow.*:*_slow/*",
             "--gtest_brief=1"], env=env)

    # 4. Every new part trains one epoch, and the CLI names it.
    cac = os.path.join(sbuild, "apps", "cac")
    out = os.path.join(work, "out")

    def train(name, *args):
        run([cac, "train", *args, "--max-epochs", "1", "--quiet", "--out",
             os.path.join(out, name)], env=env)
        with open(os.path.join(out, name, "config.json"), encoding="utf-8") as f:
            return json.load(f)

    cfg = train("algo", "--algo", ALGO)
    expect(cfg["agent"]["algo"] == ALGO and cfg["agent"]["reward_gain"] == 2.0, "algo config")
    cfg = train("critic-preset", "--algo", f"cac-{CRITIC}")
    expect(cfg["agent"]["critic"]["kind"] == CRITIC, "critic preset config")
    cfg = train("critic-set", "--set", f"agent.critic.kind={CRITIC}")
    expect(cfg["agent"]["critic"]["kind"] == CRITIC, "critic --set config")
    cfg = train("code", "--set", f"agent.actor_code.kind={CODE}")
    expect(cfg["agent"]["actor_code"]["kind"] == CODE, "actor code config")
    cfg = train("obs", "--set", f"task.observation={OBS}")
    expect(cfg["task"]["observation"] == OBS, "observation config")
    cfg = train("task", "--task", TASK)
    expect(cfg["task"]["a_max"] == 2.0, "task config")
    cfg = train("preset", "--algo", PRESET)
    expect(cfg["agent"]["actor"]["learning_rate"] == 3.0, "preset config")
    run([cac, "cues", "--critic", CRITIC, "--nets", "2", "--early", "5", "--late", "10",
         "--quiet", "--out", os.path.join(out, "cues")], env=env)

    listing = run([cac, "presets"], env=env, quiet=True)
    for name in (ALGO, f"cac-{CRITIC}", PRESET, TASK):
        expect(re.search(rf"\b{re.escape(name)}\b", listing), f"`cac presets` names {name}")
    run([cac, "presets", PRESET], env=env)
    run([cac, "presets", f"cac-{CRITIC}", "--task", TASK], env=env)
    params = run([cac, "train", "--algo", ALGO, "--list-params"], env=env, quiet=True)
    expect("agent.reward_gain" in params, "--list-params names agent.reward_gain")
    params = run([cac, "train", "--set", f"agent.critic.kind={CRITIC}", "--set",
                  "agent.critic.step_rule=fixed", "--list-params"], env=env, quiet=True)
    expect("agent.critic.output_step" in params, "--list-params names the critic's output_step")
    # The lists of choices come from the registries and the task files.
    params = run([cac, "train", "--list-params"], env=env, quiet=True)
    for key, name in (("agent.algo", ALGO), ("agent.critic.kind", CRITIC),
                      ("agent.actor_code.kind", CODE), ("task.observation", OBS)):
        line = next((s for s in params.splitlines() if s.startswith(key + " = ")), "")
        expect(re.search(rf"[:|] {name}\b", line), f"--list-params: {key}'s choices name {name}")
    helps = run([cac, "train", "--help"], env=env, quiet=True)
    expect(re.search(rf"--task .*\b{TASK}\b", helps), f"cac train --help names the task {TASK}")
    # A key of the new algorithm under another: refused, naming its owner.
    msg = run([cac, "train", "--set", "agent.reward_gain=2", "--max-epochs", "1", "--out",
               os.path.join(out, "refused")], env=env, expect=2, quiet=True)
    expect(f"agent.algo={ALGO}" in msg, f"the refusal names agent.algo={ALGO}: {msg.strip()}")
    return True


def expect(ok, what):
    if not ok:
        raise Failure(f"not as the recipe says: {what}")
    log(f"ok: {what}")


if __name__ == "__main__":
    # A ctest timeout or ^C still removes the copy (main's finally).
    signal.signal(signal.SIGTERM, lambda *_: sys.exit(143))
    try:
        sys.exit(main())
    except Failure as e:
        print(f"recipe: FAILED: {e}", flush=True)
        sys.exit(1)
