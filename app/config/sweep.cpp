#include "app/config/sweep.h"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <sstream>

namespace rockfrac::app {

namespace fs = std::filesystem;

namespace {

constexpr std::size_t max_runs = 10000;

struct Setting {
  std::string value;
  SourcePosition position;
  bool given = false;
};

struct FixedValue {
  const Param* param;
  ParamValue value;
  SourcePosition position;
};

struct Axis {
  const Param* param;
  std::vector<ParamValue> values;
  std::vector<SourcePosition> positions;
  SourcePosition position;
};

// Characters other than letters, digits, '_', '-' and '.' become '_' in run names.
std::string sanitise(const std::string& name) {
  std::string out = name;
  for (char& c : out)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.')) c = '_';
  return out;
}

// "1 value", "2 values"
std::string count_of(std::size_t n, const std::string& noun) {
  return std::to_string(n) + " " + noun + (n == 1 ? "" : "s");
}

class SweepLoader {
 public:
  SweepLoader(const fs::path& file, const std::vector<Override>& overrides)
      : file_(file), label_(file.string()), overrides_(overrides) {}

  SweepPlan load() {
    const auto entries = read_toml_file(file_, label_, {}, errors_);
    if (!entries) throw ConfigError(std::move(errors_));
    check_schema_version(*entries, label_, {}, errors_);
    for (const TomlEntry& e : *entries) classify(e);
    check_settings();
    if (!errors_.empty()) throw ConfigError(std::move(errors_));

    SweepPlan plan;
    plan.name = name_.given ? name_.value : file_.stem().string();
    plan.file = file_;
    plan.base = (file_.parent_path() / base_.value).lexically_normal();
    plan.zip = mode_.value == "zip";
    for (const Axis& a : axes_) plan.axes.push_back({a.param->key, a.values});
    const LoadedScenario base = load_base(plan.base);
    build_runs(plan, base);
    if (!errors_.empty()) throw ConfigError(std::move(errors_));
    return plan;
  }

 private:
  void error(SourcePosition p, std::string key, std::string message,
             std::vector<std::string> notes = {}) {
    errors_.push_back({label_, p, std::move(key), std::move(message), std::move(notes)});
  }

  void classify(const TomlEntry& e) {
    if (e.key == "schema_version" || is_empty_section(e)) return;
    if (e.key.rfind("set.", 0) == 0) return add_fixed(e, e.key.substr(4));
    if (e.key.rfind("vary.", 0) == 0) {
      ++vary_entries_;
      return add_axis(e, e.key.substr(5));
    }
    for (auto [key, setting] :
         {std::pair{"sweep.name", &name_}, std::pair{"sweep.base", &base_},
          std::pair{"sweep.mode", &mode_}, std::pair{"sweep.run_name", &run_name_}}) {
      if (e.key != key) continue;
      if (e.value.kind != TomlValue::Kind::string) {
        error(e.value.position, e.key,
              e.key + " = " + toml_value_text(e.value) + ": expected a string, got " +
                  toml_kind_name(e.value.kind));
      } else {
        *setting = {e.value.text, e.value.position, true};
      }
      return;
    }
    const std::vector<std::string> known = {"schema_version", "sweep.name", "sweep.base",
                                            "sweep.mode", "sweep.run_name"};
    if (e.key.size() > 200) return error(e.key_position, "", unknown_key_message(e.key));
    std::string message = "unknown key '" + e.key + "' in a sweep file";
    if (const auto near = nearest_name(e.key, known))
      message += "; did you mean '" + *near + "'?";
    else
      message +=
          "; a sweep has [sweep] name, base, mode, run_name, and the tables [set] and "
          "[vary] of scenario keys";
    error(e.key_position, e.key, message);
  }

  // `[sweep]`, `[set]`, `[vary]` or a section of scenario keys below them, left empty.
  static bool is_empty_section(const TomlEntry& e) {
    if (e.value.kind != TomlValue::Kind::table) return false;
    if (e.key == "sweep" || e.key == "set" || e.key == "vary") return true;
    for (const char* table : {"set.", "vary."})
      if (e.key.rfind(table, 0) == 0 && is_section_name(e.key.substr(std::strlen(table))))
        return true;
    return false;
  }

  void add_fixed(const TomlEntry& e, const std::string& key) {
    const Param* p = find_param(key);
    if (!p) return error(e.key_position, key, "[set] " + unknown_key_message(key));
    const ConvertedValue cv = convert_value(*p, e.value);
    if (!cv.error.empty()) return error(cv.position, key, cv.error);
    fixed_.push_back({p, cv.value, e.key_position});
  }

