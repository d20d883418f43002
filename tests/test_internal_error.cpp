// Internal errors are not statuses (issue 24): a failed internal invariant (RBHD_DEMAND, which throws
// std::logic_error, rbhd/core/error.hpp) inside a step ends a run as an error — the library call
// throws, the oracle answers `internal_error` (and its stream goes on), the command line exits 3 —
// never as the status step_failure. The failure is injected only here: by a C++ model of this file
// whose mass matrix demands a condition the run breaks, and by an Oracle progress callback (code the
// caller runs inside a step). No production code has a hook for it.
#include "cli/text.hpp"
#include "rbhd/io/oracle.hpp"
#include "rbhd/model/lagrangian.hpp"
#include "testing.hpp"

#include <chrono>
#include <memory>
#include <stdexcept>

namespace rbhd::testing {
namespace {

/// What the injected model does at x ≥ 1/2: fail an internal invariant, or (the contrast) give a
/// mass matrix that is not positive definite, which is a step failure (model_invalid in a step).
enum class AtHalf { fail_invariant, not_positive_definite };

/// A point (x, y) of mass 1 under gravity 10 above the floor y ≥ 0 (C++ Lagrangian model); at
/// x ≥ 1/2 its mass matrix does what `at_half` says.
template <class S> struct Injected {
  AtHalf at_half = AtHalf::fail_invariant;
  ConstraintSet K = [] {
    ConstraintSet k;
    k.add_normal("floor");
    return k;
  }();
  Eigen::Index n() const { return 2; }
  Eigen::Index inputs() const { return 0; }
  const ConstraintSet& constraints() const { return K; }
  SlidingFriction sliding_friction() const { return SlidingFriction::coulomb; }
  S friction(std::size_t) const { return S(0); }
  template <class T> T mass(Eigen::Index i, Eigen::Index j, const std::vector<T>& q) const {
    const bool past = base_value(q[0]) >= S(1) / S(2);
    if (at_half == AtHalf::fail_invariant) RBHD_DEMAND(!past);
    const int diagonal = past && i == 0 ? -1 : 1;
    return lift<T>(S(i == j ? diagonal : 0));
  }
  template <class T> T potential(const std::vector<T>& q) const { return T(lift<T>(S(10)) * q[1]); }
  template <class T> T gap(std::size_t, const std::vector<T>& q) const { return q[1]; }
  template <class T> T row(std::size_t, Eigen::Index, const std::vector<T>&) const { return lift<T>(S(0)); }
  template <class T> T force(Eigen::Index, const T&, const std::vector<T>&, const std::vector<T>&, const std::vector<T>&) const {
    return lift<T>(S(0));
  }
};

/// From (0, 1) at velocity (2, 0) in the empty mode: x = 1/2 at t = 1/4, at the height 11/16, in flight.
template <class S> Simulation<S> run_injected(AtHalf at_half) {
  const LagrangianModel<S, Injected<S>> m{Injected<S>{at_half}};
  State<S> x0{Vec<S>(2), Vec<S>(2)};
  x0.q << S(0), S(1);
  x0.qd << S(2), S(0);
  return simulate(m, Mode(), x0, InputFunction<S>{}, S(1));
}

template <class S> class InternalError : public ::testing::Test {};
using Floating = ::testing::Types<double, mp50>;
TYPED_TEST_SUITE(InternalError, Floating);

TYPED_TEST(InternalError, AFailedAssertionInAStepIsThrownNotAStatus) {
  using S = TypeParam;
  EXPECT_THROW(run_injected<S>(AtHalf::fail_invariant), std::logic_error);
  try {
    run_injected<S>(AtHalf::fail_invariant);
  } catch (const Error&) {
    ADD_FAILURE() << "a failed invariant came back as a coded error";
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("rbhd internal invariant violated: !past"), std::string::npos) << e.what();
  }
}

// The contrast: a model error the run reaches (M not positive definite at x ≥ 1/2) is what
// step_failure means, and the run keeps what it computed up to there.
TYPED_TEST(InternalError, AModelErrorReachedInAStepIsStillStepFailure) {
  using S = TypeParam;
  const Simulation<S> r = run_injected<S>(AtHalf::not_positive_definite);
  EXPECT_EQ(r.status, SimulationStatus::step_failure);
  EXPECT_NE(r.message.find("model_invalid: mass matrix is not symmetric positive definite"), std::string::npos) << r.message;
  ASSERT_FALSE(r.arcs.empty());  // what was computed before the failure survives: the arc, its last step's state
  EXPECT_GT(r.t, S(0));
  EXPECT_LT(r.t, S(0.25));
  EXPECT_LT(r.x.q[0], S(0.5));
}

/// The chapter's point from the origin with velocity (1, 0) under u = (0, −10), with steps so small
/// that the run lasts longer than the half second after which it reports its progress (the run is
/// meant never to finish: the injected progress callback ends it at its first report).
const char* const long_run =
    R"({"op":"simulate","scalar":"double","mode":[],"q":[0,0],"qd":[1,0],"u":[0,-10],"until":1000,"max_step":1e-6})";

/// An oracle of the chapter whose progress callback fails an internal invariant at each call,
/// counting its calls in `calls`.
std::unique_ptr<Oracle> failing_oracle(int& calls) {
  auto o = std::make_unique<Oracle>(load_model(std::string(RBHD_MODELS) + "/chapter.json"));
  o->on_progress([&calls](const std::string&, std::size_t events) {
    ++calls;
    RBHD_DEMAND(events > 1000000000);
  });
  return o;
}

TEST(InternalErrorOracle, AFailedAssertionInAStepIsTheErrorInternalError) {
  int calls = 0;
  const auto o = failing_oracle(calls);
  const auto start = std::chrono::steady_clock::now();
  const nlohmann::json a = o->answer(nlohmann::json::parse(long_run));
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(30));
  ASSERT_FALSE(a["ok"].get<bool>()) << a.dump().substr(0, 400);
  EXPECT_EQ(a["error"]["code"], "internal_error");
  EXPECT_NE(a["error"]["message"].get<std::string>().find("rbhd internal invariant violated: events > 1000000000"), std::string::npos)
      << a["error"]["message"];
  // The command line's exit code for this answer (src/cli/main.cpp returns cli::exit_code).
  EXPECT_EQ(cli::exit_code(Op::simulate, a), 3);
}

