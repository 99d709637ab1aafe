#include "dpem/study/sweep_plan.hpp"

#include <toml++/toml.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <sstream>

#include "dpem/study/run_error.hpp"
#include "dpem/study/run_file.hpp"

namespace dpem::study {

namespace {

std::string Where(const std::filesystem::path& file, const toml::node& node) {
  const auto& at = node.source().begin;
  return file.string() + ":" + std::to_string(at.line) + ": ";
}

// A value as the TOML text that sets it (`v = 3.5` without `v = `).
std::string Literal(const toml::node& node) {
  toml::table t;
  t.insert("v", node);
  std::ostringstream s;
  s << toml::toml_formatter{t};
  std::string text = s.str();
  return text.substr(text.find('=') + 2);
}

bool IsRange(const toml::table& t) {
  if (t.size() != 3) return false;
  for (const char* k : {"from", "to", "step"}) {
    if (!t.contains(k) || !t.get(k)->is_number()) return false;
  }
  return true;
}

// A range's bound or step as a double. A range counts in doubles, so its integers must be exact
// there: toml++'s value<double>() declines one beyond 2^53, and so does this, with the key.
double NumberOf(const std::filesystem::path& file, const std::string& sweep_key,
                const toml::table& t, const char* key) {
  const toml::node& node = *t.get(key);
  if (const std::optional<double> v = node.value<double>()) return *v;
  throw RunError(Where(file, node) + "[sweep] " + sweep_key + ": " + key + " = " + Literal(node) +
                 " is beyond 2^53 = 9007199254740992, where a range's integers stop being exact");
}

// {from, to, step}: the values from + i step up to `to` (a rounding's worth beyond it included).
std::vector<std::string> RangeValues(const std::filesystem::path& file, const std::string& key,
                                     const toml::table& range) {
  const double from = NumberOf(file, key, range, "from"), to = NumberOf(file, key, range, "to"),
               step = NumberOf(file, key, range, "step");
  const std::string where = Where(file, range) + "[sweep] " + key + ": ";
  if (!std::isfinite(from) || !std::isfinite(to) || !std::isfinite(step)) {
    throw RunError(where + "from, to and step must be finite numbers");
  }
  if (step == 0.0) throw RunError(where + "a step of zero never reaches `to`");
  const double steps = (to - from) / step;
  if (steps < -1e-9) {
    throw RunError(where + "the range is empty: a step of " + Literal(*range.get("step")) +
                   " goes away from `to`");
  }
  if (steps > 1e9) throw RunError(where + "more than 1e9 values");
  const auto count = static_cast<int64_t>(std::floor(steps + 1e-9)) + 1;
  const bool integers = range.get("from")->is_integer() && range.get("to")->is_integer() &&
                        range.get("step")->is_integer();
  std::vector<std::string> values;
  for (int64_t i = 0; i < count; ++i) {
    // 12 significant digits: 0.7 + 2 * 0.05 is 0.8, not 0.7999999999999999.
    char text[32];
    std::snprintf(text, sizeof text, "%.12g", from + static_cast<double>(i) * step);
    const double v = std::strtod(text, nullptr);
    values.push_back(integers ? Literal(toml::value<int64_t>(std::llround(v)))
                              : Literal(toml::value<double>(v)));
  }
  return values;
}

// The parameters of a [sweep] table (dotted keys become nested tables in TOML: walked back).
void CollectParameters(const std::filesystem::path& file, const toml::table& table,
                       const std::string& prefix, std::vector<SweepParameter>* out) {
  for (const auto& [name, node] : table) {
    const std::string key = prefix + std::string(name.str());
    if (prefix.empty() && (key == "cycles" || key == "points")) continue;
    if (const toml::array* list = node.as_array()) {
      if (list->empty()) throw RunError(Where(file, node) + "[sweep] " + key + ": an empty list");
      SweepParameter p{key, {}};
      for (const toml::node& v : *list) p.values.push_back(Literal(v));
      out->push_back(std::move(p));
    } else if (const toml::table* t = node.as_table()) {
      if (IsRange(*t)) {
        out->push_back({key, RangeValues(file, key, *t)});
      } else {
        CollectParameters(file, *t, key + ".", out);
      }
    } else {
      throw RunError(Where(file, node) + "[sweep] " + key +
                     ": a swept parameter takes a list [a, b, ...] or a range {from, to, step}");
    }
  }
}

// An explicit point's keys and values, nested tables flattened to dotted keys.
void FlattenPoint(const toml::table& table, const std::string& prefix,
                  std::vector<std::pair<std::string, std::string>>* out) {
  for (const auto& [name, node] : table) {
    const std::string key = prefix + std::string(name.str());
    if (const toml::table* t = node.as_table()) {
      FlattenPoint(*t, key + ".", out);
    } else {
      out->emplace_back(key, Literal(node));
    }
  }
}

// Sets the dotted `key` of `root` to the value a literal spells, creating tables on the way.
void SetKey(toml::table& root, const std::string& key, const std::string& literal) {
  toml::table* table = &root;
  std::size_t start = 0;
  for (std::size_t dot = key.find('.'); dot != std::string::npos; dot = key.find('.', start)) {
    const std::string part = key.substr(start, dot - start);
    if (!table->contains(part) || !(*table)[part].is_table()) {
      table->insert_or_assign(part, toml::table{});
    }
    table = (*table)[part].as_table();
    start = dot + 1;
  }
  toml::table parsed = toml::parse("v = " + literal);
  table->insert_or_assign(key.substr(start), *parsed.get("v"));
}

}  // namespace

SweepPlan SweepPlan::Load(const std::filesystem::path& file, int64_t max_points) {
  SweepPlan plan;
  plan.file_ = file;
  toml::table root;
  try {
    root = toml::parse_file(file.string());
  } catch (const toml::parse_error& e) {
    throw RunError(file.string() + ":" + std::to_string(e.source().begin.line) + ": " +
                   std::string(e.description()));
  }
  const toml::table* sweep = root["sweep"].as_table();
  if (sweep == nullptr) {
    throw RunError(file.string() +
                   ": no [sweep] table: a sweep file is a run file (dpem info "
                   "PROBLEM --run-file) with a [sweep] table of swept values");
  }
  plan.problem_ = root["run"]["problem"].value_or(std::string());
  if (plan.problem_.empty()) {
    throw RunError(file.string() + ": no [run] problem: the sweep file names its problem");
  }

  std::vector<SweepParameter> parameters;
  if (const toml::node* cycles = sweep->get("cycles")) {
    const toml::array* list = cycles->as_array();
    if (list == nullptr || list->empty()) {
      throw RunError(Where(file, *cycles) + "[sweep] cycles: a non-empty list of cycle names");
    }
    SweepParameter p{"cycle", {}};
    for (const toml::node& c : *list) {
      if (!c.is_string()) throw RunError(Where(file, c) + "[sweep] cycles: names, as strings");
      p.values.push_back(Literal(c));
    }
    parameters.push_back(std::move(p));
  }
  CollectParameters(file, *sweep, "", &parameters);

  // Explicit points: the union of their keys; a key a point leaves out keeps the file's value.
  std::vector<std::vector<std::pair<std::string, std::string>>> explicit_points;
  if (const toml::node* points = sweep->get("points")) {
    const toml::array* list = points->as_array();
    if (list == nullptr || list->empty()) {
      throw RunError(Where(file, *points) + "[sweep] points: a non-empty list of tables");
    }
    for (const toml::node& point : *list) {
      if (!point.is_table()) throw RunError(Where(file, point) + "[sweep] points: tables");
      explicit_points.emplace_back();
      FlattenPoint(*point.as_table(), "", &explicit_points.back());
    }
    for (const SweepParameter& p : parameters) {
      if (p.key != "cycle") {
        throw RunError(file.string() + ": [sweep] " + p.key +
                       ": a sweep has either explicit points or swept lists, not both");
      }
    }
  }
  if (parameters.empty() && explicit_points.empty()) {
    throw RunError(file.string() + ": [sweep] sweeps nothing: give a list, a range or points");
  }

  // Every swept key must be the problem's (or the run file's) parameter.
  {
    RunValues values;
    std::unique_ptr<problems::PowertrainProblem> problem;
    try {
      problem = problems::MakeProblem(plan.problem_);
    } catch (const base::ConfigError& e) {
      throw RunError(file.string() + ": " + e.what());
    }
    controllers::ControllerSettings settings = RunFileRegistry().DefaultSettings();
    const base::ParameterSet known = RunParameters(values, *problem, &settings);
    auto check = [&](const std::string& key) {
      if (key == "run.problem" || key == "run.command") {
        throw RunError(file.string() + ": [sweep] " + key + ": one sweep is one problem's");
      }
      if (!known.Has(key)) {
        throw RunError(file.string() + ": [sweep] " + key + ": the problem " + plan.problem_ +
                       " has no parameter " + key + " (dpem info " + plan.problem_ +
                       " --run-file lists them)");
      }
    };
    for (const SweepParameter& p : parameters) check(p.key);
    for (const auto& point : explicit_points) {
      for (const auto& kv : point) check(kv.first);
    }
  }

  // The points: the product (the last key fastest), or the cycles times the explicit points.
  for (const SweepParameter& p : parameters) plan.keys_.push_back(p.key);
  std::vector<std::string> point_keys;
  for (const auto& point : explicit_points) {
    for (const auto& kv : point) {
      if (std::find(point_keys.begin(), point_keys.end(), kv.first) == point_keys.end()) {
        point_keys.push_back(kv.first);
      }
    }
  }
  plan.keys_.insert(plan.keys_.end(), point_keys.begin(), point_keys.end());
  double count = explicit_points.empty() ? 1.0 : static_cast<double>(explicit_points.size());
  for (const SweepParameter& p : parameters) count *= static_cast<double>(p.values.size());
  if (count > static_cast<double>(max_points)) {
    std::ostringstream s;
    s << file.string() << ": [sweep] has " << count << " points, more than " << max_points
      << " (pass --yes to run them all)";
    throw RunError(s.str());
  }
  const auto n = static_cast<int64_t>(count);
  const int64_t per_block =
      explicit_points.empty() ? 1 : static_cast<int64_t>(explicit_points.size());
  plan.points_.reserve(n);
  for (int64_t i = 0; i < n; ++i) {
    std::vector<std::string> v(plan.keys_.size());
    int64_t rest = i / per_block;
    for (std::size_t k = parameters.size(); k-- > 0;) {
      const auto size = static_cast<int64_t>(parameters[k].values.size());
      v[k] = parameters[k].values[rest % size];
      rest /= size;
    }
    if (!explicit_points.empty()) {
      for (const auto& [key, value] : explicit_points[i % per_block]) {
        const auto at = std::find(point_keys.begin(), point_keys.end(), key) - point_keys.begin();
        v[parameters.size() + at] = value;
      }
    }
    plan.points_.push_back(std::move(v));
  }

  std::ostringstream whole;
  whole << toml::toml_formatter{*sweep};
  root.erase("sweep");  // `sweep` points into it
  std::ostringstream base;
  base << toml::toml_formatter{root};
  plan.base_toml_ = base.str();
  plan.fingerprint_ = plan.base_toml_ + "\n[sweep]\n" + whole.str();
  return plan;
}

std::string SweepPlan::PointToml(int64_t i) const {
  toml::table root = toml::parse(base_toml_);
  for (std::size_t k = 0; k < keys_.size(); ++k) {
    if (!points_[i][k].empty()) SetKey(root, keys_[k], points_[i][k]);
  }
  std::ostringstream s;
  s << toml::toml_formatter{root};
  return s.str();
}

}  // namespace dpem::study
