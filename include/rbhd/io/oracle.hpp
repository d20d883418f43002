// rbhd — the JSON-lines oracle (docs/protocol.md §4): one request object → one answer
// object, for every op and scalar. The command line (src/cli/main.cpp) is a thin shell around it.
#pragma once

#include "rbhd/io/answer_writer.hpp"
#include "rbhd/io/model_file.hpp"

#include <functional>
#include <memory>
#include <string>
#include <nlohmann/json.hpp>

namespace rbhd {

/// Answers requests about one model; converts the model to each scalar once, on first use.
class Oracle {
 public:
  explicit Oracle(ModelSpec spec);
  ~Oracle();
  Oracle(const Oracle&) = delete;
  Oracle& operator=(const Oracle&) = delete;

  /// The answer to one request: {"ok": true, …} or {"ok": false, "error": {code, message}}, with the
  /// request's "id" echoed. Never throws for a bad request.
  nlohmann::json answer(const nlohmann::json& request);
  /// The answer's fields (all but "ok" and "id") to `w`, the general way of answer(), which is
  /// this with a writer of nlohmann::json. A bad request throws rbhd::Error with the code answer()
  /// would give (parse_error for a field of the wrong JSON type, internal_error for a failed invariant).
  void write(const nlohmann::json& request, AnswerWriter& w);
  /// The same for one line of text (a malformed line is a parse_error answer).
  nlohmann::json answer_line(const std::string& line);
  /// The same as JSON text appended to `out` (no newline), byte for byte json_text(answer_line(line)).
  /// A request line that is a flat JSON object is read by simdjson On-Demand and its answer written
  /// directly, without JSON trees (the hot path of `rbhd query`); every other line, and every error,
  /// goes through answer_line.
  void answer_text(const std::string& line, std::string& out);

  const ModelSpec& spec() const;
  /// Progress of long simulate requests: `f(t, events)` at most twice a second of wall-clock time,
  /// with the time reached (as the answer would write it) and the events so far.
  void on_progress(std::function<void(const std::string& t, std::size_t events)> f);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// A JSON value as the oracle writes it (answer_text, `rbhd query`): nlohmann::json::dump's layout,
/// with doubles as the shortest text that reads back to them (std::to_chars) — dump's own digits
/// except where its Grisu2 gives a longer or less close string (docs/performance.md §1, §7).
std::string json_text(const nlohmann::json& value);

/// Whether an error code means "this query could not be answered" (exit code 1) rather than a usage
/// or model error (exit code 2).
bool is_query_error(const std::string& code);

}  // namespace rbhd
