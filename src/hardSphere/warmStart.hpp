// hardSphere: the impulses of a step's resting contacts, kept for the next
// step as the first guess of its resting solution (warm start).
//
// A contact is known by its key (ContactKey): the identities of its bodies
// (Body::id, two 64-bit integers each, compared whole), or of its body and
// wall face, and the periodic image; the tangential impulse as seen from
// the key's first body. Keys are compared field by field: the hash only
// picks a bucket, so two contacts never share their carried impulse. A
// body without an identity carries nothing. The carried impulses can be
// read out and put back (entries(), load()): a restart keeps them.
#pragma once

#include "bodyState.hpp"
#include "restingContacts.hpp"
#include "wallFace.hpp"

#include <algorithm>
#include <cstdint>
#include <iterator>
#include <optional>
#include <unordered_map>
#include <utility>
#include <vector>

namespace hardSphere {

//- The key of a resting contact: a pair (first < second, face -1) or a
//  body against a wall face (second without identity, face: the face's
//  identity, WallFace::id, >= 0), and the
//  second's periodic image
struct ContactKey
{
    BodyId first, second;
    std::int64_t face = -1;
    int image = 0;

    bool wall() const { return face >= 0; }

    friend bool operator==(const ContactKey& a, const ContactKey& b)
    {
        return a.first == b.first && a.second == b.second
            && a.face == b.face && a.image == b.image;
    }
    friend bool operator<(const ContactKey& a, const ContactKey& b)
    {
        if (a.first != b.first) return a.first < b.first;
        if (a.second != b.second) return a.second < b.second;
        if (a.face != b.face) return a.face < b.face;
        return a.image < b.image;
    }
};

//- The key's hash: every field mixed (splitmix64 finaliser); equal hashes
//  of different keys only share a bucket (keys are compared whole)
struct ContactKeyHash
{
    static std::uint64_t mix(std::uint64_t h, std::uint64_t v)
    {
        std::uint64_t z = h ^ (v + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2));
        z = (z ^ (z >> 30))*0xbf58476d1ce4e5b9ULL;
        z = (z ^ (z >> 27))*0x94d049bb133111ebULL;
        return z ^ (z >> 31);
    }
    std::size_t operator()(const ContactKey& k) const
    {
        std::uint64_t h = 0;
        for (const std::int64_t v :
             {k.first.origin, k.first.index, k.second.origin, k.second.index,
              k.face, std::int64_t(k.image)})
        {
            h = mix(h, std::uint64_t(v));
        }
        return std::size_t(h);
    }
};

//- A carried contact: its key and impulses (tangential from key.first)
struct CarriedContact
{
    ContactKey key;
    double normalImpulse = 0;
    Vector tangentImpulse = Vector::Zero();
};

class WarmStartCache
{
    struct Carried
    {
        double normalImpulse;
        Vector tangentImpulse;
    };

    //- The carried contacts, sorted by key, one per key: a flat array kept
    //  from step to step (its memory reused: nothing allocated per step
    //  once it has grown; looked up by binary search)
    std::vector<std::pair<ContactKey, Carried>> carried_;

    //- settle()'s work arrays: the entries with their order of arrival (the
    //  last of one key wins, as an assignment), and the sorted result.
    //  Scratch: a copy of the store (a resolver's attempt) copies none of it
    struct Scratch
    {
        std::vector<std::pair<ContactKey, std::size_t>> order;
        std::vector<std::pair<ContactKey, Carried>> sorted;

        Scratch() = default;
        Scratch(const Scratch&) {}
        Scratch& operator=(const Scratch&) { return *this; }
    };
    Scratch scratch_;

    static bool byKey
    (
        const std::pair<ContactKey, Carried>& a,
        const std::pair<ContactKey, Carried>& b
    )
    {
        return a.first < b.first;
    }

    //- Sort carried_ by key, keeping of equal keys the one appended last
    void settle()
    {
        auto& order = scratch_.order;
        auto& sorted = scratch_.sorted;
        order.clear();
        for (std::size_t k = 0; k < carried_.size(); ++k)
        {
            order.push_back({carried_[k].first, k});
        }
        std::sort
        (
            order.begin(), order.end(),
            [](const std::pair<ContactKey, std::size_t>& a,
               const std::pair<ContactKey, std::size_t>& b)
            {
                return a.first < b.first
                    || (a.first == b.first && a.second < b.second);
            }
        );
        sorted.clear();
        for (std::size_t m = 0; m < order.size(); ++m)
        {
            const bool last =
                m + 1 == order.size() || !(order[m + 1].first == order[m].first);
            if (last) sorted.push_back(carried_[order[m].second]);
        }
        carried_.swap(sorted);
    }

