// Controllers' parameters, each controller owning its tables: an entry declares the sections it
// reads ([ecms] and the [shooting] it shares with PMP), each a value of its options type with the
// function that declares its keys, ranges and docs in a ParameterSet. A registry's settings are
// the union of its entries' sections: read from one TOML file (`dpem compare --controller-config`),
// written back as one (`dpem controllers`), and serialized into summary.json through the same
// declarations.
#pragma once

#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "dpem/base/parameter_set.hpp"

namespace dpem::controllers {

// One table of parameters.
class ParameterSection {
 public:
  explicit ParameterSection(std::string table) : table_(std::move(table)) {}
  virtual ~ParameterSection() = default;
  const std::string& table() const { return table_; }
  // Adds the table's section and its keys ("table.key") bound to this object.
  virtual void Declare(base::ParameterSet& set) = 0;
  // The values' consistency together (beyond each key's range), "" when fine.
  virtual std::string Validate() const = 0;
  virtual std::unique_ptr<ParameterSection> Clone() const = 0;

 private:
  std::string table_;
};

// A section holding an options struct. Declare binds its fields; Validate calls the struct's own
// Validate() when it has one.
template <class Options>
class OptionsSection final : public ParameterSection {
 public:
  using Declarer = void (*)(base::ParameterSet&, const std::string& table, Options&);
  OptionsSection(std::string table, Declarer declare, Options defaults = {})
      : ParameterSection(std::move(table)), declare_(declare), value(std::move(defaults)) {}
  void Declare(base::ParameterSet& set) override { declare_(set, table(), value); }
  std::string Validate() const override {
    if constexpr (requires(const Options& o) { o.Validate(); }) {
      return value.Validate();
    } else {
      return "";
    }
  }
  std::unique_ptr<ParameterSection> Clone() const override {
    return std::make_unique<OptionsSection>(*this);
  }

 private:
  Declarer declare_;

 public:
  Options value;
};

template <class Options>
std::shared_ptr<const ParameterSection> MakeSection(
    std::string table, typename OptionsSection<Options>::Declarer declare, Options defaults = {}) {
  return std::make_shared<OptionsSection<Options>>(std::move(table), declare, std::move(defaults));
}

// The sections of a set of controllers, with their values.
class ControllerSettings {
 public:
  ControllerSettings() = default;
  ControllerSettings(const ControllerSettings& other);
  ControllerSettings& operator=(const ControllerSettings& other);
  ControllerSettings(ControllerSettings&&) = default;
  ControllerSettings& operator=(ControllerSettings&&) = default;

  // Adds a copy of the section unless one of the same table is there already (two controllers
  // sharing [shooting] share its values).
  void Add(const ParameterSection& section);
  bool Has(const std::string& table) const { return Find(table) != nullptr; }
  std::vector<std::string> Tables() const;

  // Every table's keys, bound to this object (valid while it lives and no section is added).
  base::ParameterSet Parameters();
  // The same added to another set (a run file's, beside the problem's tables).
  void Declare(base::ParameterSet& set);
  // Loads a TOML file or text into the tables: unknown tables or keys and values out of range are
  // ConfigErrors naming the file, line and key.
  void LoadFile(const std::string& path);
  void LoadString(const std::string& text, const std::string& source);
  std::string ToToml();
  // The first inconsistency, "table: what", or "".
  std::string Validate() const;
  // One table's values by key (null for a non-finite number), for summary.json.
  nlohmann::json ToJson(const std::string& table) const;

  // The options of a table; throws std::logic_error when it is missing or of another type (a
  // registration mistake, not a user's).
  template <class Options>
  const Options& Get(const std::string& table) const {
    const auto* s = dynamic_cast<const OptionsSection<Options>*>(Find(table));
    if (s == nullptr)
      throw std::logic_error("controller settings: no table [" + table + "] of that type");
    return s->value;
  }
  template <class Options>
  Options& Get(const std::string& table) {
    return const_cast<Options&>(static_cast<const ControllerSettings&>(*this).Get<Options>(table));
  }

 private:
  const ParameterSection* Find(const std::string& table) const;
  std::vector<std::unique_ptr<ParameterSection>> sections_;
};

}  // namespace dpem::controllers
