// Physically invalid values are refused (docs/model-format.md §13.1): each field's accepted range,
// tested at its bounds — a value just inside is read, one just outside is a coded error naming the
// field — when the model is read (so every op, the query stream and the Python module refuse it,
// with --param overrides named), and the functions of q at the samples of `check`.
#include "model_files.hpp"
#include "testing.hpp"

#include "rbhd/io/oracle.hpp"

#include <filesystem>

namespace rbhd::testing {
namespace {

using json = nlohmann::json;

/// "code: message" of reading `text`, or "no error".
std::string read_error(const std::string& text, const std::map<std::string, std::string>& overrides = {}) {
  try {
    parse_model(text, "m.json", overrides);
  } catch (const Error& e) {
    return e.code() + ": " + e.what();
  }
  return "no error";
}

/// A point on a floor with a hand-written tangential row of friction `mu` (the parameter m = 1/2).
std::string floor_row(const std::string& mu) {
  return R"({"coordinates":["x","y"],"parameters":{"m":"1/2"},"mass_matrix":[["1","0"],["0","1"]],"constraints":[
      {"name":"floor","gap":"y"},{"name":"slide","tangent_of":"floor","row":["1","0"],"friction":")" + mu + R"("}]})";
}

/// The same point as a contact from a point, on the surface `normal`, `offset`, with `friction` (a JSON member or "").
std::string floor_point(const std::string& normal, const std::string& offset, const std::string& friction) {
  return R"({"coordinates":["x","y"],"parameters":{"m":"1/2"},"mass_matrix":[["1","0"],["0","1"]],"constraints":[
      {"name":"p","point":["x","y"],"surface":{"normal":)" + normal + R"(,"offset":")" + offset + R"("})" +
         (friction.empty() ? "" : R"(,"friction":")" + friction + "\"") + "}]}";
}

TEST(Validation, FrictionOfAHandWrittenRowIsAFiniteNumberAtLeastZero) {
  for (const char* ok : {"0", "-0", "1e-300", "m", "m - 1/2", "1e308", "sqrt(m)"}) EXPECT_EQ(read_error(floor_row(ok)), "no error") << ok;
  EXPECT_EQ(read_error(floor_row("-1e-300")),
            "model_invalid: m.json: constraints[1].friction: friction '-1e-300' of constraint \"slide\" = -1e-300 < 0");
  // −5·10⁻²¹: 5·10⁻²¹ ≥ 0 in double (1 − 10⁻²⁰ rounds to 1), negative in mp50, which names it.
  EXPECT_EQ(read_error(floor_row("(1 - 1e-20) - 1 + 1e-20/2")).rfind(
                "model_invalid: m.json: constraints[1].friction: friction '(1 - 1e-20) - 1 + 1e-20/2' of constraint \"slide\" = -5", 0),
            0u) << read_error(floor_row("(1 - 1e-20) - 1 + 1e-20/2"));
  EXPECT_EQ(read_error(floor_row("-0.4")), "model_invalid: m.json: constraints[1].friction: friction '-0.4' of constraint \"slide\" = -0.4 < 0");
  // Not finite: +∞ (a literal beyond double, an overflow), NaN (0/0; exact division by zero in rational).
  EXPECT_EQ(read_error(floor_row("1e400")),
            "model_invalid: m.json: constraints[1].friction: friction '1e400' of constraint \"slide\" = inf in double, not a finite number");
  EXPECT_EQ(read_error(floor_row("1e308*10")).rfind("model_invalid: m.json: constraints[1].friction: friction '1e308*10' of constraint \"slide\" = inf in double", 0), 0u);
  EXPECT_EQ(read_error(floor_row("0/0")).rfind("model_invalid: m.json: constraints[1].friction: friction '0/0' of constraint \"slide\" = ", 0), 0u);
  EXPECT_EQ(read_error(floor_row("sqrt(m - 1)")).rfind("model_invalid: m.json: constraints[1].friction: friction 'sqrt(m - 1)' of constraint \"slide\" = ", 0), 0u);
}

