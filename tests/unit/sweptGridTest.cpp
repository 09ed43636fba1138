// The neighbour search: a query visits every item whose box meets its own,
// each exactly once, whatever the items' sizes (within a cell, over several
// cells, over more than maxCellsPerItem cells), after items moved, and with
// either layout (singleCell or not). The expected sets are found by testing
// every pair of boxes, not with the code under test.
#include "sweptGrid.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>

using namespace hardSphere;

namespace {

//- A box of the given size at a random place in [0, 1]^3
Box randomBox(std::mt19937_64& gen, double size)
{
    std::uniform_real_distribution<double> place(0, 1);
    std::uniform_real_distribution<double> shape(0.2, 1);
    const Vector lower(place(gen), place(gen), place(gen));
    const Vector extent(size*shape(gen), size*shape(gen), size*shape(gen));
    Box box;
    box.include(lower);
    box.include(Vector(lower + extent));
    return box;
}

//- Sizes from much less than a cell to most of the domain: mostly small
//  (most within a cell), some over a few cells, a few over very many
double randomSize(std::mt19937_64& gen)
{
    std::uniform_real_distribution<double> u(0, 1);
    const double x = u(gen);
    return x < 0.8 ? 0.03*u(gen) : x < 0.97 ? 0.2*u(gen) : 0.9*u(gen);
}

//- Every item visited for the query, with the number of visits
std::map<int, int> visits(SweptGrid& grid, const Box& query)
{
    std::map<int, int> seen;
    grid.query(query, [&](int item) { ++seen[item]; });
    return seen;
}

void expectSameVisits(SweptGrid& grid, const std::vector<Box>& boxes, const Box& query)
{
    const std::map<int, int> seen = visits(grid, query);
    for (int item = 0; item < int(boxes.size()); ++item)
    {
        const auto it = seen.find(item);
        if (boxes[item].meets(query))
        {
            ASSERT_TRUE(it != seen.end()) << "item " << item << " missed";
            EXPECT_EQ(it->second, 1) << "item " << item << " visited more than once";
        }
    }
    // Items beyond the query may be visited only where their boxes, grown
    // by round-off, meet it: none of these random boxes comes that close
    for (const auto& [item, count] : seen)
    {
        EXPECT_TRUE(boxes[item].meets(query)) << "item " << item << " does not meet";
    }
}

class SweptGridLayouts : public ::testing::TestWithParam<bool> {};

//- Random boxes, queried, then a third of them moved, queried again; with
//  the boxes in the order given by the comparison (null: as they came)
void checkQueries(bool singleCell, bool (*before)(const Box&, const Box&))
{
    std::mt19937_64 gen(7);
    std::vector<Box> boxes;
    for (int item = 0; item < 3000; ++item)
    {
        boxes.push_back(randomBox(gen, randomSize(gen)));
    }
    if (before)
    {
        std::sort(boxes.begin(), boxes.end(), before);
    }
    SweptGrid grid;
    grid.build(0.02, boxes, singleCell);
    for (int q = 0; q < 400; ++q)
    {
        expectSameVisits(grid, boxes, randomBox(gen, randomSize(gen)));
    }
    // Move a third of the items (some twice), some to large boxes
    std::uniform_int_distribution<int> pick(0, int(boxes.size()) - 1);
    for (int m = 0; m < 1000; ++m)
    {
        const int item = pick(gen);
        boxes[item] = randomBox(gen, randomSize(gen));
        grid.move(item, boxes[item]);
    }
    for (int q = 0; q < 400; ++q)
    {
        expectSameVisits(grid, boxes, randomBox(gen, randomSize(gen)));
    }
}

TEST_P(SweptGridLayouts, QueriesFindExactlyTheBoxesThatMeetOnce)
{
    checkQueries(GetParam(), nullptr);
}

TEST_P(SweptGridLayouts, QueriesFindThemWhateverTheOrderOfTheItems)
{
    // Sorted by one coordinate, that one changes least from item to item:
    // with singleCell, the grid's axes are then held in another order
    checkQueries(GetParam(), [](const Box& a, const Box& b) { return a.lower.z() < b.lower.z(); });
    checkQueries(GetParam(), [](const Box& a, const Box& b) { return a.lower.y() < b.lower.y(); });
}

TEST_P(SweptGridLayouts, TouchingBoxesMeet)
{
    // Boxes that touch exactly, on a cell boundary and off it: found
    SweptGrid grid;
    std::vector<Box> boxes;
    for (const double x : {0.25, 0.3, 0.5})
    {
        Box box;
        box.include(Vector(x, 0.1, 0.1));
        box.include(Vector(x + 0.01, 0.11, 0.11));
        boxes.push_back(box);
    }
    Box everything;
    everything.include(Vector::Zero());
    everything.include(Vector::Ones());
    boxes.push_back(everything);   // the extent: cells of 1/16
    grid.build(0.05, boxes, GetParam());
    for (int item = 0; item < 3; ++item)
    {
        Box query;
        query.include(Vector(boxes[item].upper.x(), 0.1, 0.1));
        query.include(Vector(boxes[item].upper.x() + 0.2, 0.2, 0.2));
        EXPECT_EQ(visits(grid, query).count(item), 1u) << "item " << item;
        Box below;
        below.include(Vector(boxes[item].lower.x() - 0.2, 0.0, 0.0));
        below.include(Vector(boxes[item].lower.x(), 0.1, 0.1));
        EXPECT_EQ(visits(grid, below).count(item), 1u) << "item " << item;
    }
}

TEST_P(SweptGridLayouts, QueriesBeyondTheGridFindWhatMeetsThem)
{
    // Queries wholly or partly beyond the grid's extent, along one axis or
    // all: only what meets them (here and there nothing)
    std::mt19937_64 gen(11);
    std::vector<Box> boxes;
    for (int item = 0; item < 500; ++item)
    {
        boxes.push_back(randomBox(gen, 0.03));
    }
    SweptGrid grid;
    grid.build(0.02, boxes, GetParam());
    for (int axis = 0; axis < 3; ++axis)
    {
        for (const double from : {-3.0, -0.5, 0.5, 3.0})
        {
            Box query;
            query.include(Vector(0.2, 0.2, 0.2));
            query.include(Vector(0.8, 0.8, 0.8));
            query.lower[axis] = from;
            query.upper[axis] = from + 1;
            expectSameVisits(grid, boxes, query);
        }
    }
    Box below;
    below.include(Vector(-3, -3, -3));
    below.include(Vector(-2, -2, -2));
    expectSameVisits(grid, boxes, below);
    EXPECT_TRUE(visits(grid, below).empty());
}

INSTANTIATE_TEST_SUITE_P(Layout, SweptGridLayouts, ::testing::Values(false, true),
    [](const ::testing::TestParamInfo<bool>& info)
    {
        return info.param ? std::string("singleCell") : std::string("overlappedCells");
    });

} // namespace
