#include "core/history.hpp"

#include <gtest/gtest.h>

TEST(History, RowsMustMatchColumns) {
  si::History h;
  h.add_column("time", "s");
  h.add_column("force", "N");
  h.append({0.0, 1.0});
  EXPECT_EQ(h.rows(), 1u);
  EXPECT_THROW(h.append({1.0}), std::logic_error);
  EXPECT_THROW(h.add_column("late", "1"), std::logic_error);
  ASSERT_NE(h.find("force"), nullptr);
  EXPECT_DOUBLE_EQ(h.find("force")->values[0], 1.0);
}

TEST(Summary, SetOverwritesInPlace) {
  si::Summary s;
  s.set("a", 1.0);
  s.set("b", true);
  s.set("a", 2.0);
  ASSERT_EQ(s.entries.size(), 2u);
  EXPECT_EQ(s.entries[0].first, "a");
  EXPECT_DOUBLE_EQ(std::get<double>(s.entries[0].second), 2.0);
}
