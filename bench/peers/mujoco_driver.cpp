// rbhd_mujoco — runs a scenario of rbhd's reference suite in MuJoCo 2.2 and writes its trajectory as a
// candidate CSV for `rbhd compare`, in the coordinates of the scenario's rbhd model.
//
//   ./build/rbhd_mujoco SCENARIO.json [--dt 0.002] [--solref 0.02,1] [--solimp 0.9,0.95,0.001,0.5,2]
//                       [--integrator Euler|RK4] [--mjcf FILE] > candidate.csv
//
// Scenes it can express (by the scenario's model): ball, bar, box, disk, rocking_block, pendulum_wall —
// spheres, capsules, boxes and cylinders on planes and walls, with slide and hinge joints whose qpos are
// rbhd's coordinates (x; the height y as MuJoCo's z; the angle θ by a hinge about −y, counterclockwise
// in the x–z plane as in rbhd). Masses and inertias are given explicitly (<inertial>), friction is the
// model's μ (condim 3, pyramidal cone; condim 1 when frictionless). A scenario's "q", "qd", "until" and
// "params" are read from its file; the model's parameters from the model file beside it (models/).
#include <mujoco/mujoco.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

using json = nlohmann::json;

namespace {

/// A number as the scenario files write it: "3/10", "1e-3", "0.5".
double value(const std::string& s) {
  const auto slash = s.find('/');
  return slash == std::string::npos ? std::stod(s) : std::stod(s.substr(0, slash)) / std::stod(s.substr(slash + 1));
}

std::string num(double x) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", x);
  return b;
}

[[noreturn]] void fail(const std::string& what) {
  std::cerr << "rbhd_mujoco: " << what << "\n";
  std::exit(2);
}

struct Options {
  double dt = 0.002;
  std::string solref = "0.02 1", solimp = "0.9 0.95 0.001 0.5 2", integrator = "Euler", mjcf;
};

/// The principal inertias of a body turning about y only: J about every axis (the joints lock x and
/// z; equal values meet MuJoCo's triangle inequality A + B ≥ C).
std::string inertia(double J) { return num(J) + " " + num(J) + " " + num(J); }

