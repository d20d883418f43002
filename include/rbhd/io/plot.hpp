// rbhd — files drawn from a `simulate` answer (docs/protocol.md §3 `--csv`, `--svg`): the answer object
// of the JSON-lines op with "trajectory": true (dense output points {t, j, mode, q, qd, lambda, gaps}).
#pragma once

#include "rbhd/io/model_file.hpp"

#include <nlohmann/json.hpp>

#include <ostream>

namespace rbhd {

/// One row per dense output point: t, j, mode, q_<coordinate>…, qd_<coordinate>…, lambda_<constraint>…
/// (empty when the constraint is not in the mode), gap_<constraint>….
void write_csv(std::ostream& out, const nlohmann::json& simulation, const ModelSpec& spec);

/// A self-contained SVG: for models with two coordinates, the configuration region {q : a(q) ≥ 0}
/// with the path coloured by mode and the events marked; for every model, time plots of the gaps
/// and of the contact forces λ.
void write_svg(std::ostream& out, const nlohmann::json& simulation, const ModelSpec& spec);

/// The SVG of a `compare` answer with "trajectory": true: per coordinate and per gap against t, the
/// reference and the candidate overlaid, with the events marked.
void write_compare_svg(std::ostream& out, const nlohmann::json& comparison, const ModelSpec& spec);

}  // namespace rbhd
