#include "mx_values.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <new>
#include <sstream>

#include "dpm_error.hpp"

namespace dpem::dpm {

namespace {

template <class T>
void Convert(const void* data, double* out, int64_t values, int64_t count) {
  const T* in = static_cast<const T*>(data);
  if (values == 1 && count != 1) {
    std::fill_n(out, count, static_cast<double>(in[0]));
  } else {
    for (int64_t i = 0; i < values; ++i) out[i] = static_cast<double>(in[i]);
  }
}

void CheckReal(const mxArray* value, const std::string& name) {
  if (!IsRealArray(value)) {
    throw DpmError(name + ": expected a real number, got a " + ClassName(value));
  }
}

}  // namespace

std::string ClassName(const mxArray* value) {
  if (value == nullptr) return "missing value";
  std::string name = mxGetClassName(value);
  if (mxIsComplex(value)) name = "complex " + name;
  if (mxIsSparse(value)) name = "sparse " + name;
  return name;
}

std::string Number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

bool IsRealArray(const mxArray* value) {
  return value != nullptr && (mxIsNumeric(value) || mxIsLogical(value)) && !mxIsComplex(value) &&
         !mxIsSparse(value);
}

void CopyDoubles(const mxArray* value, double* out, int64_t count) {
  const auto values = static_cast<int64_t>(mxGetNumberOfElements(value));
  const void* data = mxGetData(value);
  if (values == 0) return;
  switch (mxGetClassID(value)) {
    case mxDOUBLE_CLASS:
      if (values == count) {
        std::memcpy(out, data, static_cast<std::size_t>(count) * sizeof(double));
      } else {
        Convert<double>(data, out, values, count);
      }
      return;
    case mxSINGLE_CLASS:
      return Convert<float>(data, out, values, count);
    case mxLOGICAL_CLASS:
      return Convert<mxLogical>(data, out, values, count);
    case mxINT8_CLASS:
      return Convert<int8_t>(data, out, values, count);
    case mxUINT8_CLASS:
      return Convert<uint8_t>(data, out, values, count);
    case mxINT16_CLASS:
      return Convert<int16_t>(data, out, values, count);
    case mxUINT16_CLASS:
      return Convert<uint16_t>(data, out, values, count);
    case mxINT32_CLASS:
      return Convert<int32_t>(data, out, values, count);
    case mxUINT32_CLASS:
      return Convert<uint32_t>(data, out, values, count);
    case mxINT64_CLASS:
      return Convert<int64_t>(data, out, values, count);
    case mxUINT64_CLASS:
      return Convert<uint64_t>(data, out, values, count);
    default:
      throw DpmError(std::string("a ") + mxGetClassName(value) + " is not a real array");
  }
}

const mxArray* Struct(const mxArray* value, const std::string& name) {
  if (value == nullptr || !mxIsStruct(value) || mxGetNumberOfElements(value) != 1) {
    throw DpmError(name + ": expected a scalar struct, got a " + ClassName(value));
  }
  return value;
}

bool HasField(const mxArray* s, const char* field) { return mxGetFieldNumber(s, field) >= 0; }

const mxArray* GetField(const mxArray* s, const char* field) { return mxGetField(s, 0, field); }

const mxArray* Field(const mxArray* s, const std::string& name, const char* field) {
  if (!HasField(s, field)) throw DpmError(name + "." + field + ": missing (required)");
  return GetField(s, field);
}

std::vector<const mxArray*> Cells(const mxArray* value, const std::string& name, int count) {
  if (value == nullptr || !mxIsCell(value)) {
    throw DpmError(name + ": expected a cell array, got a " + ClassName(value));
  }
  const auto n = static_cast<int64_t>(mxGetNumberOfElements(value));
  if (count >= 0 && n != count) {
    throw DpmError(name + ": expected " + std::to_string(count) + " entries, got " +
                   std::to_string(n));
  }
  std::vector<const mxArray*> c(static_cast<std::size_t>(n));
  for (int64_t i = 0; i < n; ++i) {
    c[static_cast<std::size_t>(i)] = mxGetCell(value, static_cast<mwIndex>(i));
  }
  return c;
}

double Scalar(const mxArray* value, const std::string& name, bool allow_inf) {
  CheckReal(value, name);
  const auto n = static_cast<int64_t>(mxGetNumberOfElements(value));
  if (n != 1) {
    throw DpmError(name + ": expected a scalar, got " + std::to_string(n) + " values");
  }
  double v = 0.0;
  CopyDoubles(value, &v, 1);
  if (std::isnan(v) || (!allow_inf && std::isinf(v))) {
    throw DpmError(name + ": expected a finite number, got " + Number(v));
  }
  return v;
}

int Count(const mxArray* value, const std::string& name) {
  const double v = Scalar(value, name);
  if (v < 1 || v != std::floor(v) || v > 1e9) {
    throw DpmError(name + ": expected a positive integer, got " + Number(v));
  }
  return static_cast<int>(v);
}

std::vector<double> Vector(const mxArray* value, const std::string& name, int count,
                           bool allow_nonfinite) {
  CheckReal(value, name);
  const auto n = static_cast<int64_t>(mxGetNumberOfElements(value));
  if (count >= 0 && n != count) {
    throw DpmError(name + ": expected " + std::to_string(count) + " values, got " +
                   std::to_string(n));
  }
  std::vector<double> v(static_cast<std::size_t>(n));
  CopyDoubles(value, v.data(), n);
  for (std::size_t i = 0; i < v.size() && !allow_nonfinite; ++i) {
    if (!std::isfinite(v[i])) {
      throw DpmError(name + ": value " + std::to_string(i + 1) + " is not finite");
    }
  }
  return v;
}

bool Switch(const mxArray* value, const std::string& name) {
  if (value != nullptr && mxIsChar(value)) {
    const std::string s = Text(value, name);
    if (s == "on") return true;
    if (s == "off") return false;
    throw DpmError(name + ": expected 'on' or 'off', got '" + s + "'");
  }
  return Scalar(value, name) != 0.0;
}

std::string Text(const mxArray* value, const std::string& name) {
  if (value == nullptr || !mxIsChar(value)) {
    throw DpmError(name + ": expected a string, got a " + ClassName(value));
  }
  // mxArrayToString's copy is mxMalloc'd: freed here, whatever the std::string does.
  std::unique_ptr<char, decltype(&mxFree)> s(mxArrayToString(value), &mxFree);
  if (!s) throw DpmError(name + ": not a string Octave or MATLAB can convert");
  return std::string(s.get());
}

std::vector<std::string> FieldNames(const mxArray* s) {
  std::vector<std::string> names;
  const int n = mxGetNumberOfFields(s);
  for (int f = 0; f < n; ++f) names.emplace_back(mxGetFieldNameByNumber(s, f));
  return names;
}

void RejectUnknownFields(const mxArray* s, const std::string& name,
                         const std::vector<std::string>& known, const std::string& what) {
  for (const std::string& field : FieldNames(s)) {
    if (std::find(known.begin(), known.end(), field) != known.end()) continue;
    std::string list;
    for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
    throw DpmError(name + "." + field + ": " + what + " (known: " + list + ")");
  }
}

MxPtr DoubleMatrix(int64_t rows, int64_t cols) {
  // Uninitialized (MATLAB R2015a on; Octave has it): every caller fills the whole array, and the
  // zeroing of mxCreateDoubleMatrix would be one more pass over each model call's pairs.
  MxPtr m(mxCreateUninitNumericMatrix(static_cast<mwSize>(rows), static_cast<mwSize>(cols),
                                      mxDOUBLE_CLASS, mxREAL));
  if (!m) throw std::bad_alloc();
  return m;
}

MxPtr Row(const double* values, int64_t count) {
  MxPtr r = DoubleMatrix(1, count);
  if (count > 0) std::copy_n(values, count, static_cast<double*>(mxGetData(r.get())));
  return r;
}

MxPtr Double(double v) {
  MxPtr m(mxCreateDoubleScalar(v));
  if (!m) throw std::bad_alloc();
  return m;
}

MxPtr String(const std::string& s) {
  MxPtr m(mxCreateString(s.c_str()));
  if (!m) throw std::bad_alloc();
  return m;
}

StructBuilder::StructBuilder() : struct_(mxCreateStructMatrix(1, 1, 0, nullptr)) {
  if (!struct_) throw std::bad_alloc();
}

void StructBuilder::Set(const std::string& field, MxPtr value) {
  int number = mxGetFieldNumber(struct_.get(), field.c_str());
  if (number < 0) number = mxAddField(struct_.get(), field.c_str());
  if (number < 0) throw DpmError("cannot add the field '" + field + "' to a struct");
  // mxSetFieldByNumber does not free what it replaces.
  if (mxArray* old = mxGetFieldByNumber(struct_.get(), 0, number)) mxDestroyArray(old);
  mxSetFieldByNumber(struct_.get(), 0, number, value.release());
}

MxPtr CellRow(std::vector<MxPtr> entries) {
  MxPtr c(mxCreateCellMatrix(1, static_cast<mwSize>(entries.size())));
  if (!c) throw std::bad_alloc();
  for (std::size_t i = 0; i < entries.size(); ++i) {
    mxSetCell(c.get(), static_cast<mwIndex>(i), entries[i].release());
  }
  return c;
}

}  // namespace dpem::dpm
