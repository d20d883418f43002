// The chapter's Section 2 example, component by component (chapter eqs. 10–46), in exact rational
// arithmetic, and the answers to both practice problems. Run: ./build/chapter_walkthrough
//
// A point particle of mass m in the plane, q = (x, y), inside the parallelogram of four plastic
// frictionless walls a_1 = −y + 1, a_2 = −2x + y + 3, a_3 = y + 1, a_4 = 2x − y + 3 (eqs. 10–11).
#include "rbhd/model/chapter.hpp"
#include "rbhd/rbhd.hpp"

#include <functional>
#include <iostream>
#include <string>
#include <vector>

using namespace rbhd;
using Q = rational;

namespace {

Vec<Q> v2(Q a, Q b) {
  Vec<Q> r(2);
  r << a, b;
  return r;
}

std::string vec_text(const Vec<Q>& x) {
  std::string s = "(";
  for (Eigen::Index i = 0; i < x.size(); ++i) s += (i ? ", " : "") + to_string(x[i]);
  return s + ")";
}

/// A linear form c_x·ux + c_y·uy written like the chapter ("ux/5 + 2uy/5"), m = 1.
std::string form(const Q& cx, const Q& cy, const char* x = "ux", const char* y = "uy") {
  std::string s;
  for (auto [c, name] : {std::pair{cx, x}, std::pair{cy, y}}) {
    if (c == 0) continue;
    std::string t = c == 1 ? name : c == -1 ? std::string("-") + name : to_string(c) + "·" + name;
    s += s.empty() ? t : (t[0] == '-' ? " - " + t.substr(1) : " + " + t);
  }
  return s.empty() ? "0" : s;
}

/// A condition with its value: "A_4 qd⁺ > 0" at −10 reads "A_4 qd⁺ = -10 is not > 0".
std::string statement(const Condition<Q>& d) {
  for (const std::string rel : {" > 0", " ≥ 0"}) {
    const auto at = d.what.rfind(rel);
    if (at != std::string::npos && d.value)
      return d.what.substr(0, at) + " = " + to_string(*d.value) + (d.holds ? "" : " is not") + rel + d.what.substr(at + rel.size());
  }
  return (d.holds ? "" : "not: ") + d.what;
}

/// An admitted candidate's conditions, or the first condition that rules a rejected one out.
std::string reason(const CandidateExplanation<Q>& c) {
  std::string s;
  for (const auto& d : c.conditions) {
    if (c.admissible != d.holds) continue;
    s += (s.empty() ? "" : ", ") + statement(d);
    if (!c.admissible) break;
  }
  return s.empty() ? "no condition" : s;
}

/// One line of reason: which candidate won, and the inequality that ruled out each other one.
void why_line(const GuardExplanation<Q>& e, const ConstraintSet& K) {
  std::string won, lost;
  for (const auto& c : e.candidates)
    (c.admissible ? won : lost) += std::string((c.admissible ? won : lost).empty() ? "" : "; ") + K.label(c.mode) + ": " + reason(c);
  std::cout << "    why: " << (won.empty() ? "no candidate admissible" : won) << " — rejected " << (lost.empty() ? "none" : lost) << "\n";
}

void guard_line(const PolyhedralModel<Q>& model, const char* title, Mode I, const State<Q>& x, const Vec<Q>& u) {
  const ConstraintSet& K = model.constraints();
  const GuardExplanation<Q> e = explain_guard(snapshot(model, x, Input<Q>{Q(0), u}), I);
  const GuardResult<Q>& g = e.result;
  std::cout << "  " << title << "\n    in D_" << K.label(I) << " at q = " << vec_text(x.q) << ", qd = " << vec_text(x.qd)
            << ", u = " << vec_text(u) << ": " << (g.kind == Case::impulsive ? "impulsive" : "non-impulsive")
            << ", scope {" << K.label(g.scope) << "}\n    admissible:";
  for (const auto& c : g.admissible)
    std::cout << " " << K.label(c.mode) << (g.kind == Case::impulsive ? " with P̂ = " : " with λ = ") << vec_text(c.force)
              << (g.kind == Case::impulsive ? ", qd⁺ = " : ", q̈ = ") << vec_text(c.motion) << ", margin " << (c.margin ? to_string(*c.margin) : "—");
  std::cout << "\n    stays in " << K.label(I) << ": " << (g.stays ? "yes" : "no")
            << "; in the outlet G_" << K.label(I) << ": " << (g.outlet ? "yes" : "no") << "\n";
  why_line(e, K);
}

/// An erratum of the chapter run side by side: its statement, the state that contradicts it, rbhd's
/// answer with the explanation, and whether rbhd's answer is the one proofs/chapter_example.md derives.
bool erratum(const PolyhedralModel<Q>& model, const char* equation, const char* chapter_says, const char* correction, Mode I,
             const State<Q>& x, const Vec<Q>& u, const std::function<bool(const GuardExplanation<Q>&)>& confirms) {
  const ConstraintSet& K = model.constraints();
  const GuardExplanation<Q> e = explain_guard(snapshot(model, x, Input<Q>{Q(0), u}), I);
  const bool ok = confirms(e);
  std::cout << "  " << equation << "\n    the chapter: " << chapter_says << "\n    the state: D_" << K.label(I) << " at q = " << vec_text(x.q)
            << ", qd = " << vec_text(x.qd) << ", u = " << vec_text(u) << "\n    rbhd --explain: "
            << (e.result.kind == Case::impulsive ? "impulsive" : "non-impulsive") << ", scope {" << K.label(e.result.scope) << "}, next:";
  for (Mode J : e.result.next) std::cout << " " << K.label(J);
  std::cout << (e.result.next.empty() ? " none" : "") << "; stays: " << (e.result.stays ? "yes" : "no")
            << "; outlet: " << (e.result.outlet ? "yes" : "no") << "\n";
  for (const auto& c : e.candidates)
    std::cout << "      " << K.label(c.mode) << (c.admissible ? " admissible: " : " rejected: ") << reason(c) << "\n";
  std::cout << "    so: " << correction << (ok ? "  [checked]" : "  [NOT CONFIRMED]") << "\n";
  return ok;
}

}  // namespace

