#include "dpem/models/mat_writer.hpp"

#include <matio.h>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <memory>
#include <stdexcept>

#include "dpem/base/atomic_file.hpp"

namespace dpem::models {

namespace {

struct VarDeleter {
  void operator()(matvar_t* v) const { Mat_VarFree(v); }
};
using VarPtr = std::unique_ptr<matvar_t, VarDeleter>;

VarPtr Create(const std::string& name, const MatValue& value);

VarPtr CreateStruct(const std::string& name, const MatValue& value) {
  // Unique, valid field names, in order.
  std::vector<std::string> names;
  for (const auto& [field, v] : value.fields()) {
    std::string n = MatFieldName(field);
    const std::string base = n;
    for (int k = 2; std::find(names.begin(), names.end(), n) != names.end(); ++k) {
      n = base.substr(0, 60) + "_" + std::to_string(k);
    }
    names.push_back(n);
  }
  std::vector<const char*> pointers;  // null-terminated, as libmatio wants it
  for (const std::string& n : names) pointers.push_back(n.c_str());
  pointers.push_back(nullptr);
  const size_t dims[2] = {1, 1};
  VarPtr s(Mat_VarCreateStruct2(name.c_str(), 2, dims, pointers.data()));
  if (!s) throw std::runtime_error("cannot create the struct '" + name + "'");
  for (std::size_t i = 0; i < names.size(); ++i) {
    VarPtr field = Create(names[i], value.fields()[i].second);
    // The struct takes the field over.
    Mat_VarSetStructFieldByName(s.get(), names[i].c_str(), 0, field.release());
  }
  return s;
}

VarPtr CreateCell(const std::string& name, const MatValue& value) {
  size_t dims[2] = {value.items().size(), 1};
  VarPtr c(Mat_VarCreate(name.c_str(), MAT_C_CELL, MAT_T_CELL, 2, dims, nullptr, 0));
  if (!c) throw std::runtime_error("cannot create the cell '" + name + "'");
  for (std::size_t i = 0; i < value.items().size(); ++i) {
    VarPtr item = Create("", value.items()[i]);
    Mat_VarSetCell(c.get(), static_cast<int>(i), item.release());
  }
  return c;
}

VarPtr Create(const std::string& name, const MatValue& value) {
  switch (value.kind()) {
    case MatValue::Kind::kStruct:
      return CreateStruct(name, value);
    case MatValue::Kind::kCell:
      return CreateCell(name, value);
    case MatValue::Kind::kText: {
      // One byte per character: non-ASCII bytes become '?'. Stored as UTF-8: libmatio 1.5.23
      // corrupts the fields after a uint8 char array in a compressed struct.
      std::string ascii = value.text();
      for (char& c : ascii) {
        if (static_cast<unsigned char>(c) >= 0x80) c = '?';
      }
      size_t dims[2] = {1, ascii.size()};
      return VarPtr(Mat_VarCreate(name.c_str(), MAT_C_CHAR, MAT_T_UTF8, 2, dims, ascii.data(), 0));
    }
    case MatValue::Kind::kLogical: {
      std::uint8_t b = value.numbers().front() != 0.0 ? 1 : 0;
      size_t dims[2] = {1, 1};
      return VarPtr(
          Mat_VarCreate(name.c_str(), MAT_C_UINT8, MAT_T_UINT8, 2, dims, &b, MAT_F_LOGICAL));
    }
    case MatValue::Kind::kNumbers:
      break;
  }
  size_t dims[2] = {value.numbers().size(), 1};
  return VarPtr(Mat_VarCreate(name.c_str(), MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims,
                              const_cast<double*>(value.numbers().data()), 0));
}

}  // namespace

MatValue MatValue::Number(double value) {
  MatValue v;
  v.numbers_ = {value};
  v.scalar_ = true;
  return v;
}

MatValue MatValue::Column(std::vector<double> values) {
  MatValue v;
  v.numbers_ = std::move(values);
  return v;
}

MatValue MatValue::Text(std::string text) {
  MatValue v;
  v.kind_ = Kind::kText;
  v.text_ = std::move(text);
  return v;
}

MatValue MatValue::Logical(bool value) {
  MatValue v;
  v.kind_ = Kind::kLogical;
  v.numbers_ = {value ? 1.0 : 0.0};
  v.scalar_ = true;
  return v;
}

MatValue MatValue::Struct(std::vector<std::pair<std::string, MatValue>> fields) {
  MatValue v;
  v.kind_ = Kind::kStruct;
  v.fields_ = std::move(fields);
  return v;
}

MatValue MatValue::Cell(std::vector<MatValue> items) {
  MatValue v;
  v.kind_ = Kind::kCell;
  v.items_ = std::move(items);
  return v;
}

std::string MatFieldName(const std::string& name) {
  std::string out;
  for (const char c : name) {
    out += std::isalnum(static_cast<unsigned char>(c)) || c == '_' ? c : '_';
  }
  if (out.empty() || !std::isalpha(static_cast<unsigned char>(out.front()))) out = "x" + out;
  return out.substr(0, 63);
}

void WriteMatFile(const std::filesystem::path& path,
                  const std::vector<std::pair<std::string, MatValue>>& variables,
                  MatVersion version) {
  base::CreateParentFolder(path);
  const std::filesystem::path temp = base::TemporaryNameFor(path);
  mat_t* mat = Mat_CreateVer(temp.c_str(), nullptr,
                             version == MatVersion::kV73 ? MAT_FT_MAT73 : MAT_FT_MAT5);
  if (mat == nullptr) throw std::runtime_error(temp.string() + ": cannot create the MAT-file");
  bool ok = true;
  std::string failed;
  for (const auto& [name, value] : variables) {
    VarPtr var = Create(MatFieldName(name), value);
    const auto compression =
        version == MatVersion::kV5 ? MAT_COMPRESSION_ZLIB : MAT_COMPRESSION_NONE;
    if (!var || Mat_VarWrite(mat, var.get(), compression) != 0) {
      ok = false;
      failed = name;
      break;
    }
  }
  Mat_Close(mat);
  if (!ok) {
    std::error_code ignored;
    std::filesystem::remove(temp, ignored);
    throw std::runtime_error(path.string() + ": writing the variable '" + failed + "' failed");
  }
  base::CommitTemporary(temp, path);
}

}  // namespace dpem::models
