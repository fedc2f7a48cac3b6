// The binding functions of the compiled module, one per file (module.cpp calls them all).
#pragma once

#include <memory>

#include <pybind11/pybind11.h>

#include "cac/core/agent.h"

namespace cac::python {

void bind_env(pybind11::module_& m);          // env_binding.cpp: CartPoleCore
void bind_vector(pybind11::module_& m);       // vector_binding.cpp: CartPoleVectorCore
void bind_agent(pybind11::module_& m);        // agent_binding.cpp: Agent, load_agent
void bind_experiments(pybind11::module_& m);  // experiment_binding.cpp: train, two_cue
void bind_render(pybind11::module_& m);       // render_binding.cpp: frames of a state
void bind_rbf(pybind11::module_& m);          // rbf_binding.cpp: RbfCode

// A trained agent as a cac.Agent (agent_binding.cpp; bind_agent must have run).
pybind11::object wrap_agent(std::unique_ptr<core::Agent> agent);

}  // namespace cac::python
