// rbhd — the registry of operations (docs/architecture.md §4): every op of the protocol
// (docs/protocol.md §4) declared once, with its name, what it answers, whether "auto" means rational
// for it, the positional arguments of its Python method and its request fields. The oracle checks
// requests and dispatches by it, the command line lists its commands and the Python module makes its
// methods from it; each front end then switches on Op, never on the op's name.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>

namespace rbhd {

/// The ops, in the order the command line lists them (`rbhd --help`).
enum class Op : std::uint8_t { modes, transitions, check, achievable, domain, flow, guard, reset, simulate, compare };

/// What a request field carries (docs/protocol.md §4.1).
enum class FieldType : std::uint8_t {
  boolean,  ///< true or false
  integer,  ///< a JSON integer
  number,   ///< a number, or its text, read exactly by the request's scalar ("1/3", "1e-12")
  numbers,  ///< an array of numbers: a vector indexed by coordinates (q, qd) or inputs (u)
  mode,     ///< an array of constraint names, [] the empty mode
  slip,     ///< an object {tangential constraint's name: +1 or -1}
  text,     ///< a string
  names,    ///< an array of strings
  rows,     ///< an array of arrays of numbers
  any,      ///< any JSON value ("id")
};

/// The tag of a field type as the help texts and rbhd.operations() write it ("numbers", "mode", …).
std::string_view type_name(FieldType type);

/// A request field: its name in the JSON object (and as a Python keyword), what it carries, and
/// what it means for the op, in one sentence.
struct Field {
  std::string_view name;
  FieldType type;
  std::string_view help;
};

/// A positional argument of the op's Python method (the op's required fields): its Python name and
/// the field it fills (`frm` fills `from`, a Python keyword).
struct Positional {
  std::string_view name;
  std::string_view field;
};

struct Operation {
  Op op;
  std::string_view name;
  /// One paragraph: what the op answers, in the chapter's terms (the command's description).
  std::string_view summary;
  /// A command line that asks it of an example model.
  std::string_view example;
  /// The answer's main fields, for help texts (docs/protocol.md §4.1 lists them all).
  std::string_view answer;
  /// A set-valued op, exact for a polyhedral model: "scalar": "auto" is rational for it there, double
  /// otherwise (docs/protocol.md §2). Its answer lists the set under the op's own name.
  bool set_valued;
  /// The op may run long (a search, an integration): the Python module releases the GIL during it.
  bool long_running;
  std::span<const Positional> positional;
  /// The fields it reads besides those of every request (envelope_fields): a request with any other
  /// field is a usage error, which names this list in this order.
  std::span<const Field> fields;

  /// The field of that name, or nullptr if the op does not read it.
  const Field* field(std::string_view name) const;
  bool reads(std::string_view name) const { return field(name) != nullptr; }
  /// The summary and the example, as `rbhd --help` shows them.
  std::string description() const;
};

/// Every op, in the order of Op.
std::span<const Operation> operations();
const Operation& operation(Op op);
/// The op of that name, or nullptr.
const Operation* find_operation(std::string_view name);
/// The ops' names, ", "-separated (the unknown_op message).
std::string operation_names();
/// The fields every request may carry: "op", "id" and "scalar" (docs/protocol.md §4.1).
std::span<const Field> envelope_fields();

}  // namespace rbhd
