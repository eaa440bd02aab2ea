# golden/testbed: the simulated testbed — paths, capsule/gut/belt motion, sensors, scenarios, simulator.
add_library(wf_golden_world STATIC
  ambient_field.cpp
  belt_magnetometers.cpp
  cameras.cpp
  imu.cpp
  kinematics.cpp
  magnet_field.cpp
  motion.cpp
  path.cpp
  rf_link.cpp
  rigid_motion.cpp
  rng.cpp
  scenario.cpp
  simulator.cpp
  toml_reader.cpp)
add_library(wf::golden_world ALIAS wf_golden_world)
wf_warnings(wf_golden_world)
target_include_directories(wf_golden_world PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(wf_golden_world PUBLIC wf::golden_core tomlplusplus::tomlplusplus PRIVATE wf::golden_io fmt::fmt)
wf_cli_uses(wf_golden_world)
