// hardSphere: is a step resolved with copies of other resolvers' bodies
// (a halo) the step the whole scene gives?
//
// A decomposed step: each resolver holds its own bodies and copies of the
// bodies of others that can reach them within the step (the halo), and
// resolves them all, as if they were the whole scene. A copy may miss what
// its owner's resolver saw: a body beyond the halo that it collided with,
// or a body that such a collision sent towards it. Its owner's history of
// the step (HistoryEntry) is then not the copy's: from the first
// difference on, the copy's path is not the true one.
//
// The own bodies are right when none of them is touched by a wrong path:
// taint every copy from the first time its history differs from its
// owner's, and every own body from the first event it has (in this
// resolver's history of the step, in time order) with a tainted body at or
// after that body's taint, and from any event its owner's history gives a
// copy with it after the copy's taint (one this resolver did not see). No
// own body tainted: every event of an own body was found with partners on
// their true paths, so the own bodies' outcomes are those of the whole
// scene (the earliest event anywhere that would differ is found by a
// resolver whose bodies are all on their true paths before it: a
// contradiction). Bodies beyond the halo that could reach an own body on
// their own are excluded by the halo's width (checked by whoever builds it,
// from the speeds the step reached).
#pragma once

#include "arrayRoom.hpp"
#include "stepTypes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace hardSphere {

//- A step's history by body: the entries of body i are entries[begin[i]]
//  .. entries[begin[i + 1] - 1], in time order
struct BodyHistories
{
    std::vector<HistoryEntry> entries;
    std::vector<int> begin;

    //- From a resolver's history (in the order of the events) of n bodies
    static BodyHistories of(const std::vector<HistoryEntry>& log, int n)
    {
        BodyHistories h;
        h.sort(log, n);
        return h;
    }

    //- The same, into this one (its memory reused)
    void sort(const std::vector<HistoryEntry>& log, int n)
    {
        assignWithRoom(begin, n + 1, 0);
        for (const HistoryEntry& e : log) ++begin[e.body + 1];
        for (int i = 0; i < n; ++i) begin[i + 1] += begin[i];
        resizeWithRoom(entries, log.size());
        for (const HistoryEntry& e : log) entries[begin[e.body]++] = e;
        for (int i = n; i > 0; --i) begin[i] = begin[i - 1];    // back to
        begin[0] = 0;                                           // the starts
    }

    int size(int i) const { return begin[i + 1] - begin[i]; }
    const HistoryEntry* of(int i) const { return entries.data() + begin[i]; }
};

namespace detail {

inline bool sameVector(const Vector& a, const Vector& b, double tolerance)
{
    return (a - b).norm() <= tolerance*(a.norm() + b.norm()) || a == b;
}

inline bool sameEntry(const HistoryEntry& a, const HistoryEntry& b, double dt)
{
    constexpr double tolerance = 1e-12;
    return a.partner == b.partner
        && a.image == b.image
        && std::abs(a.time - b.time) <= tolerance*dt
        && sameVector(a.velocity, b.velocity, tolerance)
        && sameVector(a.angularVelocity, b.angularVelocity, tolerance);
}

} // namespace detail

//- The first time at which two histories of one body in a step of length
//  dt differ (the earlier of the two first entries that differ; infinity:
//  the same)
inline double firstDifference
(
    const HistoryEntry* a, int na,
    const HistoryEntry* b, int nb,
    double dt
)
{
    const int n = std::min(na, nb);
    for (int k = 0; k < n; ++k)
    {
        if (!detail::sameEntry(a[k], b[k], dt))
        {
            return std::min(a[k].time, b[k].time);
        }
    }
    if (na > n) return a[n].time;
    if (nb > n) return b[n].time;
    return std::numeric_limits<double>::infinity();
}

//- The own bodies that a wrong path may have touched (see the top of the
//  file). Given: this resolver's history of the step (log, in the order of
//  its events; local: the same by body, BodyHistories::of(log, n)) over
//  its n bodies (idOf(i): body i's identity; byIdentity: the bodies'
//  indices in the order of their identities, as StepScene::byRank;
//  own[i] != 0 for its own), and for each copy its owner's history
//  (owners: the copy's local index and its entries). Returns their count;
//  taint[i] is the time from which body i's path is not known to be true
//  (infinity: it is). The work is one pass over the bodies' flags and,
//  for the partners only the owners saw, a search by identity each.
template<class IdOf>
inline long taintedOwnBodies
(
    const std::vector<HistoryEntry>& log,
    const BodyHistories& local,
    const int n,
    const IdOf& idOf,
    const std::vector<int>& byIdentity,
    const std::vector<char>& own,
    const std::vector<std::pair<int, std::vector<HistoryEntry>>>& owners,
    double dt,
    std::vector<double>& taint
)
{
    constexpr double never = std::numeric_limits<double>::infinity();
    assignWithRoom(taint, n, never);

    // Copies: from their first difference with their owners; own bodies:
    // from the owners' events with them that this resolver did not see
    // (each such partner found among the bodies by its identity)
    for (const auto& owned : owners)
    {
        const int g = owned.first;
        const std::vector<HistoryEntry>& truth = owned.second;
        const double t = firstDifference
        (
            local.of(g), local.size(g), truth.data(), int(truth.size()), dt
        );
        taint[g] = std::min(taint[g], t);
        if (t == never) continue;
        for (const HistoryEntry& e : truth)
        {
            if (e.time < t || e.wall()) continue;
            auto k = std::lower_bound
            (
                byIdentity.begin(), byIdentity.end(), e.partner,
                [&](int i, const BodyId& id) { return idOf(i) < id; }
            );
            for (; k != byIdentity.end() && idOf(*k) == e.partner; ++k)
            {
                taint[*k] = std::min(taint[*k], e.time);
            }
        }
    }

    // Through this resolver's events, in time order
    for (const HistoryEntry& e : log)
    {
        if (e.partnerBody < 0 || e.body > e.partnerBody) continue;  // each pair once
        const int i = e.body, j = e.partnerBody;
        if (taint[i] <= e.time || taint[j] <= e.time)
        {
            taint[i] = std::min(taint[i], e.time);
            taint[j] = std::min(taint[j], e.time);
        }
    }

    long count = 0;
    for (int i = 0; i < n; ++i) count += own[i] && taint[i] != never;
    return count;
}

//- The same, given the bodies' identities only
inline long taintedOwnBodies
(
    const std::vector<HistoryEntry>& log,
    const std::vector<BodyId>& ids,
    const std::vector<char>& own,
    const std::vector<std::pair<int, std::vector<HistoryEntry>>>& owners,
    double dt,
    std::vector<double>& taint
)
{
    const int n = ids.size();
    std::vector<int> byIdentity(n);
    for (int i = 0; i < n; ++i) byIdentity[i] = i;
    std::stable_sort
    (
        byIdentity.begin(), byIdentity.end(),
        [&](int a, int b) { return ids[a] < ids[b]; }
    );
    return taintedOwnBodies
    (
        log, BodyHistories::of(log, n), n, [&](int i) { return ids[i]; },
        byIdentity, own, owners, dt, taint
    );
}

} // namespace hardSphere
