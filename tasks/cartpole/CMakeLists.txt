# cac_cartpole: the cart-pole balancing protocol (the paper's §IV-A and the other tasks' rules
# it can express): CartPoleTask, the trial loop, the boxes and Gaussian-grid input codes, the
# value map, the limits a trial accepts, and the roll-out of a trained policy.
# The registered observation codes, one .cpp each (observations/registry.cpp lists them), are
# picked up by the glob (CONFIGURE_DEPENDS: no edit here for a new one).
file(GLOB cac_cartpole_observations CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/observations/*.cpp)
add_library(cac_cartpole
  ${cac_cartpole_observations}
  cartpole_task.cpp
  cartpole_trial.cpp
  cartpole_boxes.cpp
  cartpole_rbf.cpp
  value_map.cpp
  policy_rollout.cpp
  trial_limits.cpp
)
target_include_directories(cac_cartpole PUBLIC $<BUILD_INTERFACE:${CAC_INCLUDE_DIR}>)
target_link_libraries(cac_cartpole PUBLIC cac_base cac_core cac_sim PRIVATE Threads::Threads $<BUILD_INTERFACE:cac_warnings>)
