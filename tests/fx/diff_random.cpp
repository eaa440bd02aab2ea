// Differential sweep of the runtime twin fx::dyn over random runtime formats against SystemC sc_fix /
// sc_ufix (formats chosen at run time, as a word-length sweep would).
#include "tests/fx/diff_impl.hpp"

namespace wf::fx::test {
namespace {

/// Random format: W 1..max_w, I from -8 to W+8, random signedness and modes.
Format random_format(std::mt19937_64& rng, int max_w) {
  Format f;
  f.w = 1 + static_cast<int>(rng() % static_cast<unsigned>(max_w));
  f.i = static_cast<int>(rng() % static_cast<unsigned>(f.w + 17)) - 8;
  f.is_signed = (rng() & 1U) != 0;
  if (!f.is_signed && f.w > 127) f.w = 127;
  f.q = all_quant[rng() % 7];
  f.o = all_ovf[rng() % 4];
  return f;
}

TEST(FxVsSystemC, DynRandomFormats) {
  std::mt19937_64 rng(0xD1CEu);
  constexpr int pairs = 3000;
  for (int p = 0; p < pairs; ++p) {
    const Format src = random_format(rng, p % 3 == 0 ? 128 : 64);  // a third are exact wide intermediates
    const Format dst = random_format(rng, 64);
    sc_num ref(dst);
    for (i128 v : cast_sources(src, dst, rng, 8)) {
      const std::uint64_t want = ref.assign(exact_sc(v, src.frac()));
      const cast_flags wf = ref.flags();
      cast_flags got;
      const dyn r = dyn::from_raw_exact(v, src).cast(dst, &got);
      const std::string ctx = describe(src) + " -> " + describe(dst) + " raw=" + to_string(v);
      WF_FX_CHECK(r.bits() == want, ctx);
      WF_FX_CHECK(got == wf, ctx);
    }
  }
}

}  // namespace
}  // namespace wf::fx::test
