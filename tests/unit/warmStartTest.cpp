// The identities that key the warm start of resting contacts (BodyId,
// ContactKey) with large values, and the carried impulses read out and put
// back (what a restart does).
#include "testSupport.hpp"
#include "wallFace.hpp"
#include "warmStart.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_set>

using namespace hardSphere;
using namespace hardSphereTest;

namespace {

const std::int64_t two32 = std::int64_t(1) << 32;
const std::int64_t big = std::numeric_limits<std::int64_t>::max();

// Two leaning columns of 8 on a floor, each sphere given gravity's kick of
// one step; ids[c][i]: the identity of sphere i of column c
struct Columns
{
    std::vector<Body> bodies;
    StepResolver resolver;
    StepSettings s;
    double kick = 9.81*5e-5;

    explicit Columns(const std::vector<std::vector<BodyId>>& ids)
    {
        const double r = 0.003, m = 2.8e-4;
        for (int c = 0; c < 2; ++c)
        {
            for (int i = 0; i < 8; ++i)
            {
                // each touching the one below a little off its axis:
                // friction carries it
                const double dz = 2*r*std::sqrt(1 - 0.1*0.1);
                const Vector x(0.03 + 0.04*c + 0.2*r*(i % 2), 0.05, r + dz*i);
                bodies.push_back(makeBody(x, Vector(0, 0, -kick), r, m));
                bodies.back().id = ids[c][i];
            }
        }
        resolver.setWalls(boxWalls(Vector::Zero(), Vector(0.1, 0.1, 1.0)));
        s.pairLaw = {0.85, 0.5};
        s.wallLaws = {{0.85, 0.4}};
        s.contactDuration = 1e-7;
        s.restingSpeed = 2*kick;
    }

    std::vector<BodyOutcome> step()
    {
        std::vector<BodyOutcome> out;
        resolver.resolve(bodies, 5e-5, s, out);
        for (std::size_t i = 0; i < bodies.size(); ++i)
        {
            bodies[i].position += out[i].displacement;
            bodies[i].velocity = out[i].velocity + Vector(0, 0, -kick);
            bodies[i].angularVelocity = out[i].angularVelocity;
        }
        return out;
    }
};

std::vector<std::vector<BodyId>> idsOf(std::int64_t origin0, std::int64_t base0,
                                       std::int64_t origin1, std::int64_t base1)
{
    std::vector<std::vector<BodyId>> ids(2);
    for (int i = 0; i < 8; ++i)
    {
        ids[0].push_back({origin0, base0 + i});
        ids[1].push_back({origin1, base1 + i});
    }
    return ids;
}

void expectSame(const std::vector<Body>& a, const std::vector<Body>& b)
{
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i)
    {
        EXPECT_EQ(a[i].position, b[i].position) << i;
        EXPECT_EQ(a[i].velocity, b[i].velocity) << i;
        EXPECT_EQ(a[i].angularVelocity, b[i].angularVelocity) << i;
    }
}

} // namespace

// Identities that packing origProc into the high 32 bits would merge,
// (0, 2^32 + i) and (1, i), and values near the 64-bit limit: all distinct
// as BodyIds and as contact keys, ordered by origin then index.
TEST(WarmStart, LargeIdentitiesStayDistinct)
{
    const BodyId a{0, two32}, b{1, 0}, c{big, big}, d{big, big - 1};
    EXPECT_NE(a, b);
    EXPECT_LT(a, b);
    EXPECT_LT(b, d);
    EXPECT_LT(d, c);
    EXPECT_TRUE(c.valid());
    EXPECT_FALSE(BodyId{}.valid());
    EXPECT_FALSE((BodyId{0, -1}.valid()));

    std::unordered_set<ContactKey, ContactKeyHash> keys;
    const std::vector<BodyId> ids{a, b, c, d, {0, 0}, {0, 1}, {1, two32}};
    for (const BodyId& x : ids)
    {
        for (const BodyId& y : ids)
        {
            if (x < y) keys.insert({x, y, -1, 0});
        }
        keys.insert({x, BodyId{}, 0, 0});           // x on wall face 0
        keys.insert({x, BodyId{}, two32, 0});       // on a face 2^32
    }
    EXPECT_EQ(keys.size(), 21u + 2*7u);
    EXPECT_FALSE(keys.count({a, b, -1, 1}));          // another image
}

// The warm start is keyed by the whole identity: columns whose spheres have
// identities (0, 2^32 + i) and (1, i), or near 2^63, step for step as
// columns identified (0, i) and (0, 100 + i), bit for bit; with the old
// packed identity the two columns' keys would coincide.
TEST(WarmStart, LargeIdentitiesKeyTheirOwnContacts)
{
    Columns small(idsOf(0, 0, 0, 100));
    Columns merged(idsOf(0, two32, 1, 0));
    Columns huge(idsOf(big - 1, big - 20, big, big - 10));
    for (int step = 0; step < 10; ++step)
    {
        small.step();
        merged.step();
        huge.step();
        expectSame(small.bodies, merged.bodies);
        expectSame(small.bodies, huge.bodies);
    }
    // 2 x (7 pairs + the floor), all carried
    EXPECT_EQ(merged.resolver.carried().size(), 16u);
}

