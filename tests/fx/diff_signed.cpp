// Differential tests, signed shapes (W 2..64, I from -4 to W+4): fx vs SystemC sc_fix.
#include "tests/fx/diff_impl.hpp"

namespace wf::fx::test {
namespace {

TEST(FxVsSystemC, SignedNarrow) {
  run_shape<2, 1, true>();
  run_shape<2, -4, true>();
  run_shape<2, 6, true>();
  run_shape<3, 0, true>();
  run_shape<4, 2, true>();
  run_shape<5, -1, true>();
  run_shape<7, 3, true>();
  run_shape<8, 8, true>();
  run_shape<8, 12, true>();
  run_shape<9, 1, true>();
  run_shape<12, -3, true>();
  run_shape<13, 5, true>();
}

TEST(FxVsSystemC, SignedMedium) {
  run_shape<16, 1, true>();
  run_shape<16, 16, true>();
  run_shape<16, 20, true>();
  run_shape<17, 9, true>();
  run_shape<20, -4, true>();
  run_shape<24, 4, true>();
  run_shape<31, 7, true>();
  run_shape<32, 1, true>();
  run_shape<32, 36, true>();
  run_shape<33, 17, true>();
}

TEST(FxVsSystemC, SignedWide) {
  run_shape<40, -2, true>();
  run_shape<48, 10, true>();
  run_shape<53, 3, true>();
  run_shape<57, 61, true>();
  run_shape<63, 31, true>();
  run_shape<64, 1, true>();
  run_shape<64, -4, true>();
  run_shape<64, 68, true>();
  run_shape<64, 32, true>();
  run_shape<64, 64, true>();
}

}  // namespace
}  // namespace wf::fx::test
