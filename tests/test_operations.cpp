// The registry of operations (rbhd/io/operations.hpp) walked against what it drives: the oracle
// answers every op and refuses, for every op, a field outside the op's list, naming that list; the op
// functions read no field the registry does not declare; docs/protocol.md §4 documents every op and
// every field of it. (The Python module's methods: python/tests/test_registry.py.)
#include "model_files.hpp"
#include "testing.hpp"

#include "oracle/codec.hpp"  // JsonRequest: its check of the fields an op reads
#include "rbhd/io/operations.hpp"
#include "rbhd/io/oracle.hpp"

#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#ifndef RBHD_SOURCE_DIR
#error "RBHD_SOURCE_DIR must name the source tree (docs/protocol.md)"
#endif

namespace rbhd::testing {
namespace {

using json = nlohmann::json;

/// Free flight of the chapter's point from (0, 0) at qd = (1, 0) without input, t ∈ [0, 1]: no wall
/// is reached (wall 2 is at x = 3/2), so it is compare's candidate of one arc.
const json free_flight_rows = json::array({json::array({0, 0, 0, 1, 0}), json::array({0.5, 0.5, 0, 1, 0}), json::array({1, 1, 0, 1, 0})});

/// A minimal valid request of each op on chapter.json: its required fields only (docs/protocol.md
/// §4.1). An op added to the registry needs its case here (the switch names every Op).
json minimal_request(Op op) {
  const auto names = [](const char* name) { return json::array({name}); };
  const auto pair = [](double a, double b) { return json::array({a, b}); };
  json r = json::object();
  switch (op) {
    case Op::modes:
    case Op::transitions:
    case Op::check:
    case Op::achievable: break;
    case Op::domain: r = {{"mode", names("1")}, {"q", pair(0, 0)}, {"qd", pair(0, 1)}}; break;
    case Op::flow: r = {{"mode", names("1")}, {"q", pair(0, 1)}, {"qd", pair(1, 0)}, {"u", pair(0, 10)}}; break;
    case Op::guard: r = {{"mode", names("1")}, {"q", pair(-1, 1)}, {"qd", pair(-5, 0)}}; break;
    case Op::reset: r = {{"from", names("1")}, {"to", names("4")}, {"q", pair(-1, 1)}, {"qd", pair(-5, 0)}}; break;
    case Op::simulate: r = {{"mode", json::array()}, {"q", pair(0, 0)}, {"qd", pair(1, 0)}, {"until", 1}}; break;
    case Op::compare: r = {{"rows", free_flight_rows}}; break;
  }
  r["op"] = std::string(operation(op).name);
  return r;
}

/// A value of a field's type that chapter.json can take (the answer may still be an error, e.g.
/// "csv" and "rows" together).
json value_of(FieldType type) {
  switch (type) {
    case FieldType::boolean: return true;
    case FieldType::integer: return 1;
    case FieldType::number: return "0";
    case FieldType::numbers: return json::array({0, 0});
    case FieldType::mode: return json::array();
    case FieldType::slip: return json::object();
    case FieldType::text: return "stop";
    case FieldType::names: return json::array({"t", "q_x", "q_y", "qd_x", "qd_y"});
    case FieldType::rows: return free_flight_rows;
    case FieldType::any: return 7;
  }
  return nullptr;
}

std::string error_code(const json& a) { return a["ok"].get<bool>() ? "" : a["error"]["code"].get<std::string>(); }

TEST(Registry, EntriesAreConsistent) {
  std::set<std::string_view> names;
  std::size_t i = 0;
  for (const Operation& op : operations()) {
    EXPECT_EQ(static_cast<std::size_t>(op.op), i++) << op.name;
    EXPECT_EQ(&operation(op.op), &op) << op.name;
    EXPECT_EQ(find_operation(op.name), &op) << op.name;
    EXPECT_TRUE(names.insert(op.name).second) << "two ops named " << op.name;
    EXPECT_FALSE(op.summary.empty() || op.answer.empty()) << op.name;
    EXPECT_EQ(op.example.substr(0, 6 + op.name.size()), "rbhd " + std::string(op.name) + " ") << op.name;
    EXPECT_EQ(op.description(), std::string(op.summary) + "\n  e.g. " + std::string(op.example));
    std::set<std::string_view> fields;
    for (const Field& f : op.fields) {
      EXPECT_TRUE(fields.insert(f.name).second) << op.name << " declares " << f.name << " twice";
      EXPECT_FALSE(f.help.empty()) << op.name << "." << f.name;
      for (const Field& e : envelope_fields()) EXPECT_NE(f.name, e.name) << op.name << ": every request may carry it";
    }
    for (const Positional& p : op.positional) EXPECT_TRUE(op.reads(p.field)) << op.name << ": positional " << p.name;
  }
  EXPECT_EQ(find_operation("fly"), nullptr);
}

// (a) The oracle answers every op of the registry, on both paths, and refuses a field outside the
// op's list with a usage error that names the list, in the registry's order.
TEST(Registry, TheOracleAnswersEveryOpAndRefusesOtherFields) {
  Oracle o(load_model(model_path("chapter.json")));
  for (const Operation& op : operations()) {
    SCOPED_TRACE(std::string(op.name));
    const json r = minimal_request(op.op);
    const json a = o.answer(r);
    EXPECT_TRUE(a["ok"].get<bool>()) << a.dump();
    std::string text;
    o.answer_text(r.dump(), text);
    EXPECT_EQ(text, json_text(a));
    if (op.set_valued) {
      EXPECT_TRUE(a.contains(std::string(op.name))) << "a set-valued op lists its set under its name";
    }

    json bad = r;
    bad["zz_not_a_field"] = 1;
    std::string reads = "op, id, scalar";
    for (const Field& f : op.fields) reads += ", " + std::string(f.name);
    const json b = o.answer(bad);
    EXPECT_EQ(error_code(b), "usage");
    EXPECT_EQ(b["error"]["message"], "unknown field \"zz_not_a_field\" for op " + std::string(op.name) + " (it reads: " + reads + ")");
    text.clear();
    o.answer_text(bad.dump(), text);
    EXPECT_EQ(text, json_text(b));
  }
  const json unknown = o.answer({{"op", "fly"}});
  EXPECT_EQ(error_code(unknown), "unknown_op");
  EXPECT_EQ(unknown["error"]["message"], "unknown op 'fly' (" + operation_names() + ")");
  for (const Operation& op : operations()) EXPECT_NE(operation_names().find(std::string(op.name)), std::string::npos);
}

// Every field the codec reads for an op is in the registry: a request reader demands it of every key
// it is asked for, so each op run with each of its fields (one at a time, with a value of its type)
// reads through every accessor those fields reach; an undeclared key would be internal_error.
TEST(Registry, TheOpsReadOnlyTheirDeclaredFields) {
  Oracle o(load_model(model_path("chapter.json")));
  for (const Operation& op : operations()) {
    for (const Field& f : op.fields) {
      SCOPED_TRACE(std::string(op.name) + " with " + std::string(f.name));
      json r = minimal_request(op.op);
      if (!r.contains(std::string(f.name))) r[std::string(f.name)] = value_of(f.type);
      const json a = o.answer(r);
      EXPECT_NE(error_code(a), "internal_error") << a.dump();
      EXPECT_NE(error_code(a), "unknown_op") << a.dump();
      if (error_code(a) == "usage") {
        EXPECT_EQ(a["error"]["message"].get<std::string>().find("unknown field"), std::string::npos) << a.dump();
      }
    }
  }
}

// The check itself: an op asking its request for a field it does not declare fails an invariant.
TEST(Registry, AReadOfAnUndeclaredFieldIsAFailedInvariant) {
  const json request{{"op", "check"}, {"q", json::array({0, 0})}};
  const oracle::JsonRequest r(request, operation(Op::check));
  EXPECT_THROW(r.has("q"), std::logic_error);
  EXPECT_THROW(r.flag("explain", false), std::logic_error);
  const oracle::JsonRequest g(request, operation(Op::guard));
  EXPECT_TRUE(g.has("q"));
  EXPECT_FALSE(g.flag("explain", false));
}

std::string protocol_section_4() {
  std::ifstream in(std::string(RBHD_SOURCE_DIR) + "/docs/protocol.md");
  std::stringstream s;
  s << in.rdbuf();
  const std::string text = s.str();
  const std::size_t begin = text.find("\n## 4. "), end = text.find("\n## 5. ");
  EXPECT_NE(begin, std::string::npos);
  EXPECT_NE(end, std::string::npos);
  return begin == std::string::npos || end == std::string::npos ? "" : text.substr(begin, end - begin);
}

// (b) docs/protocol.md §4 has a section of its own for every op, and its table of requests (§4.1)
// a row for every op that names each field of it and for no op the registry does not have.
TEST(Registry, ProtocolMdDocumentsEveryOpAndField) {
  const std::string doc = protocol_section_4();
  ASSERT_FALSE(doc.empty());
  for (const Operation& op : operations()) {
    SCOPED_TRACE(std::string(op.name));
    const std::regex heading("\n### 4\\.[0-9]+ `" + std::string(op.name) + "`\n");
    EXPECT_TRUE(std::regex_search(doc, heading)) << "no section ### 4.N `" << op.name << "`";
    const std::string row_start = "\n| `" + std::string(op.name) + "` | ";
    const std::size_t at = doc.find(row_start);
    ASSERT_NE(at, std::string::npos) << "no row of " << op.name << " in the table of §4.1";
    const std::size_t from = at + row_start.size();
    const std::string fields = doc.substr(from, doc.find(" | ", from) - from);  // the row's request fields
    for (const Field& f : op.fields)
      EXPECT_NE(fields.find("`" + std::string(f.name) + "`"), std::string::npos) << op.name << "'s row does not name " << f.name;
    if (op.fields.empty()) {
      EXPECT_EQ(fields, "—");
    }
  }
  const std::regex row("\n\\| `([a-z_]+)` \\| ");
  for (auto it = std::sregex_iterator(doc.begin(), doc.end(), row); it != std::sregex_iterator(); ++it)
    EXPECT_NE(find_operation((*it)[1].str()), nullptr) << "§4.1 has a row of " << (*it)[1] << ", not an op of the registry";
}

}  // namespace
}  // namespace rbhd::testing
