// The local index of each particle id, built at neighbour-list rebuilds of
// a decomposed run (halo indexing, migration, springs that arrive).
//
// An open-addressing hash table (linear probing, power-of-two capacity at
// least twice the entries) in one flat array, as SpringTable.H: a
// node-based std::unordered_map of the ~25,000 particles of a rank, made
// three times per rebuild, spent about 6% of a decomposed charge in malloc
// and free. No erase: the tables are built whole and thrown away.
#pragma once

#include "Types.H"

#include <cstddef>
#include <vector>

namespace dem
{

class IdIndex
{
public:
    // Room for `expected` entries without growing.
    explicit IdIndex(std::size_t expected = 0)
    {
        std::size_t capacity = 16;
        while (capacity < 2*expected)
        {
            capacity *= 2;
        }
        slots_.assign(capacity, Slot{0, empty_});
        mask_ = capacity - 1;
    }

    // Adds id -> index (index >= 0); an id already there keeps its first
    // index.
    void insert(Label id, int index)
    {
        if (2*(size_ + 1) > slots_.size())
        {
            grow();
        }
        Slot& slot = probe(id);
        if (slot.index == empty_)
        {
            slot = Slot{id, index};
            ++size_;
        }
    }

    // The index of id, or -1.
    int find(Label id) const
    {
        for (std::size_t s = hash(id) & mask_;; s = (s + 1) & mask_)
        {
            const Slot& slot = slots_[s];
            if (slot.index == empty_ || slot.id == id)
            {
                return slot.index;
            }
        }
    }

    std::size_t size() const { return size_; }

private:
    struct Slot
    {
        Label id;
        int index;      // empty_: a free slot
    };
    static constexpr int empty_ = -1;

    std::vector<Slot> slots_;
    std::size_t mask_ = 0;
    std::size_t size_ = 0;

    static std::size_t hash(Label id)
    {
        // Fibonacci hashing: consecutive ids spread over the table
        return std::size_t(id)*0x9E3779B97F4A7C15ull >> 16;
    }

    Slot& probe(Label id)
    {
        for (std::size_t s = hash(id) & mask_;; s = (s + 1) & mask_)
        {
            if (slots_[s].index == empty_ || slots_[s].id == id)
            {
                return slots_[s];
            }
        }
    }

    void grow()
    {
        std::vector<Slot> old;
        old.swap(slots_);
        slots_.assign(2*old.size(), Slot{0, empty_});
        mask_ = slots_.size() - 1;
        size_ = 0;
        for (const Slot& slot : old)
        {
            if (slot.index != empty_)
            {
                insert(slot.id, slot.index);
            }
        }
    }
};

} // namespace dem
