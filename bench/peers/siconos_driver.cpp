// rbhd_siconos — runs a scenario of rbhd's reference suite in Siconos 4.4 and writes its trajectory as
// a candidate CSV for `rbhd compare`, in the coordinates of the scenario's rbhd model.
//
//   ./build/rbhd_siconos SCENARIO.json [--method event|moreau] [--h 1e-3] [--theta 0.5] > candidate.csv
//
// Scenes it can express: a constant mass matrix and a constant force (scene.hpp): a LagrangianLinearTIDS
// with rbhd's M and force, one Interaction per contact of the model — its normal gap and its
// tangential rows — with e = 0 (plastic):
//  - frictionless contacts: a NewtonImpactNSL; frictional ones (one tangential row in 2-D, two in 3-D):
//    a NewtonImpactFrictionNSL(e_n = 0, e_t = 0, μ) of size 2 or 3, Coulomb's law — in 3-D Siconos's
//    cone ‖λ_t‖₂ ≤ μ λ_n where rbhd's pyramid bounds each row, |λ_i| ≤ μ λ_n;
//  - polyhedral models (the gaps affine, the rows constant): LagrangianLinearTIR y = C q + e with C the
//    rows of rbhd's A; the others (the bar, the box, the rocking block): a LagrangianScleronomousR whose
//    h, ∇h and its time derivative are rbhd's own a(q), A(q) and Ȧ(q, qd) (SceneRelation below).
// Event-driven (frictionless only: Siconos 4.4's LsodarOSI has no NewtonImpactFrictionNSL): EventDriven
// with LsodarOSI, an impact LCP and an acceleration LCP, a row at each time step h and after each event.
// Time-stepping: TimeStepping with MoreauJeanOSI(θ) and, at the velocity level, an LCP without friction
// or a FrictionContact of dimension 2 (Lemke) or 3 (NSGS, tolerance 1e-12) with it; Newton iterations
// on the nonlinear relations (SICONOS_TS_NONLINEAR). Its rows carry lambda_<constraint> columns: the
// step's percussion over h (Siconos's λ(1)/h, the mean contact force over the step, per row of A) —
// not the first row, which has no step before it.
#include "scene.hpp"

#include <SiconosKernel.hpp>
#include <SolverOptions.h>
#include <boost/exception/diagnostic_information.hpp>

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

double last_t = 0;  ///< the time of the last row written

/// A row t, q, qd and, when `lambda` is given, one cell per contact row of `inters` (empty if none).
void row(double t, const SiconosVector& q, const SiconosVector& v, const std::vector<SP::Interaction>* inters = nullptr,
         double h = 0, bool empty_lambda = false) {
  last_t = t;
  std::printf("%.17g", t);
  for (unsigned i = 0; i < q.size(); ++i) std::printf(",%.17g", q(i));
  for (unsigned i = 0; i < v.size(); ++i) std::printf(",%.17g", v(i));
  if (inters) {
    for (const auto& inter : *inters) {
      for (unsigned r = 0; r < inter->dimension(); ++r) {
        if (empty_lambda) std::printf(",");
        else std::printf(",%.17g", inter->lambda(1)->getValue(r) / h);
      }
    }
  }
  std::printf("\n");
}

std::vector<double> values(const BlockVector& v) {
  std::vector<double> r(v.size());
  for (unsigned i = 0; i < v.size(); ++i) r[i] = v.getValue(i);
  return r;
}

/// A scleronomous relation y = h(q) from rbhd's model: the rows of K it holds (the contact's normal
/// first, then its tangential rows); y₀ = a_normal(q) (the tangential components of h are never read:
/// Siconos activates a contact on its first component), ∇h = those rows of A(q), and d/dt ∇h = Ȧ(q, qd).
class SceneRelation : public LagrangianScleronomousR {
 public:
  SceneRelation(const rbhd_peers::Scene& scene, std::vector<std::size_t> rows) : scene_(scene), rows_(std::move(rows)) {}

  void computeh(const BlockVector& q, BlockVector&, SiconosVector& y) override {
    const std::vector<double> gap = scene_.gaps(values(q));
    y.zero();
    y.setValue(0, gap[rows_[0]]);
  }

  void computeJachq(const BlockVector& q, BlockVector&) override {
    const auto A = scene_.rows(values(q));
    for (unsigned r = 0; r < rows_.size(); ++r)
      for (unsigned j = 0; j < A[rows_[r]].size(); ++j) _jachq->setValue(r, j, A[rows_[r]][j]);
  }

  /// Ȧ(q, qd): Ȧ qd = Q(qd) is quadratic in qd with Q_k(v) = vᵀ H_k v for a normal (H_k = ∇²a_k), so
  /// column j of Ȧ, H_k qd · e_j, is (Q(qd + e_j) − Q(qd − e_j)) / 4, exactly (a tangential row's
  /// column is the symmetric part's; Ȧ qd is exact for every row).
  void computeDotJachq(const BlockVector& q, BlockVector&, const BlockVector& qDot) override {
    if (!_dotjachq) _dotjachq.reset(new SimpleMatrix(static_cast<unsigned>(rows_.size()), q.size()));
    const std::vector<double> x = values(q), v = values(qDot);
    for (unsigned j = 0; j < v.size(); ++j) {
      std::vector<double> plus = v, minus = v;
      plus[j] += 1, minus[j] -= 1;
      const std::vector<double> a = scene_.rows_dot_qd(x, plus), b = scene_.rows_dot_qd(x, minus);
      for (unsigned r = 0; r < rows_.size(); ++r) _dotjachq->setValue(r, j, (a[rows_[r]] - b[rows_[r]]) / 4);
    }
  }

