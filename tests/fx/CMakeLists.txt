# fx tests: exactness against Boost.Multiprecision, conversion/flag behaviour.
# (The SystemC differential test and the benchmark are added in the next step.)
wf_add_gtest(NAME test_fx
  SOURCES test_fx_exact.cpp test_fx_convert.cpp
  LIBS wf::fx Boost::headers
  LABELS unit fx)
