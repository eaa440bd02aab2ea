// Differential tests, unsigned shapes (W 2..64, I from -4 to W+4): fx vs SystemC sc_ufix.
#include "tests/fx/diff_impl.hpp"

namespace wf::fx::test {
namespace {

TEST(FxVsSystemC, UnsignedNarrow) {
  run_shapes<false>(Shape<2, 0>{}, Shape<2, 6>{}, Shape<3, -2>{}, Shape<5, 5>{}, Shape<8, 0>{}, Shape<8, 12>{},
                    Shape<12, 4>{}, Shape<16, -4>{}, Shape<16, 16>{});
}

TEST(FxVsSystemC, UnsignedWide) {
  run_shapes<false>(Shape<23, 11>{}, Shape<31, 31>{}, Shape<32, 0>{}, Shape<40, 44>{}, Shape<47, 13>{},
                    Shape<63, 1>{}, Shape<63, 67>{}, Shape<64, 0>{}, Shape<64, -4>{}, Shape<64, 68>{},
                    Shape<64, 33>{});
}

}  // namespace
}  // namespace wf::fx::test
