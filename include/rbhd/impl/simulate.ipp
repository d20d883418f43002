// rbhd — hybrid executions: the definitions (see rbhd/hybrid/simulate.hpp for the method).
// Included by the translation units that instantiate `simulate` for a model type; a user with a
// model of their own includes it too.
#pragma once

#include "rbhd/hybrid/flow.hpp"
#include "rbhd/hybrid/guard.hpp"
#include "rbhd/hybrid/reset.hpp"
#include "rbhd/hybrid/simulate.hpp"

#include <boost/math/tools/toms748_solve.hpp>
#include <boost/numeric/odeint.hpp>

#include <cmath>
#include <limits>

// PLATFORM.md §2: in Boost 1.74 number<>::value_type is the number itself, so odeint's value-type
// chain recurses; name the value type of each multiprecision scalar explicitly.
namespace boost::numeric::odeint::detail {
template <> struct extract_value_type<rbhd::mp50, void> { using type = rbhd::mp50; };
template <> struct extract_value_type<rbhd::mp100, void> { using type = rbhd::mp100; };
}  // namespace boost::numeric::odeint::detail

namespace rbhd {

namespace detail {

template <class S> S default_simulation_tolerance() {
  if constexpr (std::is_same_v<S, double>) return 1e-12;
  else if constexpr (std::is_same_v<S, mp50>) return S("1e-40");
  else return S("1e-80");
}

/// M-orthogonal projection of q onto {a_Z(q) = 0} (Newton) and of qd onto ker A_Z: the drift
/// correction and the snap of an event state. Z holds row indices; for q only its normals count.
/// Returns whether anything moved.
template <Model Mdl> struct Projector {
  using S = typename Mdl::Scalar;
  const Mdl& m;

  static S size_of(const Vec<S>& v) { return v.size() ? max_abs<S>(Mat<S>(v)) : S(0); }

  /// One correction δ = M⁻¹ A_Zᵀ y with (A_Z M⁻¹ A_Zᵀ) y = r; empty if r is not in the range.
  static std::optional<Vec<S>> correction(const Snapshot<S>& s, const std::vector<Eigen::Index>& Z, const Vec<S>& r) {
    Mat<S> A(static_cast<Eigen::Index>(Z.size()), s.n());
    for (std::size_t k = 0; k < Z.size(); ++k) A.row(static_cast<Eigen::Index>(k)) = s.A.row(Z[k]);
    const Mat<S> W = A * s.Minv * A.transpose();
    const auto y = solve_affine<S>(W, r);
    if (!y.consistent) return std::nullopt;
    return Vec<S>(s.Minv * A.transpose() * y.particular);
  }

  /// `allowed`: residuals up to it are left alone (the drift test after a step allows the tolerance).
  bool position(const S& t, const Vec<S>& u, State<S>& x, Mode Z, const S& allowed = S(0)) const {
    const ConstraintSet& K = m.constraints();
    std::vector<Eigen::Index> rows;
    for (auto k : Z.indices())
      if (K.is_normal(k)) rows.push_back(static_cast<Eigen::Index>(k));
    bool moved = false;
    for (int iteration = 0; iteration < 8 && !rows.empty(); ++iteration) {
      const Snapshot<S> s = snapshot(m, x, Input<S>{t, u});
      Vec<S> r(static_cast<Eigen::Index>(rows.size()));
      bool zero = true;
      for (std::size_t k = 0; k < rows.size(); ++k) {
        r[static_cast<Eigen::Index>(k)] = s.gap[rows[k]];
        if (!Tolerance<S>::is_zero(S(s.gap[rows[k]] * S(4)), s.gap_scale(static_cast<std::size_t>(rows[k]))) &&
            abs_value(S(s.gap[rows[k]])) > allowed)
          zero = false;
      }
      if (zero) break;
      const auto d = correction(s, rows, r);
      if (!d) break;
      x.q -= *d;
      moved = true;
    }
    return moved;
  }

  bool velocity(const S& t, const Vec<S>& u, State<S>& x, Mode Z, const S& allowed = S(0)) const {
    if (Z.empty()) return false;
    std::vector<Eigen::Index> rows;
    for (auto k : Z.indices()) rows.push_back(static_cast<Eigen::Index>(k));
    const Snapshot<S> s = snapshot(m, x, Input<S>{t, u});
    Vec<S> r(static_cast<Eigen::Index>(rows.size()));
    bool zero = true;
    for (std::size_t k = 0; k < rows.size(); ++k) {
      const auto kk = static_cast<Eigen::Index>(k);
      r[kk] = s.velocity(static_cast<std::size_t>(rows[k]));
      if (!Tolerance<S>::is_zero(S(r[kk] * S(4)), dot_scale<S>(s.A.row(rows[k]).transpose(), x.qd)) && abs_value(S(r[kk])) > allowed)
        zero = false;
    }
    if (zero) return false;
    const auto d = correction(s, rows, r);
    if (!d) return false;
    x.qd -= *d;
    return true;
  }
};

/// What a watched function is: its cause, its constraint, and (for gaps and sliding velocities)
/// whether its derivative is known.
struct Watch {
  EventCause cause;
  std::size_t constraint;
  int sign = 1;  ///< s_i for slip_to_stick
};

template <class S> struct Probe {
  S t;
  State<S> x;
  std::vector<S> g, dg, zero;  ///< values, derivatives (gaps, velocities), zero tolerances
  bool ok = true;
};

template <Model Mdl> class Execution {
 public:
  using S = typename Mdl::Scalar;
  using Vector = std::vector<S>;

  Execution(const Mdl& m, const InputFunction<S>& u, const S& until, const SimulationOptions<S>& o)
      : m_(m), K_(m.constraints()), u_(u), until_(until), o_(o) {
    if (o_.tol == S(0)) o_.tol = default_simulation_tolerance<S>();
  }

  Simulation<S> run(Mode I0, const State<S>& x0, const S& t0) {
    r_.t = t0;
    r_.mode = I0;
    r_.x = x0;
    require_in_domain(snap(t0, x0), I0);  // errors before starting are thrown
    try {
      settle(EventCause::start, std::nullopt, std::nullopt);
      while (!stopped_) {
        if (!(r_.t < until_)) {
          r_.status = SimulationStatus::reached_time;
          break;
        }
        integrate_arc();
      }
    } catch (const Error& e) {
      stop(SimulationStatus::step_failure, std::string(e.code()) + ": " + e.what());
    } catch (const std::exception& e) {
      stop(SimulationStatus::step_failure, e.what());
    }
    return std::move(r_);
  }

 private:
  const Mdl& m_;
  const ConstraintSet& K_;
  const InputFunction<S>& u_;
  S until_;
  SimulationOptions<S> o_;
  Simulation<S> r_;
  Slip slip_;                 // slip of the current arc
  bool stopped_ = false;
  std::vector<S> instants_;   // distinct event times, for Zeno

  Vec<S> input(const S& t) const { return u_ ? u_(t) : Vec<S>(Vec<S>::Zero(m_.inputs())); }
  Snapshot<S> snap(const S& t, const State<S>& x) const { return snapshot(m_, x, Input<S>{t, input(t)}); }

  void stop(SimulationStatus s, std::string message) {
    if (stopped_) return;
    stopped_ = true;
    r_.status = s;
    r_.message = std::move(message);
  }

  /// q̈ and λ of the current arc's mode at a snapshot (no domain check: stages may leave it slightly).
  std::pair<Vec<S>, Vec<S>> acceleration(const Snapshot<S>& s) const {
    const ContactSystem<S> sys = contact_system(s, r_.mode, slip_, Case::non_impulsive);
    RBHD_THROW_UNLESS(sys.force.consistent, "singular_constraints",
                      "the constraint equations of mode " << K_.label(r_.mode) << " have no solution at t = " << to_string(s.t));
    Vec<S> lambda = admissible_witness(s, sys).first;
    return {sys.motion(lambda), std::move(lambda)};
  }

  static State<S> split(const Vector& v) {
    const auto n = static_cast<Eigen::Index>(v.size() / 2);
    State<S> x{Vec<S>(n), Vec<S>(n)};
    for (Eigen::Index i = 0; i < n; ++i) {
      x.q[i] = v[static_cast<std::size_t>(i)];
      x.qd[i] = v[static_cast<std::size_t>(i + n)];
    }
    return x;
  }
  static Vector join(const State<S>& x) {
    Vector v(static_cast<std::size_t>(2 * x.q.size()));
    for (Eigen::Index i = 0; i < x.q.size(); ++i) {
      v[static_cast<std::size_t>(i)] = x.q[i];
      v[static_cast<std::size_t>(i + x.q.size())] = x.qd[i];
    }
    return v;
  }

  // ---- watched functions --------------------------------------------------------------------

  std::vector<Watch> watches() const {
    std::vector<Watch> w;
    const Mode sliding = sliding_rows(K_, r_.mode, m_.sliding_friction());
    for (std::size_t k = 0; k < K_.size(); ++k) {
      if (K_.is_normal(k)) w.push_back({r_.mode.contains(k) ? EventCause::liftoff : EventCause::impact, k});
      else if (r_.mode.contains(k)) w.push_back({EventCause::stick_to_slip, k});
      else if (sliding.contains(k)) w.push_back({EventCause::slip_to_stick, k, slip_.at(k)});
    }
    return w;
  }

  Probe<S> probe(const S& t, const State<S>& x, const std::vector<Watch>& w) {
    Probe<S> p;
    p.t = t;
    p.x = x;
    const Snapshot<S> s = snap(t, x);
    const auto [qdd, lambda] = acceleration(s);
    ++r_.stats.evaluations;
    const auto rows = r_.mode.indices();
    const auto position = [&](std::size_t k) {
      return static_cast<Eigen::Index>(std::find(rows.begin(), rows.end(), k) - rows.begin());
    };
    S force_scale = S(0);
    for (Eigen::Index i = 0; i < lambda.size(); ++i) force_scale += abs_value(S(lambda[i]));
    force_scale += max_abs<S>(Mat<S>(s.f)) + max_abs<S>(Mat<S>(s.Adot_qd));
    for (const Watch& c : w) {
      const auto row = static_cast<Eigen::Index>(c.constraint);
      switch (c.cause) {
        case EventCause::impact:
          p.g.push_back(s.gap[row]);
          p.dg.push_back(s.velocity(c.constraint));
          p.zero.push_back(Tolerance<S>::absolute(s.gap_scale(c.constraint)));
          break;
        case EventCause::liftoff:
          p.g.push_back(lambda[position(c.constraint)]);
          p.dg.push_back(S(0));
          p.zero.push_back(Tolerance<S>::absolute(force_scale));
          break;
        case EventCause::stick_to_slip: {
          const S normal = lambda[position(K_.alpha(c.constraint))];
          p.g.push_back(S(s.mu[row] * normal - abs_value(S(lambda[position(c.constraint)]))));
          p.dg.push_back(S(0));
          p.zero.push_back(Tolerance<S>::absolute(S(force_scale * (S(1) + s.mu[row]))));
          break;
        }
        default: {  // slip_to_stick
          const S sign(c.sign);
          p.g.push_back(S(sign * s.velocity(c.constraint)));
          p.dg.push_back(S(sign * (s.A.row(row).dot(qdd) + s.Adot_qd[row])));
          p.zero.push_back(Tolerance<S>::absolute(S(max_abs<S>(Mat<S>(s.A.row(row))) * (S(1) + max_abs<S>(Mat<S>(x.qd))))));
        }
      }
    }
    return p;
  }

  static bool has_derivative(const Watch& w) {
    return w.cause == EventCause::impact || w.cause == EventCause::slip_to_stick;
  }

  /// A root of f in [a, b], f(a) > 0 ≥ f(b), to the scalar's precision; returns the end before it.
  template <class F> S locate(F&& f, const S& a, const S& b, const S& fa, const S& fb) const {
    using boost::math::tools::eps_tolerance;
    std::uintmax_t iterations = 200;
    const auto bracket =
        boost::math::tools::toms748_solve(f, a, b, fa, fb, eps_tolerance<S>(std::numeric_limits<S>::digits - 2), iterations);
    return bracket.first;
  }

  struct Found {
    S t;
    std::size_t watch;
  };

  /// The earliest event in the piece [a, b] of a step, from the probes at its ends.
  template <class Dense>
  std::optional<Found> scan(const Dense& dense, const std::vector<Watch>& w, const Probe<S>& a, const Probe<S>& b) {
    std::optional<Found> best;
    const auto value = [&](std::size_t i, bool derivative) {
      return [&, i, derivative](const S& t) {
        const Probe<S> p = probe(t, dense(t), w);
        return derivative ? p.dg[i] : p.g[i];
      };
    };
    for (std::size_t i = 0; i < w.size(); ++i) {
      std::optional<S> t;
      if (b.g[i] < -b.zero[i]) {  // clearly below zero at b
        t = a.g[i] > S(0) ? locate(value(i, false), a.t, b.t, a.g[i], b.g[i]) : a.t;
      } else if (has_derivative(w[i]) && a.g[i] > S(0) && a.dg[i] < S(0) && b.dg[i] > S(0)) {
        // A minimum inside the piece: where the derivative vanishes. Below zero there → a crossing
        // before it, which end-point signs alone would miss (grazing).
        const S tm = locate([&](const S& t) { return S(-value(i, true)(t)); }, a.t, b.t, S(-a.dg[i]), S(-b.dg[i]));
        const Probe<S> pm = probe(tm, dense(tm), w);
        if (pm.g[i] < -pm.zero[i]) t = locate(value(i, false), a.t, tm, a.g[i], pm.g[i]);
      }
      if (t && (!best || *t < best->t)) best = Found{*t, i};
    }
    return best;
  }

  // ---- one arc --------------------------------------------------------------------------------

  /// One arc with a fresh copy of `prototype`. After a drift projection the stepper restarts from a
  /// fresh copy too: Boost 1.74's bulirsch_stoer_dense_out, re-initialised while its order is at the
  /// maximum, reads past its cost table in the first step (found by ASan); a fresh copy starts at the
  /// middle order, where that cannot happen.
  template <class Stepper> void integrate_with(const Stepper& prototype) {
    std::optional<Stepper> stepper(prototype);
    const std::vector<Watch> w = watches();
    r_.arcs.push_back(Arc<S>{r_.t, r_.t, r_.events.size(), r_.mode, slip_});  // its end moves with each step
    const auto rhs = [&](const Vector& v, Vector& dv, const S& t) {
      const State<S> x = split(v);
      const Vec<S> qdd = acceleration(snap(t, x)).first;
      ++r_.stats.evaluations;
      dv.resize(v.size());
      const auto n = x.q.size();
      for (Eigen::Index i = 0; i < n; ++i) {
        dv[static_cast<std::size_t>(i)] = x.qd[i];
        dv[static_cast<std::size_t>(i + n)] = qdd[i];
      }
    };
    Vector v = join(r_.x);
    S dt = until_ - r_.t;
    if (o_.max_step > S(0) && o_.max_step < dt) dt = o_.max_step;
    dt /= S(16);
    stepper->initialize(v, r_.t, dt);
    Probe<S> start = probe(r_.t, r_.x, w);
    S next_output = r_.t;
    while (true) {
      RBHD_THROW_UNLESS(r_.stats.steps < o_.max_steps, "step_failure",
                        "more than " << o_.max_steps << " integration steps (options.max_steps)");
      const auto [ta, tb_raw] = stepper->do_step(rhs);
      ++r_.stats.steps;
      const S tb = tb_raw < until_ ? S(tb_raw) : until_;
      const auto dense = [&](const S& t) {
        Vector y(v.size());
        stepper->calc_state(t, y);
        return split(y);
      };
      // The pieces of [ta, tb]: a sign change or a hidden minimum in the earliest piece is the event.
      std::optional<Found> found;
      Probe<S> a = start, b = start;
      for (int piece = 1; piece <= o_.samples && !found; ++piece) {
        const S tp = piece == o_.samples ? tb : S(ta + (tb - ta) * S(piece) / S(o_.samples));
        b = probe(tp, dense(tp), w);
        found = scan(dense, w, a, b);
        if (!found) a = b;
      }
      if (found) {
        const S te = found->t;
        State<S> x = dense(te);
        record_until(next_output, te, dense);
        r_.arcs.back().t1 = te;
        // Look-ahead for a force event (an order-0 tie): where the crossing function is clearly negative.
        std::optional<std::pair<S, State<S>>> ahead;
        const Watch& c = w[found->watch];
        const Probe<S> at = probe(te, x, w);
        if (!has_derivative(c)) {
          const std::size_t i = found->watch;
          using std::sqrt;
          const S eta = sqrt(S(std::numeric_limits<S>::epsilon())) * (S(1) + b.zero[i] / Tolerance<S>::relative());
          S tl = b.t;
          if (b.g[i] < -eta) {
            const auto shifted = [&](const S& t) { return S(probe(t, dense(t), w).g[i] + eta); };
            const S pe = at.g[i] + eta;
            if (pe > S(0)) tl = locate(shifted, te, b.t, pe, S(b.g[i] + eta));
          }
          ahead.emplace(tl, dense(tl));
        }
        Mode snapped = r_.mode;
        const Projector<Mdl> project{m_};
        if (c.cause == EventCause::impact) {
          // Simultaneous impacts: every inactive gap whose root is te to the scalar's precision
          // (|a_j| ≤ |A_j qd| τ + its zero tolerance, τ = 2¹⁰ ε (1 + |te|)) is snapped with it, so
          // the guard sees all of them touching and decides with the full scope.
          const S tau = Tolerance<S>::absolute(S(S(1) + abs_value(te)));
          for (std::size_t i = 0; i < w.size(); ++i)
            if (w[i].cause == EventCause::impact && abs_value(at.g[i]) <= abs_value(at.dg[i]) * tau + at.zero[i])
              snapped = snapped.with(w[i].constraint);
          snapped = snapped.with(c.constraint);
          project.position(te, input(te), x, snapped);
          project.velocity(te, input(te), x, r_.mode);
        } else if (c.cause == EventCause::slip_to_stick) {
          project.velocity(te, input(te), x, snapped.with(c.constraint));
        }
        r_.t = te;
        r_.x = x;
        settle(c.cause, c.constraint, ahead);
        return;
      }
      record_until(next_output, tb, dense);
      if (!(tb < until_)) {
        r_.t = until_;
        r_.x = dense(until_);
        r_.arcs.back().t1 = until_;
        return;
      }
      // Drift of a_I(q) = 0 and A_I qd = 0: project and restart the stepper from the projected state.
      State<S> x = split(stepper->current_state());
      const Projector<Mdl> project{m_};
      // A drift within the tolerance is the integration error itself and is left (restarting costs
      // Bulirsch–Stoer its order); beyond it the state is projected.
      const S size_q = Projector<Mdl>::size_of(x.q), size_qd = Projector<Mdl>::size_of(x.qd);
      const bool moved_q = project.position(tb, input(tb), x, r_.mode, S(o_.drift * o_.tol * (S(1) + size_q)));
      const bool moved_qd = project.velocity(tb, input(tb), x, r_.mode, S(o_.drift * o_.tol * (S(1) + size_qd)));
      if (moved_q || moved_qd) {
        ++r_.stats.projections;
        v = join(x);
        const S dt_next = stepper->current_time_step();
        stepper.emplace(prototype);
        stepper->initialize(v, tb, dt_next);
      }
      r_.t = tb;  // the state reached so far survives a later stop
      r_.x = x;
      r_.arcs.back().t1 = tb;
      start = probe(tb, x, w);
    }
  }

  template <class Dense> void record_until(S& next, const S& t, const Dense& dense) {
    if (!o_.record) return;
    if (o_.output_step > S(0)) {
      for (; !(t < next); next += o_.output_step) sample(next, dense(next));
    } else {
      sample(t, dense(t));
    }
  }

  void sample(const S& t, const State<S>& x) {
    if (!o_.record) return;
    const Snapshot<S> s = snap(t, x);
    r_.trajectory.push_back({t, r_.events.size(), r_.mode, x.q, x.qd, acceleration(s).second, s.gap});
  }

  void integrate_arc() {
    using namespace boost::numeric::odeint;
    const S tol = o_.tol;
    if constexpr (std::is_same_v<S, double>) {
      using Dopri = runge_kutta_dopri5<Vector, S, Vector, S>;
      if (o_.max_step > S(0)) integrate_with(make_dense_output(tol, tol, o_.max_step, Dopri()));
      else integrate_with(make_dense_output(tol, tol, Dopri()));
    } else {
      integrate_with(bulirsch_stoer_dense_out<Vector, S, Vector, S>(tol, tol, S(1), S(1), o_.max_step));
    }
  }

  // ---- events ---------------------------------------------------------------------------------

  /// The guard decides at (t, x) in the current mode, and chains follow until the mode stays.
  void settle(EventCause cause, std::optional<std::size_t> constraint, std::optional<std::pair<S, State<S>>> ahead) {
    const std::size_t bound = 2 * K_.size() + 2;
    bool by_trend = false;
    for (std::size_t chain = 0;; ++chain) {
      if (chain > bound) {
        stop(SimulationStatus::instantaneous_cycle,
             "more than 2|K| + 2 = " + std::to_string(bound) + " transitions at t = " + to_string(r_.t));
        return;
      }
      const Snapshot<S> s = snap(r_.t, r_.x);
      // Trends at order 0 only: the guard's jets hold u constant, while an execution's u(t) moves.
      GuardResult<S> g = guard(s, r_.mode, 0);
      // A force event is an order-0 tie (λ_k = 0 and the gap's acceleration 0): the first-order trend
      // decides, read by the guard at the look-ahead state on I's flow. A chain at such an instant has
      // no impact, so its resets are identities and every step of it is decided there too.
      if (chain == 0 && ahead && g.kind == Case::non_impulsive && g.stays) by_trend = true;
      if (by_trend) {
        GuardResult<S> later = guard(snap(ahead->first, ahead->second), r_.mode, 0);
        RBHD_THROW_UNLESS(chain > 0 || !later.stays, "step_failure",
                          "at t = " << to_string(r_.t) << " a " << to_string(cause) << " of '" << K_[*constraint].name
                                    << "' crosses zero, yet mode " << K_.label(r_.mode) << " stays admissible after it");
        g.admissible = std::move(later.admissible);
      }
      if (g.admissible.empty()) {
        stop(SimulationStatus::no_admissible_mode, "no admissible mode at t = " + to_string(r_.t) + " from mode " + K_.label(r_.mode));
        return;
      }
      if (g.admissible.size() > 1) {
        r_.admissible = g.admissible;
        std::string list;
        for (const auto& c : g.admissible) list += (list.empty() ? "" : ", ") + K_.label(c.mode);
        stop(SimulationStatus::ambiguous, "several admissible modes at t = " + to_string(r_.t) + ": " + list);
        return;
      }
      const Candidate<S>& c = g.admissible.front();
      if (c.mode == r_.mode) {
        slip_ = c.slip;
        sample(r_.t, r_.x);
        return;
      }
      const ResetResult<S> R = reset(s, r_.mode, c.mode, c.slip);
      Event<S> e;
      e.t = r_.t;
      e.j = r_.events.size() + 1;
      e.from = r_.mode;
      e.to = c.mode;
      e.cause = chain == 0 ? cause : EventCause::chain;
      if (chain == 0) e.constraint = constraint;
      e.kind = g.kind;
      e.q = r_.x.q;
      e.qd_minus = r_.x.qd;
      e.qd_plus = R.qd;
      if (g.kind == Case::impulsive) e.impulse = R.impulse;
      e.slip = c.slip;
      r_.events.push_back(e);
      r_.x.qd = R.qd;
      r_.mode = c.mode;
      // qd⁺ carries rounding of the size of qd⁻: the projection again (idempotent in exact arithmetic)
      // brings A_J qd⁺ to the rounding of qd⁺ itself, which is what D_J's test measures.
      Projector<Mdl>{m_}.velocity(r_.t, input(r_.t), r_.x, r_.mode);
      slip_ = c.slip;
      if (r_.events.size() >= o_.max_events) {
        stop(SimulationStatus::step_failure, "more than " + std::to_string(o_.max_events) + " events (options.max_events)");
        return;
      }
      if (instants_.empty() || instants_.back() < r_.t) {
        instants_.push_back(r_.t);
        if (const auto z = zeno_accumulation(instants_, o_.zeno_window); z && !(until_ < *z)) {
          r_.accumulation_time = z;
          stop(SimulationStatus::zeno, "events accumulate at t ≈ " + to_string(*z));
          return;
        }
      }
    }
  }
};

}  // namespace detail

template <class S> std::optional<S> zeno_accumulation(const std::vector<S>& instants, int window) {
  if (window < 2 || instants.size() < static_cast<std::size_t>(window) + 1) return std::nullopt;
  const std::size_t n = instants.size();
  using std::log;
  S log_ratio = S(0);
  for (std::size_t k = n - static_cast<std::size_t>(window) + 1; k < n; ++k) {
    const S previous = instants[k - 1] - instants[k - 2], now = instants[k] - instants[k - 1];
    if (!(previous > S(0)) || !(now > S(0)) || !(now <= S(0.99) * previous)) return std::nullopt;
    log_ratio += log(S(now / previous));
  }
  using std::exp;
  const S r = exp(S(log_ratio / S(window - 1)));
  const S last = instants[n - 1] - instants[n - 2];
  return S(instants[n - 1] + last * r / (S(1) - r));
}

template <Model Mdl>
Simulation<typename Mdl::Scalar> simulate(const Mdl& m, Mode I0, const State<typename Mdl::Scalar>& x0,
                                          const InputFunction<typename Mdl::Scalar>& u,
                                          const typename Mdl::Scalar& until,
                                          const SimulationOptions<typename Mdl::Scalar>& options,
                                          const typename Mdl::Scalar& t0) {
  using S = typename Mdl::Scalar;
  RBHD_THROW_UNLESS(!is_not_finite(until) && !is_not_finite(t0), "not_a_number", "until and t0 must be finite");
  RBHD_THROW_UNLESS(t0 <= until, "usage", "until (" << to_string(until) << ") is before t0 (" << to_string(t0) << ")");
  RBHD_THROW_UNLESS(options.tol >= S(0) && options.samples >= 1, "usage", "options: tol ≥ 0 and samples ≥ 1");
  return detail::Execution<Mdl>(m, u, until, options).run(I0, x0, t0);
}

}  // namespace rbhd
