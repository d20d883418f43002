// rbhd_siconos — runs a scenario of rbhd's reference suite in Siconos 4.4 and writes its trajectory as
// a candidate CSV for `rbhd compare`, in the coordinates of the scenario's rbhd model.
//
//   ./build/rbhd_siconos SCENARIO.json [--method event|moreau] [--h 1e-3] [--theta 0.5] > candidate.csv
//
// Scenes it can express: the polyhedral frictionless ones (ball, chapter): a LagrangianLinearTIDS with
// rbhd's constant mass matrix and constant force, one LagrangianLinearTIR y = a_k(q) = C_k q + d_k
// per constraint, Newton impact law with e = 0 (plastic). Event-driven: EventDriven with LsodarOSI,
// an impact LCP and an acceleration LCP, a row at each time step h and after each event; time-
// stepping: TimeStepping with MoreauJeanOSI(θ) and an LCP at the velocity level.
#include "rbhd/io/model_file.hpp"
#include "rbhd/model/polyhedral.hpp"

#include <siconos/kernel/SiconosKernel.hpp>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <string>

using json = nlohmann::json;

namespace {

[[noreturn]] void fail(const std::string& what) {
  std::cerr << "rbhd_siconos: " << what << "\n";
  std::exit(2);
}

double value(const std::string& s) {
  const auto slash = s.find('/');
  return slash == std::string::npos ? std::stod(s) : std::stod(s.substr(0, slash)) / std::stod(s.substr(slash + 1));
}

void row(double t, const SiconosVector& q, const SiconosVector& v) {
  std::printf("%.17g", t);
  for (unsigned i = 0; i < q.size(); ++i) std::printf(",%.17g", q(i));
  for (unsigned i = 0; i < v.size(); ++i) std::printf(",%.17g", v(i));
  std::printf("\n");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) fail("usage: rbhd_siconos SCENARIO.json [--method event|moreau] [--h 1e-3] [--theta 0.5]");
  std::string method = "event";
  double h = 1e-3, theta = 0.5;
  for (int i = 2; i + 1 < argc; i += 2) {
    const std::string a = argv[i], v = argv[i + 1];
    if (a == "--method") method = v;
    else if (a == "--h") h = std::stod(v);
    else if (a == "--theta") theta = std::stod(v);
    else fail("unknown option " + a);
  }
  const std::filesystem::path path(argv[1]);
  std::ifstream in(path);
  if (!in) fail("cannot read " + path.string());
  const json s = json::parse(in);
  std::map<std::string, std::string> params;
  for (const auto& [k, v] : s["params"].items()) params[k] = v.get<std::string>();
  const rbhd::ModelSpec spec = rbhd::load_model((path.parent_path() / "models" / s["model"].get<std::string>()).string(), params);
  if (!spec.polyhedral() || !spec.K.tangentials().empty())
    fail("Siconos is driven here for polyhedral frictionless models only (ball, chapter), not '" + spec.name + "'");
  const auto m = rbhd::polyhedral_model<double>(spec);
  const unsigned n = static_cast<unsigned>(spec.n());
  rbhd::Vec<double> u = rbhd::Vec<double>::Zero(spec.p());
  for (std::size_t i = 0; i < s["u"].size(); ++i) u[static_cast<Eigen::Index>(i)] = value(s["u"][i].get<std::string>());
  const rbhd::Vec<double> zero = rbhd::Vec<double>::Zero(n);
  const rbhd::Vec<double> f = m.applied_force(0.0, zero, zero, u) - m.potential_force(zero);
  const rbhd::Mat<double> M = m.mass(zero);

  SP::SiconosVector q0(new SiconosVector(n)), v0(new SiconosVector(n)), fext(new SiconosVector(n));
  SP::SimpleMatrix mass(new SimpleMatrix(n, n));
  for (unsigned i = 0; i < n; ++i) {
    (*q0)(i) = value(s["q"][i].get<std::string>());
    (*v0)(i) = value(s["qd"][i].get<std::string>());
    (*fext)(i) = f[i];
    for (unsigned j = 0; j < n; ++j) (*mass)(i, j) = M(i, j);
  }
  SP::LagrangianLinearTIDS body(new LagrangianLinearTIDS(q0, v0, mass));
  body->setFExtPtr(fext);
  const double t0 = 0, T = value(s["until"].get<std::string>());
  SP::NonSmoothDynamicalSystem nsds(new NonSmoothDynamicalSystem(t0, T));
  nsds->insertDynamicalSystem(body);
  for (std::size_t k = 0; k < spec.K.size(); ++k) {
    SP::SimpleMatrix C(new SimpleMatrix(1, n));
    SP::SiconosVector e(new SiconosVector(1));
    for (unsigned j = 0; j < n; ++j) (*C)(0, j) = m.gap_matrix()(static_cast<Eigen::Index>(k), j);
    (*e)(0) = m.gap_offsets()[static_cast<Eigen::Index>(k)];
    SP::Interaction inter(new Interaction(SP::NonSmoothLaw(new NewtonImpactNSL(0.0)), SP::Relation(new LagrangianLinearTIR(C, e))));
    nsds->link(inter, body);
  }
  SP::TimeDiscretisation td(new TimeDiscretisation(t0, h));
  std::printf("t");
  for (const auto& c : spec.coordinates) std::printf(",q_%s", c.c_str());
  for (const auto& c : spec.coordinates) std::printf(",qd_%s", c.c_str());
  std::printf("\n");
  row(t0, *body->q(), *body->velocity());
  if (method == "moreau") {
    SP::MoreauJeanOSI osi(new MoreauJeanOSI(theta));
    SP::TimeStepping sim(new TimeStepping(nsds, td, osi, SP::OneStepNSProblem(new LCP())));
    while (sim->hasNextEvent()) {
      sim->computeOneStep();
      row(sim->nextTime(), *body->q(), *body->velocity());
      sim->nextStep();
    }
  } else if (method == "event") {
    SP::LsodarOSI osi(new LsodarOSI());
    SP::EventDriven sim(new EventDriven(nsds, td));
    sim->insertIntegrator(osi);
    sim->insertNonSmoothProblem(SP::OneStepNSProblem(new LCP()), SICONOS_OSNSP_ED_IMPACT);
    sim->insertNonSmoothProblem(SP::OneStepNSProblem(new LCP()), SICONOS_OSNSP_ED_SMOOTH_ACC);
    while (sim->hasNextEvent()) {
      sim->advanceToEvent();
      sim->processEvents();
      row(sim->startingTime(), *body->q(), *body->velocity());
    }
  } else {
    fail("--method is event or moreau");
  }
  return 0;
}
