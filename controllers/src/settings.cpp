#include "dpem/controllers/settings.hpp"

namespace dpem::controllers {

ControllerSettings::ControllerSettings(const ControllerSettings& other) { *this = other; }

ControllerSettings& ControllerSettings::operator=(const ControllerSettings& other) {
  if (this == &other) return *this;
  sections_.clear();
  for (const auto& s : other.sections_) sections_.push_back(s->Clone());
  return *this;
}

void ControllerSettings::Add(const ParameterSection& section) {
  if (Has(section.table())) return;
  sections_.push_back(section.Clone());
}

std::vector<std::string> ControllerSettings::Tables() const {
  std::vector<std::string> tables;
  for (const auto& s : sections_) tables.push_back(s->table());
  return tables;
}

const ParameterSection* ControllerSettings::Find(const std::string& table) const {
  for (const auto& s : sections_) {
    if (s->table() == table) return s.get();
  }
  return nullptr;
}

base::ParameterSet ControllerSettings::Parameters() {
  base::ParameterSet set;
  Declare(set);
  return set;
}

void ControllerSettings::Declare(base::ParameterSet& set) {
  for (const auto& s : sections_) s->Declare(set);
}

void ControllerSettings::LoadFile(const std::string& path) { Parameters().LoadFile(path); }

void ControllerSettings::LoadString(const std::string& text, const std::string& source) {
  Parameters().LoadString(text, source);
}

std::string ControllerSettings::ToToml() { return Parameters().ToToml(); }

std::string ControllerSettings::Validate() const {
  for (const auto& s : sections_) {
    const std::string bad = s->Validate();
    if (!bad.empty()) return "[" + s->table() + "] " + bad;
  }
  return "";
}

nlohmann::json ControllerSettings::ToJson(const std::string& table) const {
  // The parameter set binds for reading and writing; it is only read here.
  return const_cast<ControllerSettings*>(this)->Parameters().ToJson(table);
}

}  // namespace dpem::controllers
