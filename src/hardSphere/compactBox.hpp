// hardSphere: a box in single precision relative to an origin, with the
// item it belongs to (CompactBox): the entries of the swept grid's small
// boxes (sweptGrid.hpp), 32 bytes an entry, so that a query's scan reads
// half the memory. An entry meets every query its box meets; where it
// meets one in single precision only, the box itself says no.
#pragma once

#include "box.hpp"

#include <algorithm>
#include <limits>

namespace hardSphere {

struct CompactBox
{
    float lower[3];
    float upper[3];
    int item;
    int unused;

    CompactBox() = default;

    //- Item i's box (as registered, grown by round-off), relative to origin
    CompactBox(const Box& box, const Vector& origin, int i)
    :
        item(i), unused(0)
    {
        toSingle(box, origin, lower, upper);
    }

    //- Does the entry meet the box (lower, upper), in single
    //  precision? All six tests evaluated: one branch, seldom taken.
    bool meets(const float* l, const float* u) const
    {
        return (lower[0] <= u[0]) & (lower[1] <= u[1]) & (lower[2] <= u[2])
             & (l[0] <= upper[0]) & (l[1] <= upper[1]) & (l[2] <= upper[2]);
    }

    //- A box relative to origin in single precision. Rounding to nearest
    //  keeps the order (a <= b gives float(a) <= float(b)), and so does
    //  the clamp to its range, so two boxes that meet still meet in single
    //  precision.
    static void toSingle(const Box& box, const Vector& origin, float* lower, float* upper)
    {
        constexpr double most = std::numeric_limits<float>::max();
        for (int a = 0; a < 3; ++a)
        {
            lower[a] = float(std::clamp(box.lower[a] - origin[a], -most, most));
            upper[a] = float(std::clamp(box.upper[a] - origin[a], -most, most));
        }
    }
};

} // namespace hardSphere