TEST(Validation, FrictionOfAContactFromAPointIsAFiniteNumberAtLeastZero) {
  EXPECT_EQ(read_error(floor_point(R"(["0","1"])", "0", "")), "no error");  // frictionless: no row
  EXPECT_EQ(read_error(floor_point(R"(["0","1"])", "0", "0")), "no error");
  EXPECT_EQ(read_error(floor_point(R"(["0","1"])", "0", "1e-300")), "no error");
  EXPECT_EQ(read_error(floor_point(R"(["0","1"])", "0", "-1e-300")),
            "model_invalid: m.json: constraints[0].friction: friction '-1e-300' of contact \"p\" = -1e-300 < 0");
  EXPECT_EQ(read_error(floor_point(R"(["0","1"])", "0", "1e400")),
            "model_invalid: m.json: constraints[0].friction: friction '1e400' of contact \"p\" = inf in double, not a finite number");
  // In 3-D its two rows share the friction: one problem, named once.
  const std::string cube = R"({"coordinates":["x","y","z"],"mass_matrix":[["1","0","0"],["0","1","0"],["0","0","1"]],"constraints":[
      {"name":"p","point":["x","y","z"],"surface":{"normal":["0","1","0"]},"friction":"-1/2"}]})";
  EXPECT_EQ(read_error(cube), "model_invalid: m.json: constraints[0].friction: friction '-1/2' of contact \"p\" = -0.5 < 0");
}

TEST(Validation, SurfaceNormalAndOffsetAreFinite) {
  EXPECT_EQ(read_error(floor_point(R"(["0","1e-300"])", "1e308", "")), "no error");  // any non-zero normal, any finite offset
  EXPECT_EQ(read_error(floor_point(R"(["0","1e400"])", "0", "")),
            "model_invalid: m.json: constraints[0].surface.normal[1]: normal entry '1e400' of contact \"p\" = inf in double, not a finite number");
  EXPECT_EQ(read_error(floor_point(R"(["0","1"])", "1e400", "")),
            "model_invalid: m.json: constraints[0].surface.offset: offset '1e400' of contact \"p\" = inf in double, not a finite number");
  EXPECT_EQ(read_error(floor_point(R"(["0","0/0"])", "0", "")).rfind("model_invalid: m.json: constraints[0].surface.normal[1]: normal entry '0/0'", 0), 0u);
  EXPECT_EQ(read_error(floor_point(R"(["0","0"])", "0", "")), "model_invalid: m.json: constraints[0].surface.normal: is zero");
}

TEST(Validation, ParameterOverridesAreNamedWhereTheyWereGiven) {
  const std::string what = "constraints[1].friction: friction 'mu' of constraint \"slide\" = -0.4 < 0";
  EXPECT_EQ(read_error(floor_row("m"), {{"m", "0"}}), "no error");
  EXPECT_EQ(read_error(floor_row("m"), {{"m", "-0.4"}}), "model_invalid: m.json: --param m=-0.4: constraints[1].friction: friction 'm' of constraint \"slide\" = -0.4 < 0");
  // The example file: from the file, and overridden (load_model is what every command, `query` and the Python module call).
  try {
    (void)load_model(model_path("floor_friction.json"), {{"mu", "-0.4"}});
    ADD_FAILURE() << "loaded";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), "model_invalid");
    EXPECT_EQ(std::string(e.what()), model_path("floor_friction.json") + ": --param mu=-0.4: " + what);
  }
  EXPECT_NO_THROW((void)load_model(model_path("floor_friction.json"), {{"mu", "0"}}));
  // Beyond double is not a number at all (docs/protocol.md §5), named as given.
  EXPECT_EQ(read_error(floor_row("m"), {{"m", "1.7e308"}}), "no error");
  EXPECT_EQ(read_error(floor_row("m"), {{"m", "1e309"}}), "not_a_number: m.json: --param m=1e309: parameters.m: 1e309 is beyond the range of double (|x| < 1.8e308)");
  EXPECT_EQ(read_error(R"({"coordinates":["x"],"parameters":{"g":"-1e309"},"mass_matrix":[["1"]],"constraints":[{"name":"a","gap":"x"}]})"),
            "not_a_number: m.json: parameters.g: -1e309 is beyond the range of double (|x| < 1.8e308)");
}

