# golden/algorithms/magnetic: host magnetic localization (thesis eq 5.1-5.9): dipole model, pairwise residuals,
# PSO, Levenberg-Marquardt, the fix policy and broken-sensor detection. Floating point, SI units.
add_library(wf_golden_magnetic
  settings.cpp
  problem.cpp
  pso.cpp
  lm.cpp
  health.cpp
  tracker.cpp)
add_library(wf::golden_magnetic ALIAS wf_golden_magnetic)
wf_warnings(wf_golden_magnetic)
target_include_directories(wf_golden_magnetic PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(wf_golden_magnetic PUBLIC wf_golden_core Eigen3::Eigen PRIVATE fmt::fmt)
wf_cli_uses(wf_golden_magnetic)
