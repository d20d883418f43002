// rbhd — the figures a learner draws of a guard at a corner (`rbhd figure`, docs/protocol.md §3):
// for a planar polyhedral model, the plane of pre-event velocities qd⁻ (or, at rest, of inputs u)
// cut into the cones on which the guard (5)–(8) gives one answer, and the SVG of that partition.
#pragma once

#include "rbhd/io/model_file.hpp"
#include "rbhd/io/oracle.hpp"

#include <nlohmann/json.hpp>

#include <ostream>

namespace rbhd {

/// The partition of a plane by the guard of mode I at configuration q (docs/conventions.md §5),
/// exact in rational. `request`: {"kind": "velocity" | "input", "mode": [names], "q": [2 numbers],
/// "u": [p numbers] (velocity; default 0), "t"}.
///
/// - "velocity": the plane of qd⁻ at q under u. Only qd⁻ in D_I (A_I qd⁻ = 0, (3)) are states of
///   the guard, so for a non-empty I the answer holds the rays of ker A_I (or only qd⁻ = 0).
/// - "input": the plane of u at q with qd = 0 (at rest; the non-impulsive case, scope (7)). The
///   force is f = Y₀ + G u, so the regions are cones about the input u₀ = −G⁻¹ Y₀ where f = 0.
///
/// For a polyhedral model every quantity a guard tests, the impulse P̂_J and qd⁺ (9) or the force
/// λ_J and q̈ (4), is linear in x = qd⁻ (resp. x = M⁻¹ f), so each condition of (5) changes sign only
/// on a line through the apex. The boundaries are those lines, computed from A, M, G and μ for every
/// candidate (J, s) of the touching rows, with the lines A_i x = 0 (the case and the scope, (6), (7))
/// and the axes (so every open cone between consecutive rays is narrower than π). On an open cone no
/// condition changes sign, so the guard's answer is constant there: it is asked (the oracle's guard, in
/// rational) at the cone's interior direction a + b and checked at 3a + b and a + 3b; on each ray at
/// its direction; and at the apex. Consecutive cones with the same answer, and the rays between them
/// that also have it, are merged.
///
/// The answer: {"kind", "mode", "q", "u", "t", "touching", "apex", "plane" (axis names), "domain"
/// ("plane", "line" or "point": what of the plane is in D_I), "normals": [{"constraint", "direction"}]
/// (the row A_k, resp. A_k M⁻¹ G, of each touching normal, in the plane), "answers": [{"case",
/// "scope", "admissible": [{"mode", "slip"}], "stays", "next", "outlet"}] (each distinct answer once),
/// "items": [{"type": "ray" | "cone", "direction" (ray) or "from", "to" (cone, counter-clockwise),
/// "sample", "answer" (its index in "answers"), "checked" (samples asked), "constant" (they agree)}]
/// in counter-clockwise order, and "origin": {"answer"} (the apex)}. Directions are primitive
/// integer vectors, as strings.
///
/// Throws not_supported when the model is not planar (n ≠ 2), not polyhedral, or (input) has not two
/// inputs with G invertible; the guard's own errors (state_not_in_domain, …) with its message.
nlohmann::json figure(Oracle& oracle, const nlohmann::json& request);

/// The SVG of a figure() answer: each region filled in the colour of its answer and labelled with the
/// modes the guard admits, in the chapter's notation; the boundary rays in the colour of their own
/// answer, the apex, the constraint normals of the touching walls, and a legend naming each answer's
/// guards G_{I,J} and the chapter's equations they come from.
void write_figure_svg(std::ostream& out, const nlohmann::json& figure, const ModelSpec& spec);

}  // namespace rbhd
