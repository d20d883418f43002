// rbhd — the modes 𝒥 (chapter eq. 1); the transitions Γ (eq. 2) are rbhd/hybrid/transitions.hpp.
#pragma once

#include "rbhd/model/polyhedral.hpp"

#include <optional>
#include <vector>

namespace rbhd {

template <class S> struct ModeWitness {
  Mode mode;
  Vec<S> q;  ///< a configuration with a_{I_n}(q) = 0 and a_{K_n}(q) ≥ 0, > 0 off I_n where possible
};

/// Why a set of normals N can never touch at once: a Farkas certificate y over K_n with y_k ≥ 0 off N,
/// Σ_k y_k c_k = 0 and Σ_k y_k d_k = −1, so Σ_k y_k a_k(q) = −1 for every q — impossible when a_N = 0
/// and the other gaps are ≥ 0.
template <class S> struct ModeExclusion {
  Mode normals;    ///< a minimal infeasible set N (every mode containing it is excluded)
  Vec<S> farkas;   ///< y, one entry per constraint of K (0 for tangential rows)
};

template <class S> struct ModeSet {
  std::vector<ModeWitness<S>> modes;  ///< by size, then lexicographically by indices (the chapter's order)
  std::vector<ModeExclusion<S>> excluded;  ///< the minimal infeasible normal sets, each with its certificate
  bool exact = false;                 ///< decided in exact arithmetic
  std::optional<std::size_t> find(Mode I) const {
    for (std::size_t i = 0; i < modes.size(); ++i)
      if (modes[i].mode == I) return i;
    return std::nullopt;
  }
  bool contains(Mode I) const { return find(I).has_value(); }
  std::vector<Mode> list() const {
    std::vector<Mode> r;
    for (const auto& m : modes) r.push_back(m.mode);
    return r;
  }
};

/// 𝒥 = {I ⊆ K : α(I) ⊆ I, ∃q: a_{I_n}(q) = 0, a_{K_n}(q) ≥ 0} (eq. 1). For affine gaps each normal set
/// is one LP (rbhd/solve/lp.hpp): exact in rational, with a witness q per mode and a Farkas
/// certificate per minimal excluded normal set. Supersets of an infeasible set are infeasible too.
template <class S> ModeSet<S> modes(const PolyhedralModel<S>& m);

/// The same set by trying every normal set in increasing order of bits (the reference of the tests;
/// `modes` extends only realisable sets, proofs/modes_subsets.md, and gives the identical answer).
template <class S> ModeSet<S> modes_by_enumeration(const PolyhedralModel<S>& m);

/// The chapter's order of modes: by size, then lexicographically by constraint indices.
inline bool chapter_order(Mode a, Mode b) {
  if (a.size() != b.size()) return a.size() < b.size();
  return a.indices() < b.indices();
}

}  // namespace rbhd
