#pragma once
// Reading numeric CSV tables with errors that name the file, line and column.
//
// Format: a header row of column names, then rows of numbers separated by commas. Blank lines and
// lines starting with '#' are skipped; spaces around cells are ignored; CRLF line ends are accepted.
// Every cell must be a finite decimal number: text, NaN or infinity is an error naming row and column.

#include <string>
#include <vector>

#include "core/error.hpp"

namespace wearplace::io {

struct CsvTable {
  std::string file;
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;  // rows[i].size() == header.size()
  std::vector<int> lines;                 // line number (1-based) of each row in the file

  // index of a column, or -1
  int column(const std::string& name) const;
  // index of a column; an InputError listing the columns there are when it is missing
  std::size_t require_column(const std::string& name) const;
};

CsvTable read_numeric_csv(const std::string& path);
// `name` stands for the file name in messages
CsvTable parse_numeric_csv(const std::string& text, const std::string& name);

// A CSV table of text cells (RFC 4180 quoting: "a,b" and "say ""hi"""), for files with names in them,
// such as candidates.csv.
struct TextCsvTable {
  std::string file;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;  // rows[i].size() == header.size()
  std::vector<int> lines;
  int column(const std::string& name) const;
  std::size_t require_column(const std::string& name) const;  // InputError listing the columns
};
TextCsvTable parse_text_csv(const std::string& text, const std::string& name);
TextCsvTable read_text_csv(const std::string& path);

// One CSV cell: quoted (and inner quotes doubled) when it holds a comma, a quote or a line break.
std::string csv_field(const std::string& s);

}  // namespace wearplace::io
