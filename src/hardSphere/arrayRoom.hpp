// hardSphere: arrays sized by the step, with room to grow.
//
// The arrays of a step are sized by its bodies (or cells), a number that
// drifts from step to step: a halo's copies, parcels that migrate between
// processors, injection. A std::vector that must grow reallocates, and
// assign() to exactly the new size, so an array whose size creeps up
// would move to fresh memory in every step that passes its largest size
// so far. Fresh memory costs a page fault per 4 KiB when first touched
// (10-15 us each measured on the virtual machine of doc/validation.md: a
// reallocation of the 1e5-body arrays cost a whole step's work). These
// leave room of an eighth when they must grow: untouched room costs
// nothing, and the memory is reused by the steps after.
#pragma once

#include <cstddef>

namespace hardSphere {

//- Reserve room for n and an eighth more, if v cannot hold n
template <class V>
void makeRoom(V& v, std::size_t n)
{
    if (n > v.capacity())
    {
        v.reserve(n + n/8);
    }
}

//- v.resize(n), growing with room (see the top of this file)
template <class V>
void resizeWithRoom(V& v, std::size_t n)
{
    makeRoom(v, n);
    v.resize(n);
}

//- v.assign(n, value), growing with room (see the top of this file)
template <class V, class T>
void assignWithRoom(V& v, std::size_t n, const T& value)
{
    makeRoom(v, n);
    v.assign(n, value);
}

} // namespace hardSphere
