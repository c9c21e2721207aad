#include "hullscope/big_memory.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#if defined(__linux__)
#include <sys/mman.h>
#include <unistd.h>
#endif

namespace hullscope {

void* allocate_big_block(std::size_t bytes, std::size_t alignment) {
    constexpr std::size_t kHuge = std::size_t(2) << 20;
    const bool huge = bytes >= kHuge;
    alignment = std::max({alignment, alignof(std::max_align_t), huge ? kHuge : 1});
    // aligned_alloc wants a multiple of the alignment.
    const std::size_t rounded = (std::max<std::size_t>(bytes, 1) + alignment - 1) / alignment * alignment;
    void* p = std::aligned_alloc(alignment, rounded);
    if (!p) throw std::bad_alloc();
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    if (huge) madvise(p, rounded, MADV_HUGEPAGE);  // a hint: failure only costs speed
#endif
    return p;
}

void free_big_block(void* block) noexcept { std::free(block); }

#if defined(__linux__)

namespace {

constexpr std::size_t kHugePage = std::size_t(2) << 20;

// From 16 MiB on: a huge page is resident whole, and below that the rounding up to whole huge
// pages cost more memory than the faults it saves are worth (a 10^4-point sphere's 2.5 MB of
// faces took 4 MB).
void offer_huge_pages(void* pages, std::size_t bytes) {
#if defined(MADV_HUGEPAGE)
    if (bytes >= 8 * kHugePage) madvise(pages, bytes, MADV_HUGEPAGE);  // a hint
#else
    (void)pages, (void)bytes;
#endif
}

std::size_t page_size() {
    static const std::size_t size = static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
    return size;
}

std::size_t whole_pages(std::size_t bytes) {
    const std::size_t page = page_size();
    return (std::max<std::size_t>(bytes, 1) + page - 1) / page * page;
}

// A fresh region of `bytes` (whole pages); from 2 MiB on, aligned to 2 MiB, since huge pages
// can back only the aligned 2 MiB ranges of a mapping.
void* map_region(std::size_t bytes) {
    const std::size_t extra = bytes >= kHugePage ? kHugePage : 0;
    void* p = mmap(nullptr, bytes + extra, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (p == MAP_FAILED) throw std::bad_alloc();
    if (!extra) return p;
    const std::uintptr_t start = reinterpret_cast<std::uintptr_t>(p);
    const std::uintptr_t aligned = (start + kHugePage - 1) / kHugePage * kHugePage;
    if (aligned > start) munmap(p, aligned - start);
    if (const std::uintptr_t tail = start + bytes + extra - (aligned + bytes); tail > 0)
        munmap(reinterpret_cast<void*>(aligned + bytes), tail);
    return reinterpret_cast<void*>(aligned);
}

}  // namespace

void* map_pages(std::size_t bytes) {
    bytes = whole_pages(bytes);
    void* p = map_region(bytes);
    offer_huge_pages(p, bytes);
    return p;
}

void* remap_pages(void* pages, std::size_t old_bytes, std::size_t new_bytes) {
    old_bytes = whole_pages(old_bytes);
    new_bytes = whole_pages(new_bytes);
    if (new_bytes == old_bytes) return pages;
    // In place when the pages after it are free and it starts where huge pages can back it;
    // otherwise its pages move (not their content) into an aligned region made for it.
    const bool aligned = reinterpret_cast<std::uintptr_t>(pages) % kHugePage == 0;
    void* p = aligned || new_bytes < kHugePage ? mremap(pages, old_bytes, new_bytes, 0) : MAP_FAILED;
    if (p == MAP_FAILED) {
        void* target = new_bytes >= kHugePage ? map_region(new_bytes) : nullptr;
        p = target ? mremap(pages, old_bytes, new_bytes, MREMAP_MAYMOVE | MREMAP_FIXED, target)
                   : mremap(pages, old_bytes, new_bytes, MREMAP_MAYMOVE);
        if (p == MAP_FAILED) {
            if (target) munmap(target, new_bytes);
            throw std::bad_alloc();
        }
    }
    offer_huge_pages(p, new_bytes);
    return p;
}

void unmap_pages(void* pages, std::size_t bytes) noexcept {
    if (pages) munmap(pages, whole_pages(bytes));
}

void forget_pages(void* begin, void* end) noexcept {
    const std::uintptr_t page = page_size();
    const std::uintptr_t lo = (reinterpret_cast<std::uintptr_t>(begin) + page - 1) / page * page;
    const std::uintptr_t hi = reinterpret_cast<std::uintptr_t>(end) / page * page;
    if (hi > lo) madvise(reinterpret_cast<void*>(lo), hi - lo, MADV_DONTNEED);
}

#else  // elsewhere: ordinary blocks, copied to grow, nothing handed back

void* map_pages(std::size_t bytes) { return allocate_big_block(bytes, 64); }

void* remap_pages(void* pages, std::size_t old_bytes, std::size_t new_bytes) {
    void* p = allocate_big_block(new_bytes, 64);
    std::memcpy(p, pages, std::min(old_bytes, new_bytes));
    free_big_block(pages);
    return p;
}

void unmap_pages(void* pages, std::size_t) noexcept { free_big_block(pages); }

void forget_pages(void*, void*) noexcept {}

#endif

}  // namespace hullscope
