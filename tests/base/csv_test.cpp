// Tests of base/csv.h: header and rows, number formatting, refused cells and row shapes.
#include "cac/base/csv.h"

#include <stdexcept>

#include <gtest/gtest.h>

namespace cac {
namespace {

TEST(CsvTable, WritesHeaderAndRows) {
  CsvTable t{"name", "dt", "n", "ok"};
  t.add("cac").add(0.01).add(20).add(true).end_row();
  t.add("pg").add(1e-5).add(-3LL).add(false).end_row();
  EXPECT_EQ(t.text(), "name,dt,n,ok\ncac,0.01,20,true\npg,1e-05,-3,false\n");
  EXPECT_EQ(t.rows(), 2U);
  EXPECT_EQ(t.columns(), 4U);
}

TEST(CsvTable, WithHeaderTakesAHeaderLine) {
  CsvTable t = CsvTable::with_header("a,b,c");
  EXPECT_EQ(t.columns(), 3U);
  t.add(1).add("x").add(0.5);
  t.end_row();
  EXPECT_EQ(t.text(), "a,b,c\n1,x,0.5\n");
}

TEST(CsvTable, RefusesBadRowsAndCells) {
  CsvTable t{"a", "b"};
  t.add("x");
  EXPECT_THROW(t.end_row(), std::logic_error);
  t.add("y");
  EXPECT_THROW(t.add("z"), std::logic_error);
  t.end_row();
  EXPECT_THROW(t.add("a,b"), std::logic_error);
  EXPECT_THROW(t.add("a\nb"), std::logic_error);
  EXPECT_THROW(CsvTable(std::vector<std::string>{}), std::logic_error);
}

}  // namespace
}  // namespace cac
