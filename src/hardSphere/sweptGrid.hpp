// hardSphere: neighbour search over swept volumes.
//
// Every item (a sphere's path over the rest of the step, or a wall face) is
// registered in the cells of a uniform grid that its axis-aligned box
// overlaps. Two spheres can only touch within the step if the boxes of their
// paths, each grown by its radius, overlap; so querying the cells of one box
// finds every partner, whatever the speeds.
//
// Layout, for speed: the boxes known when the grid is built go into a dense
// grid over their extent, stored as one array of items sorted by cell (CSR,
// built by counting sort, no allocation per item). With singleCell (the
// bodies' grid), a box no larger than a cell is registered once, in the
// cell of its lower corner, together with a copy of the box: a query scans
// the cells from its own lower corner less the largest such box's size,
// row by row (a row of cells is contiguous in memory), tests the copies in
// place and needs no mark against visiting an item twice; the items' own
// arrays are touched only for the few whose box meets. Larger boxes go
// into every cell they overlap. A box that changes later (a sphere after a
// collision) is added to a small hash grid; its old dense entries stay and
// are skipped or merely visited in vain. An item whose box would cover
// more than maxCellsPerItem cells goes to an "oversized" list that every
// query sees: a rare very fast sphere costs O(N) once, never a miss.
// (The grid's cells: gridIndex.hpp; the copies of the small boxes, in
// single precision: compactBox.hpp.)
#pragma once

#include "arrayRoom.hpp"
#include "box.hpp"
#include "cellLists.hpp"
#include "compactBox.hpp"
#include "gridIndex.hpp"
#include "inputCheck.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace hardSphere {

class SweptGrid : private GridIndex
{
public:
    static constexpr long maxCellsPerItem = 4096;

private:
    // Dense part (CSR): the items in every cell their box overlaps
    std::vector<int> cellStart_;
    std::vector<int> cellItems_;

    // Dense part of the boxes no larger than a cell (singleCell): each
    // item once, in the cell of its box's lower corner, with its box as
    // registered in single precision (compactBox.hpp)
    typedef CompactBox Entry;
    bool singleCell_ = false;
    std::vector<int> smallStart_;
    std::vector<Entry> smallEntries_;
    std::vector<int> smallCell_;            //!< build's work array
    Vector smallReach_ = Vector::Zero();    //!< largest small box's size
    std::vector<char> movedSinceBuild_;     //!< its dense entries stale

    // Hash part, for boxes that changed after the build; a query looks up
    // only the cells of the dense grid marked as registered there since.
    // Open addressing over a pool of cell lists kept from build to build:
    // no allocation once the pool has grown (a step moves thousands of
    // paths, each over a few cells)
    CellLists moved_;
    std::vector<char> movedCell_;
    //- Each moved item's lists in moved_: [first, first + count) of
    //  movedCellPool_ (one pool, appended at every move and emptied at the
    //  build: its memory kept, nothing allocated per move)
    struct CellsOf { int first = 0; int count = 0; };
    std::vector<CellsOf> movedCellsOf_;
    std::vector<int> movedCellPool_;
    std::vector<int> movedItems_;     //!< items with hash entries

    std::vector<char> oversized_;
    std::vector<int> oversizedItems_;

    //- Each item's box as registered, grown by round-off: a query visits
    //  only the items whose box meets its own (a cell holds items that do
    //  not). The margin keeps touching spheres, whose boxes meet only to
    //  round-off of the positions along their paths, among the candidates.
    std::vector<Box> boxes_;

    static Box withRoundOff(Box box)
    {
        const double size = (box.upper - box.lower).maxCoeff();
        const double place = box.lower.cwiseAbs().cwiseMax(box.upper.cwiseAbs()).maxCoeff();
        box.grow(1e-9*size + 1e-14*place);
        return box;
    }

    std::vector<unsigned> stamp_;
    unsigned currentStamp_ = 0;

    // Work arrays of build(), kept to reuse their memory
    std::vector<Range> ranges_;
    std::vector<int> fill_;
    std::vector<int> smallFill_;

