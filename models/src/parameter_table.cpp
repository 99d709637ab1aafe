#include "dpem/models/parameter_table.hpp"

#include <sstream>
#include <utility>

#include "dpem/models/data_error.hpp"
#include "dpem/models/input_file.hpp"

namespace dpem::models {

namespace {

// The line up to (not including) its third comma outside double quotes.
std::string LeadingFields(const std::string& line) {
  bool quoted = false;
  int commas = 0;
  for (std::size_t i = 0; i < line.size(); ++i) {
    if (line[i] == '"') quoted = !quoted;
    if (line[i] == ',' && !quoted && ++commas == 3) return line.substr(0, i);
  }
  return line;
}

}  // namespace

ParameterTable ParameterTable::Read(const std::filesystem::path& path) {
  return Parse(ReadInputFile(path), path.string());
}

ParameterTable ParameterTable::Parse(const std::string& text, const std::string& source) {
  // Line by line, so that the numbering CsvTable reports stays that of the file.
  std::istringstream in(text);
  std::string line, kept;
  while (std::getline(in, line)) kept += LeadingFields(line) + "\n";
  return FromTable(CsvTable::Parse(kept, source));
}

ParameterTable ParameterTable::FromTable(CsvTable table) {
  for (const char* column : {"parameter", "value"}) {
    if (!table.has(column)) {
      throw DataError(table.source() + ": missing column '" + std::string(column) + "'");
    }
  }
  const int c = table.Find("parameter");
  for (int r = 0; r < table.num_rows(); ++r) {
    for (int q = 0; q < r; ++q) {
      if (table.cell(r, c) == table.cell(q, c)) {
        throw DataError(table.Where(r) + "parameter '" + table.cell(r, c) +
                        "' already appeared on line " + std::to_string(table.line(q)));
      }
    }
  }
  return ParameterTable(std::move(table));
}

int ParameterTable::Row(const std::string& name) const {
  const int c = table_.Find("parameter");
  for (int r = 0; r < table_.num_rows(); ++r) {
    if (table_.cell(r, c) == name) return r;
  }
  return -1;
}

double ParameterTable::Value(const std::string& name) const {
  const int r = Row(name);
  if (r < 0) throw DataError(source() + ": no parameter '" + name + "'");
  try {
    return table_.Number(r, "value");
  } catch (const DataError& e) {
    throw DataError(std::string(e.what()) + " (parameter '" + name + "')");
  }
}

std::string ParameterTable::Unit(const std::string& name) const {
  const int r = Row(name);
  if (r < 0) throw DataError(source() + ": no parameter '" + name + "'");
  const int c = table_.Find("unit");
  return c < 0 ? "" : table_.cell(r, c);
}

}  // namespace dpem::models