// rbhd query: the line's answer is the error object, and the next line is answered.
TEST(InternalErrorOracle, TheQueryStreamGoesOnAfterAnInternalError) {
  int calls = 0;
  const auto o = failing_oracle(calls);
  std::string text;
  o->answer_text(std::string(R"({"id":7,)") + (long_run + 1), text);
  EXPECT_EQ(calls, 1);  // the fast way's own internal error is the answer: the op is not run again the general way
  const nlohmann::json first = nlohmann::json::parse(text);
  EXPECT_EQ(first["id"], 7);
  EXPECT_EQ(first["ok"], false);
  EXPECT_EQ(first["error"]["code"], "internal_error");
  text.clear();
  o->answer_text(R"({"op":"domain","mode":["1"],"q":[0,1],"qd":[1,0]})", text);
  const nlohmann::json second = nlohmann::json::parse(text);
  EXPECT_EQ(second["ok"], true) << text;
  EXPECT_EQ(second["in_domain"], true) << text;
}

// The command line's exit codes (docs/protocol.md §6), as main returns them.
TEST(InternalErrorCli, ExitCodes) {
  const auto error = [](const char* code) { return nlohmann::json{{"ok", false}, {"error", {{"code", code}, {"message", "m"}}}}; };
  EXPECT_EQ(cli::exit_code(Op::simulate, error("internal_error")), 3);
  EXPECT_EQ(cli::exit_code(Op::guard, error("internal_error")), 3);
  EXPECT_EQ(cli::exit_code(Op::guard, error("state_not_in_domain")), 1);
  EXPECT_EQ(cli::exit_code(Op::guard, error("usage")), 2);
  EXPECT_EQ(cli::exit_code(Op::modes, error("parse_error")), 2);
  EXPECT_EQ(cli::error_exit_code("internal_error"), 3);
  EXPECT_EQ(cli::error_exit_code("not_supported"), 1);
  EXPECT_EQ(cli::error_exit_code("model_invalid"), 2);
  EXPECT_EQ(cli::exit_code(Op::simulate, nlohmann::json{{"ok", true}, {"status", "step_failure"}}), 1);
  EXPECT_EQ(cli::exit_code(Op::simulate, nlohmann::json{{"ok", true}, {"status", "instantaneous_cycle"}}), 1);
  EXPECT_EQ(cli::exit_code(Op::simulate, nlohmann::json{{"ok", true}, {"status", "zeno"}}), 0);
  EXPECT_EQ(cli::exit_code(Op::compare, nlohmann::json{{"ok", true}, {"verdict", "differs"}}), 1);
  EXPECT_EQ(cli::exit_code(Op::check, nlohmann::json{{"ok", true}, {"valid", false}}), 2);
  EXPECT_EQ(cli::exit_code(Op::guard, nlohmann::json{{"ok", true}}), 0);
}

}  // namespace
}  // namespace rbhd::testing