    void markOversized(int item)
    {
        if (!oversized_[item])
        {
            oversized_[item] = 1;
            oversizedItems_.push_back(item);
        }
    }

public:
    //- Build over the given boxes (one per item) with cells of about
    //  cellSize, grown where the extent would need too many cells. With
    //  singleCell, the boxes no larger than a cell are registered once
    //  (see the top of this file).
    void build(double cellSize, const std::vector<Box>& boxes, bool singleCell = false)
    {
        const int n = boxes.size();
        singleCell_ = singleCell;
        layOut(cellSize, boxes, singleCell_);
        clearItems(n);
        resizeWithRoom(boxes_, n);
        for (int item = 0; item < n; ++item)
        {
            boxes_[item] = withRoundOff(boxes[item]);
        }

        // Counting sort of the items by cell: the small ones by the cell of
        // their lower corner, the others over every cell they overlap
        countByCell(n);
        for (std::size_t c = 1; c < cellStart_.size(); ++c)
        {
            cellStart_[c] += cellStart_[c - 1];
        }
        for (std::size_t c = 1; c < smallStart_.size(); ++c)
        {
            smallStart_[c] += smallStart_[c - 1];
        }
        fillCells(n);
    }

    double cellSize() const { return cellSize_; }

    //- The item's box changed: register it anew (old entries go stale).
    void move(int item, const Box& box)
    {
        movedSinceBuild_[item] = 1;
        CellsOf& cells = movedCellsOf_[item];
        if (cells.count == 0)
        {
            movedItems_.push_back(item);    // listed once while it has entries
        }
        for (int m = cells.first; m < cells.first + cells.count; ++m)
        {
            const int c = movedCellPool_[m];
            std::vector<int>& list = moved_.list(c);
            auto it = std::find(list.begin(), list.end(), item);
            *it = list.back();
            list.pop_back();
        }
        cells = CellsOf{int(movedCellPool_.size()), 0};
        boxes_[item] = withRoundOff(box);
        const Range r = rangeOf(boxes_[item]);
        if (count(r) > maxCellsPerItem)
        {
            markOversized(item);
            return;
        }
        forRange(r, [&](long i, long j, long k)
        {
            const int c = moved_.listOf(key(i, j, k));
            moved_.list(c).push_back(item);
            if (movedCellPool_.size() == movedCellPool_.capacity())
            {
                makeRoom(movedCellPool_, movedCellPool_.size() + 1);
            }
            movedCellPool_.push_back(c);
            ++cells.count;
            if (inside(i, j, k)) movedCell_[dense(i, j, k)] = 1;
        });
    }

    //- Visit each item whose box meets the box (each once): those
    //  registered in the cells the box meets, and the oversized items. An
    //  oversized query looks at all items.
    template <class Visit>
    void query(const Box& box, Visit&& visit)
    {
        if (++currentStamp_ == 0)
        {
            std::fill(stamp_.begin(), stamp_.end(), 0);
            currentStamp_ = 1;
        }
        auto once = [&](int item)
        {
            if (stamp_[item] != currentStamp_)
            {
                stamp_[item] = currentStamp_;
                if (boxes_[item].meets(box)) visit(item);
            }
        };
        const Range r = rangeOf(box);
        if (count(r) > maxCellsPerItem)
        {
            for (int item = 0; item < int(stamp_.size()); ++item) once(item);
            return;
        }
        if (singleCell_)
        {
            querySmall(box, visit);
        }
        if (!cellItems_.empty())
        {
            forRange(clamped(r), [&](long i, long j, long k)
            {
                const long c = dense(i, j, k);
                for (int s = cellStart_[c]; s < cellStart_[c + 1]; ++s)
                {
                    once(cellItems_[s]);
                }
            });
        }
        if (!moved_.empty())
        {
            forRange(r, [&](long i, long j, long k)
            {
                if (inside(i, j, k) && !movedCell_[dense(i, j, k)]) return;
                if (const std::vector<int>* list = moved_.find(key(i, j, k)))
                {
                    for (const int item : *list) once(item);
                }
            });
        }
        for (const int item : oversizedItems_) once(item);
    }

private:
    //- No moved, oversized or stamped item among the n of a new build
    void clearItems(int n)
    {
        moved_.clear();
        for (const int item : movedItems_)
        {
            if (item < int(movedCellsOf_.size())) movedCellsOf_[item] = CellsOf();
        }
        movedItems_.clear();
        movedCellPool_.clear();
        resizeWithRoom(movedCellsOf_, n);
        assignWithRoom(movedSinceBuild_, n, 0);
        assignWithRoom(oversized_, n, 0);
        oversizedItems_.clear();
        assignWithRoom(stamp_, n, 0u);
        currentStamp_ = 0;
    }