  void add_axis(const TomlEntry& e, const std::string& key) {
    const Param* p = find_param(key);
    if (!p) return error(e.key_position, key, "[vary] " + unknown_key_message(key));
    if (e.value.kind != TomlValue::Kind::array || e.value.items.empty())
      return error(e.value.position, key,
                   "[vary] " + key + " = " + toml_value_text(e.value) +
                       ": expected a non-empty array of values, each " + describe_allowed(*p));
    Axis axis{p, {}, {}, e.key_position};
    for (const TomlValue& item : e.value.items) {
      const ConvertedValue cv = convert_value(*p, item);
      if (!cv.error.empty()) return error(cv.position, key, "[vary] " + cv.error);
      axis.values.push_back(cv.value);
      axis.positions.push_back(item.position);
    }
    axes_.push_back(std::move(axis));
  }

  void check_settings() {
    if (!base_.given || base_.value.empty())
      error({}, "sweep.base", "missing required key 'sweep.base' (the base scenario file)");
    if (mode_.given && mode_.value != "product" && mode_.value != "zip")
      error(mode_.position, "sweep.mode",
            "sweep.mode = \"" + mode_.value + "\": not one of product, zip");
    if (name_.given) {
      const std::string reason = find_param("scenario.name")->check_text(name_.value);
      if (!reason.empty()) error(name_.position, "sweep.name", "sweep.name " + reason);
    }
    if (vary_entries_ == 0)
      error({}, "vary", "a sweep needs at least one array of values in [vary]");
    if (mode_.value == "zip") {
      for (const Axis& a : axes_)
        if (a.values.size() != axes_.front().values.size())
          error(a.position, a.param->key,
                "sweep.mode = \"zip\" needs lists of equal length: " + a.param->key + " has " +
                    count_of(a.values.size(), "value") + ", " + axes_.front().param->key + " has " +
                    std::to_string(axes_.front().values.size()));
    }
  }

  LoadedScenario load_base(const fs::path& base) {
    try {
      return load_scenario(base);
    } catch (const ConfigError& e) {
      std::vector<Diagnostic> diagnostics = e.diagnostics();
      for (Diagnostic& d : diagnostics)
        d.notes.push_back("base scenario of " + source_location(label_, base_.position));
      throw ConfigError(std::move(diagnostics));
    }
  }

  // Index of each axis for run r: product (last axis fastest) or zip.
  std::vector<std::size_t> combination(std::size_t r) const {
    std::vector<std::size_t> index(axes_.size());
    for (std::size_t a = axes_.size(); a-- > 0;) {
      const std::size_t n = axes_[a].values.size();
      index[a] = zip() ? r : r % n;
      if (!zip()) r /= n;
    }
    return index;
  }
  bool zip() const { return mode_.value == "zip"; }

  std::size_t run_count() const {
    if (zip()) return axes_.front().values.size();
    std::size_t n = 1;
    for (const Axis& a : axes_) n = std::min(max_runs + 1, n * a.values.size());
    return n;
  }

  std::string default_template() const {
    std::string t = "{scenario.name}";
    for (const Axis& a : axes_) {
      const std::string& key = a.param->key;
      t += "_" + key.substr(key.rfind('.') + 1) + "_{" + key + "}";
    }
    return t;
  }

  // Expands {key} and {index}; sets `failure` when a placeholder is not a key.
  std::string expand(const std::string& pattern, const ScenarioConfig& config, std::size_t index,
                     std::string& failure) const {
    std::string out;
    for (std::size_t i = 0; i < pattern.size(); ++i) {
      if (pattern[i] != '{') {
        out += pattern[i];
        continue;
      }
      const std::size_t close = pattern.find('}', i);
      if (close == std::string::npos) {
        failure = "'{' without a closing '}'";
        return out;
      }
      const std::string key = pattern.substr(i + 1, close - i - 1);
      if (key == "index") {
        out += std::to_string(index + 1);
      } else if (const Param* p = find_param(key)) {
        out += format_bare_value(*p, p->get(config));
      } else {
        failure = "{" + key + "} is neither {index} nor a key; " + unknown_key_message(key);
        return out;
      }
      i = close;
    }
    return sanitise(out);
  }

