#include "rbhd/core/constraints.hpp"

#include "rbhd/core/error.hpp"

namespace rbhd {

std::size_t ConstraintSet::add_normal(const std::string& name) {
  RBHD_THROW_UNLESS(!name.empty(), "model_invalid", "a constraint needs a non-empty name");
  for (const auto& c : items_)
    RBHD_THROW_UNLESS(c.name != name, "model_invalid", "constraint name '" << name << "' is repeated");
  RBHD_THROW_UNLESS(items_.size() < 64, "model_invalid", "at most 64 constraints are supported");
  items_.push_back({name, Kind::normal, items_.size()});
  normals_ = normals_.with(items_.size() - 1);
  return items_.size() - 1;
}

std::size_t ConstraintSet::add_tangential(const std::string& name, const std::string& normal) {
  std::size_t a = index(normal);
  RBHD_THROW_UNLESS(is_normal(a), "model_invalid",
                    "tangential constraint '" << name << "': tangent_of '" << normal << "' is not a normal constraint");
  std::size_t i = add_normal(name);
  items_[i].kind = Kind::tangential;
  items_[i].alpha = a;
  normals_ = normals_.without(i);
  return i;
}

std::size_t ConstraintSet::index(const std::string& name) const {
  for (std::size_t i = 0; i < items_.size(); ++i)
    if (items_[i].name == name) return i;
  RBHD_THROW_UNLESS(false, "unknown_constraint", "no constraint is named '" << name << "'");
}

Mode ConstraintSet::alpha(Mode I) const {
  Mode m;
  for (auto i : I.indices()) m = m.with(alpha(i));
  return m;
}

Mode ConstraintSet::over_normals(Mode N) const {
  Mode m;
  for (std::size_t i = 0; i < size(); ++i)
    if (N.contains(alpha(i))) m = m.with(i);
  return m;
}

std::string ConstraintSet::label(Mode I) const {
  bool chapter = true;  // the chapter's notation: one character per name, "0" free for the empty mode
  for (const auto& c : items_) chapter = chapter && c.name.size() == 1 && c.name != "0";
  std::string s;
  for (auto i : I.indices()) s += (!chapter && !s.empty() ? "," : "") + items_[i].name;
  if (chapter) return I.empty() ? "0" : s;
  return "{" + s + "}";
}

std::vector<std::string> ConstraintSet::names(Mode I) const {
  std::vector<std::string> r;
  for (auto i : I.indices()) r.push_back(items_[i].name);
  return r;
}

Mode ConstraintSet::mode(const std::vector<std::string>& names) const {
  bool zero_named = false;
  for (const auto& c : items_) zero_named = zero_named || c.name == "0";
  Mode m;
  for (const auto& n : names) {
    if (n == "{}" || (n == "0" && !zero_named)) continue;  // the empty mode's labels
    m = m.with(index(n));
  }
  return m;
}

}  // namespace rbhd
