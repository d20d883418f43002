// The explanations (rbhd/hybrid/explain.hpp) of the chapter's guards (27)–(44), resets and modes:
// each guard's explanation lists exactly the candidates of its scope, each rejected candidate fails
// exactly the conditions proofs/chapter_example.md names for it, and the answer is the guard's.
// Typed over double, mp50 and rational (m = 3/2).
#include "testing.hpp"

#include <array>
#include <map>
#include <set>

namespace rbhd::testing {
namespace {

/// "U_1" for "U_1(P̂_14) ≥ 0", "A_2" for "A_2 qd⁺ > 0" or "(A_2 q̈ + Ȧ_2 qd) > 0".
std::string key(const std::string& what) {
  const std::size_t at = std::min(what.find("U_"), what.find("A_"));
  std::size_t end = at + 2;
  while (end < what.size() && what[end] != '(' && what[end] != ' ') ++end;
  return what.substr(at, end - at);
}

struct GuardCase {
  const char* equation;  // the chapter's, and the section of proofs/chapter_example.md
  const char* I;
  std::array<const char*, 2> q, qd, u;
  const char* scope;
  /// Every candidate of the scope by label, with the conditions it fails (none: admissible).
  std::map<std::string, std::set<std::string>> fails;
};

const std::vector<GuardCase>& chapter_guards() {
  static const std::vector<GuardCase> cases = {
      // §7.1: hitting the ceiling from 0; {} keeps A_1 qd⁺ = A_1 qd < 0.
      {"(21), (27)", "0", {"1/2", "1"}, {"3/7", "2"}, {"0", "0"}, "1", {{"0", {"A_1"}}, {"1", {}}}},
      // §7.2, the erratum (22): at corner 12 with ẋ < 0 < ẏ the answer is 1; {2} fails both, {12} has P̂_2 < 0.
      {"(22)", "0", {"2", "1"}, {"-1", "1"}, {"0", "0"}, "12", {{"0", {"A_1"}}, {"1", {}}, {"2", {"U_2", "A_1"}}, {"12", {"U_2"}}}},
      // §7.1 (23): corner 14, double impact, ẋ > 0: into 1; {4} penetrates the ceiling, {14} has P̂_4 < 0.
      {"(23)", "0", {"-1", "1"}, {"1", "3"}, {"0", "0"}, "14", {{"0", {"A_1", "A_4"}}, {"1", {}}, {"4", {"A_1"}}, {"14", {"U_4"}}}},
      // §7.1 (24): resting on the ceiling, pushed up: λ_1 = u_y ≥ 0; {} has A_1 q̈_0 = −u_y/m < 0.
      {"(24)", "0", {"1/2", "1"}, {"1", "0"}, {"0", "1"}, "1", {{"0", {"A_1"}}, {"1", {}}}},
      // §7.3 (31): sliding into corner 12: 12; {2} gives A_1 qd⁺ = −2ẋ/5 < 0 (§7.6), {1} and {} keep A_2 qd⁺ < 0.
      {"(31)", "1", {"2", "1"}, {"1", "0"}, {"0", "0"}, "12", {{"0", {"A_1", "A_2"}}, {"1", {"A_2"}}, {"2", {"A_1"}}, {"12", {}}}},
      // §7.4–7.5 (35), (37), (39): sliding into corner 14: 4; U_1(P̂_14) = mẋ/2 < 0, {1} keeps A_4 qd⁺ = 2ẋ < 0.
      {"(35), (37), (39)", "1", {"-1", "1"}, {"-5", "0"}, {"0", "0"}, "14", {{"0", {"A_1", "A_4"}}, {"1", {"A_4"}}, {"4", {}}, {"14", {"U_1"}}}},
      // §7.4 (34): at rest in corner 14, pushed in: λ_14 = (2, 1) ≥ 0.
      {"(34)", "1", {"-1", "1"}, {"0", "0"}, {"-2", "3"}, "14", {{"0", {"A_1", "A_4"}}, {"1", {"A_4"}}, {"4", {"A_1"}}, {"14", {}}}},
      // §7.5 (38): at rest in corner 14 with u_y ≥ 2u_x, u_x + 2u_y < 0: slides onto 4.
      {"(38)", "1", {"-1", "1"}, {"0", "0"}, {"-1", "-1"}, "14", {{"0", {"A_4"}}, {"1", {"U_1", "A_4"}}, {"4", {}}, {"14", {"U_1"}}}},
      // §7.7 (40): pulled off the ceiling: λ_1 = u_y < 0.
      {"(40)", "1", {"1/2", "1"}, {"1", "0"}, {"0", "-1"}, "1", {{"0", {}}, {"1", {"U_1"}}}},
      // §7.7, the erratum (40)–(42): (40) holds at (2, 1, 1, 0), u = (0, −1), yet it impacts wall 2: 12.
      {"(40) erratum", "1", {"2", "1"}, {"1", "0"}, {"0", "-1"}, "12", {{"0", {"A_1", "A_2"}}, {"1", {"A_2"}}, {"2", {"A_1"}}, {"12", {}}}},
      // §7.7 (41): at rest in corner 12 with u_y < 0 and −2u_x + u_y > 0: lifts off both walls.
      {"(41)", "1", {"2", "1"}, {"0", "0"}, {"-1", "-1"}, "12", {{"0", {}}, {"1", {"U_1"}}, {"2", {"U_2"}}, {"12", {"U_1", "U_2"}}}},
      // §7.6: G_1,2 at rest in corner 12, pushed along wall 2 (2u_x ≥ u_y, u_x + 2u_y < 0).
      {"G_1,2 (§7.6)", "1", {"2", "1"}, {"0", "0"}, {"1", "-1"}, "12", {{"0", {"A_2"}}, {"1", {"U_1", "A_2"}}, {"2", {}}, {"12", {"U_1"}}}},
      // §7.8 (43): wall 2 releases: A_2 q̈_1 = −2u_x/m > 0, U_2(λ_12) = u_x/2 < 0.
      {"(43)", "12", {"2", "1"}, {"0", "0"}, {"-1", "1"}, "12", {{"0", {"A_1"}}, {"1", {}}, {"2", {"U_2", "A_1"}}, {"12", {"U_2"}}}},
      // §7.10, the erratum (44): u_x = 0, u_y ≥ 0 at corner 12: A_2 q̈_1 = 0 is not > 0, so 1 is not admissible.
      {"(44) erratum", "1", {"2", "1"}, {"0", "0"}, {"0", "1"}, "12", {{"0", {"A_1"}}, {"1", {"A_2"}}, {"2", {"U_2", "A_1"}}, {"12", {}}}},
      // §7.6: G_4,1 and G_2,1 impulsive.
      {"G_4,1 (§7.6)", "4", {"-1", "1"}, {"1", "2"}, {"0", "0"}, "14", {{"0", {"A_1", "A_4"}}, {"1", {}}, {"4", {"A_1"}}, {"14", {"U_4"}}}},
      {"G_2,1 (§7.6)", "2", {"2", "1"}, {"1", "2"}, {"0", "0"}, "12", {{"0", {"A_1", "A_2"}}, {"1", {"A_2"}}, {"2", {"A_1"}}, {"12", {}}}},
  };
  return cases;
}

template <class S> Vec<S> pair(const std::array<const char*, 2>& a) {
  Vec<S> r(2);
  r << v<S>(a[0]), v<S>(a[1]);
  return r;
}

template <class S> class Explain : public ::testing::Test {
 protected:
  const PolyhedralModel<S> model = chapter_example<S>(v<S>("3/2"));
  const ConstraintSet& K = model.constraints();
};
TYPED_TEST_SUITE(Explain, Scalars);

TYPED_TEST(Explain, ChapterGuardsListEveryCandidateAndItsFailingConditions) {
  using S = TypeParam;
  const ConstraintSet& K = this->K;
  for (const GuardCase& c : chapter_guards()) {
    SCOPED_TRACE(c.equation);
    const Snapshot<S> x = snapshot(this->model, State<S>{pair<S>(c.q), pair<S>(c.qd)}, Input<S>{S(0), pair<S>(c.u)});
    const GuardExplanation<S> e = explain_guard(x, mode(K, c.I));
    EXPECT_EQ(K.label(e.result.scope), c.scope);
    std::map<std::string, std::set<std::string>> got;
    for (const auto& cand : e.candidates) {
      std::set<std::string> failing;
      for (const auto& cond : cand.conditions)
        if (!cond.holds) failing.insert(key(cond.what));
      EXPECT_TRUE(got.emplace(K.label(cand.mode), failing).second) << "candidate listed twice: " << K.label(cand.mode);
      EXPECT_EQ(cand.admissible, failing.empty()) << K.label(cand.mode);  // unique forces: the conditions decide
      EXPECT_TRUE(cand.force_unique);
    }
    EXPECT_EQ(got, c.fails);
    // The explanation's answer is the guard's.
    const GuardResult<S> g = guard(x, mode(K, c.I));
    EXPECT_EQ(labels<S>(K, e.result.next), labels<S>(K, g.next));
    EXPECT_EQ(admissible_labels<S>(K, e.result), admissible_labels<S>(K, g));
    EXPECT_EQ(e.result.stays, g.stays);
    EXPECT_EQ(e.result.outlet, g.outlet);
  }
}

// The case and the scope, each with its reason: (31)'s state impacts wall 2 (A_2 qd = −2 < 0), and
// the scope (6) is every row whose normal touches.
TYPED_TEST(Explain, CaseAndScopeReasons) {
  using S = TypeParam;
  const Snapshot<S> x = snapshot(this->model, state<S>({"2", "1"}, {"1", "0"}));
  const GuardExplanation<S> e = explain_guard(x, mode(this->K, "1"));
  ASSERT_EQ(e.why_case.size(), 2u);  // walls 1 and 2 touch
  EXPECT_FALSE(e.why_case[0].holds);  // A_1 qd = 0: no impact on 1
  EXPECT_TRUE(e.why_case[1].holds);   // A_2 qd = −2 < 0
  EXPECT_TRUE(same<S>(*e.why_case[1].value, S(-2)));
  ASSERT_EQ(e.why_scope.size(), 4u);
  for (const auto& r : e.why_scope) EXPECT_EQ(r.in_scope, r.constraint < 2) << r.reason;
  EXPECT_EQ(e.why_scope[2].equation, "(6)");
  // Not impulsive at rest: the scope is (7), with the velocities named.
  const GuardExplanation<S> rest = explain_guard(snapshot(this->model, state<S>({"2", "1"}, {"0", "0"})), mode(this->K, "1"));
  EXPECT_EQ(rest.why_scope[1].equation, "(7)");
  EXPECT_NE(rest.why_scope[1].reason.find("A_2 qd = 0"), std::string::npos) << rest.why_scope[1].reason;
}

// The example: R_1,2 at (2, 1, 1, 0) is a reset, but the state is not in G_1,2 — its guard
// sends it to 12 (31); at rest in corner 12 pushed along wall 2 it is (§7.6).
TYPED_TEST(Explain, ResetWarnsOutsideItsGuard) {
  using S = TypeParam;
  const Mode I = mode(this->K, "1"), J = mode(this->K, "2");
  const ResetExplanation<S> e = explain_reset(snapshot(this->model, state<S>({"2", "1"}, {"1", "0"})), I, J);
  EXPECT_FALSE(e.in_guard);
  EXPECT_NE(e.warning.find("sends it to 12"), std::string::npos) << e.warning;
  for (const auto& c : e.preconditions) EXPECT_TRUE(c.holds) << c.what;
  const ResetExplanation<S> in = explain_reset(snapshot(this->model, state<S>({"2", "1"}, {"0", "0"}), input<S>({"1", "-1"})), I, J);
  EXPECT_TRUE(in.in_guard) << in.warning;
}

// Each condition of (3), held or not: (5/2, 1) is outside D_1 because a_2 = −2 < 0.
TYPED_TEST(Explain, DomainConditions) {
  using S = TypeParam;
  const auto d = explain_domain(snapshot(this->model, state<S>({"5/2", "1"}, {"0", "0"})), mode(this->K, "1"));
  ASSERT_EQ(d.size(), 5u);  // a_1 = 0, A_1 qd = 0, a_2, a_3, a_4 ≥ 0
  std::set<std::string> failing;
  for (const auto& c : d)
    if (!c.holds) failing.insert(c.what);
  EXPECT_EQ(failing, (std::set<std::string>{"a_2 ≥ 0"}));
}

// The Farkas certificates of 13 and 24 as sentences: a_1 + a_3 = 2, a_2 + a_4 = 6 (§1).
TYPED_TEST(Explain, FarkasSentences) {
  using S = TypeParam;
  const ModeSet<S> J = modes(this->model);
  ASSERT_EQ(J.excluded.size(), 2u);
  if constexpr (ScalarTraits<S>::is_exact) {
    EXPECT_EQ(farkas_sentence(this->model, J.excluded[0]),
              "constraints 1 and 3 cannot touch at once: 1/2·a_1(q) + 1/2·a_3(q) = 1 for every q, but with a_1 = a_3 = 0 "
              "the left-hand side is 0 (a Farkas certificate, (1))");
    EXPECT_NE(farkas_sentence(this->model, J.excluded[1]).find("1/6·a_2(q) + 1/6·a_4(q) = 1"), std::string::npos);
  }
  for (const auto& e : J.excluded) EXPECT_NE(farkas_sentence(this->model, e).find("cannot touch at once"), std::string::npos);
}

// The mode witnesses are in the relative interior of their faces: the witness of 0 touches nothing.
TYPED_TEST(Explain, ModeWitnessesAreInterior) {
  using S = TypeParam;
  for (const auto& w : modes(this->model).modes) {
    const Vec<S> a = this->model.gaps(w.q);
    for (std::size_t k = 0; k < 4; ++k)
      if (!w.mode.contains(k)) {
        EXPECT_GT(a[static_cast<Eigen::Index>(k)], S(0)) << this->K.label(w.mode) << " " << k;
      }
  }
}

// achievable with why under gravity (proofs/practice_2.md): 23 pairs, and the other 17 each with a
// reason; (1,14) fails U_1(λ_14) ≥ 0 at rest. A witness has a positive margin where one exists: the
// first witness of (0,12), qd = (0, 1) at corner 12, had P̂_2 = 0; (2,23) has only λ_2 = u_x/2 = 0.
TYPED_TEST(Explain, NotAchievableUnderGravity) {
  using S = TypeParam;
  const auto A = achievable(this->model, input<S>({"0", "-10"}), true);
  const auto Gamma = transitions(modes(this->model).list());
  EXPECT_EQ(A.transitions.size(), 23u);
  EXPECT_EQ(A.not_achievable.size(), Gamma.size() - A.transitions.size());
  for (const auto& t : A.transitions) {
    ASSERT_TRUE(t.margin.has_value());
    const std::string name = this->K.label(t.from) + "," + this->K.label(t.to);
    if constexpr (ScalarTraits<S>::is_exact) {
      EXPECT_GE(*t.margin, S(0)) << name;
    }
    if (name == "0,12") {
      EXPECT_GT(*t.margin, S(0));
    }
    if (name == "2,23") {
      EXPECT_TRUE(same<S>(*t.margin, S(0)));
    }
  }
  bool found = false;
  for (const auto& na : A.not_achievable) {
    EXPECT_FALSE(na.tried.empty()) << this->K.label(na.from) << "," << this->K.label(na.to);
    for (const auto& f : na.tried) {
      ASSERT_EQ(static_cast<std::size_t>(f.certificate.size()), f.rows.size());
      bool nonzero = false;
      for (Eigen::Index i = 0; i < f.certificate.size(); ++i) nonzero = nonzero || f.certificate[i] != S(0);
      EXPECT_TRUE(nonzero);
    }
    if (this->K.label(na.from) == "1" && this->K.label(na.to) == "14")
      for (const auto& f : na.tried)
        if (f.kind == Case::non_impulsive)
          for (std::size_t i = 0; i < f.rows.size(); ++i)
            if (f.rows[i] == "U_1(λ_14) ≥ 0" && f.certificate[static_cast<Eigen::Index>(i)] != S(0)) found = true;
  }
  EXPECT_TRUE(found);
}

// A scope of more than max_explained_candidates candidates is refused with a coded error, while the
// guard itself (its pruned search) answers: 13 walls a_k = x + k·y through the origin, all impacted.
TEST(ExplainLimits, LargeScopesAreRefused) {
  ConstraintSet K;
  Mat<rational> C(13, 2);
  for (int k = 0; k < 13; ++k) {
    K.add_normal(std::to_string(k));
    C(k, 0) = rational(1);
    C(k, 1) = rational(k);
  }
  const PolyhedralModel<rational> model(K, Mat<rational>(Mat<rational>::Identity(2, 2)), C, Vec<rational>(Vec<rational>::Zero(13)));
  const Snapshot<rational> x = snapshot(model, state<rational>({"0", "0"}, {"-1", "0"}));
  try {
    explain_guard(x, Mode());
    ADD_FAILURE() << "a scope of 8192 candidates was explained";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.code()), "not_supported");
    EXPECT_NE(std::string(e.what()).find("8192"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(guard(x, Mode()).admissible.empty());
}

}  // namespace
}  // namespace rbhd::testing
