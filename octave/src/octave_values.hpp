// Reading Octave values with the name of the field they came from, so that every complaint says
// which field ("grd.Nx{1}", "options.MyInf") is wrong.
#pragma once

#include <octave/oct.h>
#include <octave/ov-struct.h>

#include <string>
#include <vector>

namespace dpem::dpm {

// The scalar struct `value`, or an error naming `name`.
octave_scalar_map Struct(const octave_value& value, const std::string& name);
// Field `field` of `s` (named `name.field` in errors); an error when it is absent.
octave_value Field(const octave_scalar_map& s, const std::string& name, const std::string& field);
// The cell `value` with exactly `count` entries (count < 0: any number).
Cell Cells(const octave_value& value, const std::string& name, int count = -1);
// A real, finite (unless allow_inf) scalar.
double Scalar(const octave_value& value, const std::string& name, bool allow_inf = false);
// A positive integer scalar.
int Count(const octave_value& value, const std::string& name);
// A real vector (any orientation) of finite values, `count` of them (count < 0: any number).
std::vector<double> Vector(const octave_value& value, const std::string& name, int count = -1);
// 'on'/'off' or a logical/number (nonzero is on), as DPM's switches accept both.
bool Switch(const octave_value& value, const std::string& name);
// A string.
std::string Text(const octave_value& value, const std::string& name);
// A number as a message shows it: 2.5, 1e-08, inf (std::to_string gives 2.500000).
std::string Number(double v);
// Errors naming the first field of `s` that is not in `known` ("grd.Nxx: unknown field").
void RejectUnknownFields(const octave_scalar_map& s, const std::string& name,
                         const std::vector<std::string>& known,
                         const std::string& what = "unknown field");

}  // namespace dpem::dpm
