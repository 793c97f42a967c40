#pragma once
// Reading numeric CSV tables with errors that name the file, line and column.
//
// Format: a header row of column names, then rows of numbers separated by commas (or whitespace). Blank lines and
// lines starting with '#' are skipped; spaces around cells are ignored; CRLF line ends are accepted.
// Every cell must be a finite decimal number: text, NaN or infinity is an error naming row and column.

#include <string>
#include <string_view>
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

// kCommaOrWhitespace: cells separated by commas when the header has one, else by spaces or tabs
enum class CsvDelimiter { kComma, kWhitespace, kCommaOrWhitespace };
CsvTable read_numeric_csv(const std::string& path, CsvDelimiter delimiter = CsvDelimiter::kComma);
// `name` stands for the file name in messages
CsvTable parse_numeric_csv(const std::string& text, const std::string& name, CsvDelimiter delimiter = CsvDelimiter::kComma);

// A CSV table of text cells (RFC 4180 quoting: "a,b" and "say ""hi"""), for files with names in them,
// such as candidates.csv.
// The cells are kept unquoted in one buffer and read as views into it: candidates.csv has a quarter
// of a million rows of 26 cells, and a string per cell made reading it mostly allocation and page
// faults.
struct TextCsvTable {
  std::string file;
  std::vector<std::string> header;
  std::vector<int> lines;  // per row: its line in the file
  // row i's cells (as many as the header's), valid while the table lives
  class Row {
   public:
    Row(const TextCsvTable& table, std::size_t row) : table_(&table), first_(row * table.header.size()) {}
    std::string_view operator[](std::size_t column) const { return table_->cell(first_ + column); }
    std::size_t size() const { return table_->header.size(); }
    std::vector<std::string> strings() const;

   private:
    const TextCsvTable* table_;
    std::size_t first_;
  };
  std::size_t row_count() const { return lines.size(); }
  Row row(std::size_t i) const { return Row(*this, i); }
  int column(const std::string& name) const;
  std::size_t require_column(const std::string& name) const;  // InputError listing the columns

 private:
  friend TextCsvTable parse_text_csv(const std::string& text, const std::string& name);
  // the k-th cell of the buffer (row-major)
  std::string_view cell(std::size_t k) const {
    const std::size_t from = k == 0 ? 0 : ends_[k - 1];
    return std::string_view(cells_.data() + from, ends_[k] - from);
  }
  std::string cells_;              // every row's cells, unquoted, one after the other
  std::vector<std::size_t> ends_;  // where each cell ends in cells_ (row-major)
};
TextCsvTable parse_text_csv(const std::string& text, const std::string& name);
TextCsvTable read_text_csv(const std::string& path);

// One CSV cell: quoted (and inner quotes doubled) when it holds a comma, a quote or a line break.
std::string csv_field(const std::string& s);

}  // namespace wearplace::io