int main() {
  const PolyhedralModel<Q> model = chapter_example<Q>(Q(1));
  const ConstraintSet& K = model.constraints();
  const auto M = [&](const std::string& label) {
    std::vector<std::string> names;
    if (label != "0")
      for (char c : label) names.push_back(std::string(1, c));
    return K.mode(names);
  };
  const Vec<Q> zero = v2(0, 0);

  std::cout << "rbhd — the chapter's example (Section 2), exact arithmetic, m = 1\n\n";

  // (12) Modes, each with a witness configuration.
  const ModeSet<Q> J = modes(model);
  std::cout << "Modes (12): 𝒥 = {";
  for (std::size_t i = 0; i < J.modes.size(); ++i) std::cout << (i ? ", " : "") << K.label(J.modes[i].mode);
  std::cout << "}   (|𝒥| = " << J.modes.size() << ", decided exactly)\n";
  for (const auto& w : J.modes) std::cout << "  " << K.label(w.mode) << ": witness q = " << vec_text(w.q) << "\n";

  // (13) Transitions.
  const auto Gamma = transitions(J.list());
  std::cout << "\nTransitions (13): |Γ| = " << Gamma.size() << "\n";
  for (const auto& wI : J.modes) {
    std::cout << "  from " << K.label(wI.mode) << ":";
    for (const auto& t : Gamma)
      if (t.from == wI.mode) std::cout << " (" << K.label(t.from) << "," << K.label(t.to) << ")";
    std::cout << "\n";
  }

  // (14)–(18) Domains at sample states.
  std::cout << "\nDomains (14)–(18):\n";
  struct Sample { const char* I; Vec<Q> q, qd; };
  for (const auto& s : {Sample{"0", v2(0, 0), v2(3, -1)}, Sample{"1", v2(Q(1, 2), 1), v2(2, 0)},
                        Sample{"1", v2(Q(5, 2), 1), v2(0, 0)}, Sample{"2", v2(Q(3, 2), 0), v2(1, 2)},
                        Sample{"12", v2(2, 1), v2(0, 0)}, Sample{"12", v2(2, 1), v2(1, 0)}}) {
    const auto d = domain(model, M(s.I), State<Q>{s.q, s.qd});
    std::cout << "  (q, qd) = " << vec_text(s.q) << ", " << vec_text(s.qd) << " ∈ D_" << s.I << ": "
              << (d.in_domain ? "yes" : "no");
    for (const auto& viol : d.violations)
      std::cout << "  [" << (viol.kind == DomainViolation<Q>::Kind::gap ? "a_" : "A qd of ") << K[viol.constraint].name
                << " = " << to_string(viol.value) << "]";
    std::cout << "\n";
  }

  // (19) Flows: q̈ is linear in u; read its coefficients from u = e_x and u = e_y.
  std::cout << "\nFlows (19), m = 1 (q̈ and the contact forces λ, positive when pushing):\n";
  for (const auto& w : J.modes) {
    State<Q> x{w.q, zero};
    const auto fx = flow(model, w.mode, x, Input<Q>{Q(0), v2(1, 0)});
    const auto fy = flow(model, w.mode, x, Input<Q>{Q(0), v2(0, 1)});
    std::cout << "  F_" << K.label(w.mode) << ": ẍ = " << form(fx.qdd[0], fy.qdd[0]) << ", ÿ = " << form(fx.qdd[1], fy.qdd[1]);
    const auto rows = w.mode.indices();
    for (std::size_t r = 0; r < rows.size(); ++r)
      std::cout << ", λ_" << K[rows[r]].name << " = " << form(fx.lambda[static_cast<Eigen::Index>(r)], fy.lambda[static_cast<Eigen::Index>(r)]);
    std::cout << "\n";
  }

  // (20)–(44) Guards at representative states.
  std::cout << "\nGuards (27), (31), (35), (39), (40)–(44):\n";
  guard_line(model, "(27) G_0,1: hitting wall 1 from mode 0", M("0"), {v2(Q(1, 2), 1), v2(Q(3, 7), 2)}, zero);
  guard_line(model, "(23) corner 14 from mode 0, ẋ⁻ > 0: into 1", M("0"), {v2(-1, 1), v2(1, 3)}, zero);
  guard_line(model, "(31) G_1,12: sliding into corner 12", M("1"), {v2(2, 1), v2(1, 0)}, zero);
  guard_line(model, "(35)/(39) G_1,14 ≈ ∅, G_1,4: sliding into corner 14", M("1"), {v2(-1, 1), v2(-5, 0)}, zero);
  guard_line(model, "(34) G_1,14 non-impulsive: at rest in corner 14, pushed in", M("1"), {v2(-1, 1), zero}, v2(-2, 3));
  guard_line(model, "(40) G_1,0: pulled off wall 1", M("1"), {v2(Q(1, 2), 1), v2(1, 0)}, v2(0, -1));
  guard_line(model, "(41) G_1,0 at rest in corner 12, pulled off both walls", M("1"), {v2(2, 1), zero}, v2(-1, -1));
  guard_line(model, "G_1,2 (not a numbered equation): at rest in corner 12, pushed along wall 2: slides onto 2", M("1"), {v2(2, 1), zero}, v2(1, -1));
  guard_line(model, "(43) G_12,1: wall 2 releases", M("12"), {v2(2, 1), zero}, v2(-1, 1));
  guard_line(model, "(44) degenerate: zero force and zero trend at corner 12", M("1"), {v2(2, 1), zero}, zero);

  // The errata (proofs/chapter_example.md §7.2, §7.5, §7.7, §7.10), each checked: a failed check
  // makes the walkthrough exit 1 (it runs under ctest).
  std::cout << "\nErrata of the chapter, side by side with rbhd's answer (proofs/chapter_example.md):\n";
  const auto next_is = [&](const GuardExplanation<Q>& e, const char* label) {
    return e.result.next.size() == 1 && K.label(e.result.next[0]) == label;
  };
  bool errata = true;
  errata &= erratum(model, "(22), §7.2", "\"there is no approach velocity ... that will result in the system ending in mode 1, and so (22) is not possible\"",
                    "(22) does occur: at corner 12 with ẋ < 0 < ẏ, wall 2 separates and the state goes to 1", M("0"), {v2(2, 1), v2(-1, 1)},
                    zero, [&](const auto& e) { return next_is(e, "1"); });
  errata &= erratum(model, "(37), §7.5", "G_1,4 impulsive needs \"U_4(P̂_14) ≥ 0\"",
                    "a typo: (5) asks U_4(P̂_4) ≥ 0, the impulse of the target J = 4 (P̂_4 = 2 here, P̂_14 = (-5/2, 5/2))", M("1"),
                    {v2(-1, 1), v2(-5, 0)}, zero, [&](const auto& e) {
                      for (const auto& c : e.candidates)
                        if (K.label(c.mode) == "4")
                          return c.admissible && c.conditions[0].what == "U_4(P̂_4) ≥ 0" && *c.conditions[0].value == Q(2);
                      return false;
                    });
  errata &= erratum(model, "(40)–(42), §7.7", "G_1,0 = {A_1 q̈_0 > 0} (u_y < 0), with (41)/(42) only at rest in a corner",
                    "(40) needs \"no new impact\" too: this state meets (40) but impacts wall 2 and goes to 12", M("1"),
                    {v2(2, 1), v2(1, 0)}, v2(0, -1), [&](const auto& e) { return e.result.kind == Case::impulsive && next_is(e, "12"); });
  errata &= erratum(model, "(44), §7.10", "G_1 = {a_2 ≺ 0 ∨ a_4 ≺ 0 ∨ U_1(λ_1) ≺ 0}",
                    "at u_x = 0 no gap trends negative and λ_1 = u_y ≥ 0, yet 1 is not admissible (A_2 q̈_1 = 0 is not > 0): "
                    "it goes to 12 while the outlet formula says it stays", M("1"), {v2(2, 1), zero}, v2(0, 1),
                    [&](const auto& e) { return !e.result.stays && next_is(e, "12") && !e.result.outlet; });

  // (45)–(46) Resets.
  std::cout << "\nResets (45)–(46), qd⁺ as functions of qd⁻ (linear: read from unit velocities):\n";
  struct R { const char* I; const char* Jn; Vec<Q> q; Vec<Q> dx, dy; };
  for (const auto& r : {R{"1", "0", v2(0, 1), v2(1, 0), v2(0, 0)}, R{"0", "1", v2(0, 1), v2(1, 0), v2(0, 1)},
                        R{"4", "1", v2(-1, 1), v2(1, 2), v2(0, 0)}, R{"1", "4", v2(-1, 1), v2(1, 0), v2(0, 0)},
                        R{"1", "12", v2(2, 1), v2(1, 0), v2(0, 0)}, R{"12", "1", v2(2, 1), v2(0, 0), v2(0, 0)}}) {
    const auto rx = reset(model, M(r.I), M(r.Jn), State<Q>{r.q, r.dx});
    std::cout << "  R_" << r.I << "," << r.Jn << ": q = " << vec_text(r.q) << ", ";
    if (r.dx.isZero()) {
      std::cout << "qd⁺ = " << vec_text(rx.qd) << "\n";
      continue;
    }
    const auto ry = r.dy.isZero() ? rx : reset(model, M(r.I), M(r.Jn), State<Q>{r.q, r.dy});
    const Q ky = r.dy.isZero() ? Q(0) : Q(1);
    std::cout << "ẋ⁺ = " << form(rx.qd[0], ky * ry.qd[0], "ẋ⁻", "ẏ⁻") << ", ẏ⁺ = " << form(rx.qd[1], ky * ry.qd[1], "ẋ⁻", "ẏ⁻")
              << (r.dx[1] != 0 ? "   (qd⁻ in D_4: ẏ⁻ = 2ẋ⁻)" : "") << "\n";
  }

  // Practice problem 1: guards and resets of (2,3), (3,2), (4,3), (0,23) — see proofs/practice_1.md.
  std::cout << "\nPractice problem 1 (proofs/practice_1.md):\n";
  guard_line(model, "(2,3): sliding down wall 2 into corner 23", M("2"), {v2(1, -1), v2(-1, -2)}, zero);
  guard_line(model, "(3,2): sliding along wall 3 into corner 23", M("3"), {v2(1, -1), v2(1, 0)}, zero);
  guard_line(model, "(4,3): sliding down wall 4 into corner 34", M("4"), {v2(-2, -1), v2(-1, -2)}, zero);
  guard_line(model, "(0,23): hitting corner 23 from mode 0", M("0"), {v2(1, -1), v2(1, -3)}, zero);
  guard_line(model, "(2,3) non-impulsive: at rest in corner 23", M("2"), {v2(1, -1), zero}, v2(-1, 0));

  // Practice problem 2: Γ̃ under gravity, u = (0, −m g) with m = 1, g = 10.
  const auto A = achievable(model, Input<Q>{Q(0), v2(0, -10)}, true);
  std::cout << "\nPractice problem 2 (proofs/practice_2.md): achievable transitions Γ̃ under gravity u = (0, −m g), "
            << A.transitions.size() << " of " << Gamma.size() << " (margin: the smallest inequality at the witness):\n";
  for (const auto& t : A.transitions)
    std::cout << "  (" << K.label(t.from) << "," << K.label(t.to) << ") "
              << (t.kind == Case::impulsive ? "impulsive    " : "non-impulsive") << "  witness q = " << vec_text(t.q)
              << ", qd = " << vec_text(t.qd) << ", margin " << (t.margin ? to_string(*t.margin) : "—") << "\n";
  std::cout << "  not achievable, each with the conditions no state meets together (a Farkas certificate):\n";
  for (const auto& na : A.not_achievable)
    std::cout << "  (" << K.label(na.from) << "," << K.label(na.to) << "): " << not_achievable_reason(K, na) << "\n";
  std::cout << "\n";
  return errata ? 0 : 1;
}