TEST(Validation, EveryValueOutOfRangeIsListedOnce) {
  const std::string two = R"({"coordinates":["x","y"],"parameters":{"mu":"-1"},"mass_matrix":[["1","0"],["0","1"]],"constraints":[
      {"name":"L","gap":"y"},{"name":"Lt","tangent_of":"L","row":["1","0"],"friction":"mu"},
      {"name":"R","gap":"y"},{"name":"Rt","tangent_of":"R","row":["1","0"],"friction":"mu"}],
      "configuration_box":{"x":["1","1"]}})";
  EXPECT_EQ(read_error(two),
            "model_invalid: m.json: 3 values out of range: constraints[1].friction: friction 'mu' of constraint \"Lt\" = -1 < 0; "
            "constraints[3].friction: friction 'mu' of constraint \"Rt\" = -1 < 0; configuration_box.x: [1, 1] is empty (low < high is needed)");
}

TEST(Validation, ConfigurationBoxIsANonEmptyIntervalOfFiniteNumbers) {
  const auto box = [](const std::string& low, const std::string& high) {
    return read_error(R"({"coordinates":["x"],"mass_matrix":[["1"]],"constraints":[{"name":"a","gap":"x^2 - 1"}],"configuration_box":{"x":[")" +
                      low + R"(",")" + high + R"("]}})");
  };
  EXPECT_EQ(box("0", "1e-300"), "no error");
  EXPECT_EQ(box("-1.7e308", "1.7e308"), "no error");
  EXPECT_EQ(box("1/3", "0.3333333333333333"), "model_invalid: m.json: configuration_box.x: [1/3, 0.3333333333333333] is empty (low < high is needed)");
  EXPECT_EQ(box("1", "1"), "model_invalid: m.json: configuration_box.x: [1, 1] is empty (low < high is needed)");
  EXPECT_EQ(box("0", "1e309"), "not_a_number: m.json: configuration_box.x[1]: 1e309 is beyond the range of double (|x| < 1.8e308)");
  EXPECT_EQ(box("low", "1").rfind("not_a_number: m.json: configuration_box.x[0]: 'low' is not a number", 0), 0u);
  EXPECT_EQ(read_error(R"({"coordinates":["x"],"mass_matrix":[["1"]],"constraints":[{"name":"a","gap":"x"}],"configuration_box":[0, 1]})"),
            "model_invalid: m.json: configuration_box: must be an object coordinate → [low, high]");
}

TEST(Validation, CountsAndTextFieldsHaveTheirRanges) {
  const auto with = [](const std::string& field) {
    return read_error(R"({"coordinates":["x"],"mass_matrix":[["1"]],"constraints":[{"name":"a","gap":"x"}],)" + field + "}");
  };
  EXPECT_EQ(with(R"("name":"n","description":"d","sliding_friction":"none")"), "no error");
  EXPECT_EQ(with(R"("name":1)"), "model_invalid: m.json: name: must be a string");
  EXPECT_EQ(with(R"("description":["d"])"), "model_invalid: m.json: description: must be a string");
  EXPECT_EQ(with(R"("sliding_friction":0)"), "model_invalid: m.json: sliding_friction: must be \"coulomb\" or \"none\"");
  // 1 to 64 constraints; at least one coordinate.
  const auto constraints = [](std::size_t count) {
    std::string list;
    for (std::size_t k = 0; k < count; ++k) list += (k ? "," : "") + std::string(R"({"name":"c)") + std::to_string(k) + R"(","gap":"x"})";
    return read_error(R"({"coordinates":["x"],"mass_matrix":[["1"]],"constraints":[)" + list + "]}");
  };
  EXPECT_EQ(constraints(1), "no error");
  EXPECT_EQ(constraints(64), "no error");
  EXPECT_EQ(constraints(65), "model_invalid: m.json: constraints[64]: at most 64 constraints are supported");
  EXPECT_EQ(constraints(0), "model_invalid: m.json: constraints: needs at least one constraint");
  EXPECT_EQ(read_error(R"({"coordinates":[],"mass_matrix":[],"constraints":[{"name":"a","gap":"1"}]})"),
            "model_invalid: m.json: coordinates: needs at least one coordinate");
}

/// The problems of `check` on `text` in `scalar`, one message each ("-nan" written "nan": a NaN's sign means nothing).
std::vector<std::string> check_problems(const std::string& text, const std::string& scalar) {
  Oracle o(parse_model(text, "m.json"));
  const json a = o.answer_line(R"({"op":"check","scalar":")" + scalar + "\"}");
  EXPECT_TRUE(a["ok"].get<bool>()) << a.dump();
  std::vector<std::string> r;
  for (const auto& p : a["problems"]) {
    std::string m = p["code"].get<std::string>() + ": " + p["message"].get<std::string>();
    if (const auto at = m.find("-nan"); at != std::string::npos) m.erase(at, 1);
    r.push_back(m);
  }
  EXPECT_EQ(a["valid"].get<bool>(), r.empty());
  return r;
}

