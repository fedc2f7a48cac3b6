# sim: the Bullet cart-pole and its analytic reference. The only module that includes Bullet.
add_library(cac_sim
  analytic_cartpole.cpp
  bullet_cartpole.cpp
  cartpole_engine.cpp
  cartpole_types.cpp
  compact_bullet_cartpole.cpp
  validation.cpp
)
target_include_directories(cac_sim PUBLIC $<BUILD_INTERFACE:${CAC_INCLUDE_DIR}>)
target_link_libraries(cac_sim PUBLIC cac_base PRIVATE PkgConfig::BULLET $<BUILD_INTERFACE:cac_warnings>)