  /// Ȧ is refreshed with every output of velocity or acceleration level: the event-driven scheme's
  /// acceleration LCP reads it (computedotjacqhXqdot calls the base's computeDotJachq, which only
  /// evaluates plugins) right after an impact has changed the velocity.
  void computeOutput(double time, Interaction& inter, unsigned int derivativeNumber = 0) override {
    LagrangianScleronomousR::computeOutput(time, inter, derivativeNumber);
    if (derivativeNumber == 0) return;
    VectorOfBlockVectors& link = inter.linkToDSVariables();
    computeDotJachq(*link[LagrangianR::q0], *link[LagrangianR::z], *link[LagrangianR::q1]);
  }

 private:
  const rbhd_peers::Scene& scene_;
  std::vector<std::size_t> rows_;
};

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
  if (method != "event" && method != "moreau") fail("--method is event or moreau");
  rbhd_peers::Scene sc;
  try {
    sc = rbhd_peers::read_scene(argv[1]);
  } catch (const std::exception& e) {
    fail(e.what());
  }
  const unsigned n = static_cast<unsigned>(sc.q0.size());
  const unsigned dim = sc.contacts.empty() ? 1 : 1 + static_cast<unsigned>(sc.contacts.front().tangents.size());
  if (dim > 3) fail("a contact with more than two tangential rows");
  if (dim > 1 && method == "event")
    fail("Siconos 4.4's event-driven scheme (LsodarOSI) has no friction (NewtonImpactFrictionNSL): use --method moreau for '" + sc.model + "'");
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
  const std::vector<std::vector<double>> A0 = sc.rows(sc.q0);
  std::vector<SP::Interaction> inters;  // one per contact, in sc.contacts' order
  for (const auto& c : sc.contacts) {
    std::vector<std::size_t> rows{c.normal};
    rows.insert(rows.end(), c.tangents.begin(), c.tangents.end());
    SP::Relation relation;
    if (sc.linear) {
      SP::SimpleMatrix C(new SimpleMatrix(dim, n));
      SP::SiconosVector e(new SiconosVector(dim));
      for (unsigned r = 0; r < dim; ++r) {
        for (unsigned j = 0; j < n; ++j) (*C)(r, j) = A0[rows[r]][j];
        (*e)(r) = sc.d[rows[r]];
      }
      relation.reset(new LagrangianLinearTIR(C, e));
    } else {
      relation.reset(new SceneRelation(sc, rows));
    }
    SP::NonSmoothLaw law(dim == 1 ? static_cast<NonSmoothLaw*>(new NewtonImpactNSL(0.0))
                                  : static_cast<NonSmoothLaw*>(new NewtonImpactFrictionNSL(0.0, 0.0, c.mu, dim)));
    inters.push_back(SP::Interaction(new Interaction(law, relation)));
    nsds->link(inters.back(), body);
  }
  SP::TimeDiscretisation td(new TimeDiscretisation(t0, h));
  std::printf("t");
  for (const auto& c : sc.coordinates) std::printf(",q_%s", c.c_str());
  for (const auto& c : sc.coordinates) std::printf(",qd_%s", c.c_str());
  if (method == "moreau")
    for (const auto& c : sc.contacts) {
      std::printf(",lambda_%s", c.name.c_str());
      for (const auto k : c.tangents) std::printf(",lambda_%s", sc.constraints[k].c_str());
    }
  std::printf("\n");
  row(t0, *body->q(), *body->velocity(), method == "moreau" ? &inters : nullptr, h, true);
  try {
    if (method == "moreau") {
      SP::MoreauJeanOSI osi(new MoreauJeanOSI(theta));
      SP::OneStepNSProblem velocity_problem;
      if (dim == 1) {
        velocity_problem.reset(new LCP());
      } else {
        SP::FrictionContact fc(new FrictionContact(static_cast<int>(dim), dim == 2 ? SICONOS_FRICTION_2D_LEMKE : SICONOS_FRICTION_3D_NSGS));
        fc->numericsSolverOptions()->dparam[SICONOS_DPARAM_TOL] = 1e-12;
        fc->numericsSolverOptions()->iparam[SICONOS_IPARAM_MAX_ITER] = 100000;
        velocity_problem = fc;
      }
      SP::TimeStepping sim(new TimeStepping(nsds, td, osi, velocity_problem));
      sim->setNewtonTolerance(1e-12);
      sim->setNewtonMaxIteration(50);
      while (sim->hasNextEvent()) {
        sim->computeOneStep();
        row(sim->nextTime(), *body->q(), *body->velocity(), &inters, h);
        sim->nextStep();
      }
    } else {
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
    }
  } catch (...) {  // Siconos throws boost exceptions whose what() is empty: their diagnostic names the cause
    std::fflush(stdout);
    fail("Siconos stopped at t = " + std::to_string(last_t) + ": " + boost::current_exception_diagnostic_information(true));
  }
  return 0;
}
