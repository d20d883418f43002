// Reading the constraints of a model file (docs/model-format.md §8, §9, §9.1), in order: normals
// with a gap, tangential rows written by hand, and contacts given by a point of a body and a fixed
// surface, which add their normal and, with friction, their tangential rows (names `<name>_t` in
// 2-D, `<name>_t1`, `<name>_t2` in 3-D).
#include "model_reader.hpp"

#include <algorithm>

namespace rbhd::model_file_detail {

void Reader::constraints(const json& C) {
  const auto n = static_cast<std::size_t>(spec_.n());
  for (std::size_t k = 0; k < C.size(); ++k) {
    const std::string field = "constraints[" + std::to_string(k) + "]";
    const json& c = C[k];
    if (!c.is_object() || !c.contains("name") || !c["name"].is_string()) fail("model_invalid", field, "needs a \"name\"");
    const std::string name = c["name"].get<std::string>();
    if (c.contains("point") || c.contains("surface")) {
      point_contact(c, field, name);
      continue;
    }
    only(c, field, {"name", "gap", "tangent_of", "row", "friction", "comment"});
    spec_.from_point.emplace_back();
    if (c.contains("gap")) {
      if (c.contains("tangent_of") || c.contains("row")) fail("model_invalid", field, "a constraint is either normal (gap) or tangential (tangent_of, row)");
      try {
        spec_.K.add_normal(name);
      } catch (const Error& e) {
        fail(e.code(), field, e.what());
      }
      spec_.gap.push_back(configuration(c["gap"], field + ".gap"));
      spec_.row.emplace_back();
      spec_.friction.push_back(expression(json("0"), field));
      continue;
    }
    if (!c.contains("tangent_of") || !c["tangent_of"].is_string() || !c.contains("row"))
      fail("model_invalid", field, "needs \"gap\" (normal), \"tangent_of\" and \"row\" (tangential), or \"point\" and \"surface\" (a contact from a point)");
    try {
      spec_.K.add_tangential(name, c["tangent_of"].get<std::string>());
    } catch (const Error& e) {
      fail(e.code(), field + ".tangent_of", e.what());
    }
    const json& r = c["row"];
    if (!r.is_array() || r.size() != n) fail("dimension_mismatch", field + ".row", "must have " + std::to_string(n) + " entries");
    spec_.gap.push_back(expression(json("0"), field));
    spec_.row.emplace_back();
    for (std::size_t j = 0; j < n; ++j) spec_.row.back().push_back(configuration(r[j], field + ".row[" + std::to_string(j) + "]"));
    spec_.friction.push_back(constant(c.value("friction", json("0")), field + ".friction"));
    range(spec_.friction.back(), field + ".friction", "friction '" + spec_.friction.back().text() + "' of constraint \"" + name + "\"", true);
  }
}

void Reader::point_contact(const json& c, const std::string& field, const std::string& name) {
  if (c.contains("gap") || c.contains("tangent_of") || c.contains("row"))
    fail("model_invalid", field, "a constraint is a normal (gap), a tangential row (tangent_of, row) or a contact from a point (point, surface), not two of them");
  only(c, field, {"name", "point", "surface", "friction", "comment"});
  if (!c.contains("point")) fail("model_invalid", field + ".point", "is required with \"surface\": the point of the body that touches it");
  if (!c.contains("surface") || !c["surface"].is_object())
    fail("model_invalid", field + ".surface", "is required with \"point\", an object {\"normal\": [...], \"offset\": ...}");
  PointContact p;
  p.field = field;
  p.point = point(c["point"], field + ".point", 0);
  const std::size_t d = p.point.size();
  const json& s = c["surface"];
  only(s, field + ".surface", {"normal", "offset", "comment"});
  if (!s.contains("normal")) fail("model_invalid", field + ".surface.normal", "is required");
  if (!s["normal"].is_array() || s["normal"].size() != d)
    fail("dimension_mismatch", field + ".surface.normal", "must have " + std::to_string(d) + " entries, as the point has");
  for (std::size_t i = 0; i < d; ++i) {
    const std::string entry = field + ".surface.normal[" + std::to_string(i) + "]";
    p.normal.push_back(constant(s["normal"][i], entry));
    range(p.normal.back(), entry, "normal entry '" + p.normal.back().text() + "' of contact \"" + name + "\"", false);
  }
  p.offset = constant(s.value("offset", json("0")), field + ".surface.offset");
  range(p.offset, field + ".surface.offset", "offset '" + p.offset.text() + "' of contact \"" + name + "\"", false);
  // The normal's value (in mp50, whatever the functions): it must not be zero, and in 3-D it names
  // the axis of the tangent basis once for every scalar (rbhd/model/surface.hpp). Entries that are
  // not finite are out of range (above): the model is refused at the end of read().
  std::vector<mp50> v;
  for (const auto& e : p.normal) v.push_back(e.evaluate<mp50>(constants<mp50>()));
  const bool finite = std::none_of(v.begin(), v.end(), [](const mp50& x) { return is_not_finite(x); });
  if (finite && std::all_of(v.begin(), v.end(), [](const mp50& x) { return x == 0; }))
    fail("model_invalid", field + ".surface.normal", "is zero");
  if (finite) p.axis = static_cast<std::size_t>(std::min_element(v.begin(), v.end()) - v.begin());

  const std::size_t contact = spec_.point_contacts.size();
  const auto add = [&](const std::string& constraint, std::size_t tangent, const Expression& mu) {
    try {
      tangent ? spec_.K.add_tangential(constraint, name) : spec_.K.add_normal(constraint);
    } catch (const Error& e) {
      fail(e.code(), field, e.what());
    }
    spec_.gap.push_back(expression(json("0"), field));
    spec_.row.emplace_back();
    spec_.friction.push_back(mu);
    spec_.from_point.push_back(FromPoint{contact, tangent});
  };
  add(name, 0, expression(json("0"), field));
  if (c.contains("friction")) {
    const Expression mu = constant(c["friction"], field + ".friction");
    range(mu, field + ".friction", "friction '" + mu.text() + "' of contact \"" + name + "\"", true);
    if (d == 2) add(name + "_t", 1, mu);
    else add(name + "_t1", 1, mu), add(name + "_t2", 2, mu);
  }
  spec_.point_contacts.push_back(std::move(p));
}

}  // namespace rbhd::model_file_detail
