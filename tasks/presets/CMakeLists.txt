# cac_presets: the presets as data (the learner and task files of presets/) and the one run
# resolver of `cac train`, `cac sweep`, `cac render` and the Python module, and the task a saved
# policy is rolled out on. It configures the cart-pole protocol, so it uses cac_cartpole.
add_library(cac_presets
  preset_files.cpp
  preset_store.cpp
  run_resolver.cpp
  policy_task.cpp
  sweep_learners.cpp
)
target_include_directories(cac_presets PUBLIC $<BUILD_INTERFACE:${CAC_INCLUDE_DIR}>)
target_link_libraries(cac_presets PUBLIC cac_base cac_cartpole PRIVATE $<BUILD_INTERFACE:cac_warnings>)
