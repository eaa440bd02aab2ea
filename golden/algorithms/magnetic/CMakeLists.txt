# golden/algorithms/magnetic: host magnetic localization (thesis eq 5.1-5.9): dipole model, pairwise residuals,
# PSO, Levenberg-Marquardt, the fix policy and broken-sensor detection. Floating point, SI units.
wf_library(wf_golden_magnetic ALIAS wf::golden_magnetic
  SOURCES settings.cpp problem.cpp pso.cpp lm.cpp health.cpp tracker.cpp
  PUBLIC wf_golden_core Eigen3::Eigen
  PRIVATE fmt::fmt)