    const Carried* find(const ContactKey& key) const
    {
        const auto it = std::lower_bound
        (
            carried_.begin(), carried_.end(), std::make_pair(key, Carried()),
            byKey
        );
        return it != carried_.end() && it->first == key ? &it->second : nullptr;
    }

    //- The key of resting contact c, and the sign of its tangential impulse
    //  as seen from the key's first body; none when a body has no identity
    static std::optional<std::pair<ContactKey, double>> keyOf
    (
        const RestingContact& c,
        const std::vector<BodyState>& states,
        const std::vector<WallFace>& faces
    )
    {
        const BodyId a = states[c.body].id;
        if (!a.valid()) return std::nullopt;
        if (c.wall())
        {
            const std::int64_t face = faces[-1 - c.partner].id;
            return std::make_pair(ContactKey{a, BodyId{}, face, c.image}, 1.0);
        }
        const BodyId b = states[c.partner].id;
        if (!b.valid()) return std::nullopt;
        if (a <= b)
        {
            return std::make_pair(ContactKey{a, b, -1, c.image}, 1.0);
        }
        return std::make_pair(ContactKey{b, a, -1, c.image}, -1.0);
    }

public:
    void clear() { carried_.clear(); }

    std::size_t size() const { return carried_.size(); }

    //- The carried contacts, ordered by key (the same on every run)
    std::vector<CarriedContact> entries() const
    {
        std::vector<CarriedContact> out;
        out.reserve(carried_.size());
        for (const auto& kv : carried_)
        {
            out.push_back({kv.first, kv.second.normalImpulse, kv.second.tangentImpulse});
        }
        return out;
    }

    //- Visit every carried contact (in the order of their keys)
    template<class Visit>
    void forEach(Visit&& visit) const
    {
        for (const auto& kv : carried_)
        {
            visit(CarriedContact{kv.first, kv.second.normalImpulse, kv.second.tangentImpulse});
        }
    }

    //- Carry these contacts instead (e.g. read back at a restart)
    void load(const std::vector<CarriedContact>& contacts)
    {
        carried_.clear();
        add(contacts);
    }

    //- Keep only the contacts whose key keep(key) accepts (e.g. those of
    //  a processor's own bodies)
    template<class Keep>
    void keepOnly(const Keep& keep)
    {
        carried_.erase
        (
            std::remove_if
            (
                carried_.begin(), carried_.end(),
                [&](const std::pair<ContactKey, Carried>& kv) { return !keep(kv.first); }
            ),
            carried_.end()
        );
    }

    //- Carry these contacts too (those of the same key replaced)
    void add(const std::vector<CarriedContact>& contacts)
    {
        for (const CarriedContact& c : contacts)
        {
            carried_.push_back({c.key, {c.normalImpulse, c.tangentImpulse}});
        }
        settle();
    }

    //- Start contacts from the impulses they carried in the previous step
    //  (normal along today's normal, tangential projected on today's
    //  tangent plane, within the Coulomb disc)
    void warmStart
    (
        std::vector<RestingContact>& contacts,
        const std::vector<BodyState>& states,
        const std::vector<WallFace>& faces
    ) const
    {
        if (carried_.empty()) return;
        for (RestingContact& c : contacts)
        {
            const auto key = keyOf(c, states, faces);
            if (!key) continue;
            const Carried* found = find(key->first);
            if (!found) continue;
            c.normalImpulse = found->normalImpulse;
            Vector Jt = key->second*found->tangentImpulse;
            Jt -= c.normal.dot(Jt)*c.normal;
            c.tangentImpulse =
                detail::withinCoulombDisc(Jt, c.friction*c.normalImpulse);
        }
    }

    //- Keep this step's resting impulses for the next
    void carry
    (
        const std::vector<RestingContact>& contacts,
        const std::vector<BodyState>& states,
        const std::vector<WallFace>& faces
    )
    {
        carried_.clear();
        for (const RestingContact& c : contacts)
        {
            if (!(c.normalImpulse > 0) || c.impact) continue;
            if (const auto key = keyOf(c, states, faces))
            {
                carried_.push_back
                (
                    {key->first, {c.normalImpulse, key->second*c.tangentImpulse}}
                );
            }
        }
        settle();
    }
};

} // namespace hardSphere
