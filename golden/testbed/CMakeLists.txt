# golden/testbed: the simulated testbed — paths, capsule/gut/belt motion, sensors, scenarios, simulator.
wf_library(wf_golden_world STATIC ALIAS wf::golden_world
  SOURCES ambient_field.cpp arm_hold.cpp belt_magnetometers.cpp cameras.cpp imu.cpp kinematics.cpp magnet_field.cpp motion.cpp
          path.cpp rf_link.cpp rigid_motion.cpp rng.cpp scenario.cpp simulator.cpp toml_reader.cpp
  PUBLIC wf::golden_core tomlplusplus::tomlplusplus
  PRIVATE wf::golden_io fmt::fmt)
