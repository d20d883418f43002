// Reading a candidate trajectory (rbhd/compare/candidate.hpp): RFC 4180 records, then the columns
// t, q_<coordinate>, qd_<coordinate>, lambda_<constraint> by name.
#include "rbhd/compare/candidate.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

namespace rbhd {

std::vector<std::vector<std::string>> read_csv_records(std::istream& in, const std::string& source, std::vector<std::size_t>* lines) {
  std::vector<std::vector<std::string>> records;
  std::vector<std::string> record;
  std::string field;
  std::size_t line = 1, record_line = 1, quote_line = 0;
  bool quoted = false, after_quote = false, any = false;
  const auto end_field = [&] {
    record.push_back(std::move(field));
    field.clear();
    after_quote = false;
  };
  const auto end_record = [&] {
    end_field();
    if (!(record.size() == 1 && record[0].empty())) {  // blank lines are skipped
      records.push_back(std::move(record));
      if (lines) lines->push_back(record_line);
    }
    record.clear();
    any = false;
  };
  char c;
  while (in.get(c)) {
    if (quoted) {
      if (c == '"') {
        if (in.peek() == '"') in.get(c), field += '"';
        else quoted = false, after_quote = true;
      } else {
        if (c == '\n') ++line;
        field += c;
      }
      continue;
    }
    if (!any) record_line = line, any = true;
    if (c == ',') {
      end_field();
    } else if (c == '\n' || c == '\r') {
      if (c == '\r' && in.peek() == '\n') in.get(c);
      end_record();
      ++line;
    } else if (c == '"' && field.empty() && !after_quote) {
      quoted = true, quote_line = line;
    } else {
      RBHD_THROW_UNLESS(!after_quote, "parse_error", source << ": line " << line << ": text after a closing quote");
      field += c;
    }
  }
  RBHD_THROW_UNLESS(!quoted, "parse_error", source << ": the quote opened on line " << quote_line << " does not close");
  if (any || !field.empty() || !record.empty()) end_record();
  return records;
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

namespace {

/// A cell without its surrounding blanks.
std::string trimmed(const std::string& cell) {
  const std::size_t b = cell.find_first_not_of(" \t"), e = cell.find_last_not_of(" \t");
  return b == std::string::npos ? std::string() : cell.substr(b, e - b + 1);
}

/// A cell as a finite double; not_a_number naming the place otherwise.
double number(const std::string& cell, const std::string& where, const std::string& column) {
  const std::string s = trimmed(cell);
  double v = 0;
  const char* first = s.data() + (!s.empty() && s[0] == '+' ? 1 : 0);
  const auto [ptr, ec] = std::from_chars(first, s.data() + s.size(), v);
  RBHD_THROW_UNLESS(!s.empty() && ec == std::errc() && ptr == s.data() + s.size() && std::isfinite(v), "not_a_number",
                    where << ", column '" << column << "': '" << cell << "' is not a finite number");
  return v;
}

/// The significant digits a number cell is written with: "0.4515" → 4, "-1.25e-3" → 3, "0" → 0.
int significant_digits(const std::string& cell) {
  const std::string s = trimmed(cell);
  const std::size_t end = std::min(s.find_first_of("eE"), s.size()), first = s.find_first_of("123456789");
  if (first == std::string::npos || first >= end) return 0;
  int digits = 0;
  for (std::size_t i = first; i < end; ++i) digits += s[i] >= '0' && s[i] <= '9';
  return digits;
}

/// Whether row b repeats row a (a sampler's duplicate, not an event): every text column the same text;
/// every number column both empty, or both numbers within `relative` of the larger.
bool repeats(const std::vector<std::string>& a, const std::vector<std::string>& b, const std::vector<std::size_t>& numbers,
             const std::vector<std::size_t>& texts, double relative) {
  for (std::size_t c : texts)
    if (trimmed(a[c]) != trimmed(b[c])) return false;
  for (std::size_t c : numbers) {
    const std::string x = trimmed(a[c]), y = trimmed(b[c]);
    if (x.empty() || y.empty()) {
      if (x.empty() != y.empty()) return false;
      continue;
    }
    const double u = number(x, "", ""), v = number(y, "", "");  // both read already
    if (std::abs(u - v) > relative * std::max(std::abs(u), std::abs(v))) return false;
  }
  return true;
}

/// A mode cell: the label ConstraintSet::label writes — the chapter's names run together ("12", "0" for
/// the empty mode) when every name is one character, else the set in braces ("{BL,BLt}", "{}") — or the
/// names separated by commas without braces. unknown_constraint or not_a_mode, naming the place, otherwise.
Mode mode_cell(const ConstraintSet& K, const std::string& cell, const std::string& where) {
  std::string s = trimmed(cell);
  bool chapter = true;  // ConstraintSet::label's rule for running the names together
  for (std::size_t k = 0; k < K.size(); ++k) chapter = chapter && K[k].name.size() == 1 && K[k].name != "0";
  const bool braced = s.size() >= 2 && s.front() == '{' && s.back() == '}';
  if (braced) s = s.substr(1, s.size() - 2);
  std::vector<std::string> names;
  if (chapter && !braced && s.find(',') == std::string::npos) {
    if (s != "0")
      for (char ch : s) names.emplace_back(1, ch);
  } else {
    std::stringstream in(s);
    for (std::string name; std::getline(in, name, ',');)
      if (!trimmed(name).empty()) names.push_back(trimmed(name));
  }
  Mode I;
  for (const auto& name : names) {
    std::size_t k = 0;
    try {
      k = K.index(name);
    } catch (const Error& e) {
      throw Error(e.code(), where + ", column 'mode': '" + cell + "' names '" + name + "', which is no constraint of the model");
    }
    I = I.with(k);
  }
  RBHD_THROW_UNLESS(K.alpha_closed(I), "not_a_mode",
                    where << ", column 'mode': '" << cell << "' holds a tangential row without its normal (not a mode)");
  return I;
}

/// A j cell: a count (a non-negative integer); not_a_number naming the place otherwise.
std::size_t count_cell(const std::string& cell, const std::string& where) {
  const std::string s = trimmed(cell);
  std::size_t v = 0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  RBHD_THROW_UNLESS(!s.empty() && ec == std::errc() && ptr == s.data() + s.size(), "not_a_number",
                    where << ", column 'j': '" << cell << "' is not a count of events (a non-negative integer)");
  return v;
}

}  // namespace

CandidateTrajectory candidate_from_cells(const ModelSpec& spec, const std::vector<std::string>& header,
                                         const std::vector<std::vector<std::string>>& rows, const std::string& source,
                                         const std::vector<std::string>& where) {
  std::map<std::string, std::size_t> column;
  for (std::size_t i = 0; i < header.size(); ++i) {
    std::string h = header[i];
    const std::size_t b = h.find_first_not_of(" \t"), e = h.find_last_not_of(" \t");
    h = b == std::string::npos ? std::string() : h.substr(b, e - b + 1);
    RBHD_THROW_UNLESS(!column.count(h) || h.empty(), "parse_error", source << ": column '" << h << "' appears twice in the header");
    column[h] = i;
  }
  const auto need = [&](const std::string& name) {
    const auto it = column.find(name);
    std::string all;
    for (const auto& c : spec.coordinates) all += (all.empty() ? "" : ", ") + c;
    RBHD_THROW_UNLESS(it != column.end(), "dimension_mismatch",
                      source << ": no column '" << name << "' (the header needs t, q_<coordinate> and qd_<coordinate> for "
                             << spec.name << "'s coordinates " << all << ")");
    return it->second;
  };
  const std::size_t ct = need("t");
  std::vector<std::size_t> cq, cqd;
  for (const auto& c : spec.coordinates) cq.push_back(need("q_" + c)), cqd.push_back(need("qd_" + c));
  std::vector<std::optional<std::size_t>> cl(spec.K.size());
  CandidateTrajectory r;
  r.source = source;
  for (std::size_t k = 0; k < spec.K.size(); ++k) {
    const auto it = column.find("lambda_" + spec.K[k].name);
    if (it != column.end()) cl[k] = it->second, r.has_lambda = true;
  }
  // The input, per row: a u_<input> column for every input of the model, or none.
  std::vector<std::size_t> cu;
  std::string inputs;
  for (const auto& name : spec.inputs) inputs += (inputs.empty() ? "" : ", ") + ("u_" + name);
  for (const auto& [name, i] : column) {
    if (name.rfind("u_", 0) != 0) continue;
    bool known = false;
    for (const auto& in : spec.inputs) known = known || name == "u_" + in;
    RBHD_THROW_UNLESS(known, "dimension_mismatch",
                      source << ": column '" << name << "' names no input of " << spec.name << " ("
                             << (inputs.empty() ? std::string("it has no inputs") : "its input columns are " + inputs) << ")");
  }
  for (const auto& name : spec.inputs)
    if (column.count("u_" + name)) cu.push_back(column["u_" + name]);
  RBHD_THROW_UNLESS(cu.empty() || cu.size() == spec.inputs.size(), "dimension_mismatch",
                    source << ": the header gives " << cu.size() << " of the " << spec.inputs.size() << " input columns " << inputs
                           << " (a candidate gives its input u as every u_ column or none)");
  RBHD_THROW_UNLESS(rows.size() >= 2, "dimension_mismatch", source << ": a trajectory needs at least two rows, it has " << rows.size());
  // A row that repeats the one before it is read as one row with it: the same t, j and mode (where
  // given), and q_, qd_, lambda_, u_ within one unit in the p-th significant digit, p the candidate's own
  // precision, the most digits a number cell of it is written with (at least 4 roundings of a double).
  std::vector<std::size_t> numbers = cq, texts;
  numbers.insert(numbers.end(), cqd.begin(), cqd.end());
  numbers.insert(numbers.end(), cu.begin(), cu.end());
  for (const auto& k : cl)
    if (k) numbers.push_back(*k);
  for (const char* name : {"j", "mode"})
    if (column.count(name)) texts.push_back(column[name]);
  int digits = 1;
  for (const auto& row : rows)
    for (std::size_t c : numbers)
      if (c < row.size()) digits = std::max(digits, significant_digits(row[c]));
  const double relative = std::max(std::pow(10.0, 1 - digits), 4 * std::numeric_limits<double>::epsilon());
  r.precision = relative;
  // The candidate's own contact modes and arcs (rbhd simulate --csv writes both).
  const std::optional<std::size_t> cmode = column.count("mode") ? std::optional(column["mode"]) : std::nullopt;
  const std::optional<std::size_t> cj = column.count("j") ? std::optional(column["j"]) : std::nullopt;
  std::size_t kept = 0;  // the row the last one kept was read from
  const auto n = spec.n();
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& row = rows[i];
    const std::string& at = where[i];
    RBHD_THROW_UNLESS(row.size() == header.size(), "dimension_mismatch",
                      source << ": " << at << " has " << row.size() << " fields, the header " << header.size());
    const double t = number(row[ct], source + ": " + at, "t");
    RBHD_THROW_UNLESS(r.t.empty() || t >= r.t.back(), "parse_error",
                      source << ": " << at << ", column 't': t = " << row[ct] << " is before the previous row's t = " << r.t.back()
                             << " (rows must be in increasing t)");
    State<double> x{Vec<double>(n), Vec<double>(n)};
    for (Eigen::Index j = 0; j < n; ++j) {
      const auto u = static_cast<std::size_t>(j);
      x.q[j] = number(row[cq[u]], source + ": " + at, "q_" + spec.coordinates[u]);
      x.qd[j] = number(row[cqd[u]], source + ": " + at, "qd_" + spec.coordinates[u]);
    }
    std::vector<std::optional<double>> lambda(spec.K.size());
    for (std::size_t k = 0; k < spec.K.size(); ++k) {
      if (!cl[k] || row[*cl[k]].find_first_not_of(" \t") == std::string::npos) continue;
      lambda[k] = number(row[*cl[k]], source + ": " + at, "lambda_" + spec.K[k].name);
    }
    Vec<double> u(static_cast<Eigen::Index>(cu.size()));
    for (std::size_t j = 0; j < cu.size(); ++j) u[static_cast<Eigen::Index>(j)] = number(row[cu[j]], source + ": " + at, "u_" + spec.inputs[j]);
    const Mode I = cmode ? mode_cell(spec.K, row[*cmode], source + ": " + at) : Mode();
    const std::size_t j = cj ? count_cell(row[*cj], source + ": " + at) : 0;
    if (!r.t.empty() && t == r.t.back() && repeats(rows[kept], row, numbers, texts, relative)) continue;
    kept = i;
    if (!cu.empty()) r.u.push_back(std::move(u));
    if (cmode) r.mode.push_back(I);
    if (cj) r.j.push_back(j);
    r.t.push_back(t);
    r.x.push_back(std::move(x));
    r.lambda.push_back(std::move(lambda));
    r.where.push_back(at);
  }
  RBHD_THROW_UNLESS(r.size() >= 2, "dimension_mismatch",
                    source << ": a trajectory needs at least two rows, it has " << r.size() << " once the " << rows.size() - r.size()
                           << " that repeat the row before them are read as one with it");
  return r;
}

Vec<double> candidate_input(const CandidateTrajectory& c, double t) {
  RBHD_DEMAND(!c.u.empty() && c.u.size() == c.t.size());
  if (!(t > c.t.front())) return c.u.front();
  // the first row after t; the segment [t[b-1], t[b]) holds t, and at a jump written twice the later row counts
  const auto b = static_cast<std::size_t>(std::upper_bound(c.t.begin(), c.t.end(), t) - c.t.begin());
  if (b == c.t.size()) return c.u.back();
  const std::size_t a = b - 1;
  const double s = (t - c.t[a]) / (c.t[b] - c.t[a]);
  return (1 - s) * c.u[a] + s * c.u[b];
}

CandidateTrajectory read_candidate_csv(const ModelSpec& spec, const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  RBHD_THROW_UNLESS(in, "parse_error", "cannot read the candidate '" << path << "'");
  std::vector<std::size_t> lines;
  auto records = read_csv_records(in, path, &lines);
  RBHD_THROW_UNLESS(!records.empty(), "parse_error", path << ": empty file (a header line and rows are needed)");
  std::vector<std::string> header = std::move(records.front());
  if (!header.empty() && header[0].rfind("\xEF\xBB\xBF", 0) == 0) header[0].erase(0, 3);  // a UTF-8 byte order mark
  records.erase(records.begin());
  std::vector<std::string> where;
  for (std::size_t i = 0; i < records.size(); ++i)
    where.push_back("row " + std::to_string(i + 1) + " (line " + std::to_string(lines[i + 1]) + ")");
  return candidate_from_cells(spec, header, records, path, where);
}

}  // namespace rbhd
