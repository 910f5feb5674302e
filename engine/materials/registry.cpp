// The one list of constitutive models, by stable name (never by index).
#include <functional>
#include <stdexcept>
#include <string>

#include "engine/material.h"

namespace rockfrac {

std::shared_ptr<const Material> make_elastic_material(const MaterialInputs& in);
std::shared_ptr<const Material> make_utss_damage_material(const MaterialInputs& in);
std::shared_ptr<const Material> make_utss_tensile_damage_material(const MaterialInputs& in);

namespace {

struct Registration {
  const char* name;
  std::function<std::shared_ptr<const Material>(const MaterialInputs&)> make;
};

const std::vector<Registration>& registry() {
  static const std::vector<Registration> list = {
      {"elastic", make_elastic_material},
      {"utss_damage", make_utss_damage_material},
      {"utss_tensile_damage", make_utss_tensile_damage_material},
  };
  return list;
}

}  // namespace

std::vector<std::string> material_names() {
  std::vector<std::string> names;
  for (const auto& r : registry()) names.emplace_back(r.name);
  return names;
}

std::shared_ptr<const Material> make_material(std::string_view name, const MaterialInputs& in) {
  for (const auto& r : registry())
    if (name == r.name) return r.make(in);
  std::string known;
  for (const auto& r : registry()) known += (known.empty() ? "" : ", ") + std::string(r.name);
  throw std::invalid_argument("unknown material '" + std::string(name) + "' (known: " + known + ")");
}

}  // namespace rockfrac
