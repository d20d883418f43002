// rbhd — the frame of a fixed surface, for a contact given by a point of a body (docs/model-format.md
// §9.1): the surface {x : n·x + offset = 0}, its unit normal ν = n/|n| and an orthonormal basis of its
// tangent plane, in any scalar. With it the contact's gap is the signed distance ν·p + offset/|n| and
// its tangential rows are τ_rᵀ ∂p/∂q (chapter §1: A_i qd is the sliding velocity along τ_r).
#pragma once

#include "rbhd/core/error.hpp"
#include "rbhd/core/scalar.hpp"

#include <cmath>
#include <string>
#include <vector>

namespace rbhd {

template <class S> struct SurfaceFrame {
  std::vector<S> normal;                 ///< ν = n/|n|
  std::vector<std::vector<S>> tangents;  ///< 2-D: τ; 3-D: τ₁, τ₂ (orthonormal, ⊥ ν)
  S offset;                              ///< offset/|n|, so that ν·p + offset is the signed distance
};

/// √x of x ≥ 0. In rational it is exact when x is the square of a rational, else
/// Error("not_exact", "<where>: <what> = √x is not rational …").
template <class S> S square_root(const S& x, const std::string& where, const std::string& what) {
  if constexpr (ScalarTraits<S>::is_exact) {
    using boost::multiprecision::cpp_int;
    const cpp_int p = numerator(x), q = denominator(x);
    const cpp_int rp = boost::multiprecision::sqrt(p), rq = boost::multiprecision::sqrt(q);
    RBHD_THROW_UNLESS(rp * rp == p && rq * rq == q, "not_exact",
                      where << ": " << what << " = √(" << to_string(x) << ") is not rational, so the unit normal is not exact "
                            << "(use --scalar double, mp50 or mp100, or a normal of rational length such as (3, 4) or (1, 2, 2))");
    return S(rp) / S(rq);
  } else {
    using std::sqrt;
    return S(sqrt(x));
  }
}

/// The frame of the surface n·x + offset = 0, n with 2 or 3 entries, not zero:
///   2-D: ν = n/|n|, τ = (ν₂, −ν₁) (ν turned clockwise: the floor (0, 1) has τ = (1, 0));
///   3-D: ν = n/|n| and, with the Householder reflection H = I − 2 v vᵀ/(vᵀ v), v = e_a − ν, which
///        swaps e_a and ν, τ₁ = H e_b, τ₂ = H e_c for the other two axes b < c. H is orthogonal, so
///        (τ₁, τ₂) is an orthonormal basis of the tangent plane. The model file takes for a the first
///        axis along which n_a is least (signed), so vᵀ v = 2(1 − ν_a) ≥ 2(1 − 1/√3): the floor
///        (0, 1, 0) has τ₁ = (1, 0, 0), τ₂ = (0, 0, 1); the wall (1, 0, 0) has τ₁ = (0, 1, 0), τ₂ = (0, 0, 1).
/// Exact in rational whenever |n| is rational (H is then rational). Errors name `where`.
template <class S> SurfaceFrame<S> surface_frame(const std::vector<S>& n, const S& offset, std::size_t axis, const std::string& where) {
  S nn(0);
  for (const S& x : n) nn += x * x;
  RBHD_THROW_UNLESS(nn != S(0), "model_invalid", where << ": the normal is zero");
  const S length = square_root(nn, where, "|n|");
  SurfaceFrame<S> f{{}, {}, S(offset / length)};
  for (const S& x : n) f.normal.push_back(S(x / length));
  const std::vector<S>& nu = f.normal;
  if (n.size() == 2) {
    f.tangents.push_back({nu[1], S(-nu[0])});
    return f;
  }
  RBHD_DEMAND(n.size() == 3 && axis < 3);
  std::vector<S> v(3);
  S vv(0);
  for (std::size_t i = 0; i < 3; ++i) v[i] = S(S(i == axis ? 1 : 0) - nu[i]), vv += v[i] * v[i];
  for (std::size_t b = 0; b < 3; ++b) {
    if (b == axis) continue;
    const S c = S(S(2) * v[b] / vv);
    std::vector<S> t(3);
    for (std::size_t i = 0; i < 3; ++i) t[i] = S(S(i == b ? 1 : 0) - c * v[i]);
    f.tangents.push_back(std::move(t));
  }
  return f;
}

}  // namespace rbhd
