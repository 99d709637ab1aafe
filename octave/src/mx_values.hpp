// The front end's value layer on the MEX C API (mex.h), which both Octave (mkoctfile --mex) and
// MATLAB (mex) implement, so that one source builds for both: reading mxArrays with the name of
// the field they came from, so that every complaint says which field ("grd.Nx{1}",
// "options.MyInf") is wrong, and building the result's structs and cells with an owner that
// destroys whatever an error leaves half-built.
#pragma once

#include <mex.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace dpem::dpm {

// An mxArray this code created (or got back from a call) and has not handed on: destroyed with
// the owner, so that an error path leaks nothing and a solve's thousands of model calls do not
// pile up arrays until the MEX function returns (when Octave and MATLAB would free them).
struct MxDeleter {
  void operator()(mxArray* a) const { mxDestroyArray(a); }
};
using MxPtr = std::unique_ptr<mxArray, MxDeleter>;

// mxGetClassName (with "complex", "sparse"), or "missing value" for the null an unset cell entry
// or field reads as.
std::string ClassName(const mxArray* value);

// The scalar struct `value` (returned), or an error naming `name`.
const mxArray* Struct(const mxArray* value, const std::string& name);
bool HasField(const mxArray* s, const char* field);
// Field `field` of the scalar struct `s`, null when absent (or unset).
const mxArray* GetField(const mxArray* s, const char* field);
// Field `field` of `s` (named `name.field` in errors); an error when it is absent.
const mxArray* Field(const mxArray* s, const std::string& name, const char* field);
// The entries of the cell `value`, exactly `count` of them (count < 0: any number); an unset
// entry is null.
std::vector<const mxArray*> Cells(const mxArray* value, const std::string& name, int count = -1);
// A real, finite (unless allow_inf) scalar.
double Scalar(const mxArray* value, const std::string& name, bool allow_inf = false);
// A positive integer scalar.
int Count(const mxArray* value, const std::string& name);
// A real array's values (any class, as doubles), `count` of them (count < 0: any number); finite
// unless allow_nonfinite.
std::vector<double> Vector(const mxArray* value, const std::string& name, int count = -1,
                           bool allow_nonfinite = false);
// 'on'/'off' or a logical/number (nonzero is on), as DPM's switches accept both.
bool Switch(const mxArray* value, const std::string& name);
// A string.
std::string Text(const mxArray* value, const std::string& name);
// A number as a message shows it: 2.5, 1e-08, inf (std::to_string gives 2.500000).
std::string Number(double v);
// The field names of the struct `s`, in order.
std::vector<std::string> FieldNames(const mxArray* s);
// Errors naming the first field of `s` that is not in `known` ("grd.Nxx: unknown field").
void RejectUnknownFields(const mxArray* s, const std::string& name,
                         const std::vector<std::string>& known,
                         const std::string& what = "unknown field");

// Numeric (full, real) or logical: what every numeric field and model output must be.
bool IsRealArray(const mxArray* value);
// Converts the real array `value` to doubles: numel(value) values into `out`, or (broadcast, a
// 1-element `value`) its one value into all `count` of them. The model's outputs may be double,
// single, an integer class or logical (a mask I = P > Pmax is), as Octave's and MATLAB's own
// arithmetic accepts them all.
void CopyDoubles(const mxArray* value, double* out, int64_t count);

// Building values: a double matrix of rows x cols (uninitialized: its data, in column-major
// order, is the caller's to fill), a row vector, a scalar, a string.
MxPtr DoubleMatrix(int64_t rows, int64_t cols);
MxPtr Row(const double* values, int64_t count);
MxPtr Double(double v);
MxPtr String(const std::string& s);

// A 1 x 1 struct built field by field; setting a field again replaces its value (the result
// lets DPM's own fields win over a model's signal of the same name).
class StructBuilder {
 public:
  StructBuilder();
  void Set(const std::string& field, MxPtr value);
  MxPtr Release() { return std::move(struct_); }

 private:
  MxPtr struct_;
};

// A 1 x n cell from its entries.
MxPtr CellRow(std::vector<MxPtr> entries);

}  // namespace dpem::dpm
