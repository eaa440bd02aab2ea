// Differential tests, signed shapes (W 2..64, I from -4 to W+4): fx vs SystemC sc_fix.
#include "tests/fx/diff_impl.hpp"

namespace wf::fx::test {
namespace {

TEST(FxVsSystemC, SignedNarrow) {
  run_shapes<true>(Shape<2, 1>{}, Shape<2, -4>{}, Shape<2, 6>{}, Shape<3, 0>{}, Shape<4, 2>{}, Shape<5, -1>{},
                   Shape<7, 3>{}, Shape<8, 8>{}, Shape<8, 12>{}, Shape<9, 1>{}, Shape<12, -3>{},
                   Shape<13, 5>{});
}

TEST(FxVsSystemC, SignedMedium) {
  run_shapes<true>(Shape<16, 1>{}, Shape<16, 16>{}, Shape<16, 20>{}, Shape<17, 9>{}, Shape<20, -4>{},
                   Shape<24, 4>{}, Shape<31, 7>{}, Shape<32, 1>{}, Shape<32, 36>{}, Shape<33, 17>{});
}

TEST(FxVsSystemC, SignedWide) {
  run_shapes<true>(Shape<40, -2>{}, Shape<48, 10>{}, Shape<53, 3>{}, Shape<57, 61>{}, Shape<63, 31>{},
                   Shape<64, 1>{}, Shape<64, -4>{}, Shape<64, 68>{}, Shape<64, 32>{}, Shape<64, 64>{});
}

}  // namespace
}  // namespace wf::fx::test
