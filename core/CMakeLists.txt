# core: the learner (critic, actor, coupling). Eigen only: no physics, no pixels.
add_library(cac_core
  activation.cpp
  actor.cpp
  actor_code.cpp
  actor_critic_agent.cpp
  actor_signal.cpp
  agent.cpp
  agent_config.cpp
  ase_ace_agent.cpp
  box_code.cpp
  rbf_code.cpp
  cascade_critic.cpp
  coded_critic.cpp
  critic.cpp
  json_eigen.cpp
  linear_critic.cpp
  mix_signal.cpp
  supervised_trace.cpp
  td_lambda.cpp
)
target_include_directories(cac_core PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(cac_core PUBLIC cac_base Eigen3::Eigen nlohmann_json::nlohmann_json PRIVATE $<BUILD_INTERFACE:cac_warnings>)
