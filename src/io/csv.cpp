#include "io/csv.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "core/text.hpp"
#include "io/read_file.hpp"

namespace wearplace::io {

namespace {

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string::npos) return {};
  const auto last = s.find_last_not_of(" \t\r");
  return s.substr(first, last - first + 1);
}

// split on commas, or on runs of spaces and tabs; `columns` gets the 1-based character column where each
// cell starts
std::vector<std::string> split(const std::string& line, std::vector<int>& columns, bool whitespace = false) {
  std::vector<std::string> cells;
  columns.clear();
  if (whitespace) {
    std::size_t start = line.find_first_not_of(" \t\r");
    while (start != std::string::npos) {
      const std::size_t end = line.find_first_of(" \t\r", start);
      columns.push_back(static_cast<int>(start) + 1);
      cells.push_back(line.substr(start, end == std::string::npos ? std::string::npos : end - start));
      start = end == std::string::npos ? end : line.find_first_not_of(" \t\r", end);
    }
    return cells;
  }
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    columns.push_back(static_cast<int>(start) + 1);
    cells.push_back(trim(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start)));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return cells;
}

std::string unquote(const std::string& s) {
  if (s.size() >= 2 && s.front() == '"' && s.back() == '"') return s.substr(1, s.size() - 2);
  return s;
}

int find_column(const std::vector<std::string>& header, const std::string& name) {
  const auto it = std::find(header.begin(), header.end(), name);
  return it == header.end() ? -1 : static_cast<int>(it - header.begin());
}

std::size_t column_or_throw(const std::string& file, const std::vector<std::string>& header, const std::string& name) {
  const int c = find_column(header, name);
  if (c < 0)
    throw InputError(Problem{{file, 1, 0, {}},
                             fmt::format("missing column '{}'{}", name, did_you_mean(name, header)),
                             "columns found: " + quoted_list(header)});
  return static_cast<std::size_t>(c);
}

}  // namespace

int CsvTable::column(const std::string& name) const { return find_column(header, name); }
std::size_t CsvTable::require_column(const std::string& name) const { return column_or_throw(file, header, name); }

CsvTable parse_numeric_csv(const std::string& text, const std::string& name, CsvDelimiter delimiter) {
  CsvTable table;
  bool whitespace = delimiter == CsvDelimiter::kWhitespace;
  table.file = name;
  std::istringstream in(text);
  std::string line;
  std::vector<int> columns;
  int line_number = 0;
  bool have_header = false;
  while (std::getline(in, line)) {
    ++line_number;
    const std::string content = trim(line);
    if (content.empty() || content.front() == '#') continue;
    // a header without a comma: the columns are separated by spaces (UR's RTDE record example)
    if (!have_header && delimiter == CsvDelimiter::kCommaOrWhitespace) whitespace = content.find(',') == std::string::npos;
    std::vector<std::string> cells = split(line, columns, whitespace);
    if (!have_header) {
      for (std::size_t c = 0; c < cells.size(); ++c) {
        std::string cell = unquote(cells[c]);
        if (cell.empty())
          throw InputError(Problem{{name, line_number, columns[c], {}}, fmt::format("header column {} has no name", c + 1),
                                   "give every column a name"});
        if (std::find(table.header.begin(), table.header.end(), cell) != table.header.end())
          throw InputError(Problem{{name, line_number, columns[c], cell}, "column name given twice", "rename one of them"});
        table.header.push_back(std::move(cell));
      }
      have_header = true;
      continue;
    }
    if (cells.size() != table.header.size())
      throw InputError(Problem{{name, line_number, 0, {}},
                               fmt::format("row has {} cells, the header has {} columns", cells.size(), table.header.size()),
                               "every row needs one value per header column"});
    std::vector<double> row(cells.size());
    for (std::size_t c = 0; c < cells.size(); ++c) {
      const std::string& cell = cells[c];
      const SourceLocation where{name, line_number, columns[c], table.header[c]};
      if (cell.empty()) throw InputError(Problem{where, "empty cell", "write a number"});
      double value = 0.0;
      const DecimalParse parsed = parse_decimal(cell, value);
      if (parsed == DecimalParse::kNotANumber)
        throw InputError(Problem{where, fmt::format("'{}' is not a number", cell), "write a decimal number such as 0.25 or -1e-3"});
      if (parsed == DecimalParse::kOutOfRange || !std::isfinite(value))
        throw InputError(Problem{where, fmt::format("'{}' is out of range", cell), "write a finite number"});
      row[c] = value;
    }
    table.rows.push_back(std::move(row));
    table.lines.push_back(line_number);
  }
  if (!have_header) throw InputError(Problem{{name, 0, 0, {}}, "the file is empty: no header row", "the first line names the columns"});
  return table;
}

