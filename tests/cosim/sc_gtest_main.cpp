// GoogleTest entry point for test binaries that link libsystemc: libsystemc.so brings its own main(),
// which calls sc_main, so the tests run from here. Fails when no test was selected (a filter typo or a
// broken registration must not pass silently).
#include <gtest/gtest.h>
#include <systemc.h>

#include <cstdio>

int sc_main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  const int rc = RUN_ALL_TESTS();  // the filter is applied here, so count afterwards
  const int ran = testing::UnitTest::GetInstance()->test_to_run_count();
  std::printf("sc_gtest_main: %d tests ran\n", ran);
  if (ran == 0) {
    std::printf("sc_gtest_main: no tests selected, failing\n");
    return 1;
  }
  return rc;
}