// A restart: the carried impulses read out of one resolver and put into a
// new one give the next steps of the uninterrupted run bit for bit; a new
// resolver without them does not (the warm start matters to the answer).
TEST(WarmStart, CarriedImpulsesReadOutAndPutBack)
{
    const auto ids = idsOf(3, two32 - 4, 1, 7);
    Columns whole(ids);
    for (int step = 0; step < 5; ++step) whole.step();

    Columns restarted(ids), cold(ids);
    restarted.bodies = cold.bodies = whole.bodies;
    const std::vector<CarriedContact> carried = whole.resolver.carried().entries();
    ASSERT_EQ(carried.size(), 16u);
    for (std::size_t k = 1; k < carried.size(); ++k)
    {
        EXPECT_LT(carried[k - 1].key, carried[k].key);     // written in order
    }
    restarted.resolver.carried().load(carried);
    for (int step = 0; step < 5; ++step)
    {
        whole.step();
        restarted.step();
        cold.step();
        expectSame(whole.bodies, restarted.bodies);
    }
    double differs = 0;
    for (std::size_t i = 0; i < whole.bodies.size(); ++i)
    {
        differs = std::max(differs, (whole.bodies[i].velocity - cold.bodies[i].velocity).norm());
    }
    EXPECT_GT(differs, 0);
}

// Resting contacts are solved network by network: a column steps bit for
// bit as it does alone, beside another column or not (each network has its
// own sweeps and convergence test), and with its carried impulses kept
// alone (keepOnly, what a processor keeps of its own parcels').
TEST(RestingNetworks, EachColumnAsAlone)
{
    const auto ids = idsOf(0, 0, 0, 100);
    Columns both(ids), left(ids);
    left.bodies.resize(8);
    for (int step = 0; step < 10; ++step)
    {
        both.step();
        left.step();
        both.resolver.carried().keepOnly([](const ContactKey& k) { return k.first.index < 100; });
        const std::vector<Body> first(both.bodies.begin(), both.bodies.begin() + 8);
        expectSame(first, left.bodies);
    }
    EXPECT_EQ(both.resolver.carried().size(), 8u);      // 7 pairs + the floor
    EXPECT_GE(both.resolver.restingNetworkOf(0), 0);
    EXPECT_EQ(both.resolver.restingNetworkOf(0), both.resolver.restingNetworkOf(7));
    EXPECT_NE(both.resolver.restingNetworkOf(0), both.resolver.restingNetworkOf(8));
    EXPECT_EQ(both.resolver.restingNetworkOf(8), both.resolver.restingNetworkOf(15));
}

// A halo's resolver (counted: its own bodies): a network of own bodies
// with copies is counted as across (restingAcross), one of copies only is
// not counted at all, nor are its contacts.
TEST(RestingNetworks, OwnWithCopiesAreAcross)
{
    const auto ids = idsOf(0, 0, 0, 100);
    auto stats = [&](std::vector<char> own)
    {
        Columns c(ids);
        c.resolver.observe(&own, nullptr);
        std::vector<BodyOutcome> out;
        return c.resolver.resolve(c.bodies, 5e-5, c.s, out);
    };
    std::vector<char> all(16, 1), leftOwn(16, 1), split(16, 1);
    for (int i = 8; i < 16; ++i) leftOwn[i] = 0;
    split[11] = 0;
    const StepStatistics a = stats(all), l = stats(leftOwn), s = stats(split);
    EXPECT_EQ(a.restingAcross, 0);
    EXPECT_EQ(l.restingAcross, 0);
    EXPECT_EQ(s.restingAcross, 1);
    EXPECT_GT(a.restingContacts, 0);
    EXPECT_EQ(2*l.restingContacts, a.restingContacts);
    EXPECT_EQ(s.restingContacts, a.restingContacts);
}

// Carried contacts kept for some keys and added back: the same lookups.
TEST(WarmStart, KeptAndAddedBack)
{
    Columns c(idsOf(0, 0, 0, 100));
    c.step();
    const std::vector<CarriedContact> all = c.resolver.carried().entries();
    WarmStartCache& cache = c.resolver.carried();
    cache.keepOnly([](const ContactKey& k) { return k.first.index >= 100; });
    EXPECT_EQ(cache.size(), 8u);
    cache.add(all);
    const std::vector<CarriedContact> back = cache.entries();
    ASSERT_EQ(back.size(), all.size());
    for (std::size_t k = 0; k < all.size(); ++k)
    {
        EXPECT_EQ(back[k].key, all[k].key);
        EXPECT_EQ(back[k].normalImpulse, all[k].normalImpulse);
        EXPECT_EQ(back[k].tangentImpulse, all[k].tangentImpulse);
    }
}