TEST(Validation, CheckRefusesGapsRowsAndPotentialForcesThatAreNotFiniteAtItsSamples) {
  const auto model = [](const std::string& gap, const std::string& row, const std::string& potential) {
    return R"({"coordinates":["x","y"],"mass_matrix":[["1","0"],["0","1"]],"potential":")" + potential + R"(","constraints":[
        {"name":"a","gap":")" + gap + R"("},{"name":"at","tangent_of":"a","row":[")" + row + R"(","0"]}],"configuration_box":{"x":["1","2"],"y":["1","2"]}})";
  };
  // Finite at every sample (q = 0, the box's centre and corners): valid, in double and exactly.
  EXPECT_EQ(check_problems(model("1/(x + 3) - y", "1/(y + 3)", "1/(x + 3)"), "double"), std::vector<std::string>{});
  EXPECT_EQ(check_problems(model("1/(x + 3) - y", "1/(y + 3)", "1/(x + 3)"), "rational"), std::vector<std::string>{});
  // Singular at q = 0 only (6 samples: q = 0, the centre, 4 corners): named once, at the first sample.
  // There the AD row's ∂/∂y of 1/x is 0·∞ = NaN, and so is ∂V/∂y of log(x): not numbers either.
  EXPECT_EQ(check_problems(model("1/x - y", "1", "0"), "double"),
            (std::vector<std::string>{"model_invalid: gap of constraint 'a' is not a finite number: = inf at q = (0, 0)",
                                      "model_invalid: row A(q) of constraint 'a', ∂/∂x is not a finite number: = -inf at q = (0, 0)",
                                      "model_invalid: row A(q) of constraint 'a', ∂/∂y is not a finite number: = nan at q = (0, 0)"}));
  EXPECT_EQ(check_problems(model("y", "1/y", "0"), "double"),
            std::vector<std::string>{"model_invalid: row A(q) of constraint 'at', ∂/∂x is not a finite number: = inf at q = (0, 0)"});
  EXPECT_EQ(check_problems(model("y", "1", "log(x)"), "double"),
            (std::vector<std::string>{"model_invalid: potential force ∂V/∂x is not a finite number: = inf at q = (0, 0)",
                                      "model_invalid: potential force ∂V/∂y is not a finite number: = nan at q = (0, 0)"}));
  EXPECT_EQ(check_problems(model("y", "0/0", "0"), "double"),
            (std::vector<std::string>{"model_invalid: row A(q) of constraint 'at', ∂/∂x is not a finite number: = nan at q = (0, 0) "
                                      "(and at 5 more sample points)"}));
  // In rational the division by zero is named.
  EXPECT_EQ(check_problems(model("1/x - y", "1", "0"), "rational"),
            std::vector<std::string>{"not_a_number: m.json: constraints[0].gap: division by zero at q = (0, 0)"});
}

TEST(Validation, EveryExampleModelIsInRangeAndChecksValid) {
  std::size_t count = 0;
  for (const auto& file : std::filesystem::directory_iterator(RBHD_MODELS)) {
    if (file.path().extension() != ".json") continue;
    Oracle o(load_model(file.path().string()));
    const json a = o.answer_line(R"({"op":"check","scalar":"double"})");
    EXPECT_TRUE(a["ok"].get<bool>() && a["valid"].get<bool>()) << file.path() << ": " << a.dump();
    ++count;
  }
  EXPECT_GE(count, 19u);
}

}  // namespace
}  // namespace rbhd::testing
