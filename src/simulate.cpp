// `simulate` for polyhedral models in double, mp50 and mp100, and the names of its enums.
#include "rbhd/model/polyhedral.hpp"
#include "simulate_instantiate.hpp"

namespace rbhd {

const char* to_string(SimulationStatus s) {
  switch (s) {
    case SimulationStatus::reached_time: return "reached_time";
    case SimulationStatus::no_admissible_mode: return "no_admissible_mode";
    case SimulationStatus::ambiguous: return "ambiguous";
    case SimulationStatus::zeno: return "zeno";
    case SimulationStatus::instantaneous_cycle: return "instantaneous_cycle";
    case SimulationStatus::step_failure: return "step_failure";
  }
  return "?";
}

const char* to_string(EventCause c) {
  switch (c) {
    case EventCause::start: return "start";
    case EventCause::impact: return "impact";
    case EventCause::liftoff: return "liftoff";
    case EventCause::stick_to_slip: return "stick_to_slip";
    case EventCause::slip_to_stick: return "slip_to_stick";
    case EventCause::chain: return "chain";
    case EventCause::zeno_limit: return "zeno_limit";
  }
  return "?";
}

template std::optional<double> zeno_accumulation<double>(const std::vector<double>&, int);
template std::optional<mp50> zeno_accumulation<mp50>(const std::vector<mp50>&, int);
template std::optional<mp100> zeno_accumulation<mp100>(const std::vector<mp100>&, int);
template std::optional<AccumulationBracket<double>> zeno_bracket<double>(const std::vector<double>&, const double&, int);
template std::optional<AccumulationBracket<mp50>> zeno_bracket<mp50>(const std::vector<mp50>&, const mp50&, int);
template std::optional<AccumulationBracket<mp100>> zeno_bracket<mp100>(const std::vector<mp100>&, const mp100&, int);

}  // namespace rbhd

using PolyhedralDouble = rbhd::PolyhedralModel<double>;
RBHD_INSTANTIATE_SIMULATE(PolyhedralDouble)
