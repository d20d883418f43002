// The registry of operations (rbhd/io/operations.hpp): each op of docs/protocol.md §4 declared here
// and nowhere else. A new op is one entry below (and its op function, src/oracle/op_*.cpp, and its
// printer, src/cli/text.cpp): docs/architecture.md §4.
#include "rbhd/io/operations.hpp"

#include "rbhd/core/error.hpp"

#include <array>

namespace rbhd {

namespace {

using T = FieldType;

// Fields that several ops read with one meaning.
constexpr Field q{"q", T::numbers, "the configuration q, one number per coordinate"};
constexpr Field qd{"qd", T::numbers, "the velocity qd, one number per coordinate"};
constexpr Field u{"u", T::numbers, "the input u, one number per input (default zeros)"};
constexpr Field t{"t", T::number, "the time (default 0)"};
constexpr Field mode{"mode", T::mode, "the mode I: its constraints' names, [] the empty mode"};
constexpr Field slip{"slip", T::slip, "the direction (+1 or -1) of each sliding tangential row (default: the signs of the sliding velocities)"};
constexpr Field snap{"snap", T::boolean, "first move the state into the domain if it is within snap_distance (docs/protocol.md §4.13)"};
constexpr Field snap_distance{"snap_distance", T::number, "with snap: the largest move of each component, relative (default 8·2⁻⁵², 8 ulps of double)"};

constexpr Field modes_fields[] = {
    {"explain", T::boolean, "each excluded set's Farkas certificate read as a sentence (docs/protocol.md §4.12)"}};
constexpr Field achievable_fields[] = {
    u, t, {"why", T::boolean, "for each pair of Γ outside Γ̃: the conditions no state meets, with their Farkas certificate (polyhedral models)"}};
constexpr Field domain_fields[] = {mode, q, qd, {"explain", T::boolean, "every condition of (3) with its value"}, snap, snap_distance};
constexpr Field flow_fields[] = {mode, q, qd, u, t, slip, snap, snap_distance};
constexpr Field reset_fields[] = {
    {"from", T::mode, "the mode before the impact"},
    {"to", T::mode, "the mode after it"},
    q, qd, slip,
    {"explain", T::boolean, "the preconditions, and whether the state is in G_{from,to} (the guard at u, t)"},
    {"u", T::numbers, "with explain: the guard's input (default zeros)"},
    {"t", T::number, "with explain: the guard's time (default 0)"},
    snap, snap_distance};
constexpr Field guard_fields[] = {
    mode, q, qd, u, t,
    {"max_trend_order", T::integer, "the highest trending order read, 0 … 64 (default 6)"},
    {"explain", T::boolean, "why the case and the scope, and every candidate of the scope with its conditions"},
    snap, snap_distance};
constexpr Field simulate_fields[] = {
    {"mode", T::mode, "the initial mode: its constraints' names, [] the empty mode"},
    q, qd,
    {"u", T::numbers, "the input, constant over the run (default zeros)"},
    {"t", T::number, "the start time (default 0)"},
    {"until", T::number, "the final time (required, not before t)"},
    {"tol", T::number, "the integration tolerance (default 1e-15 double, 1e-47 mp50, 1e-97 mp100)"},
    {"max_step", T::number, "the largest integration step (default none)"},
    {"output_step", T::number, "the spacing of the dense output points (0: the end of each step)"},
    {"samples", T::integer, "the pieces of each step watched for events (default 8, at least 1)"},
    {"max_events", T::integer, "stop with step_failure after this many events (default 100000)"},
    {"trajectory", T::boolean, "also answer the dense output points"},
    {"drift", T::number, "the drift of the mode's constraints allowed after a step, in units of tol (default 0 in double, 1 in mp50, mp100)"},
    {"zeno_width", T::number, "follow accumulating impacts until the bracket of t∞ is this narrow, relative (default 1e-6)"},
    {"zeno", T::text, "at accumulating impacts: \"stop\" (default) or \"continue\" past t∞ from the limit"},
    {"refine", T::boolean, "double: ask ill-conditioned event roots again in mp50 (default true)"},
    snap, snap_distance};
constexpr Field compare_fields[] = {
    {"csv", T::text, "the candidate trajectory: the path of a CSV file with columns t, q_<coordinate>…, qd_<coordinate>…"},
    {"rows", T::rows, "the candidate trajectory as rows of numbers, in the order of columns (instead of csv)"},
    {"columns", T::names, "with rows: the names of their columns (default t, q_…, qd_…)"},
    {"mode", T::mode, "the candidate's first mode (default: read from its first row)"},
    {"u", T::numbers, "the constant input, for a candidate without u_ columns (default zeros)"},
    {"gap_tol", T::number, "a gap within this is touching (default 1e-6)"},
    {"vel_tol", T::number, "a velocity within this is zero (default from tol and the candidate's digits)"},
    {"tol", T::number, "the agreement tolerance, relative (default 1e-9)"},
    {"trajectory", T::boolean, "also answer the candidate's and the reference's rows"}};

constexpr Field envelope[] = {
    {"op", T::text, "the op"},
    {"id", T::any, "any value, echoed in the answer"},
    {"scalar", T::text, "auto (default), double, mp50, mp100 or rational (docs/protocol.md §2)"}};

constexpr Positional at_state[] = {{"mode", "mode"}, {"q", "q"}, {"qd", "qd"}};
constexpr Positional reset_positional[] = {{"frm", "from"}, {"to", "to"}, {"q", "q"}, {"qd", "qd"}};
constexpr Positional compare_positional[] = {{"candidate", "csv"}};

constexpr std::array<Operation, 10> table{{
    {Op::modes, "modes",
     "the modes 𝒥 (1): the sets of constraints that can be active at once, each with a witness q, and a Farkas "
     "certificate for each excluded one.",
     "rbhd modes examples/models/chapter.json", "{modes, excluded, count, exact, scalar}", true, true, {}, modes_fields},
    {Op::transitions, "transitions", "Γ (2): the pairs of modes (I, J), I ≠ J, whose union I ∪ J is a mode (so 1 → 4 and 2 → 1, and 12 → 14 adds and removes at once).",
     "rbhd transitions examples/models/chapter.json", "{transitions, count, exact, scalar}", true, false, {}, {}},
    {Op::check, "check",
     "validates a model: M(q) symmetric positive definite at sample points, derived Jacobians; exit 2 if invalid.",
     "rbhd check examples/models/bar.json", "{valid, polyhedral, problems, warnings}", false, false, {}, {}},
    {Op::achievable, "achievable", "Γ̃: the transitions of Γ some state takes under the input u, each with a witness state.",
     "rbhd achievable examples/models/chapter.json --u 0,-10", "{achievable, count, exact, scalar}", true, true, {},
     achievable_fields},
    {Op::domain, "domain", "whether (q, qd) is in the domain D_I (3), and each condition that fails.",
     "rbhd domain examples/models/chapter.json --mode 1 --q 0,0 --qd 0,1", "{in_domain, violations}", false, false,
     at_state, domain_fields},
    {Op::flow, "flow", "the flow F_I (4): q̈ and the contact forces λ of mode I at (q, qd) under u.",
     "rbhd flow examples/models/chapter.json --mode 1 --q 0,1 --qd 1,0 --u 0,10",
     "{qdd, lambda, U, slip, motion_unique, force_unique}", false, false, at_state, flow_fields},
    {Op::guard, "guard", "the guard (5)-(8): the modes the state goes to from mode I, impulsive or not, with P̂ or λ.",
     "rbhd guard examples/models/chapter.json --mode 1 --q -1,1 --qd -5,0",
     "{case, admissible, stays, next, outlet, scope, touching, trend_order, trend_decided, ...}", false, false, at_state,
     guard_fields},
    {Op::reset, "reset", "the reset R_{I,J} (9): the post-impact velocity qd⁺ and the impulse P̂ into mode J.",
     "rbhd reset examples/models/chapter.json --from 1 --to 4 --q -1,1 --qd -5,0",
     "{q, qd, impulse, slip, motion_unique, force_unique}", false, false, reset_positional, reset_fields},
    {Op::simulate, "simulate", "the hybrid execution from (mode, q, qd) until --until: its events, arcs and final state.",
     "rbhd simulate examples/models/chapter.json --mode {} --q 0,0 --qd 1,0 --u 0,-10 --until 20",
     "{events, arcs, status, message, final, stats, accumulation, accumulation_time, ...}", false, true, at_state,
     simulate_fields},
    {Op::compare, "compare",
     "another simulator's trajectory (CSV) against rbhd's execution from its first state: events matched, state error, "
     "penetration, energy; exit 1 if they differ.",
     "rbhd compare examples/models/ball.json ball.csv",
     "{verdict, events, extra_events, max_state_error, max_penetration, energy, reset_violations, force_violations, ...}",
     false, true, compare_positional, compare_fields},
}};

// operation(op) indexes the table by op, and every positional argument fills a field of its op.
constexpr bool consistent() {
  for (std::size_t i = 0; i < table.size(); ++i) {
    if (static_cast<std::size_t>(table[i].op) != i) return false;
    for (const Positional& p : table[i].positional) {
      bool found = false;
      for (const Field& f : table[i].fields) found = found || f.name == p.field;
      if (!found) return false;
    }
  }
  return true;
}
static_assert(consistent(), "the registry's entries are in the order of Op, and positional arguments name fields of their op");

}  // namespace

std::string_view type_name(FieldType type) {
  switch (type) {
    case T::boolean: return "boolean";
    case T::integer: return "integer";
    case T::number: return "number";
    case T::numbers: return "numbers";
    case T::mode: return "mode";
    case T::slip: return "slip";
    case T::text: return "text";
    case T::names: return "names";
    case T::rows: return "rows";
    case T::any: return "any";
  }
  RBHD_DEMAND(false);
  return {};
}

const Field* Operation::field(std::string_view name) const {
  for (const Field& f : fields)
    if (f.name == name) return &f;
  return nullptr;
}

std::string Operation::description() const { return std::string(summary) + "\n  e.g. " + std::string(example); }

std::span<const Operation> operations() { return table; }

const Operation& operation(Op op) { return table[static_cast<std::size_t>(op)]; }

const Operation* find_operation(std::string_view name) {
  for (const Operation& o : table)
    if (o.name == name) return &o;
  return nullptr;
}

std::string operation_names() {
  std::string s;
  for (const Operation& o : table) s += (s.empty() ? "" : ", ") + std::string(o.name);
  return s;
}

std::span<const Field> envelope_fields() { return envelope; }

}  // namespace rbhd
