# core: the learner (critic, actor, coupling). Eigen only: no physics, no pixels. The registered
# parts live one folder per kind (algos/, critics/, codes/), each listed in its registry.cpp; a
# new part's .cpp is picked up by the glob (CONFIGURE_DEPENDS: no edit here).
file(GLOB cac_core_parts CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/algos/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/critics/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/codes/*.cpp)
add_library(cac_core
  activation.cpp
  actor.cpp
  actor_critic_agent.cpp
  actor_params.cpp
  actor_setup.cpp
  agent.cpp
  agent_config.cpp
  box_code.cpp
  critic.cpp
  json_eigen.cpp
  rbf_code.cpp
  supervised_trace.cpp
  tapped_delay_line.cpp
  ${cac_core_parts}
)
target_include_directories(cac_core PUBLIC $<BUILD_INTERFACE:${CAC_INCLUDE_DIR}>)
target_link_libraries(cac_core PUBLIC cac_base Eigen3::Eigen nlohmann_json::nlohmann_json PRIVATE $<BUILD_INTERFACE:cac_warnings>)
