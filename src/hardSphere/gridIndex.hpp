// hardSphere: the cells of a uniform grid over the extent of a set of
// boxes (sweptGrid.hpp's): the grid laid out (cell size, origin, the
// order of its axes in memory), the cells a box overlaps as index ranges,
// and the cells' dense indices and hash keys.
#pragma once

#include "box.hpp"
#include "inputCheck.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace hardSphere {

class GridIndex
{
protected:
    struct Range { long i0, i1, j0, j1, k0, k1; };

    double cellSize_ = 1;
    double inverseCellSize_ = 1;
    Vector origin_ = Vector::Zero();
    std::array<int, 3> axis_{0, 1, 2};  //!< see rangeOf
    long nx_ = 0, ny_ = 0, nz_ = 0;     //!< cells along axis_[0], [1], [2]

    //- Lay the grid out over the boxes with cells of about cellSize, grown
    //  where the extent would need too many cells; with ordered, the
    //  axes in the order the boxes came in (see orderAxes)
    void layOut(double cellSize, const std::vector<Box>& boxes, bool ordered)
    {
        requirePositive(cellSize, "search grid cell size");
        const int n = boxes.size();
        Box extent;
        for (const Box& b : boxes) extent.include(b);
        if (extent.empty())
        {
            extent.include(Vector::Zero());
        }
        const Vector size = (extent.upper - extent.lower).cwiseMax(cellSize);
        // At most ~2 cells per item: a dilute scene gets cells larger than
        // its paths (a few candidates per query) instead of a grid mostly
        // empty and larger than the caches
        const double maxCells = std::max(2.0*n, 4096.0);
        cellSize_ = std::max(cellSize, std::cbrt(size.prod()/maxCells));
        inverseCellSize_ = 1/cellSize_;
        origin_ = extent.lower;
        axis_ = {0, 1, 2};
        if (ordered)
        {
            orderAxes(boxes);
        }
        nx_ = long(size[axis_[0]]/cellSize_) + 1;
        ny_ = long(size[axis_[1]]/cellSize_) + 1;
        nz_ = long(size[axis_[2]]/cellSize_) + 1;
    }

    //- Cell index along one axis. Truncation instead of floor (no libm
    //  call): cells -1 and 0 merge, which is safe since insertion and query
    //  map alike and the map never decreases (overlapping boxes still share
    //  a cell); the dense grid starts at the extent, so indices there are
    //  >= 0 anyway.
    long index(double x, double o) const
    {
        return long((x - o)*inverseCellSize_);
    }

    //- The cells a box overlaps, along the grid's axes: axis_[0] the one
    //  whose cells lie farthest apart in memory, axis_[2] the nearest
    Range rangeOf(const Box& box) const
    {
        const int a = axis_[0], b = axis_[1], c = axis_[2];
        return {index(box.lower[a], origin_[a]), index(box.upper[a], origin_[a]),
                index(box.lower[b], origin_[b]), index(box.upper[b], origin_[b]),
                index(box.lower[c], origin_[c]), index(box.upper[c], origin_[c])};
    }

    //- With singleCell, the axes in the order the items came in: the
    //  coordinate that changes most from one item to the next (summed
    //  over the items) varies fastest in memory, that which changes least
    //  slowest. Items that came in cell by cell of a structured mesh are
    //  then held in their own order, and queries made in that order find
    //  their cells in the caches.
    void orderAxes(const std::vector<Box>& boxes)
    {
        Vector change = Vector::Zero();
        for (std::size_t item = 1; item < boxes.size(); ++item)
        {
            change += (boxes[item].lower - boxes[item - 1].lower).cwiseAbs();
        }
        // the three axes by their change, stably (insertion sort: no buffer)
        axis_ = {0, 1, 2};
        for (int k = 1; k < 3; ++k)
        {
            for (int m = k; m > 0 && change[axis_[m]] < change[axis_[m - 1]]; --m)
            {
                std::swap(axis_[m], axis_[m - 1]);
            }
        }
    }

    static double count(const Range& r)
    {
        return double(r.i1 - r.i0 + 1)*double(r.j1 - r.j0 + 1)*double(r.k1 - r.k0 + 1);
    }

    Range clamped(Range r) const
    {
        r.i0 = std::max(r.i0, 0L); r.i1 = std::min(r.i1, nx_ - 1);
        r.j0 = std::max(r.j0, 0L); r.j1 = std::min(r.j1, ny_ - 1);
        r.k0 = std::max(r.k0, 0L); r.k1 = std::min(r.k1, nz_ - 1);
        return r;
    }

    long dense(long i, long j, long k) const { return (i*ny_ + j)*nz_ + k; }

    //- Is the cell one of the dense grid's?
    bool inside(long i, long j, long k) const
    {
        return i >= 0 && i < nx_ && j >= 0 && j < ny_ && k >= 0 && k < nz_;
    }

    static std::uint64_t key(long i, long j, long k)
    {
        constexpr long offset = 1L << 20;
        constexpr std::uint64_t mask = (1ULL << 21) - 1;
        return ((std::uint64_t(i + offset) & mask) << 42)
             | ((std::uint64_t(j + offset) & mask) << 21)
             | (std::uint64_t(k + offset) & mask);
    }

    template <class Visit>
    static void forRange(const Range& r, Visit&& visit)
    {
        for (long i = r.i0; i <= r.i1; ++i)
            for (long j = r.j0; j <= r.j1; ++j)
                for (long k = r.k0; k <= r.k1; ++k)
                    visit(i, j, k);
    }
};

} // namespace hardSphere
