// rbhd — the constraint set K = K_n ∪ K_t, the map α, and modes I ⊆ K (chapter §1; docs/conventions.md §1).
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace rbhd {

enum class Kind { normal, tangential };

/// One constraint of K. A normal k has a gap a_k(q) ≥ 0 and α(k) = k; a tangential i has only a
/// velocity row A_i(q), the normal α(i) it belongs to, and a friction coefficient (kept by the model).
struct Constraint {
  std::string name;
  Kind kind = Kind::normal;
  std::size_t alpha = 0;  ///< index of α(i) in K
};

/// The indices of a mode in declaration order, held in a fixed array (|K| ≤ 64), so that iterating
/// over a mode allocates nothing; converts to a std::vector where one is kept.
class ModeIndices {
 public:
  explicit ModeIndices(std::uint64_t bits) {
    for (std::uint64_t b = bits; b != 0; b &= b - 1) items_[size_++] = static_cast<std::size_t>(__builtin_ctzll(b));
  }
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  const std::size_t* begin() const { return items_.data(); }
  const std::size_t* end() const { return items_.data() + size_; }
  std::size_t operator[](std::size_t i) const { return items_[i]; }
  std::size_t back() const { return items_[size_ - 1]; }
  operator std::vector<std::size_t>() const { return {begin(), end()}; }
  friend bool operator<(const ModeIndices& a, const ModeIndices& b) {
    return std::lexicographical_compare(a.begin(), a.end(), b.begin(), b.end());
  }

 private:
  std::array<std::size_t, 64> items_{};
  std::size_t size_ = 0;
};

/// A mode I ⊆ K as a bit set over K's declaration order (|K| ≤ 64).
class Mode {
 public:
  constexpr Mode() = default;
  constexpr explicit Mode(std::uint64_t bits) : bits_(bits) {}
  static Mode of(std::initializer_list<std::size_t> indices) {
    Mode m;
    for (auto i : indices) m = m.with(i);
    return m;
  }
  constexpr std::uint64_t bits() const { return bits_; }
  constexpr bool contains(std::size_t i) const { return (bits_ >> i) & 1u; }
  constexpr Mode with(std::size_t i) const { return Mode(bits_ | (std::uint64_t{1} << i)); }
  constexpr Mode without(std::size_t i) const { return Mode(bits_ & ~(std::uint64_t{1} << i)); }
  constexpr Mode operator|(Mode o) const { return Mode(bits_ | o.bits_); }
  constexpr Mode operator&(Mode o) const { return Mode(bits_ & o.bits_); }
  constexpr Mode minus(Mode o) const { return Mode(bits_ & ~o.bits_); }
  constexpr bool subset_of(Mode o) const { return (bits_ & ~o.bits_) == 0; }
  constexpr bool empty() const { return bits_ == 0; }
  int size() const { return __builtin_popcountll(bits_); }
  /// Indices in declaration order.
  ModeIndices indices() const { return ModeIndices(bits_); }
  friend constexpr bool operator==(Mode, Mode) = default;
  friend constexpr auto operator<=>(Mode a, Mode b) { return a.bits_ <=> b.bits_; }

 private:
  std::uint64_t bits_ = 0;
};

/// Calls f(J) for every subset J of `of`, in increasing order of bits.
template <class F> void for_each_subset(Mode of, F&& f) {
  std::uint64_t s = 0;
  do {
    f(Mode(s));
    s = (s - of.bits()) & of.bits();
  } while (s != 0);
}

/// The ordered constraint set K (its order is the order of rows in A and of entries in λ).
class ConstraintSet {
 public:
  /// Adds a normal constraint; returns its index. Throws model_invalid on a repeated name.
  std::size_t add_normal(const std::string& name);
  /// Adds a tangential constraint of the normal named `normal`; throws model_invalid if unknown.
  std::size_t add_tangential(const std::string& name, const std::string& normal);

  std::size_t size() const { return items_.size(); }
  const Constraint& operator[](std::size_t i) const { return items_[i]; }
  bool is_normal(std::size_t i) const { return items_[i].kind == Kind::normal; }
  std::size_t alpha(std::size_t i) const { return items_[i].alpha; }
  /// Index of the constraint named `name`; throws Error("unknown_constraint").
  std::size_t index(const std::string& name) const;

  Mode all() const { return Mode(size() == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << size()) - 1); }
  Mode normals() const { return normals_; }                     ///< K_n
  Mode tangentials() const { return all().minus(normals_); }   ///< K_t
  /// α(I), the set of normals of I.
  Mode alpha(Mode I) const;
  /// α(I) ⊆ I (chapter eq. 1, "corresponding normals").
  bool alpha_closed(Mode I) const { return alpha(I).subset_of(I); }
  /// {i ∈ K : α(i) ∈ N} — every constraint whose normal is in N.
  Mode over_normals(Mode N) const;

  /// The chapter's label when every name is one character and none is "0": names concatenated in
  /// declaration order ("12"), the empty mode "0"; otherwise the set in braces: "{BL,BLt}", "{}".
  std::string label(Mode I) const;
  /// Names of I in declaration order.
  std::vector<std::string> names(Mode I) const;
  /// The mode with these names; "0"/"{}" or an empty list is the empty mode.
  Mode mode(const std::vector<std::string>& names) const;

 private:
  std::vector<Constraint> items_;
  Mode normals_;  ///< K_n, kept as constraints are added (the guard asks for it many times)
};

}  // namespace rbhd