  void build_runs(SweepPlan& plan, const LoadedScenario& base) {
    const std::size_t count = run_count();
    if (count > max_runs) {
      error({}, "vary", "the sweep has more than " + std::to_string(max_runs) + " runs");
      return;
    }
    const std::string pattern = run_name_.given ? run_name_.value : default_template();
    for (std::size_t r = 0; r < count; ++r) {
      SweepRun run{"", base, {}};
      run.scenario.files.insert(run.scenario.files.begin(), file_);
      for (const FixedValue& f : fixed_) {
        f.param->set(run.scenario.config, f.value);
        run.scenario.origins[f.param->key] = {label_, f.position};
      }
      const std::vector<std::size_t> index = combination(r);
      for (std::size_t a = 0; a < axes_.size(); ++a) {
        const Axis& axis = axes_[a];
        axis.param->set(run.scenario.config, axis.values[index[a]]);
        run.scenario.origins[axis.param->key] = {label_, axis.positions[index[a]]};
        run.varied.emplace_back(axis.param->key,
                                format_plain_value(*axis.param, axis.values[index[a]]));
      }
      // --set overrides: their errors are the same for every run, so report them once.
      std::vector<Diagnostic> override_errors;
      for (const Override& o : overrides_) apply_override(run.scenario, o, override_errors);
      if (r == 0) errors_.insert(errors_.end(), override_errors.begin(), override_errors.end());
      std::string failure;
      run.name = expand(pattern, run.scenario.config, r, failure);
      if (failure.empty()) {  // the expanded name names the run's folder: check it as one
        const std::string problem = find_param("scenario.name")->check_text(run.name);
        if (!problem.empty()) failure = "run " + std::to_string(r + 1) + "'s name " + problem;
      }
      if (!failure.empty()) {
        error(run_name_.position, "sweep.run_name",
              "sweep.run_name = \"" + pattern + "\": " + failure);
        return;
      }
      run.scenario.config.scenario.name = run.name;
      run.scenario.origins["scenario.name"] = {label_, run_name_.position};
      const std::string note = "in run " + std::to_string(r + 1) + " '" + run.name + "'";
      for (Diagnostic& d :
           constraint_diagnostics(run.scenario.config, run.scenario.origins, label_)) {
        d.notes.push_back(note);
        errors_.push_back(std::move(d));
      }
      plan.runs.push_back(std::move(run));
    }
    check_unique_names(plan);
  }

  void check_unique_names(const SweepPlan& plan) {
    for (std::size_t i = 0; i < plan.runs.size(); ++i)
      for (std::size_t j = 0; j < i; ++j)
        if (plan.runs[i].name == plan.runs[j].name) {
          error(run_name_.position, "sweep.run_name",
                "runs " + std::to_string(j + 1) + " and " + std::to_string(i + 1) +
                    " are both named '" + plan.runs[i].name +
                    "'; put every varied key into sweep.run_name, e.g. {" +
                    axes_.back().param->key + "}");
          return;
        }
  }

  fs::path file_;
  std::string label_;
  std::vector<Override> overrides_;
  Setting name_, base_, mode_{"product", {}, false}, run_name_;
  std::vector<FixedValue> fixed_;
  std::vector<Axis> axes_;
  int vary_entries_ = 0;  // [vary] entries seen, valid or not
  std::vector<Diagnostic> errors_;
};

}  // namespace

SweepPlan load_sweep(const fs::path& file, const std::vector<Override>& overrides) {
  return SweepLoader(file, overrides).load();
}

bool is_sweep_file(const fs::path& file) {
  std::vector<Diagnostic> ignored;
  const auto entries = read_toml_file(file, file.string(), {}, ignored);
  if (!entries) return false;
  return std::any_of(entries->begin(), entries->end(), [](const TomlEntry& e) {
    return e.key == "sweep" || e.key.rfind("sweep.", 0) == 0;
  });
}

std::string sweep_summary(const SweepPlan& plan) {
  std::ostringstream out;
  out << "sweep '" << plan.name << "': " << plan.runs.size() << " runs ("
      << (plan.zip ? "zip" : "product") << " of";
  for (const SweepAxis& a : plan.axes) out << " " << a.key << " [" << a.values.size() << "]";
  out << ") on base " << plan.base.string() << "\n";
  for (const SweepRun& run : plan.runs) {
    out << "  " << run.name << ":";
    for (const auto& [key, value] : run.varied) out << " " << key << " = " << value << ";";
    out << "\n";
  }
  return out.str();
}

}  // namespace rockfrac::app
