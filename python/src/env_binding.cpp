// cac._cac.CartPoleCore: one cart-pole environment, the compiled half of cac.CartPoleEnv
// (python/cac/env.py adds the spaces, the Gymnasium base class and rendering).
#include <array>
#include <optional>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <nlohmann/json.hpp>

#include "bindings.h"
#include "cac/base/error.h"
#include "cac/base/params.h"
#include "cac/base/rng.h"
#include "cac/tasks/cartpole/cartpole_trial.h"
#include "cac/tasks/presets/preset_store.h"
#include "env_core.h"
#include "fast_call.h"
#include "numpy_io.h"

namespace cac::python {

namespace py = pybind11;

namespace {

py::tuple state_tuple(const sim::CartPoleState& s) {
  return py::make_tuple(s.x, s.x_dot, s.theta, s.theta_dot);
}

std::optional<sim::CartPoleState> read_state(const py::object& state) {
  if (state.is_none()) return std::nullopt;
  std::array<double, 4> v{};
  read_numbers(state, v, "options['state']");
  return sim::CartPoleState{v[0], v[1], v[2], v[3]};
}

// (obs, reward, terminated, truncated, info) built with the C API: this is the hot path of
// every Python training loop, and pybind11's generic casts would double its cost.
py::tuple step(EnvCore& env, py::handle action) {
  double a = 0.0;
  read_numbers(action, std::span<double>(&a, 1), "action");
  const tasks::StepResult r = env.step(a);
  py::array_t<double> obs = to_numpy(r.observation);
  PyObject* t = PyTuple_New(5);
  if (t == nullptr) throw py::error_already_set();
  PyTuple_SET_ITEM(t, 0, obs.release().ptr());
  PyTuple_SET_ITEM(t, 1, PyFloat_FromDouble(r.reward));
  PyTuple_SET_ITEM(t, 2, PyBool_FromLong(static_cast<long>(r.terminated)));
  PyTuple_SET_ITEM(t, 3, PyBool_FromLong(static_cast<long>(r.truncated)));
  PyTuple_SET_ITEM(t, 4, PyDict_New());
  return py::reinterpret_steal<py::tuple>(t);
}

// The snapshot as a dict of Python numbers (exact: floats are doubles, ints unbounded).
py::dict state_dict(const EnvSnapshot& s) {
  py::dict d;
  d["physics"] = state_tuple(s.task.physics);
  d["start"] = state_tuple(s.task.start);
  const RngState& r = s.task.rng;
  d["rng"] = py::make_tuple(py::make_tuple(r.words[0], r.words[1], r.words[2], r.words[3]), r.spare,
                            r.has_spare);
  d["steps"] = s.task.steps;
  d["last_unheld_step"] = s.task.last_unheld_step;
  d["task_done"] = s.task.done;
  d["observation"] = s.task.observation;
  d["root_seed"] = s.root;
  d["seeded"] = s.seeded;
  d["episode"] = s.episode;
  d["done"] = s.done;
  d["last_input"] = s.last_input;
  return d;
}

sim::CartPoleState state_of(const py::handle& h, const char* what) {
  std::array<double, 4> v{};
  read_numbers(h, v, what);
  return sim::CartPoleState{v[0], v[1], v[2], v[3]};
}

EnvSnapshot snapshot_of(const py::dict& d) {
  static constexpr const char* kKeys[] = {
      "physics",   "start",  "rng",     "steps", "last_unheld_step", "task_done", "observation",
      "root_seed", "seeded", "episode", "done",  "last_input"};
  for (const char* k : kKeys) {
    if (!d.contains(k)) throw UsageError(std::string("state: missing key '") + k + "'");
  }
  EnvSnapshot s;
  s.task.physics = state_of(d["physics"], "state['physics']");
  s.task.start = state_of(d["start"], "state['start']");
  const auto rng = d["rng"].cast<py::tuple>();
  const auto words = rng[0].cast<py::tuple>();
  if (rng.size() != 3 || words.size() != 4) {
    throw UsageError("state['rng']: expected ((w0, w1, w2, w3), spare, has_spare)");
  }
  for (std::size_t i = 0; i < 4; ++i) s.task.rng.words[i] = words[i].cast<std::uint64_t>();
  s.task.rng.spare = rng[1].cast<double>();
  s.task.rng.has_spare = rng[2].cast<bool>();
  s.task.steps = d["steps"].cast<long long>();
  s.task.last_unheld_step = d["last_unheld_step"].cast<long long>();
  s.task.done = d["task_done"].cast<bool>();
  s.task.observation = d["observation"].cast<std::vector<double>>();
  s.root = d["root_seed"].cast<std::uint64_t>();
  s.seeded = d["seeded"].cast<bool>();
  s.episode = d["episode"].cast<int>();
  s.done = d["done"].cast<bool>();
  s.last_input = d["last_input"].cast<double>();
  return s;
}

}  // namespace

void bind_env(py::module_& m) {
  py::class_<EnvCore>(m, "CartPoleCore", "One cart-pole task (tasks::CartPoleTask)")
      .def(py::init([](const std::string& task, const py::object& dt, const std::string& engine,
                       const py::kwargs& params) {
             return EnvCore(task_params(task, engine, params), task_dt(task, dt));
           }),
           py::arg("task") = "paper2014", py::arg("dt") = py::none(), py::arg("engine") = "bullet")
      .def(
          "reset",
          [](EnvCore& env, const py::object& seed, const py::object& state) {
            return to_numpy(env.reset(read_seed(seed), read_state(state)));
          },
          py::arg("seed") = py::none(), py::arg("state") = py::none())
      .def("step", &step, py::arg("action"))
      // step() without pybind11's dispatch, for CartPoleEnv.step (fast_call.h).
      .def("step_function",
           [](const py::object& self) {
             return fast_method<&step>(self, self.cast<EnvCore&>(), "step", "action",
                                       "step(action) -> (observation, reward, terminated, "
                                       "truncated, info)");
           })
      .def("get_state", [](const EnvCore& e) { return state_dict(e.snapshot()); })
      .def(
          "set_state", [](EnvCore& e, const py::dict& d) { e.restore(snapshot_of(d)); },
          py::arg("state"))
      .def_property_readonly("dt", [](const EnvCore& e) { return e.task().dt(); })
      .def_property_readonly("observation_dim",
                             [](const EnvCore& e) { return e.task().observation_dim(); })
      .def_property_readonly(
          "boxes", [](const EnvCore& e) { return e.task().params().observation.name() == "boxes"; })
      .def_property_readonly("state",
                             [](const EnvCore& e) { return state_tuple(e.task().state()); })
      .def_property_readonly("start_state",
                             [](const EnvCore& e) { return state_tuple(e.task().start_state()); })
      .def_property_readonly("steps", [](const EnvCore& e) { return e.task().steps(); })
      .def_property_readonly("success_steps",
                             [](const EnvCore& e) { return e.task().success_steps(); })
      .def_property_readonly("episode", &EnvCore::episode)
      .def_property_readonly("root_seed", &EnvCore::root_seed)
      .def_property_readonly("done", &EnvCore::done)
      .def_property_readonly(
          "params_json", [](const EnvCore& e) { return params_to_json(e.task().params()).dump(); });
  m.def(
      "task_names", [] { return tasks::PresetStore::shipped().task_names(); },
      "The tasks (--task)");
  m.def(
      "algo_names", [] { return tasks::PresetStore::shipped().learner_names(); },
      "The learner presets (--algo)");
}

}  // namespace cac::python
