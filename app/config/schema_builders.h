// The builders of the parameter table (app/config/schema_table.cpp): one function per kind of
// key (quantity with a unit, integer, flag, choice, text) and the intervals of allowed values.
// Private to app/config/.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include "app/config/config_schema.h"
#include "app/config/units.h"

namespace rockfrac::app::schema_builders {

// Accessor of one member of ScenarioConfig, usable on const and non-const configs.
#define FIELD(path) \
  [](auto& c) -> auto& { return c.path; }

inline Interval unbounded() { return {}; }
inline Interval closed(double lo, double hi) { return {lo, hi, false, false}; }
inline Interval left_open(double lo, double hi) { return {lo, hi, true, false}; }   // (lo, hi]
inline Interval right_open(double lo, double hi) { return {lo, hi, false, true}; }  // [lo, hi)
inline Interval open(double lo, double hi) { return {lo, hi, true, true}; }

inline Param base(std::string key, ParamType type, Reload reload, std::string provenance,
           std::string doc) {
  Param p;
  p.key = std::move(key);
  p.type = type;
  p.reload = reload;
  p.provenance = std::move(provenance);
  p.doc = std::move(doc);
  return p;
}

// A real number in `unit` ("" = dimensionless).
template <class Access>
Param quantity(std::string key, Access access, std::string unit, Interval range, Reload reload,
               std::string provenance, std::string doc) {
  Param p = base(std::move(key), ParamType::real, reload, std::move(provenance), std::move(doc));
  p.dimension = parse_unit(unit).dimension;
  p.unit = std::move(unit);
  p.range = range;
  p.get = [access](const ScenarioConfig& c) -> ParamValue { return access(c); };
  p.set = [access](ScenarioConfig& c, const ParamValue& v) { access(c) = std::get<double>(v); };
  return p;
}

template <class Access>
Param integer(std::string key, Access access, Interval range, Reload reload, std::string provenance,
              std::string doc, std::int64_t multiple_of = 1) {
  Param p = base(std::move(key), ParamType::integer, reload, std::move(provenance), std::move(doc));
  p.range = range;
  p.multiple_of = multiple_of;
  p.get = [access](const ScenarioConfig& c) -> ParamValue {
    return static_cast<std::int64_t>(access(c));
  };
  p.set = [access](ScenarioConfig& c, const ParamValue& v) {
    using Field = std::remove_reference_t<decltype(access(c))>;
    access(c) = static_cast<Field>(std::get<std::int64_t>(v));
  };
  return p;
}

template <class Access>
Param flag(std::string key, Access access, Reload reload, std::string provenance, std::string doc) {
  Param p = base(std::move(key), ParamType::boolean, reload, std::move(provenance), std::move(doc));
  p.get = [access](const ScenarioConfig& c) -> ParamValue { return static_cast<bool>(access(c)); };
  p.set = [access](ScenarioConfig& c, const ParamValue& v) { access(c) = std::get<bool>(v); };
  return p;
}

// A choice among named values of type T (an enum, or a mineral index).
template <class T, class Access>
Param choice(std::string key, Access access, std::vector<std::pair<std::string, T>> names,
             Reload reload, std::string provenance, std::string doc) {
  Param p = base(std::move(key), ParamType::choice, reload, std::move(provenance), std::move(doc));
  for (const auto& n : names) p.choices.push_back(n.first);
  p.get = [access, names](const ScenarioConfig& c) -> ParamValue {
    for (const auto& n : names)
      if (n.second == access(c)) return n.first;
    return std::string("?");
  };
  p.set = [access, names](ScenarioConfig& c, const ParamValue& v) {
    for (const auto& n : names)
      if (n.first == std::get<std::string>(v)) access(c) = n.second;
  };
  return p;
}

template <class Access>
Param text(std::string key, Access access, Reload reload, std::string provenance, std::string doc,
           std::function<std::string(const std::string&)> check = {}) {
  Param p = base(std::move(key), ParamType::text, reload, std::move(provenance), std::move(doc));
  p.get = [access](const ScenarioConfig& c) -> ParamValue { return access(c); };
  p.set = [access](ScenarioConfig& c, const ParamValue& v) {
    access(c) = std::get<std::string>(v);
  };
  p.check_text = std::move(check);
  return p;
}

}  // namespace rockfrac::app::schema_builders
