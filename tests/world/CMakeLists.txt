# tests/world: the simulated testbed (golden/testbed).
wf_add_gtest(NAME test_world_physics SOURCES test_magnet_field.cpp test_sensors.cpp test_motion.cpp test_error_mechanisms.cpp
             test_arm_hold.cpp
             LIBS wf::golden_world LABELS unit)
wf_add_gtest(NAME test_world_scenarios SOURCES test_scenarios.cpp test_simulator.cpp
             LIBS wf::golden_world wf::golden_io LABELS unit)
