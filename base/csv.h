// A small CSV table writer: a fixed header, then rows of cells, rendered to one string that is
// written whole (write_file_atomic). Numbers are written in their shortest round-trip form, so
// a table read back gives the same doubles. Cells are never quoted: callers write only names
// and numbers, and a cell holding a comma, quote or newline is refused.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

namespace cac {

class CsvTable {
 public:
  explicit CsvTable(std::vector<std::string> columns);
  CsvTable(std::initializer_list<std::string_view> columns);
  // The columns of a header line "a,b,c" (a file format's header kept as one constant).
  static CsvTable with_header(std::string_view header);

  // Row building: add one cell per column, then end_row(). Throws std::logic_error if a row
  // has the wrong number of cells or a cell holds a separator.
  CsvTable& add(std::string_view cell);
  CsvTable& add(const char* cell) { return add(std::string_view(cell)); }
  CsvTable& add(double v);
  CsvTable& add(int v) { return add(static_cast<long long>(v)); }
  CsvTable& add(long v) { return add(static_cast<long long>(v)); }
  CsvTable& add(long long v);
  CsvTable& add(unsigned long v) { return add(static_cast<unsigned long long>(v)); }
  CsvTable& add(unsigned long long v);
  CsvTable& add(bool v) { return add(std::string_view(v ? "true" : "false")); }
  void end_row();

  std::size_t columns() const { return columns_; }
  std::size_t rows() const { return rows_; }
  // Header line and every finished row, each ending in '\n'.
  const std::string& text() const;

 private:
  std::size_t columns_;
  std::size_t rows_ = 0;
  std::size_t cells_in_row_ = 0;
  std::string text_;
};

}  // namespace cac
