// Every cast the datapath performs (model/datapath/cast_sites.def, the table the blocks cast through)
// against SystemC's sc_fixed / sc_ufixed<W, I, Q, O> assignment: raw value and clip flag (sticky status),
// for boundary inputs (0, +-1, the source's min and max, the target's saturation edges +-1 LSB, every
// rounding tie and its neighbours) and random ones. Also the boundary conversion to_raw of every format
// against sc_fixed<W, I, SC_RND_INF, SC_SAT> assignment from double. libsystemc.so owns main(), so
// GoogleTest runs from sc_main (as tests/fx) and the number of checks is printed.
#include <gtest/gtest.h>
#include <systemc.h>

#include "model/datapath/cast_sites.hpp"
#include "model/formats/cast.hpp"
#include "tests/fx/diff_impl.hpp"
#include "tests/fx/sc_ref.hpp"

#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace wf::model {
namespace {

using fx::test::check_count;
using fx::test::exact_sc;

/// Random sources per (cast, source scale) in addition to the boundary ones.
constexpr int kRandomPerScale = 20000;
/// Random sources per source scale of a cast whose scale is data-dependent (normalize: ~33 scales).
constexpr int kRandomPerVarScale = 3000;
/// Random doubles per format for to_raw.
constexpr int kRandomDoubles = 20000;
/// A sticky bit the cast must OR in (any nonzero bit).
constexpr std::uint32_t kBit = 1u << 3;

/// SystemC quantization mode with fx's meaning (compile-time, for sc_fixed's template arguments).
constexpr sc_dt::sc_q_mode sc_quant(fx::Quant q) {
  switch (q) {
    case fx::TRN: return sc_dt::SC_TRN;
    case fx::TRN_ZERO: return sc_dt::SC_TRN_ZERO;
    case fx::RND: return sc_dt::SC_RND;
    case fx::RND_ZERO: return sc_dt::SC_RND_ZERO;
    case fx::RND_MIN_INF: return sc_dt::SC_RND_MIN_INF;
    case fx::RND_INF: return sc_dt::SC_RND_INF;
    case fx::RND_CONV: return sc_dt::SC_RND_CONV;
  }
  return sc_dt::SC_TRN;
}

/// SystemC overflow mode with fx's meaning.
constexpr sc_dt::sc_o_mode sc_ovf(fx::Ovf o) {
  switch (o) {
    case fx::WRAP: return sc_dt::SC_WRAP;
    case fx::SAT: return sc_dt::SC_SAT;
    case fx::SAT_ZERO: return sc_dt::SC_SAT_ZERO;
    case fx::SAT_SYM: return sc_dt::SC_SAT_SYM;
  }
  return sc_dt::SC_WRAP;
}

/// sc_fixed (signed) or sc_ufixed of format Fmt with its modes.
template <class Fmt>
using sc_of =
    std::conditional_t<Fmt::info.is_signed,
                       sc_dt::sc_fixed<Fmt::info.w, Fmt::info.i, sc_quant(Fmt::info.quant), sc_ovf(Fmt::info.ovf)>,
                       sc_dt::sc_ufixed<Fmt::info.w, Fmt::info.i, sc_quant(Fmt::info.quant), sc_ovf(Fmt::info.ovf)>>;

/// Low w bits of a raw value.
std::uint64_t low_bits(std::int64_t raw, int w) {
  const auto u = static_cast<std::uint64_t>(raw);
  return w >= 64 ? u : (u & ((std::uint64_t{1} << w) - 1));
}

/// Runs one cast site for every source scale: the model's site::<Name>::apply against sc_fixed assignment.
template <class Site>
void check_site(const char* name, std::uint64_t seed) {
  using To = typename Site::to;
  using Raw = typename Site::raw;
  std::mt19937_64 rng(seed);
  const fx::Format dst = To::info.fx();
  const int n_random = Site::from_lo == Site::from_hi ? kRandomPerScale : kRandomPerVarScale;
  std::uint64_t failures = 0;
  for (int from = Site::from_lo; from <= Site::from_hi; ++from) {
    const fx::Format src{Site::src_bits, Site::src_bits - from, true, fx::TRN, fx::WRAP};
    for (const fx::i128 v : fx::test::cast_sources(src, dst, rng, n_random)) {
      std::uint32_t status = 0;
      std::int64_t got = 0;
      if constexpr (Site::from_lo == Site::from_hi) {
        got = Site::apply(static_cast<Raw>(v), status, kBit);
      } else {
        got = Site::apply(static_cast<Raw>(v), from, status, kBit);
      }
      sc_of<To> ref;
      ref = exact_sc(v, from);
      const std::uint64_t want = ref.range().to_uint64();
      ++check_count();
      const bool same = low_bits(got, To::info.w) == want && fits(got, To::info) &&
                        (status == kBit) == ref.overflow_flag() && (status & ~kBit) == 0;
      if (!same && ++failures <= 10) {
        ADD_FAILURE() << name << " from F" << from << " source " << fx::test::to_string(v) << ": model raw "
                      << got << " status " << status << ", sc_fixed bits " << want << " overflow "
                      << ref.overflow_flag();
      }
    }
  }
  EXPECT_EQ(failures, 0u) << name;
}

#define WF_CAST_SITE(N, TO, FROM_LO, FROM_HI, BITS, WHERE) \
  TEST(ModelCastsVsSystemC, N) { check_site<site::N>(#N " (" WHERE ")", std::hash<std::string>{}(#N)); }
#include "model/datapath/cast_sites.def"
#undef WF_CAST_SITE

/// to_raw of one format against sc_fixed<W, I, SC_RND_INF, SC_SAT> assignment (finite doubles only:
/// SystemC rejects NaN and infinities, which to_raw documents itself).
template <class Fmt>
void check_to_raw(std::uint64_t seed) {
  using Ref = std::conditional_t<Fmt::info.is_signed,
                                 sc_dt::sc_fixed<Fmt::info.w, Fmt::info.i, sc_dt::SC_RND_INF, sc_dt::SC_SAT>,
                                 sc_dt::sc_ufixed<Fmt::info.w, Fmt::info.i, sc_dt::SC_RND_INF, sc_dt::SC_SAT>>;
  std::mt19937_64 rng(seed);
  std::uint64_t failures = 0;
  for (const double d : fx::test::double_sources(Fmt::info.fx(), rng, kRandomDoubles)) {
    bool clipped = false;
    const std::int64_t got = to_raw(d, Fmt::info, clipped);
    Ref ref;
    ref = d;
    ++check_count();
    if ((low_bits(got, Fmt::info.w) != ref.range().to_uint64() || clipped != ref.overflow_flag()) &&
        ++failures <= 10) {
      ADD_FAILURE() << Fmt::info.name << " to_raw(" << d << ") = " << got << " clipped " << clipped
                    << ", sc_fixed bits " << ref.range().to_uint64() << " overflow " << ref.overflow_flag();
    }
  }
  EXPECT_EQ(failures, 0u) << Fmt::info.name;
}

TEST(ModelCastsVsSystemC, ToRawEveryFormat) {
#define WF_FORMAT(N, W_, I_, S, Q, O, U, D) check_to_raw<fmts::N>(std::hash<std::string>{}(#N));
#include "model/formats/formats.def"
#undef WF_FORMAT
}

/// Text of a datapath source file (tests run from the repository root).
std::string source(const std::string& name) {
  std::ifstream in("model/datapath/" + name);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

const char* const kBlockSources[] = {"calib.cpp",   "ahrs.cpp",   "heading.cpp", "flow_accum.cpp",
                                     "fusion.cpp", "normalize.cpp", "datapath.cpp"};

TEST(ModelCastsVsSystemC, TheTableIsTheDatapathsListOfCasts) {
  // Every block casts through the table (no direct cast<...>), and every table entry is used.
  std::string all;
  for (const char* f : kBlockSources) {
    const std::string text = source(f);
    ASSERT_FALSE(text.empty()) << "model/datapath/" << f << ": run from the repository root";
    for (std::size_t at = text.find("cast<"); at != std::string::npos; at = text.find("cast<", at + 1)) {
      // static_cast<, fx::cast_raw-like names are fine; a bare cast<...> bypasses the table.
      const char before = at > 0 ? text[at - 1] : ' ';
      const bool other = std::isalnum(static_cast<unsigned char>(before)) != 0 || before == '_';
      EXPECT_TRUE(other) << f << " casts outside model/datapath/cast_sites.def at offset " << at;
    }
    all += text;
  }
#define WF_CAST_SITE(N, TO, FROM_LO, FROM_HI, BITS, WHERE) \
  EXPECT_NE(all.find("site::" #N "::apply"), std::string::npos) << #N " is in the table but not used";
#include "model/datapath/cast_sites.def"
#undef WF_CAST_SITE
}

}  // namespace
}  // namespace wf::model

/// Entry point: libsystemc.so owns main() and calls sc_main; prints the check count, fails on no test.
extern "C" int sc_main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  const int rc = RUN_ALL_TESTS();
  const testing::UnitTest& ut = *testing::UnitTest::GetInstance();
  std::printf("model casts vs SystemC: %d tests run, %llu checks, %d failed tests\n", ut.test_to_run_count(),
              static_cast<unsigned long long>(wf::fx::test::check_count()), ut.failed_test_count());
  if (ut.test_to_run_count() == 0) {
    std::printf("FAIL: no test ran\n");
    return 1;
  }
  return rc;
}
