// rbhd — another simulator's trajectory, the candidate of `rbhd compare` (docs/protocol.md §3 compare):
// rows (t, q, qd) in the coordinates of a model, with optional contact forces λ per constraint.
//
// Read from CSV (RFC 4180: a quoted field may hold commas, quotes as "" and line breaks) with a header
// naming the columns t, q_<coordinate>…, qd_<coordinate>… and optionally lambda_<constraint>… and
// u_<input>… (the input the candidate ran with, per row: every input of the model or none), mode (its
// contact mode per row, the label rbhd writes: "0", "12", "{BL,BLt}") and j (its arc per row); any other
// column is ignored, so `rbhd simulate --csv` output is a candidate. Rows are in non-decreasing t (two
// rows at one t are a jump: the state before and after an event). A row that repeats the row before it —
// the same t, and its q_, qd_, lambda_ and u_ equal to the digits their cells are written with, its j and
// mode columns (where given) the same text — is a sampler's duplicate, not an event: it is read as one row.
#pragma once

#include "rbhd/io/model_file.hpp"
#include "rbhd/model/model.hpp"

#include <istream>
#include <optional>
#include <string>
#include <vector>

namespace rbhd {

struct CandidateTrajectory {
  std::string source;                 ///< the file (or "rows"), for messages
  std::vector<double> t;
  std::vector<State<double>> x;
  /// Per row, per constraint of K: the candidate's λ_k, absent when there is no column or the cell is empty.
  std::vector<std::vector<std::optional<double>>> lambda;
  bool has_lambda = false;            ///< some lambda_ column was given
  /// Per row: the candidate's input u (the u_<input> columns); empty when it gives none.
  std::vector<Vec<double>> u;
  /// Per row: the candidate's own contact mode (its mode column); empty when it has none.
  std::vector<Mode> mode;
  /// Per row: the candidate's arc (its j column, a count of its events); empty when it has none.
  std::vector<std::size_t> j;
  /// The relative precision of its number cells: one unit in the p-th significant digit, p the most
  /// significant digits a number cell has (at least 4 roundings of a double).
  double precision = 0;
  std::vector<std::string> where;     ///< per row: "row 3 (line 4)", for messages
  std::size_t size() const { return t.size(); }
};

/// The records of an RFC 4180 text: fields, quotes removed; `lines[r]` is the line record r starts on.
/// Errors: parse_error (a quote that does not close, text after a closing quote).
std::vector<std::vector<std::string>> read_csv_records(std::istream& in, const std::string& source, std::vector<std::size_t>* lines = nullptr);

/// The candidate from a header and its rows of cells (text). Errors name the row and the column:
/// dimension_mismatch (a missing t/q_/qd_ column, a row of the wrong length, fewer than two rows, some
/// but not all u_ columns, a u_ column that names no input of the model),
/// not_a_number (a cell that is not a finite number, a j cell that is not a count), parse_error (t
/// decreasing), unknown_constraint (a mode cell naming no constraint of the model), not_a_mode (a mode
/// cell holding a tangential row without its normal). A row that repeats the one
/// before it (the file's head) is read as one with it; "equal to the digits written": within one unit in
/// the p-th significant digit of the larger, p the most significant digits a number cell of the candidate
/// has (6 for C's %g, 17 for a double written to round trip; at least 4 roundings of a double).
CandidateTrajectory candidate_from_cells(const ModelSpec& spec, const std::vector<std::string>& header,
                                         const std::vector<std::vector<std::string>>& rows, const std::string& source,
                                         const std::vector<std::string>& where);

/// The candidate's input at time t: piecewise linear between its rows, constant before the first and
/// after the last; at a t written twice (a jump) the later row's. Requires !c.u.empty().
Vec<double> candidate_input(const CandidateTrajectory& c, double t);

/// The candidate from a CSV file (read_csv_records, then candidate_from_cells).
CandidateTrajectory read_candidate_csv(const ModelSpec& spec, const std::string& path);

/// A CSV field as RFC 4180 writes it: quoted (quotes doubled) when it holds a comma, a quote or a line break.
std::string csv_field(const std::string& s);

}  // namespace rbhd
