// Memory for the builder's big arrays: the mesh, the conflict lists, per-point scratch.
//
// Blocks of 2 MiB or more are offered to the kernel for transparent huge pages (Linux, where THP
// is "madvise"): a fresh page costs a fault, and faulting in tens of megabytes 4 KiB at a time is
// a visible share of a build (a fault took about 4 us on the 2-core development machine), while
// the mesh's pages are handed back and faulted in again on every build (see mesh_to_hull).
#pragma once

#include <cstddef>
#include <cstring>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>

namespace hullscope {

// At least `bytes` (aligned to `alignment`, a power of two), not initialised; throws
// std::bad_alloc.
void* allocate_big_block(std::size_t bytes, std::size_t alignment = alignof(std::max_align_t));
void free_big_block(void* block) noexcept;

// A std::allocator stand-in for big arrays, for std::vector.
template <class T> struct BigAllocator {
    using value_type = T;
    BigAllocator() = default;
    template <class U> BigAllocator(const BigAllocator<U>&) noexcept {}
    T* allocate(std::size_t n) { return static_cast<T*>(allocate_big_block(n * sizeof(T), alignof(T))); }
    void deallocate(T* p, std::size_t) noexcept { free_big_block(p); }
    template <class U> bool operator==(const BigAllocator<U>&) const noexcept { return true; }
};
template <class T> using BigVector = std::vector<T, BigAllocator<T>>;

// Pages of their own, for arrays that grow: growing moves the pages instead of copying them
// (mremap on Linux), so an array of S bytes never needs 2 S while it grows. Sizes are rounded up
// to whole pages. Throw std::bad_alloc.
void* map_pages(std::size_t bytes);
void* remap_pages(void* pages, std::size_t old_bytes, std::size_t new_bytes);
void unmap_pages(void* pages, std::size_t bytes) noexcept;
// The whole pages inside [begin, end) go back to the kernel and read as zero afterwards.
void forget_pages(void* begin, void* end) noexcept;

// A growable array of trivially copyable T in pages of its own (see map_pages), for the mesh:
// the subset of std::vector the builder uses, plus forget_front for reading it out.
template <class T> class MeshArray {
    static_assert(std::is_trivially_copyable_v<T> && std::is_trivially_destructible_v<T>);

public:
    MeshArray() = default;
    MeshArray(const MeshArray& o) { *this = o; }
    MeshArray(MeshArray&& o) noexcept { swap(o); }
    MeshArray& operator=(const MeshArray& o) {
        if (this == &o) return *this;
        clear();
        reserve(o.size_);
        if (o.size_) std::memcpy(static_cast<void*>(data_), o.data_, o.size_ * sizeof(T));
        size_ = o.size_;
        return *this;
    }
    MeshArray& operator=(MeshArray&& o) noexcept {
        MeshArray(std::move(o)).swap(*this);
        return *this;
    }
    ~MeshArray() { unmap_pages(data_, capacity_ * sizeof(T)); }
    void swap(MeshArray& o) noexcept {
        std::swap(data_, o.data_);
        std::swap(size_, o.size_);
        std::swap(capacity_, o.capacity_);
    }

    std::size_t size() const { return size_; }
    bool empty() const { return size_ == 0; }
    T* data() { return data_; }
    const T* data() const { return data_; }
    T& operator[](std::size_t i) { return data_[i]; }
    const T& operator[](std::size_t i) const { return data_[i]; }
    T* begin() { return data_; }
    T* end() { return data_ + size_; }
    const T* begin() const { return data_; }
    const T* end() const { return data_ + size_; }

    void reserve(std::size_t n) {
        if (n <= capacity_) return;
        const std::size_t bytes = n * sizeof(T);
        data_ = static_cast<T*>(data_ ? remap_pages(data_, capacity_ * sizeof(T), bytes) : map_pages(bytes));
        capacity_ = n;
    }
    T& emplace_back() {
        if (size_ == capacity_) reserve(capacity_ ? 2 * capacity_ : 64);
        return *new (data_ + size_++) T();
    }
    void clear() { size_ = forgotten_ = 0; }  // keeps the pages, as std::vector its capacity
    // Elements [0, count) will not be read again: their whole pages go back to the kernel, in
    // huge-page steps (so that none is split) and, at the end, to the last whole page.
    void forget_front(std::size_t count) {
        constexpr std::size_t kStep = std::size_t(2) << 20;
        char* const base = reinterpret_cast<char*>(data_);
        const std::size_t bytes = count * sizeof(T);
        const std::size_t upto = count == size_ ? bytes : bytes / kStep * kStep;
        if (upto <= forgotten_) return;
        forget_pages(base + forgotten_, base + upto);
        forgotten_ = upto;
    }

private:
    T* data_ = nullptr;
    std::size_t size_ = 0, capacity_ = 0;
    std::size_t forgotten_ = 0;  // bytes from the front already handed back
};

}  // namespace hullscope
