// Parameters with their ranges, units and docs (a problem's, a controller's, the DP solver's, a
// run file's), declared once and used both ways: read from a TOML file (every key known, every
// value in its range, errors naming file, line, key and the allowed range) and written back as an
// editable TOML file (`dpem info`). In base/ so that every layer may declare its own; a Path value
// is kept as given ("data:" included) for the layer that knows the data directory to resolve.
#pragma once

#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace dpem::base {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class ParameterSet {
 public:
  // A [table] and the comment written above it. Keys are "table.name"; a key without a dot lives
  // at the top level.
  void Section(const std::string& table, const std::string& doc);

  void Number(const std::string& key, double* value, double min, double max,
              const std::string& unit, const std::string& doc);
  void Integer(const std::string& key, int* value, int min, int max, const std::string& doc);
  void Flag(const std::string& key, bool* value, const std::string& doc);
  void Choice(const std::string& key, std::string* value, std::vector<std::string> allowed,
              const std::string& doc);
  // Free text ("dp,ecms", a list of names checked where it is used).
  void Text(const std::string& key, std::string* value, const std::string& doc);
  // A file path; "" means unused. A relative path is taken relative to the TOML file that sets it,
  // and "data:components/x.csv" relative to the reference data directory.
  void Path(const std::string& key, std::string* value, const std::string& doc);
  // A driving cycle, named as anywhere (models::LoadCycle): a name ("udds") is kept as it is, a
  // file path is taken relative to the TOML file that sets it, "data:cycles/x.csv" as for Path.
  void CycleName(const std::string& key, std::string* value, const std::string& doc);
  // A list of numbers; a file may give a single number for a one-value list (`x = 2` as `x = [2]`).
  void NumberList(const std::string& key, std::vector<double>* value, double min, double max,
                  int min_count, int max_count, const std::string& unit, const std::string& doc);
  // A former spelling of a list parameter, still read so that older files keep working, but never
  // written (ToToml) nor offered as a known key: the list a file gives at `old_key` is handed to
  // `apply` after the file's other keys are read (so that an old file's value wins over a key of
  // today's spelling that the same file sets beside it), then the table's parameters are checked.
  void NumberListAlias(const std::string& old_key,
                       std::function<void(const std::vector<double>&)> apply);

  // A component's own check of a table's values together (a gearbox's ratios decreasing), run
  // after a file that sets any key of the table is loaded: what it throws ("GearboxParams.
  // ratios[1]: must lie in ...") becomes a ConfigError naming the file, the line and the key.
  void Check(const std::string& table, std::function<void()> check);

  // Throws ConfigError for an unreadable file, a TOML syntax error, an unknown table or key, a
  // value of the wrong type or out of range, or a table's Check.
  void LoadFile(const std::filesystem::path& file);
  void LoadString(const std::string& text, const std::string& source,
                  const std::filesystem::path& base_dir = {});
  // Checks the present values against their ranges (after changes made in code).
  void Validate() const;
  // The current value of a number parameter, NaN when no number parameter has this key.
  double NumberValue(const std::string& key) const;
  // Whether a file may set `key` ("table.name"; former spellings included).
  bool Has(const std::string& key) const { return Find(key) != nullptr; }
  // Every parameter with its current value, unit, range and description.
  std::string ToToml() const;
  // The string at `key` ("table.name") of a TOML file, "" when the file has none (what decides
  // which parameters the rest of the file holds: a run file's problem). Throws ConfigError for an
  // unreadable file, a syntax error or a value that is not a string.
  static std::string PeekText(const std::filesystem::path& file, const std::string& key);
  // The current values of the keys of one table ("" for all), by their name within it; a
  // non-finite number is null (JSON has no infinity).
  nlohmann::json ToJson(const std::string& table = "") const;

 private:
  enum class Kind {
    kNumber,
    kInteger,
    kFlag,
    kChoice,
    kText,
    kPath,
    kCycle,
    kNumberList,
    kListAlias
  };
  struct Entry {
    std::string key;
    Kind kind;
    void* target;
    double min = 0, max = 0;
    int min_count = 0, max_count = 0;
    std::vector<std::string> allowed = {};
    std::string unit = {}, doc = {};
    std::function<void(const std::vector<double>&)> alias = nullptr;  // kListAlias: what it sets
  };
  struct SectionDoc {
    std::string table, doc;
  };
  const Entry* Find(const std::string& key) const;
  std::string RangeText(const Entry& e) const;
  void CheckValue(const Entry& e, const std::string& where) const;
  // A key a loaded file sets: "file:line: " and the line.
  struct SetAt {
    std::string key, where;
    int line = 0;
  };
  // The checks of the tables that a loaded file sets keys of.
  void RunChecks(const std::vector<SetAt>& set_at) const;

  struct TableCheck {
    std::string table;
    std::function<void()> check;
  };

  std::vector<Entry> entries_;
  std::vector<SectionDoc> sections_;
  std::vector<TableCheck> checks_;
};

}  // namespace dpem::base
