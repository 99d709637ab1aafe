#include "octave_values.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "dpm_error.hpp"

namespace dpem::dpm {

namespace {

// Numeric or logical, real, and not empty: what every numeric field must be.
NDArray RealArray(const octave_value& value, const std::string& name) {
  if (!(value.isnumeric() || value.islogical()) || value.iscomplex()) {
    throw DpmError(name + ": expected a real number, got a " + value.class_name());
  }
  return value.array_value();
}

}  // namespace

std::string Number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

octave_scalar_map Struct(const octave_value& value, const std::string& name) {
  if (!value.isstruct() || value.numel() != 1) {
    throw DpmError(name + ": expected a scalar struct, got a " + value.class_name());
  }
  return value.scalar_map_value();
}

octave_value Field(const octave_scalar_map& s, const std::string& name, const std::string& field) {
  if (!s.isfield(field)) throw DpmError(name + "." + field + ": missing (required)");
  return s.getfield(field);
}

Cell Cells(const octave_value& value, const std::string& name, int count) {
  if (!value.iscell())
    throw DpmError(name + ": expected a cell array, got a " + value.class_name());
  Cell c = value.cell_value();
  if (count >= 0 && c.numel() != count) {
    throw DpmError(name + ": expected " + std::to_string(count) + " entries, got " +
                   std::to_string(c.numel()));
  }
  return c;
}

double Scalar(const octave_value& value, const std::string& name, bool allow_inf) {
  const NDArray a = RealArray(value, name);
  if (a.numel() != 1) {
    throw DpmError(name + ": expected a scalar, got " + std::to_string(a.numel()) + " values");
  }
  const double v = a(0);
  if (std::isnan(v) || (!allow_inf && std::isinf(v))) {
    throw DpmError(name + ": expected a finite number, got " + Number(v));
  }
  return v;
}

int Count(const octave_value& value, const std::string& name) {
  const double v = Scalar(value, name);
  if (v < 1 || v != std::floor(v) || v > 1e9) {
    throw DpmError(name + ": expected a positive integer, got " + Number(v));
  }
  return static_cast<int>(v);
}

std::vector<double> Vector(const octave_value& value, const std::string& name, int count) {
  const NDArray a = RealArray(value, name);
  if (count >= 0 && a.numel() != count) {
    throw DpmError(name + ": expected " + std::to_string(count) + " values, got " +
                   std::to_string(a.numel()));
  }
  std::vector<double> v(a.data(), a.data() + a.numel());
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i])) {
      throw DpmError(name + ": value " + std::to_string(i + 1) + " is not finite");
    }
  }
  return v;
}

bool Switch(const octave_value& value, const std::string& name) {
  if (value.is_string()) {
    const std::string s = value.string_value();
    if (s == "on") return true;
    if (s == "off") return false;
    throw DpmError(name + ": expected 'on' or 'off', got '" + s + "'");
  }
  return Scalar(value, name) != 0.0;
}

std::string Text(const octave_value& value, const std::string& name) {
  if (!value.is_string()) throw DpmError(name + ": expected a string, got a " + value.class_name());
  return value.string_value();
}

void RejectUnknownFields(const octave_scalar_map& s, const std::string& name,
                         const std::vector<std::string>& known, const std::string& what) {
  const string_vector fields = s.fieldnames();
  for (octave_idx_type i = 0; i < fields.numel(); ++i) {
    if (std::find(known.begin(), known.end(), fields(i)) != known.end()) continue;
    std::string list;
    for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
    throw DpmError(name + "." + fields(i) + ": " + what + " (known: " + list + ")");
  }
}

}  // namespace dpem::dpm
