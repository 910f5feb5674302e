// The command-line parser of every rockfrac command (app/cli/cli.cpp's table of commands,
// `rockfrac material-point`, `rockfrac diff`): each command lists its options in a table (name,
// value placeholder, help) and this one parser splits argv by it and prints its --help.
//
// Syntax: --name VALUE or --name=VALUE for an option with a value, --name for a flag; -h is
// --help; an option may repeat (values() has every value, value() the last); anything not
// starting with '-' (and "-" itself) is an operand. Errors are UsageError with the message
// the command prints: "unknown option '--wacth'; did you mean '--watch'?", "--out needs a
// value: --out DIR", "--watch takes no value", "--jobs 0: expected a positive integer",
// "--increments zero: expected a number", "--tolerance 300: expected a number from 0 to 255".
#pragma once

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "engine/format.h"

namespace rockfrac {

struct OptionSpec {
  std::string name;   // "--out"
  std::string value;  // "DIR"; empty for a flag
  std::string help;
};

struct UsageError {
  std::string message;
};

// argv split by an option table.
struct ParsedArgs {
  std::vector<std::string> positionals;
  std::map<std::string, std::vector<std::string>> options;

  bool has(const std::string& name) const { return options.count(name) != 0; }
  std::optional<std::string> value(const std::string& name) const {
    const auto it = options.find(name);
    if (it == options.end()) return std::nullopt;
    return it->second.back();
  }
  std::vector<std::string> values(const std::string& name) const {
    const auto it = options.find(name);
    return it == options.end() ? std::vector<std::string>{} : it->second;
  }
};

// The likely meant name of a misspelt option, if any (app/ passes its nearest_name).
using NearestName = std::function<std::optional<std::string>(
    std::string_view name, const std::vector<std::string>& candidates)>;

namespace options_detail {

inline UsageError unknown_option(const std::string& name, const std::vector<OptionSpec>& specs,
                                 const NearestName& nearest) {
  std::vector<std::string> names;
  for (const OptionSpec& o : specs) names.push_back(o.name);
  std::string message = "unknown option '" + name + "'";
  if (nearest)
    if (const auto near = nearest(name, names)) message += "; did you mean '" + *near + "'?";
  return UsageError{message};
}

}  // namespace options_detail

// Splits argv (without the program and command words) by `specs`.
inline ParsedArgs parse_options(const std::vector<OptionSpec>& specs,
                                const std::vector<std::string>& argv,
                                const NearestName& nearest = {}) {
  ParsedArgs args;
  for (std::size_t i = 0; i < argv.size(); ++i) {
    const std::string& a = argv[i] == "-h" ? std::string("--help") : argv[i];
    if (a.size() < 2 || a.rfind("--", 0) != 0) {
      if (a.size() > 1 && a[0] == '-' && a != "-")
        throw UsageError{"unknown option '" + a + "' (options are spelled --name)"};
      args.positionals.push_back(a);
      continue;
    }
    const auto eq = a.find('=');
    const std::string name = a.substr(0, eq);
    const auto spec = std::find_if(specs.begin(), specs.end(),
                                   [&](const OptionSpec& o) { return o.name == name; });
    if (spec == specs.end()) throw options_detail::unknown_option(name, specs, nearest);
    if (spec->value.empty()) {
      if (eq != std::string::npos) throw UsageError{name + " takes no value"};
      args.options[name].push_back("");
    } else if (eq != std::string::npos) {
      args.options[name].push_back(a.substr(eq + 1));
    } else if (i + 1 < argv.size()) {
      args.options[name].push_back(argv[++i]);
    } else {
      throw UsageError{name + " needs a value: " + name + " " + spec->value};
    }
  }
  return args;
}

// "usage: rockfrac NAME OPERANDS [options]", the summary, the option table, the epilogue.
inline void print_command_help(std::ostream& out, const std::string& name,
                               const std::string& operands, const std::string& summary,
                               const std::vector<OptionSpec>& specs,
                               const std::string& epilogue = "") {
  out << "usage: rockfrac " << name << (operands.empty() ? "" : " " + operands)
      << (specs.empty() ? "" : " [options]") << "\n\n"
      << summary << "\n";
  if (!specs.empty()) {
    out << "\noptions:\n";
    for (const OptionSpec& o : specs) {
      std::string head = o.name + (o.value.empty() ? "" : " " + o.value);
      head.resize(std::max<std::size_t>(head.size() + 2, 22), ' ');
      out << "  " << head << o.help << "\n";
    }
  }
  if (!epilogue.empty()) out << "\n" << epilogue;
}

// The value of option `name` as a number (the whole text, locale-independent), in [lo, hi]
// when a range is given; `fallback` when the option is absent.
inline double real_option(const ParsedArgs& args, const std::string& name, double fallback,
                          std::optional<std::pair<double, double>> range = std::nullopt) {
  const auto text = args.value(name);
  if (!text) return fallback;
  double v = 0;
  const auto [end, ec] = std::from_chars(text->data(), text->data() + text->size(), v);
  const bool number = ec == std::errc() && end == text->data() + text->size();
  if (!number || (range && !(v >= range->first && v <= range->second)))
    throw UsageError{name + " " + *text + ": expected a number" +
                     (range ? " from " + format_number(range->first) + " to " +
                                  format_number(range->second)
                            : "")};
  return v;
}

// The value of option `name` as an integer >= 1; `fallback` when absent. Not a number:
// "expected a number"; a number but not such an integer: "expected a positive integer".
inline std::int64_t positive_integer_option(const ParsedArgs& args, const std::string& name,
                                            std::int64_t fallback) {
  const auto text = args.value(name);
  if (!text) return fallback;
  std::int64_t v = 0;
  const auto [end, ec] = std::from_chars(text->data(), text->data() + text->size(), v);
  if (ec == std::errc() && end == text->data() + text->size() && v >= 1) return v;
  real_option(args, name, 0.0);  // throws "expected a number" when it is not one
  throw UsageError{name + " " + *text + ": expected a positive integer"};
}

}  // namespace rockfrac
