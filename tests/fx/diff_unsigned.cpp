// Differential tests, unsigned shapes (W 2..64, I from -4 to W+4): fx vs SystemC sc_ufix.
#include "tests/fx/diff_impl.hpp"

namespace wf::fx::test {
namespace {

TEST(FxVsSystemC, UnsignedNarrow) {
  run_shape<2, 0, false>();
  run_shape<2, 6, false>();
  run_shape<3, -2, false>();
  run_shape<5, 5, false>();
  run_shape<8, 0, false>();
  run_shape<8, 12, false>();
  run_shape<12, 4, false>();
  run_shape<16, -4, false>();
  run_shape<16, 16, false>();
}

TEST(FxVsSystemC, UnsignedWide) {
  run_shape<23, 11, false>();
  run_shape<31, 31, false>();
  run_shape<32, 0, false>();
  run_shape<40, 44, false>();
  run_shape<47, 13, false>();
  run_shape<63, 1, false>();
  run_shape<63, 67, false>();
  run_shape<64, 0, false>();
  run_shape<64, -4, false>();
  run_shape<64, 68, false>();
  run_shape<64, 33, false>();
}

}  // namespace
}  // namespace wf::fx::test
