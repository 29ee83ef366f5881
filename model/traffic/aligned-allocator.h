/*
 * SPDX-License-Identifier: GPL-2.0-only
 * Copyright (c) 2026 The intent-sharing authors (see AUTHORS)
 */

#ifndef INTENT_SHARING_ALIGNED_ALLOCATOR_H
#define INTENT_SHARING_ALIGNED_ALLOCATOR_H

#include <cstddef>
#include <new>
#include <vector>

namespace ns3
{

/**
 * \ingroup intent-sharing
 * \brief A std::allocator that aligns every block to 64 bytes (a cache line, the widest vector
 * register).
 *
 * For the per-vehicle arrays the TrafficStepper computes on as a whole with Eigen: Eigen does
 * the first elements of an array that is not aligned to its vector width one by one, and the
 * compiler may fuse their multiplications and additions differently from the vector
 * instructions'. Aligned, every element goes through the same instructions wherever the heap
 * put the array, so a state's numbers do not depend on allocation history (two predictors
 * given the same inputs give the same bits). Plain C++.
 */
template <typename T>
class AlignedAllocator
{
  public:
    using value_type = T; //!< element type

    static constexpr std::size_t ALIGNMENT = 64; //!< bytes

    AlignedAllocator() = default;

    /// Rebinding copy.
    template <typename U>
    AlignedAllocator(const AlignedAllocator<U>& /* other */)
    {
    }

    /// \param n elements \return aligned storage for them
    T* allocate(std::size_t n)
    {
        return static_cast<T*>(::operator new(n * sizeof(T), std::align_val_t(ALIGNMENT)));
    }

    /// \param p storage from allocate
    void deallocate(T* p, std::size_t /* n */)
    {
        ::operator delete(p, std::align_val_t(ALIGNMENT));
    }

    /// \return true: every instance can free what another allocated
    template <typename U>
    bool operator==(const AlignedAllocator<U>& /* other */) const
    {
        return true;
    }

    /// \return false
    template <typename U>
    bool operator!=(const AlignedAllocator<U>& /* other */) const
    {
        return false;
    }
};

/// A vector of doubles whose data is 64-byte aligned.
using AlignedDoubles = std::vector<double, AlignedAllocator<double>>;

} // namespace ns3

#endif /* INTENT_SHARING_ALIGNED_ALLOCATOR_H */
