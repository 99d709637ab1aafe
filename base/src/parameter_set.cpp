#include "dpem/base/parameter_set.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <map>
#include <sstream>

#include "dpem/base/input_file.hpp"
#include "dpem/base/json_number.hpp"

namespace dpem::base {

namespace {

std::string TableOf(const std::string& key) {
  const auto dot = key.rfind('.');
  return dot == std::string::npos ? "" : key.substr(0, dot);
}

std::string NameOf(const std::string& key) {
  const auto dot = key.rfind('.');
  return dot == std::string::npos ? key : key.substr(dot + 1);
}

std::string FormatNumber(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  // Twelve digits read best; where they do not give the same double back, seventeen do (a
  // resolved run file must reproduce its run bit for bit).
  std::ostringstream s;
  s.precision(12);
  s << v;
  std::string text = s.str();
  if (std::strtod(text.c_str(), nullptr) != v) {
    std::ostringstream exact;
    exact.precision(17);
    exact << v;
    text = exact.str();
  }
  if (text.find_first_of(".eEn") == std::string::npos) text += ".0";  // keep it a TOML float
  return text;
}

std::string Quote(const std::string& v) {
  std::string out = "\"";
  for (char c : v) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

// A number node as a double. toml++'s value<double>() declines an integer beyond 2^53 (it would
// round), which left an empty optional to throw std::bad_optional_access (found by the fuzz
// harness); the rounded value goes on to the range check, which names the key.
double NumberOf(const toml::node& node) {
  if (const toml::value<int64_t>* integer = node.as_integer()) {
    return static_cast<double>(integer->get());
  }
  return node.as_floating_point()->get();
}

std::string Where(const std::string& source, const toml::source_region& region) {
  std::string s = source;
  if (region.begin.line > 0) s += ":" + std::to_string(region.begin.line);
  return s + ": ";
}

}  // namespace

void ParameterSet::Section(const std::string& table, const std::string& doc) {
  sections_.push_back({table, doc});
}

void ParameterSet::Number(const std::string& key, double* value, double min, double max,
                          const std::string& unit, const std::string& doc) {
  entries_.push_back({key, Kind::kNumber, value, min, max, 0, 0, {}, unit, doc});
}

void ParameterSet::Integer(const std::string& key, int* value, int min, int max,
                           const std::string& doc) {
  entries_.push_back({key,
                      Kind::kInteger,
                      value,
                      static_cast<double>(min),
                      static_cast<double>(max),
                      0,
                      0,
                      {},
                      "",
                      doc});
}

void ParameterSet::Flag(const std::string& key, bool* value, const std::string& doc) {
  entries_.push_back({key, Kind::kFlag, value, 0, 0, 0, 0, {}, "", doc});
}

void ParameterSet::Choice(const std::string& key, std::string* value,
                          std::vector<std::string> allowed, const std::string& doc) {
  entries_.push_back({key, Kind::kChoice, value, 0, 0, 0, 0, std::move(allowed), "", doc});
}

void ParameterSet::Text(const std::string& key, std::string* value, const std::string& doc) {
  entries_.push_back({key, Kind::kText, value, 0, 0, 0, 0, {}, "", doc});
}

void ParameterSet::Path(const std::string& key, std::string* value, const std::string& doc) {
  entries_.push_back({key, Kind::kPath, value, 0, 0, 0, 0, {}, "", doc});
}

void ParameterSet::CycleName(const std::string& key, std::string* value, const std::string& doc) {
  entries_.push_back({key, Kind::kCycle, value, 0, 0, 0, 0, {}, "", doc});
}

void ParameterSet::NumberList(const std::string& key, std::vector<double>* value, double min,
                              double max, int min_count, int max_count, const std::string& unit,
                              const std::string& doc) {
  entries_.push_back(
      {key, Kind::kNumberList, value, min, max, min_count, max_count, {}, unit, doc});
}

void ParameterSet::NumberListAlias(const std::string& old_key,
                                   std::function<void(const std::vector<double>&)> apply) {
  Entry e{old_key, Kind::kListAlias, nullptr};
  e.alias = std::move(apply);
  entries_.push_back(std::move(e));
}

const ParameterSet::Entry* ParameterSet::Find(const std::string& key) const {
  for (const Entry& e : entries_) {
    if (e.key == key) return &e;
  }
  return nullptr;
}

std::string ParameterSet::RangeText(const Entry& e) const {
  std::ostringstream s;
  switch (e.kind) {
    case Kind::kNumber:
      s << "a number from " << FormatNumber(e.min) << " to " << FormatNumber(e.max)
        << (e.unit.empty() ? "" : " " + e.unit);
      break;
    case Kind::kInteger:
      s << "an integer from " << static_cast<long long>(e.min) << " to "
        << static_cast<long long>(e.max);
      break;
    case Kind::kFlag:
      s << "true or false";
      break;
    case Kind::kChoice: {
      s << "one of";
      for (std::size_t i = 0; i < e.allowed.size(); ++i)
        s << (i ? ", " : " ") << Quote(e.allowed[i]);
      break;
    }
    case Kind::kText:
      s << "a string";
      break;
    case Kind::kPath:
      s << "a file path (string)";
      break;
    case Kind::kCycle:
      s << "a cycle name, data:cycles/NAME.csv or a CSV or MAT file";
      break;
    case Kind::kListAlias:
      s << "a list of numbers";
      break;
    case Kind::kNumberList:
      s << "a list of " << e.min_count << " to " << e.max_count << " numbers, each from "
        << FormatNumber(e.min) << " to " << FormatNumber(e.max)
        << (e.unit.empty() ? "" : " " + e.unit);
      break;
  }
  return s.str();
}

void ParameterSet::CheckValue(const Entry& e, const std::string& where) const {
  auto out_of_range = [&](const std::string& shown) {
    throw ConfigError(where + "key '" + e.key + "' = " + shown + " is out of range: expected " +
                      RangeText(e));
  };
  switch (e.kind) {
    case Kind::kNumber: {
      const double v = *static_cast<double*>(e.target);
      if (!(v >= e.min && v <= e.max)) out_of_range(FormatNumber(v));
      break;
    }
    case Kind::kInteger: {
      const int v = *static_cast<int*>(e.target);
      if (v < e.min || v > e.max) out_of_range(std::to_string(v));
      break;
    }
    case Kind::kChoice: {
      const auto& v = *static_cast<std::string*>(e.target);
      if (std::find(e.allowed.begin(), e.allowed.end(), v) == e.allowed.end())
        out_of_range(Quote(v));
      break;
    }
    case Kind::kNumberList: {
      const auto& v = *static_cast<std::vector<double>*>(e.target);
      const int n = static_cast<int>(v.size());
      if (n < e.min_count || n > e.max_count) {
        throw ConfigError(where + "key '" + e.key + "' has " + std::to_string(n) +
                          " values: expected " + RangeText(e));
      }
      for (std::size_t i = 0; i < v.size(); ++i) {
        if (!(v[i] >= e.min && v[i] <= e.max)) {
          throw ConfigError(where + "key '" + e.key + "', value " + std::to_string(i + 1) + " = " +
                            FormatNumber(v[i]) + " is out of range: expected " + RangeText(e));
        }
      }
      break;
    }
    case Kind::kFlag:
    case Kind::kText:
    case Kind::kPath:
    case Kind::kCycle:
    case Kind::kListAlias:
      break;
  }
}

double ParameterSet::NumberValue(const std::string& key) const {
  const Entry* e = Find(key);
  if (e == nullptr || e->kind != Kind::kNumber) return std::nan("");
  return *static_cast<const double*>(e->target);
}

nlohmann::json ParameterSet::ToJson(const std::string& table) const {
  nlohmann::json j = nlohmann::json::object();
  const std::string prefix = table.empty() ? "" : table + ".";
  for (const Entry& e : entries_) {
    if (e.key.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string name = e.key.substr(prefix.size());
    switch (e.kind) {
      case Kind::kNumber: {
        const double v = *static_cast<const double*>(e.target);
        j[name] = JsonNumber(v);
        break;
      }
      case Kind::kInteger:
        j[name] = *static_cast<const int*>(e.target);
        break;
      case Kind::kFlag:
        j[name] = *static_cast<const bool*>(e.target);
        break;
      case Kind::kChoice:
      case Kind::kText:
      case Kind::kPath:
      case Kind::kCycle:
        j[name] = *static_cast<const std::string*>(e.target);
        break;
      case Kind::kNumberList: {
        nlohmann::json list = nlohmann::json::array();
        for (double v : *static_cast<const std::vector<double>*>(e.target)) {
          list.push_back(JsonNumber(v));
        }
        j[name] = list;
        break;
      }
      case Kind::kListAlias:  // an old spelling, read but never written
        break;
    }
  }
  return j;
}

void ParameterSet::Validate() const {
  for (const Entry& e : entries_) CheckValue(e, "");
}

void ParameterSet::LoadFile(const std::filesystem::path& file) {
  std::string text;
  try {
    text = ReadInputFile(file);
  } catch (const InputFileError& e) {
    throw ConfigError(std::string(e.what()) + " (the configuration file)");
  }
  LoadString(text, file.string(), file.parent_path());
}

std::string ParameterSet::PeekText(const std::filesystem::path& file, const std::string& key) {
  std::string text;
  try {
    text = ReadInputFile(file);
  } catch (const InputFileError& e) {
    throw ConfigError(std::string(e.what()) + " (the configuration file)");
  }
  toml::table root;
  try {
    root = toml::parse(text, file.string());
  } catch (const toml::parse_error& e) {
    throw ConfigError(Where(file.string(), e.source()) +
                      "TOML syntax error: " + std::string(e.description()));
  }
  const toml::node* node = root.at_path(key).node();
  if (node == nullptr) return "";
  if (!node->is_string()) {
    throw ConfigError(Where(file.string(), node->source()) + "key '" + key + "' must be a string");
  }
  return node->value<std::string>().value();
}

void ParameterSet::LoadString(const std::string& text, const std::string& source,
                              const std::filesystem::path& base_dir) {
  toml::table root;
  try {
    root = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    throw ConfigError(Where(source, e.source()) +
                      "TOML syntax error: " + std::string(e.description()));
  }
  std::vector<std::string> tables;
  for (const Entry& e : entries_) {
    const std::string t = TableOf(e.key);
    if (std::find(tables.begin(), tables.end(), t) == tables.end()) tables.push_back(t);
  }
  auto known_in = [&](const std::string& table) {
    std::string names;
    for (const Entry& e : entries_) {
      if (TableOf(e.key) == table && e.kind != Kind::kListAlias) {
        names += (names.empty() ? "" : ", ") + NameOf(e.key);
      }
    }
    return names;
  };

  std::vector<SetAt> set_at;  // the keys this file sets, where
  // The former spellings this file uses, applied after its other keys.
  struct PendingAlias {
    const Entry* entry;
    std::vector<double> values;
    std::string where;
  };
  std::vector<PendingAlias> aliases;

  // Walks tables recursively so that [a.b] and a.b = ... both work.
  std::function<void(const toml::table&, const std::string&)> walk =
      [&](const toml::table& tbl, const std::string& prefix) {
        for (auto&& [k, node] : tbl) {
          const std::string key =
              prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
          const std::string where = Where(source, node.source());
          if (node.is_table()) {
            if (std::find(tables.begin(), tables.end(), key) == tables.end() &&
                Find(key) == nullptr) {
              std::string list;
              for (const auto& t : tables) {
                if (!t.empty()) list += (list.empty() ? "" : ", ") + t;
              }
              throw ConfigError(where + "unknown table [" + key + "]; known tables: " + list);
            }
            walk(*node.as_table(), key);
            continue;
          }
          const Entry* e = Find(key);
          if (e == nullptr) {
            throw ConfigError(where + "unknown key '" + key + "'; known keys in " +
                              (prefix.empty() ? std::string("the top level") : "[" + prefix + "]") +
                              ": " + known_in(prefix));
          }
          auto wrong_type = [&](const char* got) {
            throw ConfigError(where + "key '" + key + "': expected " + RangeText(*e) + ", got " +
                              got);
          };
          const char* type = node.is_string()    ? "a string"
                             : node.is_boolean() ? "a boolean"
                             : node.is_array()   ? "a list"
                             : node.is_number()  ? "a number"
                                                 : "another type";
          switch (e->kind) {
            case Kind::kNumber:
              if (!node.is_number()) wrong_type(type);
              *static_cast<double*>(e->target) = NumberOf(node);
              break;
            case Kind::kInteger:
              if (!node.is_integer()) wrong_type(type);
              {
                const int64_t v = node.value<int64_t>().value();
                if (static_cast<double>(v) < e->min || static_cast<double>(v) > e->max) {
                  throw ConfigError(where + "key '" + key + "' = " + std::to_string(v) +
                                    " is out of range: expected " + RangeText(*e));
                }
                *static_cast<int*>(e->target) = static_cast<int>(v);
              }
              break;
            case Kind::kFlag:
              if (!node.is_boolean()) wrong_type(type);
              *static_cast<bool*>(e->target) = node.value<bool>().value();
              break;
            case Kind::kChoice:
            case Kind::kText:
              if (!node.is_string()) wrong_type(type);
              *static_cast<std::string*>(e->target) = node.value<std::string>().value();
              break;
            case Kind::kPath:
            case Kind::kCycle: {
              if (!node.is_string()) wrong_type(type);
              std::string v = node.value<std::string>().value();
              // A cycle's name (no folder, no extension) is no path.
              const bool name =
                  e->kind == Kind::kCycle && v.find_first_of("/.") == std::string::npos;
              if (!v.empty() && !name && v.rfind("data:", 0) != 0 &&
                  std::filesystem::path(v).is_relative() && !base_dir.empty()) {
                v = (base_dir / v).lexically_normal().string();
              }
              *static_cast<std::string*>(e->target) = v;
              break;
            }
            case Kind::kNumberList:
            case Kind::kListAlias: {
              std::vector<double> values;
              if (node.is_number()) {
                values.push_back(NumberOf(node));
              } else if (node.is_array()) {
                for (auto&& item : *node.as_array()) {
                  if (!item.is_number()) wrong_type("a list with a non-number in it");
                  values.push_back(NumberOf(item));
                }
              } else {
                wrong_type(type);
              }
              if (e->kind == Kind::kListAlias) {
                aliases.push_back({e, std::move(values), where});
              } else {
                *static_cast<std::vector<double>*>(e->target) = std::move(values);
              }
              break;
            }
          }
          if (e->kind != Kind::kListAlias) CheckValue(*e, where);
          set_at.push_back({key, where, static_cast<int>(node.source().begin.line)});
        }
      };
  walk(root, "");
  for (const PendingAlias& a : aliases) {
    a.entry->alias(a.values);
    const std::string table = TableOf(a.entry->key);
    for (const Entry& e : entries_) {
      if (TableOf(e.key) == table) CheckValue(e, a.where);
    }
  }
  RunChecks(set_at);
}

void ParameterSet::Check(const std::string& table, std::function<void()> check) {
  checks_.push_back({table, std::move(check)});
}

void ParameterSet::RunChecks(const std::vector<SetAt>& set_at) const {
  for (const TableCheck& c : checks_) {
    // The table's key that comes first in the file (toml++ walks a table in key order).
    const SetAt* first = nullptr;
    for (const SetAt& k : set_at) {
      if (TableOf(k.key) == c.table && (first == nullptr || k.line < first->line)) first = &k;
    }
    if (first == nullptr) continue;  // the file leaves the table as it was
    try {
      c.check();
    } catch (const std::exception& error) {
      // "Struct.field[i]: what": the field is a key of the table, named as the file names it.
      const std::string text = error.what();
      const std::size_t dot = text.find('.'), colon = text.find(": ");
      if (dot != std::string::npos && colon != std::string::npos && dot < colon) {
        const std::string field = text.substr(dot + 1, colon - dot - 1);
        const std::size_t bracket = field.find('[');
        const std::string key =
            c.table.empty() ? field.substr(0, bracket) : c.table + "." + field.substr(0, bracket);
        if (Find(key) != nullptr) {
          std::string where = first->where;
          for (const SetAt& k : set_at) {
            if (k.key == key) where = k.where;
          }
          std::string element;
          if (bracket != std::string::npos) {
            element = ", element " + std::to_string(std::stoi(field.substr(bracket + 1)) + 1);
          }
          throw ConfigError(where + "key '" + key + "'" + element + ": " + text.substr(colon + 2));
        }
      }
      throw ConfigError(first->where + "[" + c.table + "]: " + text);
    }
  }
}

std::string ParameterSet::ToToml() const {
  std::ostringstream out;
  std::vector<std::string> order;
  for (const Entry& e : entries_) {
    const std::string t = TableOf(e.key);
    if (std::find(order.begin(), order.end(), t) == order.end()) order.push_back(t);
  }
  // Top-level keys first: TOML puts everything after a [table] header into that table.
  std::stable_sort(order.begin(), order.end(), [](const std::string& a, const std::string& b) {
    return a.empty() && !b.empty();
  });
  bool first = true;
  for (const std::string& table : order) {
    if (!first) out << "\n";
    first = false;
    for (const SectionDoc& s : sections_) {
      if (s.table == table) {
        std::istringstream lines(s.doc);
        for (std::string line; std::getline(lines, line);) out << "# " << line << "\n";
      }
    }
    if (!table.empty()) out << "[" << table << "]\n";
    for (const Entry& e : entries_) {
      if (TableOf(e.key) != table || e.kind == Kind::kListAlias) continue;
      out << "# " << e.doc << " (" << RangeText(e) << ")\n" << NameOf(e.key) << " = ";
      switch (e.kind) {
        case Kind::kNumber:
          out << FormatNumber(*static_cast<double*>(e.target));
          break;
        case Kind::kInteger:
          out << *static_cast<int*>(e.target);
          break;
        case Kind::kFlag:
          out << (*static_cast<bool*>(e.target) ? "true" : "false");
          break;
        case Kind::kChoice:
        case Kind::kText:
        case Kind::kPath:
        case Kind::kCycle:
          out << Quote(*static_cast<std::string*>(e.target));
          break;
        case Kind::kListAlias:
          break;
        case Kind::kNumberList: {
          const auto& v = *static_cast<std::vector<double>*>(e.target);
          out << "[";
          for (std::size_t i = 0; i < v.size(); ++i) out << (i ? ", " : "") << FormatNumber(v[i]);
          out << "]";
          break;
        }
      }
      out << "\n";
    }
  }
  return out.str();
}

}  // namespace dpem::base