/// The <worldbody> of a scene; p holds the model's parameters (after the scenario's overrides).
std::string scene(const std::string& model, std::map<std::string, double> p, const Options& o) {
  const auto P = [&](const char* k) {
    if (!p.count(k)) fail(std::string("the model has no parameter '") + k + "'");
    return p[k];
  };
  const std::string contact = " solref=\"" + o.solref + "\" solimp=\"" + o.solimp + "\"";
  const auto friction = [&](double mu) {
    return mu > 0 ? " condim=\"3\" friction=\"" + num(mu) + " 0.005 0.0001\"" : std::string(" condim=\"1\"");
  };
  const std::string floor = "<geom name=\"floor\" type=\"plane\" size=\"10 10 0.1\"" + contact + "/>\n";
  const std::string planar = "<joint name=\"x\" type=\"slide\" axis=\"1 0 0\"/><joint name=\"y\" type=\"slide\" axis=\"0 0 1\"/>";
  const std::string hinge = "<joint name=\"theta\" type=\"hinge\" axis=\"0 -1 0\"/>";
  if (model == "ball") {  // a point: a sphere of radius r whose lowest point is rbhd's (x, y)
    const double r = 0.01;
    return floor + "<body pos=\"0 0 " + num(r) + "\">" + planar + "<inertial pos=\"0 0 0\" mass=\"" + num(P("m")) +
           "\" diaginertia=\"1e-6 1e-6 1e-6\"/><geom type=\"sphere\" size=\"" + num(r) + "\"" + friction(0) + contact + "/></body>\n";
  }
  if (model == "bar") {  // a capsule of tiny radius between the endpoints (x ± l cos θ, y ± l sin θ)
    const double r = 0.005, l = P("l"), m = P("m");
    return floor + "<body pos=\"0 0 " + num(r) + "\">" + planar + hinge + "<inertial pos=\"0 0 0\" mass=\"" + num(m) + "\" diaginertia=\"" + inertia(m * l * l / 3) + "\"/><geom type=\"capsule\" fromto=\"" + num(-l) + " 0 0 " + num(l) + " 0 0\" size=\"" + num(r) + "\"" +
           friction(0) + contact + "/></body>\n";
  }
  if (model == "box" || model == "rocking_block") {  // half-width w, half-height h, and a depth of 0.1 along y
    const double w = P("w"), h = P("h"), m = P("m");
    return floor + "<body pos=\"0 0 0\">" + planar + hinge + "<inertial pos=\"0 0 0\" mass=\"" + num(m) + "\" diaginertia=\"" +
           inertia(m * (w * w + h * h) / 3) + "\"/><geom type=\"box\" size=\"" + num(w) + " 0.05 " + num(h) + "\"" + friction(P("mu")) +
           contact + "/></body>\n";
  }
  if (model == "disk") {  // a cylinder of radius r with its axis along y
    const double r = P("r"), m = P("m");
    return floor + "<body pos=\"0 0 0\">" + planar + hinge + "<inertial pos=\"0 0 0\" mass=\"" + num(m) + "\" diaginertia=\"" +
           inertia(m * r * r / 2) + "\"/><geom type=\"cylinder\" fromto=\"0 -0.05 0 0 0.05 0\" size=\"" + num(r) + "\"" + friction(P("mu")) +
           contact + "/></body>\n";
  }
  if (model == "pendulum_wall") {  // a point mass on a massless rod; the wall x = d faces −x
    const double r = 0.01, l = P("l"), d = P("d"), m = P("m");
    return "<geom name=\"wall\" type=\"plane\" pos=\"" + num(d + r) + " 0 0\" zaxis=\"-1 0 0\" size=\"10 10 0.1\"" + contact +
           "/>\n<body pos=\"0 0 0\">" + hinge + "<inertial pos=\"0 0 " + num(-l) + "\" mass=\"" + num(m) +
           "\" diaginertia=\"1e-9 1e-9 1e-9\"/><geom type=\"sphere\" pos=\"0 0 " + num(-l) + "\" size=\"" + num(r) + "\"" + friction(0) + contact +
           "/></body>\n";
  }
  fail("MuJoCo cannot express the scene of model '" + model + "' here (ball, bar, box, disk, rocking_block, pendulum_wall)");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) fail("usage: rbhd_mujoco SCENARIO.json [--dt X] [--solref a,b] [--solimp a,b,c,d,e] [--integrator Euler|RK4] [--mjcf FILE]");
  Options o;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    if (i + 1 >= argc) fail("option " + a + " needs a value");
    std::string v = argv[++i];
    for (char& c : v)
      if (c == ',') c = ' ';
    if (a == "--dt") o.dt = std::stod(v);
    else if (a == "--solref") o.solref = v;
    else if (a == "--solimp") o.solimp = v;
    else if (a == "--integrator") o.integrator = v;
    else if (a == "--mjcf") o.mjcf = argv[i];
    else fail("unknown option " + a);
  }
  const std::filesystem::path path(argv[1]);
  std::ifstream in(path);
  if (!in) fail("cannot read " + path.string());
  const json s = json::parse(in);
  const std::string model = std::filesystem::path(s["model"].get<std::string>()).stem().string();
  std::ifstream mf(path.parent_path() / "models" / s["model"].get<std::string>());
  if (!mf) fail("cannot read the model " + (path.parent_path() / "models" / s["model"].get<std::string>()).string() + " (rbhd scenarios export DIR writes it)");
  const json spec = json::parse(mf);
  std::map<std::string, double> p;
  for (const auto& [k, v] : spec["parameters"].items()) p[k] = value(v.get<std::string>());
  for (const auto& [k, v] : s["params"].items()) p[k] = value(v.get<std::string>());
  const double g = p.count("g") ? p["g"] : 9.81;

  std::ostringstream xml;
  xml << "<mujoco model=\"" << s["name"].get<std::string>() << "\">\n<compiler angle=\"radian\" inertiafromgeom=\"false\"/>\n<option timestep=\""
      << num(o.dt) << "\" gravity=\"0 0 " << num(-g) << "\" integrator=\"" << o.integrator << "\" cone=\"pyramidal\"/>\n<worldbody>\n"
      << scene(model, p, o) << "</worldbody>\n</mujoco>\n";
  const std::string file = o.mjcf.empty() ? (std::filesystem::temp_directory_path() / ("rbhd_mujoco_" + std::to_string(::getpid()) + ".xml")).string() : o.mjcf;
  std::ofstream(file) << xml.str();
  char error[1000] = "";
  mjModel* m = mj_loadXML(file.c_str(), nullptr, error, sizeof error);
  if (o.mjcf.empty()) std::filesystem::remove(file);
  if (!m) fail(std::string("MuJoCo: ") + error);
  mjData* d = mj_makeData(m);
  const auto coords = spec["coordinates"];
  if (static_cast<std::size_t>(m->nq) != coords.size() || s["q"].size() != coords.size()) fail("the scene's joints do not match the model's coordinates");
  for (int i = 0; i < m->nq; ++i) d->qpos[i] = value(s["q"][static_cast<std::size_t>(i)].get<std::string>());
  for (int i = 0; i < m->nv; ++i) d->qvel[i] = value(s["qd"][static_cast<std::size_t>(i)].get<std::string>());
  mj_forward(m, d);
  std::cout << "t";
  for (const auto& c : coords) std::cout << ",q_" << c.get<std::string>();
  for (const auto& c : coords) std::cout << ",qd_" << c.get<std::string>();
  std::cout << "\n";
  const double until = value(s["until"].get<std::string>());
  const auto row = [&] {
    std::cout << num(d->time);
    for (int i = 0; i < m->nq; ++i) std::cout << "," << num(d->qpos[i]);
    for (int i = 0; i < m->nv; ++i) std::cout << "," << num(d->qvel[i]);
    std::cout << "\n";
  };
  row();
  while (d->time < until - o.dt / 2) mj_step(m, d), row();
  mj_deleteData(d);
  mj_deleteModel(m);
  return 0;
}
