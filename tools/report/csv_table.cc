#include "tools/report/csv_table.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "pipeline/core/check.h"
#include "pipeline/core/file_io.h"

namespace bifurc::report {

using json = nlohmann::json;

int CsvTable::Find(const std::string& name) const {
  for (size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return static_cast<int>(i);
  return -1;
}

int CsvTable::Column(const std::string& name) const {
  const int i = Find(name);
  if (i < 0) throw InputError(path + ": no column " + Printable(name, 60));
  return i;
}

CsvTable ParseCsv(const std::string& text, const std::string& path) {
  CsvTable t;
  t.path = path;
  std::vector<std::string> row;
  std::string cell;
  bool quoted = false, any = false;
  int line = 1, row_line = 1;
  auto end_row = [&] {
    row.push_back(cell);
    cell.clear();
    if (t.header.empty()) {
      t.header = row;
    } else if (row.size() != t.header.size()) {
      throw InputError(path + ":" + std::to_string(row_line) + ": " + std::to_string(row.size()) +
                       " cells, the header has " + std::to_string(t.header.size()));
    } else {
      t.rows.push_back(row);
    }
    row.clear();
    any = false;
  };
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        cell += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        if (c == '\n') ++line;
        cell += c;
      }
      continue;
    }
    if (c == '"' && cell.empty()) {
      quoted = any = true;
    } else if (c == ',') {
      row.push_back(cell);
      cell.clear();
      any = true;
    } else if (c == '\n') {
      end_row();
      row_line = ++line;
    } else if (c != '\r') {
      cell += c;
      any = true;
    }
  }
  if (quoted) throw InputError(path + ":" + std::to_string(row_line) + ": unterminated quote");
  if (any || !cell.empty() || !row.empty()) end_row();
  if (t.header.empty()) throw InputError(path + ": empty (no header line)");
  return t;
}

CsvTable ReadCsv(const std::string& path) { return ParseCsv(ReadTextFile(path), path); }

json CellJson(const std::string& cell) {
  if (cell.empty()) return nullptr;
  const char* s = cell.c_str();
  char* end = nullptr;
  errno = 0;
  const long long i = std::strtoll(s, &end, 10);
  if (end == s + cell.size() && errno == 0) return i;
  errno = 0;
  const double d = std::strtod(s, &end);
  if (end == s + cell.size() && errno == 0 && std::isfinite(d)) return d;
  return cell;
}

json ColumnsJson(const CsvTable& t) {
  json data = json::array();
  for (size_t c = 0; c < t.header.size(); ++c) {
    json column = json::array();
    for (const auto& row : t.rows) column.push_back(CellJson(row[c]));
    data.push_back(column);
  }
  return {{"columns", t.header}, {"data", data}};
}

}  // namespace bifurc::report
