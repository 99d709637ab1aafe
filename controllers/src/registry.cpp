#include "dpem/controllers/registry.hpp"

#include <algorithm>
#include <stdexcept>

#include "dpem/controllers/adaptive_ecms.hpp"
#include "dpem/controllers/cruise.hpp"
#include "dpem/controllers/dp_entry.hpp"
#include "dpem/controllers/ecms.hpp"
#include "dpem/controllers/filter.hpp"
#include "dpem/controllers/hysteresis.hpp"
#include "dpem/controllers/parallel_rules.hpp"
#include "dpem/controllers/pmp.hpp"
#include "dpem/controllers/series_rules.hpp"

namespace dpem::controllers {

namespace {

std::string List(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& n : v) s += (s.empty() ? "" : ", ") + n;
  return s;
}

bool SameNeeds(const ControllerNeeds& a, const ControllerNeeds& b) {
  return a.soc == b.soc && a.fuel == b.fuel && a.store == b.store && a.traits == b.traits &&
         a.states == b.states && a.inputs == b.inputs && a.signals == b.signals &&
         a.num_inputs == b.num_inputs;
}

}  // namespace

void ControllerRegistry::Add(ControllerEntry entry) {
  const bool bad_name =
      entry.name.empty() || std::any_of(entry.name.begin(), entry.name.end(), [](char c) {
        return c == ',' || c == ' ' || c == '/' || c == '\\';
      });
  if (bad_name) throw std::invalid_argument("controller name '" + entry.name + "' is malformed");
  if (!entry.prepare) throw std::invalid_argument("controller '" + entry.name + "' has no prepare");
  for (ControllerEntry& e : entries_) {
    if (e.name == entry.name && SameNeeds(e.needs, entry.needs)) {
      e = std::move(entry);
      return;
    }
  }
  entries_.push_back(std::move(entry));
}

const ControllerEntry* ControllerRegistry::Find(const std::string& name,
                                                const ProblemCapabilities& problem) const {
  for (const ControllerEntry& e : entries_) {
    if (e.name == name && e.AppliesTo(problem)) return &e;
  }
  return nullptr;
}

const ControllerEntry* ControllerRegistry::Find(const std::string& name) const {
  for (const ControllerEntry& e : entries_) {
    if (e.name == name) return &e;
  }
  return nullptr;
}

std::vector<std::string> ControllerRegistry::Names() const {
  std::vector<std::string> names;
  for (const ControllerEntry& e : entries_) {
    if (std::find(names.begin(), names.end(), e.name) == names.end()) names.push_back(e.name);
  }
  return names;
}

std::vector<std::string> ControllerRegistry::NamesFor(const ProblemCapabilities& problem) const {
  std::vector<std::string> names;
  for (const ControllerEntry& e : entries_) {
    if (e.AppliesTo(problem) && std::find(names.begin(), names.end(), e.name) == names.end()) {
      names.push_back(e.name);
    }
  }
  return names;
}

std::string ControllerRegistry::CheckNames(const std::vector<std::string>& names) const {
  if (names.empty()) return "no controllers named; known controllers: " + List(Names());
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (Find(names[i]) == nullptr) {
      return "unknown controller '" + names[i] + "'; known controllers: " + List(Names());
    }
    if (std::find(names.begin(), names.begin() + static_cast<std::ptrdiff_t>(i), names[i]) !=
        names.begin() + static_cast<std::ptrdiff_t>(i)) {
      return "controller '" + names[i] + "' is named twice";
    }
  }
  return "";
}

std::string ControllerRegistry::Check(const std::vector<std::string>& names,
                                      const ProblemCapabilities& problem) const {
  if (std::string bad = CheckNames(names); !bad.empty()) return bad;
  for (const std::string& name : names) {
    if (Find(name, problem) != nullptr) continue;
    // Why not: what the first entry of that name lacks.
    std::string why;
    for (const ControllerEntry& e : entries_) {
      if (e.name == name) {
        why = e.Missing(problem);
        break;
      }
    }
    return "controller '" + name + "' does not apply to problem '" + problem.problem + "' (it " +
           why + "); those that do: " + List(NamesFor(problem));
  }
  return "";
}

ControllerSettings ControllerRegistry::DefaultSettings() const {
  ControllerSettings s;
  for (const ControllerEntry& e : entries_) {
    for (const auto& section : e.sections) s.Add(*section);
  }
  return s;
}

std::vector<std::string> SplitNames(const std::string& list) {
  std::vector<std::string> names;
  std::string current;
  auto flush = [&] {
    const auto b = current.find_first_not_of(" \t");
    const auto e = current.find_last_not_of(" \t");
    if (b != std::string::npos) names.push_back(current.substr(b, e - b + 1));
    current.clear();
  };
  for (char c : list) {
    if (c == ',') {
      flush();
    } else {
      current += c;
    }
  }
  flush();
  return names;
}

ControllerRegistry BuiltinControllers() {
  ControllerRegistry r;
  r.Add(DpEntry());
  r.Add(EcmsEntry());
  r.Add(AdaptiveEcmsEntry());
  r.Add(PmpEntry());
  r.Add(ParallelRuleEntry());
  r.Add(PowerFollowerEntry());
  r.Add(ThermostatEntry());
  r.Add(FilterEntry());
  r.Add(HysteresisEntry());
  r.Add(CruiseEntry());
  return r;
}

}  // namespace dpem::controllers
