// Fuzzing the readers with RapidCheck (run under ASan+UBSan in the sanitizer build): mutated model
// files, mutated JSON-lines requests and random expressions never crash, hang or throw anything but
// rbhd::Error; a query line always gets exactly one answer object.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "rbhd/io/oracle.hpp"
#include "model_files.hpp"

#include <fstream>
#include <set>
#include <sstream>

namespace rbhd::testing {
namespace {

std::string read(const std::string& name) {
  std::ifstream in(model_path(name));
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Up to 8 random edits (delete, insert or replace a character from a JSON-ish alphabet).
rc::Gen<std::string> mutated(std::string text) {
  return rc::gen::exec([text] {
    std::string s = text;
    static const std::string alphabet = "{}[]\",:0123456789.-+eE/*^()xyabnulltrue sincos\\";
    const int edits = *rc::gen::inRange(1, 9);
    for (int e = 0; e < edits && !s.empty(); ++e) {
      const auto at = *rc::gen::inRange<std::size_t>(0, s.size());
      const char c = alphabet[*rc::gen::inRange<std::size_t>(0, alphabet.size())];
      switch (*rc::gen::inRange(0, 3)) {
        case 0: s.erase(at, 1); break;
        case 1: s.insert(at, 1, c); break;
        default: s[at] = c;
      }
    }
    return s;
  });
}

RC_GTEST_PROP(Fuzz, ModelParserOnlyThrowsCodedErrors, ()) {
  const auto file = *rc::gen::element<std::string>("chapter.json", "floor_friction.json", "two_link_arm.json", "bar.json");
  const std::string text = *mutated(read(file));
  try {
    const ModelSpec spec = parse_model(text, "fuzz.json");
    Oracle o(spec);  // a file that parses must also answer (or refuse) a request
    const auto a = o.answer_line(R"({"op":"check"})");
    RC_ASSERT(a.contains("ok"));
  } catch (const Error& e) {
    // Text that is not JSON is a parse_error that says so; JSON that is not a model is one of the
    // model file's codes (docs/protocol.md §5), and the message names the file.
    if (!nlohmann::json::accept(text)) {
      RC_ASSERT(e.code() == "parse_error");
      RC_ASSERT(std::string(e.what()).rfind("fuzz.json: malformed JSON", 0) == 0);
    } else {
      static const std::set<std::string> model_codes = {"parse_error", "model_invalid", "unknown_name", "not_a_number",
                                                        "dimension_mismatch", "not_exact", "unknown_constraint"};
      RC_ASSERT(model_codes.count(e.code()) == 1u);
      RC_ASSERT(std::string(e.what()).find("fuzz.json") != std::string::npos);
    }
    RC_CLASSIFY(true, e.code());
  }
}

RC_GTEST_PROP(Fuzz, QueryLinesAlwaysGetOneAnswer, ()) {
  static Oracle oracle(parse_model(read("floor_friction.json"), "floor_friction.json"));
  const std::string line = *mutated(*rc::gen::element<std::string>(
      R"({"op":"guard","scalar":"rational","mode":["floor"],"q":[0,0],"qd":[0,0],"u":["3","-4"],"id":1})",
      R"({"op":"guard","mode":["floor","slide"],"q":[0,0],"qd":[0,-1e-3],"u":[0.25,-1],"t":2,"id":"a"})",
      R"({"op":"flow","mode":["floor"],"q":[0,0],"qd":[1,0],"u":[1,-1]})",
      R"({"op":"reset","from":[],"to":["floor","slide"],"q":[0,0],"qd":["1/3","-2"],"scalar":"mp50"})",
      R"({"op":"achievable","u":[0,-1]})"));
  const auto a = oracle.answer_line(line);  // must not throw
  std::string text;
  oracle.answer_text(line, text);  // the query path: byte for byte the same answer
  RC_ASSERT(text == json_text(a));
  RC_ASSERT(a.is_object());
  RC_ASSERT(a["ok"].is_boolean());
  if (a["ok"].get<bool>()) return;
  // The class of the error follows from the line: not JSON → parse_error; not an object with a known
  // op → parse_error or unknown_op; else a code of docs/protocol.md §5 other than those of a model file.
  const std::string code = a["error"]["code"].get<std::string>();
  RC_CLASSIFY(true, code);
  const nlohmann::json request = nlohmann::json::parse(line, nullptr, false);
  static const std::set<std::string> ops = {"check", "modes", "transitions", "achievable", "domain", "flow", "reset", "guard", "simulate", "compare"};
  if (request.is_discarded()) {
    RC_ASSERT(code == "parse_error");
  } else if (!request.is_object() || !request.contains("op") || !request["op"].is_string() ||
             ops.count(request["op"].get<std::string>()) == 0) {
    RC_ASSERT(code == "parse_error" || code == "unknown_op");
  } else {
    static const std::set<std::string> request_codes = {"parse_error", "usage", "unknown_constraint", "not_a_mode", "dimension_mismatch",
                                                        "not_a_number", "state_not_in_domain", "slip_required", "singular_constraints",
                                                        "not_exact", "not_supported"};
    RC_ASSERT(request_codes.count(code) == 1u);
  }
}

RC_GTEST_PROP(Fuzz, ExpressionsParseOrFailCleanly, ()) {
  static const std::vector<std::string> tokens = {"x", "y", "t", "pi", "1", "0", "2.5", "1e3", "1/3", "+", "-", "*",
                                                  "/", "^", "(", ")", "sin(", "sqrt(", "log(", ",", " ", "."};
  const auto parts = *rc::gen::container<std::vector<std::string>>(rc::gen::elementOf(tokens));
  std::string text;
  for (const auto& p : parts) text += p;
  try {
    const Expression e = Expression::parse(text, {"x", "y", "t"}, "fuzz");
    for (const auto& v : {std::vector<double>{0.5, -2, 1}, std::vector<double>{0, 0, 0}}) {
      try {
        (void)e.evaluate<double>(v);
        (void)e.evaluate<rational>({rational(1, 2), rational(-2), rational(1)});
      } catch (const Error&) {
      }
    }
  } catch (const Error& err) {
    RC_ASSERT(err.code() == "parse_error" || err.code() == "unknown_name");
  }
}

}  // namespace
}  // namespace rbhd::testing
