#include "deck/io/natural_sort.hpp"

#include <gtest/gtest.h>

namespace deck {
namespace {

TEST(NaturalSort, NumbersCompareByValue) {
  std::vector<std::string> v{"frame10.jpg", "frame2.jpg", "frame1.jpg", "frame0100.jpg",
                             "frame099.jpg"};
  NaturalSort(&v);
  EXPECT_EQ(v, (std::vector<std::string>{"frame1.jpg", "frame2.jpg", "frame10.jpg", "frame099.jpg",
                                         "frame0100.jpg"}));
}

TEST(NaturalSort, LeadingZerosAndTextAreStable) {
  EXPECT_TRUE(NaturalLess("a1", "a01"));
  EXPECT_FALSE(NaturalLess("a01", "a1"));
  EXPECT_TRUE(NaturalLess("a", "b"));
  EXPECT_TRUE(NaturalLess("a", "a0"));
  EXPECT_FALSE(NaturalLess("x", "x"));
  EXPECT_TRUE(NaturalLess("img9_b", "img10_a"));
  EXPECT_TRUE(NaturalLess("seq-2/f3", "seq-10/f1"));
}

}  // namespace
}  // namespace deck
