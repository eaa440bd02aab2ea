// Type-erased checking loops of the differential tests (compiled once): each compares the template
// result (through a function pointer), the runtime twin fx::dyn and SystemC for the same inputs.
#include "tests/fx/diff_impl.hpp"

#include <algorithm>

namespace wf::fx::test {

source_set make_sources(const Format& src, const Format& dst, std::mt19937_64& rng, int n_random) {
  source_set s{src, cast_sources(src, dst, rng, n_random), {}};
  s.sc.reserve(s.raw.size());
  for (i128 v : s.raw) s.sc.push_back(exact_sc(v, src.frac()));
  return s;
}

void check_casts(const source_set& src, sc_num& ref, tmpl_cast_fn f) {
  const Format& dst = ref.fmt;
  for (std::size_t j = 0; j < src.raw.size(); ++j) {
    const std::uint64_t want = ref.assign(src.sc[j]);
    const cast_flags wf = ref.flags();
    const tmpl_cast_out t = f(src.raw[j]);
    cast_flags df;
    const dyn d = dyn::from_raw_exact(src.raw[j], src.fmt).cast(dst, &df);
    auto ctx = [&] { return describe(src.fmt) + " -> " + describe(dst) + " raw=" + to_string(src.raw[j]); };
    WF_FX_CHECK(t.bits == want, ctx());
    WF_FX_CHECK(t.flags == wf, ctx());
    WF_FX_CHECK(t.assign_agrees, ctx());
    WF_FX_CHECK(d.bits() == want, ctx());
    WF_FX_CHECK(df == wf, ctx());
  }
}

void check_doubles(const std::vector<double>& ds, sc_num& ref, tmpl_double_fn f) {
  const Format& dst = ref.fmt;
  for (double v : ds) {
    const std::uint64_t want = ref.assign(v);
    const cast_flags wf = ref.flags();
    const tmpl_cast_out t = f(v);
    cast_flags df;
    const dyn d = dyn::from_double(v, dst, &df);
    auto ctx = [&] { return describe(dst) + " from double " + std::to_string(v); };
    WF_FX_CHECK(t.bits == want, ctx());
    WF_FX_CHECK(t.flags == wf, ctx());
    WF_FX_CHECK(t.assign_agrees, ctx());
    WF_FX_CHECK(d.bits() == want, ctx());
    WF_FX_CHECK(df == wf, ctx());
  }
}

/// Random values of a shifts test per mode, plus the extremes and one LSB.
static constexpr int n_shift_values = 24;

void check_shifts(sc_num& ref, tmpl_shift_fn f, std::mt19937_64& rng) {
  const Format& fmt = ref.fmt;
  std::vector<i128> vals;
  for (int n = 0; n < n_shift_values; ++n) vals.push_back(random_raw(fmt, rng));
  vals.push_back(detail::max_raw<i128>(fmt));
  vals.push_back(detail::min_raw<i128>(fmt));
  vals.push_back(1);
  for (i128 v : vals) {
    const sc_dt::sc_fxval sv = exact_sc(v, fmt.frac());
    const dyn dx = dyn::from_raw_exact(v, fmt);
    const int ns[] = {0, 1, 2, 5, fmt.w - 1, fmt.w + 3, static_cast<int>(rng() % static_cast<unsigned>(fmt.w + 8))};
    for (int n : ns) {
      auto ctx = [&] { return describe(fmt) + " shift " + std::to_string(n) + " raw=" + to_string(v); };
      const auto t = f(v, n);
      const std::uint64_t l = ref.assign(sc_dt::sc_fxval(sv << n));
      WF_FX_CHECK(t.first == l, ctx() + " <<");
      WF_FX_CHECK((dx << n).bits() == l, ctx() + " << dyn");
      const std::uint64_t r = ref.assign(sc_dt::sc_fxval(sv >> n));
      WF_FX_CHECK(t.second == r, ctx() + " >>");
      WF_FX_CHECK((dx >> n).bits() == r, ctx() + " >> dyn");
    }
  }
}

}  // namespace wf::fx::test

namespace wf::fx::test {

std::vector<i128> op_values(const Format& f, std::mt19937_64& rng, int n) {
  std::vector<i128> out;
  for (i128 x : {i128(0), i128(1), i128(-1), detail::max_raw<i128>(f), detail::min_raw<i128>(f),
                 detail::max_raw<i128>(f) - 1, detail::min_raw<i128>(f) + 1})
    if (fits(x, f)) out.push_back(x);
  while (static_cast<int>(out.size()) < n) out.push_back(random_raw(f, rng));
  std::shuffle(out.begin(), out.end(), rng);
  return out;
}

namespace {
/// True if the exact template result v equals SystemC's value and dyn's result d (same mantissa and shape).
bool agrees(const exact_val& v, const sc_dt::sc_fxval& want, const dyn& d) {
  return v.valid && exact_sc(v.raw, v.fmt.frac()) == want && d.raw() == v.raw && d.format().same_shape(v.fmt);
}
}  // namespace

void check_ops(const Format& fa, const Format& fb, const std::vector<i128>& av, const std::vector<i128>& bv,
               tmpl_ops_fn f) {
  for (std::size_t j = 0; j < av.size(); ++j) {
    const ops_out o = f(av[j], bv[j]);
    const dyn da = dyn::from_raw_exact(av[j], fa);
    const dyn db = dyn::from_raw_exact(bv[j], fb);
    const sc_dt::sc_fxval sa = exact_sc(av[j], fa.frac());
    const sc_dt::sc_fxval sb = exact_sc(bv[j], fb.frac());
    auto ctx = [&] {
      return describe(fa) + " op " + describe(fb) + " a=" + to_string(av[j]) + " b=" + to_string(bv[j]);
    };
    WF_FX_CHECK(agrees(o.sum, sa + sb, da + db), ctx() + " +");
    WF_FX_CHECK(agrees(o.diff, sa - sb, da - db), ctx() + " -");
    if (mul_format(fa, fb).fits128()) WF_FX_CHECK(agrees(o.prod, sa * sb, da * db), ctx() + " *");
    WF_FX_CHECK(agrees(o.neg, -sa, -da), ctx() + " neg");
    WF_FX_CHECK(agrees(o.abs_a, sa < 0 ? sc_dt::sc_fxval(-sa) : sa, abs(da)), ctx() + " abs");
    WF_FX_CHECK(o.lt == (sa < sb) && (da < db) == o.lt, ctx() + " <");
    WF_FX_CHECK(o.le == (sa <= sb) && (da <= db) == o.le, ctx() + " <=");
    WF_FX_CHECK(o.gt == (sa > sb) && (da > db) == o.gt, ctx() + " >");
    WF_FX_CHECK(o.ge == (sa >= sb) && (da >= db) == o.ge, ctx() + " >=");
    WF_FX_CHECK(o.eq == (sa == sb) && (da == db) == o.eq, ctx() + " ==");
    WF_FX_CHECK(o.ne == (sa != sb) && (da != db) == o.ne, ctx() + " !=");
    WF_FX_CHECK(o.reflexive, ctx() + " reflexive");
    if (fa.w <= 53) WF_FX_CHECK(o.a_double == sa.to_double() && da.to_double() == o.a_double, ctx() + " to_double");
  }
}

}  // namespace wf::fx::test
