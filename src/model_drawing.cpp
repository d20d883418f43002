// Reading the drawing of a model file (docs/model-format.md §14): points, segments and polygons
// whose vertices are pairs of expressions in the coordinates and parameters.
#include "model_reader.hpp"

namespace rbhd::model_file_detail {

void Reader::drawing(const json& d) {
  if (!d.is_object()) fail("model_invalid", "drawing", "must be an object {\"points\", \"segments\", \"polygons\"}");
  only(d, "drawing", {"points", "segments", "polygons", "comment"});
  const auto vertex = [&](const json& v, const std::string& field) {
    const std::vector<Expression> p = point(v, field, 2);
    return Drawing::Vertex{p[0], p[1]};
  };
  // The list `key`, each element read by `element(item, field)`.
  const auto list = [&](const char* key, auto&& element) {
    if (!d.contains(key)) return;
    const std::string field = std::string("drawing.") + key;
    if (!d[key].is_array()) fail("model_invalid", field, "must be an array");
    for (std::size_t i = 0; i < d[key].size(); ++i) element(d[key][i], field + "[" + std::to_string(i) + "]");
  };
  list("points", [&](const json& p, const std::string& field) { spec_.drawing.points.push_back(vertex(p, field)); });
  list("segments", [&](const json& s, const std::string& field) {
    if (!s.is_array() || s.size() != 2) fail("dimension_mismatch", field, "a segment has 2 vertices [[x, y], [x, y]]");
    spec_.drawing.segments.push_back({vertex(s[0], field + "[0]"), vertex(s[1], field + "[1]")});
  });
  list("polygons", [&](const json& p, const std::string& field) {
    if (!p.is_array() || p.size() < 3) fail("dimension_mismatch", field, "a polygon has at least 3 vertices [[x, y], …]");
    std::vector<Drawing::Vertex> polygon;
    for (std::size_t i = 0; i < p.size(); ++i) polygon.push_back(vertex(p[i], field + "[" + std::to_string(i) + "]"));
    spec_.drawing.polygons.push_back(std::move(polygon));
  });
}

}  // namespace rbhd::model_file_detail