    //- The counting sort's counts: each cell's items (in cellStart_[c + 1]
    //  and smallStart_[c + 1]), the small items' cells, the others' ranges
    void countByCell(int n)
    {
        const long nCells = nx_*ny_*nz_;
        assignWithRoom(cellStart_, nCells + 1, 0);
        assignWithRoom(movedCell_, nCells, 0);
        assignWithRoom(smallStart_, singleCell_ ? nCells + 1 : 1, 0);
        assignWithRoom(smallCell_, n, -1);
        std::vector<Range>& ranges = ranges_;
        resizeWithRoom(ranges, n);
        smallReach_ = Vector::Zero();
        for (int item = 0; item < n; ++item)
        {
            const Box& box = boxes_[item];
            if (singleCell_ && small(box))
            {
                smallReach_ = smallReach_.cwiseMax(box.upper - box.lower);
                const Range r = clamped(rangeOf(box));
                smallCell_[item] = dense(r.i0, r.j0, r.k0);
                ++smallStart_[smallCell_[item] + 1];
                continue;
            }
            ranges[item] = rangeOf(box);
            if (count(ranges[item]) > maxCellsPerItem)
            {
                markOversized(item);
                continue;
            }
            forRange(clamped(ranges[item]), [&](long i, long j, long k)
            {
                ++cellStart_[dense(i, j, k) + 1];
            });
        }
        smallReach_ *= 1.01;        // round-off of the sizes and corners
    }

    //- The items into their cells (the counts summed into starts)
    void fillCells(int n)
    {
        resizeWithRoom(cellItems_, cellStart_.back());
        resizeWithRoom(smallEntries_, smallStart_.back());
        std::vector<int>& fill = fill_;
        makeRoom(fill, cellStart_.size() - 1);
        fill.assign(cellStart_.begin(), cellStart_.end() - 1);
        std::vector<int>& smallFill = smallFill_;
        makeRoom(smallFill, smallStart_.size() - 1);
        smallFill.assign(smallStart_.begin(), smallStart_.end() - 1);
        for (int item = 0; item < n; ++item)
        {
            if (smallCell_[item] >= 0)
            {
                smallEntries_[smallFill[smallCell_[item]]++] = Entry(boxes_[item], origin_, item);
                continue;
            }
            if (oversized_[item]) continue;
            forRange(clamped(ranges_[item]), [&](long i, long j, long k)
            {
                cellItems_[fill[dense(i, j, k)]++] = item;
            });
        }
    }

    //- Visit each small item (registered once, see the top of this file)
    //  whose box meets the box, and that has not moved since the build
    template <class Visit>
    void querySmall(const Box& box, Visit& visit)
    {
        // A small box that meets this one has its lower corner at most
        // the largest small box's size below this one's lower corner,
        // and not above its upper
        Box reach = box;
        reach.lower -= smallReach_;
        const Range s = clamped(rangeOf(reach));
        const bool none = s.i0 > s.i1 || s.j0 > s.j1 || s.k0 > s.k1;
        float l[3], u[3];
        CompactBox::toSingle(box, origin_, l, u);
        for (long i = s.i0; !none && i <= s.i1; ++i)
        {
            for (long j = s.j0; j <= s.j1; ++j)
            {
                const int end = smallStart_[dense(i, j, s.k1) + 1];
                for (int e = smallStart_[dense(i, j, s.k0)]; e < end; ++e)
                {
                    const Entry& entry = smallEntries_[e];
                    if
                    (
                        entry.meets(l, u)
                     && !movedSinceBuild_[entry.item]
                     && boxes_[entry.item].meets(box)
                    )
                    {
                        visit(entry.item);
                    }
                }
            }
        }
    }

    //- Is the box (as registered) small enough to be registered once? A
    //  query scans the cells from its lower corner less the largest small
    //  box's size: at most a cell's size.
    bool small(const Box& box) const
    {
        return ((box.upper - box.lower).array() <= cellSize_).all();
    }
};

} // namespace hardSphere
