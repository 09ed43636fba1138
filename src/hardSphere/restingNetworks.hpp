// hardSphere: the networks of a step's resting contacts: the bodies joined
// by pair contacts (a wall contact belongs with its body), found by
// union-find, and the contacts laid out network by network. Each network
// is solved on its own (restingStep.hpp), so that a halo's resolver can
// tell the networks it holds whole from those it shares.
#pragma once

#include "arrayRoom.hpp"
#include "restingSweeps.hpp"

#include <algorithm>
#include <vector>

namespace hardSphere {

class RestingNetworks
{
    std::vector<int> root_, networkIndex_, networkStart_;   //!< (group)
    std::vector<int> contactNetwork_, networkNext_;         //!< (group)
    std::vector<int> bodyNetwork_;      //!< each body's network, -1: none

    //- The root of body i's set (halving the path on the way)
    int rootOf(int i)
    {
        std::vector<int>& root = root_;
        while (root[i] != i) { root[i] = root[root[i]]; i = root[i]; }
        return i;
    }

    //- The sets of the n bodies joined by the pair contacts
    void join(const std::vector<RestingContact>& contacts, int n)
    {
        resizeWithRoom(root_, n);
        for (int i = 0; i < n; ++i) root_[i] = i;
        for (const RestingContact& c : contacts)
        {
            if (c.wall()) continue;
            const int a = rootOf(c.body), b = rootOf(c.partner);
            if (a != b) root_[std::max(a, b)] = std::min(a, b);
        }
    }

    //- Each contact's network (numbered in the order of their first
    //  contact), and the networks' ranges networkStart_
    void number(const std::vector<RestingContact>& contacts, int n)
    {
        std::vector<int>& index = networkIndex_;
        assignWithRoom(index, n, -1);
        std::vector<int>& network = contactNetwork_;
        resizeWithRoom(network, contacts.size());
        int nNetworks = 0;
        for (std::size_t m = 0; m < contacts.size(); ++m)
        {
            const int r = rootOf(contacts[m].body);
            if (index[r] < 0) index[r] = nNetworks++;
            network[m] = index[r];
        }
        assignWithRoom(networkStart_, nNetworks + 1, 0);
        for (const int k : network) ++networkStart_[k + 1];
        for (int k = 0; k < nNetworks; ++k) networkStart_[k + 1] += networkStart_[k];
    }

public:
    //- The contacts (of n bodies, in the sweeps' order) put in their
    //  networks: each network's in that order, the networks in the order
    //  of their first contact (scratch: a work array)
    void group
    (
        std::vector<RestingContact>& contacts,
        int n,
        std::vector<RestingContact>& scratch
    )
    {
        join(contacts, n);
        number(contacts, n);
        const int nNetworks = networkStart_.size() - 1;
        std::vector<int>& next = networkNext_;
        resizeWithRoom(next, nNetworks);
        std::copy(networkStart_.begin(), networkStart_.begin() + nNetworks, next.begin());
        resizeWithRoom(scratch, contacts.size());
        for (std::size_t m = 0; m < contacts.size(); ++m)
        {
            scratch[next[contactNetwork_[m]]++] = contacts[m];
        }
        contacts.swap(scratch);
        assignWithRoom(bodyNetwork_, n, -1);
        for (const RestingContact& c : contacts)
        {
            const int k = networkIndex_[rootOf(c.body)];
            bodyNetwork_[c.body] = k;
            if (!c.wall()) bodyNetwork_[c.partner] = k;
        }
    }

    //- No networks (no resting contacts in this step)
    void clear() { bodyNetwork_.clear(); }

    //- The networks of the last group()
    int size() const
    {
        return networkStart_.empty() ? 0 : int(networkStart_.size()) - 1;
    }

    //- Network k's contacts: [first(k), last(k)) of the contacts grouped
    int first(int k) const { return networkStart_[k]; }
    int last(int k) const { return networkStart_[k + 1]; }

    //- Body i's network (-1: it has no resting contact)
    int networkOf(int i) const
    {
        return i < int(bodyNetwork_.size()) ? bodyNetwork_[i] : -1;
    }
};

} // namespace hardSphere
