// A CSV file with a header row, such as the tick log of `terrapod run --log`: its cells as
// text, found by column name. The readers of logs (the gait diagram, the sensing report) build
// on it.
#pragma once

#include <string>
#include <vector>

namespace terrapod {

struct CsvTable {
  std::string path;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;  // each as many cells as the header
  std::vector<int> line;                       // each row's line in the file (the header is 1)

  // The index of the column called `name`, or -1.
  int Column(const std::string& name) const;
  // The index of the column called `name`; throws InputError naming the file if there is none,
  // `expected` saying what the header should have.
  int RequireColumn(const std::string& name, const std::string& expected) const;
  // The cell of row `r` (an index into rows) in `column` as a finite number, or as 0/1; throws
  // InputError naming the file, the row's line and the column otherwise.
  double Number(std::size_t r, int column) const;
  bool Flag(std::size_t r, int column) const;
};

// Reads `path` (empty lines are skipped); throws InputError naming the file if it cannot be
// read, is empty, or has a row whose cell count differs from the header's.
CsvTable ReadCsvTable(const std::string& path);

}  // namespace terrapod
