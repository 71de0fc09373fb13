#include "terrapod/io/csv_table.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "input_file.h"
#include "split_fields.h"
#include "terrapod/io/input_error.h"

namespace terrapod {
namespace {

std::vector<std::string> SplitCsv(const std::string& line) {
  return line.empty() ? std::vector<std::string>{} : SplitFields(line, ',');
}

}  // namespace

int CsvTable::Column(const std::string& name) const {
  const auto found = std::find(header.begin(), header.end(), name);
  return found == header.end() ? -1 : static_cast<int>(found - header.begin());
}

int CsvTable::RequireColumn(const std::string& name, const std::string& expected) const {
  const int c = Column(name);
  if (c < 0) throw InputError(path, "header", expected, "no " + name + " column");
  return c;
}

double CsvTable::Number(std::size_t r, int column) const {
  const std::string& cell = rows[r][column];
  char* end = nullptr;
  const double value = std::strtod(cell.c_str(), &end);
  if (end == cell.c_str() || *end != '\0' || !std::isfinite(value)) {
    throw InputError(path, "row " + std::to_string(line[r]) + ", " + header[column], "a number",
                     cell);
  }
  return value;
}

bool CsvTable::Flag(std::size_t r, int column) const {
  const std::string& cell = rows[r][column];
  if (cell != "0" && cell != "1") {
    throw InputError(path, "row " + std::to_string(line[r]) + ", " + header[column], "0 or 1",
                     cell);
  }
  return cell == "1";
}

CsvTable ReadCsvTable(const std::string& path) {
  std::stringstream in(ReadInputFile(path));
  CsvTable table;
  table.path = path;
  std::string line;
  if (!std::getline(in, line)) throw InputError(path, "header", "a CSV header", "an empty file");
  table.header = SplitCsv(line);
  for (int number = 2; std::getline(in, line); ++number) {
    if (line.empty()) continue;
    std::vector<std::string> cells = SplitCsv(line);
    if (cells.size() != table.header.size()) {
      throw InputError(path, "row " + std::to_string(number),
                       std::to_string(table.header.size()) + " columns",
                       std::to_string(cells.size()));
    }
    table.rows.push_back(std::move(cells));
    table.line.push_back(number);
  }
  return table;
}

}  // namespace terrapod
