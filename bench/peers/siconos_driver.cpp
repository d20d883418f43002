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
#include "linear_scene.hpp"

#include <SiconosKernel.hpp>

#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <stdexcept>
#include <string>

namespace {

[[noreturn]] void fail(const std::string& what) {
  std::cerr << "rbhd_siconos: " << what << "\n";
  std::exit(2);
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
  rbhd_peers::LinearScene sc;
  try {
    sc = rbhd_peers::read_linear_scene(argv[1]);
  } catch (const std::exception& e) {
    fail(e.what());
  }
  const unsigned n = static_cast<unsigned>(sc.q0.size());
  SP::SiconosVector q0(new SiconosVector(n)), v0(new SiconosVector(n)), fext(new SiconosVector(n));
  SP::SimpleMatrix mass(new SimpleMatrix(n, n));
  for (unsigned i = 0; i < n; ++i) {
    (*q0)(i) = sc.q0[i];
    (*v0)(i) = sc.v0[i];
    (*fext)(i) = sc.f[i];
    for (unsigned j = 0; j < n; ++j) (*mass)(i, j) = sc.M[i][j];
  }
  SP::LagrangianLinearTIDS body(new LagrangianLinearTIDS(q0, v0, mass));
  body->setFExtPtr(fext);
  const double t0 = 0, T = sc.until;
  SP::NonSmoothDynamicalSystem nsds(new NonSmoothDynamicalSystem(t0, T));
  nsds->insertDynamicalSystem(body);
  for (std::size_t k = 0; k < sc.C.size(); ++k) {
    SP::SimpleMatrix C(new SimpleMatrix(1, n));
    SP::SiconosVector e(new SiconosVector(1));
    for (unsigned j = 0; j < n; ++j) (*C)(0, j) = sc.C[k][j];
    (*e)(0) = sc.d[k];
    SP::Interaction inter(new Interaction(SP::NonSmoothLaw(new NewtonImpactNSL(0.0)), SP::Relation(new LagrangianLinearTIR(C, e))));
    nsds->link(inter, body);
  }
  SP::TimeDiscretisation td(new TimeDiscretisation(t0, h));
  std::printf("t");
  for (const auto& c : sc.coordinates) std::printf(",q_%s", c.c_str());
  for (const auto& c : sc.coordinates) std::printf(",qd_%s", c.c_str());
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