CsvTable read_numeric_csv(const std::string& path, CsvDelimiter delimiter) {
  const std::optional<std::string> text = read_file(path);
  if (!text) throw InputError(Problem{{path, 0, 0, {}}, "cannot open the file", "check the path and its permissions"});
  return parse_numeric_csv(*text, path, delimiter);
}

}  // namespace wearplace::io

namespace wearplace::io {

int TextCsvTable::column(const std::string& name) const { return find_column(header, name); }
std::size_t TextCsvTable::require_column(const std::string& name) const { return column_or_throw(file, header, name); }

std::vector<std::string> TextCsvTable::Row::strings() const {
  std::vector<std::string> out;
  for (std::size_t c = 0; c < size(); ++c) out.emplace_back((*this)[c]);
  return out;
}

TextCsvTable parse_text_csv(const std::string& text, const std::string& name) {
  TextCsvTable t;
  t.file = name;
  // a row per line at most: room for all of them at once (candidates.csv has a quarter of a million)
  const std::size_t line_count = static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')) + 1;
  t.cells_.reserve(text.size());
  // the current row's cells go to the buffer as they come; a row is kept or dropped when it ends
  std::size_t row_start_cells = 0, row_start_ends = 0;
  int line = 1, row_line = 1;
  bool quoted = false, any = false;
  auto end_cell = [&] { t.ends_.push_back(t.cells_.size()); };
  auto end_row = [&] {
    end_cell();
    const std::size_t cells = t.ends_.size() - row_start_ends;
    const bool blank = cells == 1 && t.ends_.back() == row_start_cells;  // blank lines are skipped
    if (!blank) {
      if (t.header.empty()) {
        for (std::size_t k = row_start_ends; k < t.ends_.size(); ++k) t.header.emplace_back(t.cell(k));
        t.cells_.clear();
        t.ends_.clear();
        t.ends_.reserve(line_count * t.header.size());
        t.lines.reserve(line_count);
      } else {
        if (cells != t.header.size())
          throw InputError(Problem{{name, row_line, 0, {}},
                                   fmt::format("{} cells where the header has {}", cells, t.header.size()),
                                   "a text cell with a comma must be in double quotes"});
        t.lines.push_back(row_line);
      }
    } else {
      t.cells_.resize(row_start_cells);
      t.ends_.resize(row_start_ends);
    }
    row_start_cells = t.cells_.size();
    row_start_ends = t.ends_.size();
    any = false;
  };
  const char* const data = text.data();
  const std::size_t size = text.size();
  for (std::size_t i = 0; i < size; ++i) {
    const char c = data[i];
    if (quoted) {
      if (c == '"') {
        if (i + 1 < size && data[i + 1] == '"') {
          t.cells_ += '"';
          ++i;
        } else {
          quoted = false;
        }
      } else {
        if (c == '\n') ++line;
        t.cells_ += c;
      }
      continue;
    }
    if (!any) row_line = line;
    any = true;
    if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      end_cell();
    } else if (c == '\n') {
      end_row();
      ++line;
    } else if (c != '\r') {
      // the run of plain characters up to the next delimiter, at once
      std::size_t end = i + 1;
      while (end < size && data[end] != ',' && data[end] != '\n' && data[end] != '\r' && data[end] != '"') ++end;
      t.cells_.append(data + i, end - i);
      i = end - 1;
    }
  }
  if (quoted) throw InputError(Problem{{name, row_line, 0, {}}, "a quoted cell is not closed", "the file may be truncated"});
  if (any) end_row();
  if (t.header.empty()) throw InputError(Problem{{name, 0, 0, {}}, "empty CSV file", "is this a wearplace output folder?"});
  return t;
}

TextCsvTable read_text_csv(const std::string& path) {
  const std::optional<std::string> text = read_file(path);
  if (!text) throw InputError(fmt::format("cannot read '{}'", path), "is this a wearplace output folder? `wearplace run` writes one");
  return parse_text_csv(*text, path);
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + '"';
}

}  // namespace wearplace::io
