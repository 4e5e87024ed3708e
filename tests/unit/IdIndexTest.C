// IdIndex (the id -> local index table of a decomposed rebuild) against
// std::map on dense, sparse and negative ids, through its growth.
#include "IdIndex.H"

#include <gtest/gtest.h>

#include <map>

using namespace dem;

TEST(IdIndex, findsWhatWasInsertedAndNothingElse)
{
    IdIndex index(4);               // grows several times below
    std::map<Label, int> reference;
    int next = 0;
    for (Label id = 0; id < 3000; ++id)     // dense, as inserters number
    {
        index.insert(id, next);
        reference.emplace(id, next++);
    }
    for (Label id = 100000; id < 100000 + 600000; id += 997)    // sparse
    {
        index.insert(id, next);
        reference.emplace(id, next++);
    }
    index.insert(-5, next);
    reference.emplace(-5, next++);
    index.insert(7, 123456);        // already there: keeps its first index

    EXPECT_EQ(index.size(), reference.size());
    for (const auto& entry : reference)
    {
        EXPECT_EQ(index.find(entry.first), entry.second) << entry.first;
    }
    EXPECT_EQ(index.find(3000), -1);
    EXPECT_EQ(index.find(100001), -1);
    EXPECT_EQ(index.find(-4), -1);
    EXPECT_EQ(IdIndex().find(0), -1);
}
