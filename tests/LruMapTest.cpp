// The eviction rule every cache of the service keeps (api/LruMap.h): the least
// recently used leave first, once the costs together would pass the limit.
#include "LruMap.h"

#include <gtest/gtest.h>

#include <string>

namespace phongd {
namespace {

using Map = LruMap<std::string, int>;

TEST(LruMap, TheLeastRecentlyUsedLeaveFirst) {
    Map map(3);
    map.insert("a", 1);
    map.insert("b", 2);
    map.insert("c", 3);
    ASSERT_NE(map.find("a"), nullptr);  // a is now the most recent: b is the oldest
    const auto inserted = map.insert("d", 4);
    EXPECT_TRUE(inserted.added);
    EXPECT_EQ(inserted.evicted, 1u);
    EXPECT_EQ(map.find("b"), nullptr);
    EXPECT_EQ(*map.find("a"), 1);
    EXPECT_EQ(*map.find("c"), 3);
    EXPECT_EQ(*map.find("d"), 4);
    EXPECT_EQ(map.size(), 3u);
}

TEST(LruMap, CostsAddUpAndAsManyLeaveAsMakeRoom) {
    Map map(100);
    map.insert("a", 1, 40);
    map.insert("b", 2, 40);
    map.insert("c", 3, 10);
    EXPECT_EQ(map.cost(), 90u);
    const auto inserted = map.insert("d", 4, 70);  // 90 + 70: a and b must go, c may stay
    EXPECT_EQ(inserted.evicted, 2u);
    EXPECT_EQ(map.cost(), 80u);
    EXPECT_EQ(map.peek("a"), nullptr);
    EXPECT_EQ(map.peek("b"), nullptr);
    EXPECT_NE(map.peek("c"), nullptr);
    EXPECT_NE(map.peek("d"), nullptr);
}

TEST(LruMap, AnEntryOverTheLimitAloneChangesNothing) {
    Map map(100);
    map.insert("a", 1, 60);
    const auto inserted = map.insert("huge", 2, 101);
    EXPECT_FALSE(inserted.added);
    EXPECT_EQ(inserted.value, nullptr);
    EXPECT_EQ(inserted.evicted, 0u);
    EXPECT_EQ(map.size(), 1u);
    EXPECT_EQ(map.cost(), 60u);
    EXPECT_TRUE(map.insert("exact", 3, 40).added);  // up to the limit itself fits
    EXPECT_EQ(map.cost(), 100u);
}

TEST(LruMap, AKeyHeldKeepsItsValueAndBecomesTheMostRecent) {
    Map map(2);
    map.insert("a", 1);
    map.insert("b", 2);
    const auto again = map.insert("a", 99);
    EXPECT_FALSE(again.added);
    ASSERT_NE(again.value, nullptr);
    EXPECT_EQ(*again.value, 1);
    map.insert("c", 3);  // b, not a, is the oldest now
    EXPECT_EQ(map.peek("b"), nullptr);
    EXPECT_EQ(*map.peek("a"), 1);
}

TEST(LruMap, PeekLeavesTheOrderAndEraseGivesBackTheCost) {
    Map map(2);
    map.insert("a", 1);
    map.insert("b", 2);
    ASSERT_NE(map.peek("a"), nullptr);  // not made recent: a is still the oldest
    map.insert("c", 3);
    EXPECT_EQ(map.peek("a"), nullptr);
    EXPECT_TRUE(map.erase("b"));
    EXPECT_FALSE(map.erase("b"));
    EXPECT_EQ(map.cost(), 1u);
    EXPECT_EQ(map.insert("d", 4).evicted, 0u);  // the room b left
}

}  // namespace
}  // namespace phongd
