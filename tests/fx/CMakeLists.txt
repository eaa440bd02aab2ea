# fx tests: differential against SystemC (own sc_main, see sc_main.cpp), exactness against
# Boost.Multiprecision, conversion/flag behaviour; and the fx benchmark.
wf_add_gtest(NAME test_fx_systemc
  SOURCES sc_main.cpp diff_impl.cpp diff_signed.cpp diff_unsigned.cpp diff_random.cpp
  LIBS wf::fx wf::systemc
  MAIN none
  LABELS unit fx)

wf_add_gtest(NAME test_fx
  SOURCES test_fx_exact.cpp test_fx_convert.cpp
  LIBS wf::fx Boost::headers
  LABELS unit fx)

wf_add_bench(NAME bench_fx SOURCES ${PROJECT_SOURCE_DIR}/tests/bench/bench_fx.cpp LIBS wf::fx wf::systemc)

# The shape lists instantiate the whole fx operator set once per (W, I): at -O2 -g these two files were
# the build's critical path (7 min each on the shared 2-core machine). -O1 without debug info halves
# that; the tests they hold run in about a second either way.
set_source_files_properties(diff_signed.cpp diff_unsigned.cpp
  PROPERTIES COMPILE_OPTIONS "-O1;-g0")
