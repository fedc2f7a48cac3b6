// CsvTable (see csv.h).
#include "cac/base/csv.h"

#include <stdexcept>
#include <utility>

#include "cac/base/number.h"

namespace cac {

namespace {
void check_cell(std::string_view cell) {
  if (cell.find_first_of(",\"\n\r") != std::string_view::npos) {
    throw std::logic_error("CsvTable: cell '" + std::string(cell) + "' holds a separator");
  }
}
}  // namespace

CsvTable::CsvTable(std::vector<std::string> columns) : columns_(columns.size()) {
  if (columns.empty()) throw std::logic_error("CsvTable: no columns");
  for (std::size_t i = 0; i < columns.size(); ++i) {
    check_cell(columns[i]);
    if (i > 0) text_ += ',';
    text_ += columns[i];
  }
  text_ += '\n';
}

CsvTable::CsvTable(std::initializer_list<std::string_view> columns)
    : CsvTable(std::vector<std::string>(columns.begin(), columns.end())) {}

CsvTable CsvTable::with_header(std::string_view header) {
  std::vector<std::string> columns;
  for (std::size_t start = 0;;) {
    const std::size_t comma = header.find(',', start);
    columns.emplace_back(header.substr(start, comma - start));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return CsvTable(std::move(columns));
}

CsvTable& CsvTable::add(std::string_view cell) {
  check_cell(cell);
  if (cells_in_row_ == columns_) throw std::logic_error("CsvTable: too many cells in a row");
  if (cells_in_row_ > 0) text_ += ',';
  text_ += cell;
  ++cells_in_row_;
  return *this;
}

CsvTable& CsvTable::add(double v) {
  if (cells_in_row_ == columns_) throw std::logic_error("CsvTable: too many cells in a row");
  if (cells_in_row_ > 0) text_ += ',';
  append_double(text_, v);
  ++cells_in_row_;
  return *this;
}

CsvTable& CsvTable::add(long long v) { return add(std::string_view(std::to_string(v))); }
CsvTable& CsvTable::add(unsigned long long v) { return add(std::string_view(std::to_string(v))); }

void CsvTable::end_row() {
  if (cells_in_row_ != columns_) throw std::logic_error("CsvTable: row has too few cells");
  text_ += '\n';
  cells_in_row_ = 0;
  ++rows_;
}

const std::string& CsvTable::text() const { return text_; }

}  // namespace cac
