// The conflict lists: for each face, the input indices of the points outside it (and of those
// within the tolerance of its plane), in buffers from a pool. Internal to the core.
//
// A point costs 4 bytes in a list (where Qhull keeps a pointer). Lists are filled by a counting
// sort (point_distribution.cpp), so they are sized exactly once and never regrow; small ones
// return to the pool with their capacity, big ones give their memory back when emptied, so that
// what the builder holds follows the points still outside.
#pragma once

#include <algorithm>
#include <cstddef>
#include <memory>
#include <type_traits>
#include <vector>

#include "hullscope/big_memory.hpp"
#include "hullscope/mesh.hpp"

namespace hullscope::detail {

// Conflict lists and per-point slots live in big blocks (big_memory.hpp). Trivial types only:
// the memory is not initialised.
struct BigBlockDeleter {
    void operator()(void* p) const { free_big_block(p); }
};
template <class T> using BigBuffer = std::unique_ptr<T[], BigBlockDeleter>;

template <class T> BigBuffer<T> allocate_big(std::size_t n) {
    static_assert(std::is_trivial_v<T>);
    return BigBuffer<T>(static_cast<T*>(allocate_big_block(n * sizeof(T), alignof(T))));
}

// A per-point scratch array that keeps its capacity.
template <class T> class Scratch {
public:
    T* reserve(std::size_t n) {  // room for n; the content is not kept
        if (n > capacity_) {
            data_ = allocate_big<T>(n);
            capacity_ = n;
        }
        return data_.get();
    }
    T* data() { return data_.get(); }

private:
    BigBuffer<T> data_;
    std::size_t capacity_ = 0;
};

// A face's outside (or coplanar) points, as input indices: a buffer sized exactly before it is
// filled (see distribute), kept with its capacity in a pool while it is small.
class PointList {
public:
    // Emptied lists keep a buffer up to this many points for the next face; a bigger one is
    // freed, so that the pool's capacity does not ratchet up to the largest lists ever held.
    static constexpr std::size_t kPooledCapacity = 64;

    std::size_t size() const { return size_; }
    bool empty() const { return size_ == 0; }
    int& operator[](std::size_t i) { return data_[i]; }
    const int* begin() const { return data_.get(); }
    const int* end() const { return data_.get() + size_; }
    void clear() { size_ = 0; }
    // Empty, and without its buffer when that is big.
    void release() {
        size_ = 0;
        if (capacity_ > kPooledCapacity) {
            data_.reset();
            capacity_ = 0;
        }
    }
    void start_fill(std::size_t n) {  // drops the content; room for n points
        if (n > capacity_) {
            data_ = allocate_big<int>(n);
            capacity_ = n;
        }
        size_ = 0;
    }
    void push_back(int p) { data_[size_++] = p; }  // within start_fill's n
    // Bulk writing: the caller writes n points from end_for_writing() on, then commits them.
    int* end_for_writing() { return data_.get() + size_; }
    void commit(std::size_t n) { size_ += n; }
    void grow(std::size_t extra) {  // room for `extra` more, keeping the content
        if (size_ + extra <= capacity_) return;
        std::size_t cap = std::max(size_ + extra, 2 * capacity_);
        BigBuffer<int> bigger = allocate_big<int>(cap);
        std::copy(begin(), end(), bigger.get());
        data_ = std::move(bigger);
        capacity_ = cap;
    }
    void append(const PointList& other) {
        grow(other.size_);
        std::copy(other.begin(), other.end(), data_.get() + size_);
        size_ += other.size_;
    }
    void pop_back() { --size_; }
    void truncate(std::size_t n) { size_ = std::min(size_, n); }
    int& back() { return data_[size_ - 1]; }

private:
    BigBuffer<int> data_;
    std::size_t size_ = 0, capacity_ = 0;
};

// The pool of lists, indexed by Face::conflict and Face::coplanar, and the lists of deleted or
// absorbed faces whose points wait to be sorted again (the orphaned lists).
class ConflictLists {
public:
    PointList& operator[](int l) { return lists_[l]; }
    const PointList& operator[](int l) const { return lists_[l]; }

    int acquire() {  // an empty list
        if (!free_.empty()) {
            int l = free_.back();
            free_.pop_back();
            return l;
        }
        lists_.emplace_back();
        return static_cast<int>(lists_.size()) - 1;
    }
    void release(int l) {
        lists_[l].release();
        free_.push_back(l);
    }

    // The face's outside and coplanar points become orphans; the lists themselves are read once
    // more when the points are distributed (orphaned()), and only then returned to the pool.
    void orphan(Face& f);
    // When `keep` absorbs `gone` in a merge, gone's outside points are orphans, its coplanar
    // points stay coplanar, now to keep.
    void absorb(Face& keep, Face& gone);
    const std::vector<int>& orphaned() const { return orphaned_; }
    std::size_t orphaned_points() const;
    void release_orphaned();

    // A new run: every list empty, the pool's buffers kept, handed out in the order a fresh
    // pool would make them.
    void restart();
    void free_memory();  // everything, pool included

private:
    std::vector<PointList> lists_;
    std::vector<int> free_;
    std::vector<int> orphaned_;
};

}  // namespace hullscope::detail
