#pragma once
/// @file
/// The CSV files the commands write (docs/outputs.md, docs/sweeps.md), read back for the report
/// pages: a header line, then rows of the same width; a cell holding a comma, a quote or a
/// newline is quoted with doubled quotes (tools/studies/sweep.cc's CsvCell).

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace bifurc::report {

/// A CSV file as text cells.
struct CsvTable {
  std::string path;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;

  /// Index of column `name`, or -1.
  int Find(const std::string& name) const;
  /// Index of column `name`. @throws InputError "PATH: no column NAME".
  int Column(const std::string& name) const;
};

/// Parses CSV text; `path` names it in errors.
/// @throws InputError "PATH:LINE: ..." for a row of another width or an unterminated quote.
CsvTable ParseCsv(const std::string& text, const std::string& path);

/// Reads and parses the file at `path` (InputError naming it when missing or malformed).
CsvTable ReadCsv(const std::string& path);

/// A cell as JSON: empty is null, a number is a number (integers as integers), anything else
/// the text.
nlohmann::json CellJson(const std::string& cell);

/// Column-wise JSON of a table: {"columns": header, "data": [[cells of column 0], ...]} with
/// CellJson cells (compact for the pages' charts and tables).
nlohmann::json ColumnsJson(const CsvTable& table);

}  // namespace bifurc::report
