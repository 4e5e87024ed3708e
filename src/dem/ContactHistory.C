#include "ContactHistory.H"

#include <algorithm>
#include <tuple>

namespace dem
{

namespace
{

PairSpring pairSpring(const SpringKey& k, const Vec3& spring)
{
    return {k.a, k.b, ImageShift(k.cx, k.cy, k.cz), spring};
}

SpringKey keyOf(const PairSpring& s)
{
    return
    {
        s.idA, s.idB, s.relativeImage.x(), s.relativeImage.y(),
        s.relativeImage.z()
    };
}

// The spring of listed pair q as stored under its key (of A relative to
// B, in A's unwrapped frame), its key and A's index.
Vec3 keyedSpring
(
    const ListedPairs& pairs, std::size_t q, const ParticleStore& p,
    const PeriodicBoundary& periodic, SpringKey& key, int& a
)
{
    bool iIsA;
    key = contactKey(p, periodic, pairs.i[q], pairs.j[q], iIsA);
    a = iIsA ? pairs.i[q] : pairs.j[q];
    const Vec3 spring = iIsA ? pairs.spring[q] : Vec3(-pairs.spring[q]);
    return periodic.rotationOfShift(p.image[a])*spring;
}

} // namespace

SpringKey contactKey
(
    const ParticleStore& p, const PeriodicBoundary& periodic,
    int i, int j, bool& iIsA
)
{
    if (!p.isGhost(j))
    {
        iIsA = p.id[i] < p.id[j];
        const int a = iIsA ? i : j;
        const int b = iIsA ? j : i;
        const ImageShift c = periodic.normalised(p.image[a] - p.image[b]);
        return {p.id[a], p.id[b], c.x(), c.y(), c.z()};
    }
    // Pairs with ghosts are listed from the side of the smaller id (or the
    // particle's own image), so i is A.
    iIsA = true;
    const std::size_t g = j - p.nLocal;
    const int owner = p.ghostOwner[g];
    const ImageShift c = periodic.normalised
    (
        periodic.shift(p.ghostTransform[g]) + p.image[i] - p.image[owner]
    );
    return {p.id[i], p.id[owner], c.x(), c.y(), c.z()};
}

IdIndex localIndexOfId(const ParticleStore& p)
{
    IdIndex index(p.nLocal);
    for (std::size_t i = 0; i < p.nLocal; ++i)
    {
        index.insert(p.id[i], int(i));
    }
    return index;
}

void ContactHistory::save
(
    NeighbourList& list, ParticleStore& p, const PeriodicBoundary& periodic,
    bool sleeping
)
{
    if (!list.valid())
    {
        return;
    }
    // Each spring goes to the row of the pair's particle A (springRow, its
    // index now, follows it through re-sorting and removals), read back in
    // the order the particles are.
    const ListedPairs& pairs = list.pairs();
    const std::size_t n = p.nLocal;
    std::vector<std::pair<int, SavedSpring>> pending;
    pending.reserve(pairs.size());
    savedRowStart_.assign(n + 1, 0);
    for (std::size_t q = 0; q < pairs.size(); ++q)
    {
        if (pairs.spring[q].squaredNorm() == 0)
        {
            continue;
        }
        SavedSpring saved;
        int a;
        saved.spring = keyedSpring(pairs, q, p, periodic, saved.key, a);
        const int i = pairs.i[q], j = p.ownerOf(pairs.j[q]);
        if (sleeping && p.asleep[i] && p.asleep[j])
        {
            dormant_.set(saved.key, saved.spring);
            ++p.dormantContacts[i];
            ++p.dormantContacts[j];
        }
        else
        {
            pending.emplace_back(a, saved);
            ++savedRowStart_[a + 1];
        }
    }
    for (std::size_t i = 0; i < n; ++i)
    {
        savedRowStart_[i + 1] += savedRowStart_[i];
        p.springRow[i] = int(i);
    }
    saved_.resize(pending.size());
    std::vector<int> fill(savedRowStart_.begin(), savedRowStart_.end() - 1);
    for (const auto& entry : pending)
    {
        saved_[fill[entry.first]++] = entry.second;
    }
    list.invalidate();
}

void ContactHistory::recover
(
    ListedPairs& pairs, std::size_t q, ParticleStore& p,
    const PeriodicBoundary& periodic
)
{
    bool iIsA;
    const SpringKey key = contactKey(p, periodic, pairs.i[q], pairs.j[q], iIsA);
    const int a = iIsA ? pairs.i[q] : pairs.j[q];     // local: ghosts are B
    const int b = p.ownerOf(iIsA ? pairs.j[q] : pairs.i[q]);
    const Vec3* found = nullptr;
    const int row = p.springRow[a];
    if (row >= 0 && std::size_t(row) + 1 < savedRowStart_.size())
    {
        for (int e = savedRowStart_[row]; e < savedRowStart_[row + 1]; ++e)
        {
            if (saved_[e].key == key)
            {
                found = &saved_[e].spring;
                break;
            }
        }
    }
    if (!found && !restart_.empty())
    {
        found = restart_.find(key);
    }
    bool dormant = false;
    if (!found && p.dormantContacts[a] > 0 && p.dormantContacts[b] > 0)
    {
        found = dormant_.find(key);
        dormant = found;
    }
    if (!found)
    {
        return;
    }
    const Vec3 spring = periodic.rotationOfShift(-p.image[a])*(*found);
    pairs.spring[q] = iIsA ? spring : Vec3(-spring);
    if (dormant)
    {
        dormant_.erase(key);
        --p.dormantContacts[a];
        --p.dormantContacts[b];
    }
}

void ContactHistory::endBuild()
{
    savedRowStart_.clear();
    saved_.clear();
    restart_.clear();
}

void ContactHistory::endContactsOf
(
    const std::unordered_set<Label>& removedIds, ParticleStore& p
)
{
    if (removedIds.empty())
    {
        return;
    }
    std::vector<SpringKey> ended;
    dormant_.forEach
    (
        [&](const SpringKey& k, const Vec3&)
        {
            if (removedIds.count(k.a) || removedIds.count(k.b))
            {
                ended.push_back(k);
            }
        }
    );
    if (ended.empty())
    {
        return;
    }
    const IdIndex index = localIndexOfId(p);
    for (const SpringKey& k : ended)
    {
        dormant_.erase(k);
        for (const Label id : {k.a, k.b})
        {
            const int found = index.find(id);
            if (found >= 0)
            {
                --p.dormantContacts[found];
            }
        }
    }
}

std::vector<PairSpring> ContactHistory::all
(
    const ListedPairs* listed, const ParticleStore& p,
    const PeriodicBoundary& periodic
) const
{
    std::vector<PairSpring> springs;
    for (const SavedSpring& saved : saved_)
    {
        springs.push_back(pairSpring(saved.key, saved.spring));
    }
    for (const SpringTable* store : {&restart_, &dormant_})
    {
        store->forEach
        (
            [&](const SpringKey& k, const Vec3& spring)
            {
                springs.push_back(pairSpring(k, spring));
            }
        );
    }
    if (listed)
    {
        for (std::size_t q = 0; q < listed->size(); ++q)
        {
            if (listed->spring[q].squaredNorm() == 0)
            {
                continue;
            }
            SpringKey k;
            int a;
            const Vec3 spring = keyedSpring(*listed, q, p, periodic, k, a);
            springs.push_back(pairSpring(k, spring));
        }
    }
    // Hash maps have no fixed order; restart files do.
    auto order = [](const PairSpring& s)
    {
        return std::make_tuple
        (
            s.idA, s.idB, s.relativeImage.x(), s.relativeImage.y(),
            s.relativeImage.z()
        );
    };
    std::sort
    (
        springs.begin(), springs.end(),
        [&](const PairSpring& x, const PairSpring& y) { return order(x) < order(y); }
    );
    return springs;
}

void ContactHistory::set
(
    const std::vector<PairSpring>& springs, ParticleStore& p, bool sleeping
)
{
    savedRowStart_.clear();
    saved_.clear();
    restart_.clear();
    dormant_.clear();
    std::fill(p.dormantContacts.begin(), p.dormantContacts.end(), 0);
    const IdIndex index = localIndexOfId(p);
    auto asleepIndex = [&](Label id)
    {
        const int found = index.find(id);
        return found >= 0 && sleeping && p.asleep[found] ? found : -1;
    };
    for (const PairSpring& s : springs)
    {
        const int a = asleepIndex(s.idA), b = asleepIndex(s.idB);
        if (a >= 0 && b >= 0)
        {
            dormant_.set(keyOf(s), s.tangentialOverlap);
            ++p.dormantContacts[a];
            ++p.dormantContacts[b];
        }
        else
        {
            restart_.set(keyOf(s), s.tangentialOverlap);
        }
    }
}

std::vector<PairSpring> ContactHistory::of
(
    const std::vector<char>& flagged, const ParticleStore& p
) const
{
    Label maxId = 0;
    for (std::size_t i = 0; i < p.nLocal; ++i)
    {
        maxId = std::max(maxId, p.id[i]);
    }
    std::vector<char> flaggedId(maxId + 1, 0);
    for (std::size_t i = 0; i < p.nLocal; ++i)
    {
        flaggedId[p.id[i]] = flagged[i];
    }
    auto involved = [&](const SpringKey& k)
    {
        return (k.a <= maxId && flaggedId[k.a]) || (k.b <= maxId && flaggedId[k.b]);
    };
    std::vector<PairSpring> springs;
    for (std::size_t i = 0; i < p.nLocal; ++i)
    {
        const int row = p.springRow[i];
        if (row < 0 || std::size_t(row) + 1 >= savedRowStart_.size())
        {
            continue;
        }
        for (int e = savedRowStart_[row]; e < savedRowStart_[row + 1]; ++e)
        {
            if (involved(saved_[e].key))
            {
                springs.push_back(pairSpring(saved_[e].key, saved_[e].spring));
            }
        }
    }
    // The dormant store holds a whole resting bed's springs: it is read only
    // when a flagged particle has one (most that migrate or join a halo are
    // moving).
    bool anyDormant = false;
    for (std::size_t i = 0; i < p.nLocal && !anyDormant; ++i)
    {
        anyDormant = flagged[i] && p.dormantContacts[i] > 0;
    }
    for (const SpringTable* store : {&restart_, &dormant_})
    {
        if (store == &dormant_ && !anyDormant)
        {
            continue;
        }
        store->forEach
        (
            [&](const SpringKey& k, const Vec3& spring)
            {
                if (involved(k))
                {
                    springs.push_back(pairSpring(k, spring));
                }
            }
        );
    }
    return springs;
}

void ContactHistory::add
(
    const std::vector<PairSpring>& springs, ParticleStore& p, bool sleeping
)
{
    if (springs.empty())
    {
        return;
    }
    const IdIndex index = localIndexOfId(p);
    for (const PairSpring& s : springs)
    {
        const int a = index.find(s.idA), b = index.find(s.idB);
        if (a < 0 || b < 0 || (p.isHalo(a) && p.isHalo(b)))
        {
            continue;   // not both here, or a pair no rank lists here
        }
        const SpringKey key = keyOf(s);
        const bool dormant = sleeping && p.asleep[a] && p.asleep[b];
        SpringTable& store = dormant ? dormant_ : restart_;
        if (store.find(key))
        {
            continue;
        }
        store.set(key, s.tangentialOverlap);
        if (dormant)
        {
            ++p.dormantContacts[a];
            ++p.dormantContacts[b];
        }
    }
}

} // namespace dem
