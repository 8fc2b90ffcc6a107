// Transparent huge pages for the large arrays of a mesh. The first touch of each 4 KiB page of a
// fresh allocation is a page fault, and under virtualisation a costly one: at a million
// triangles the faults took as long as the work itself. Linux's default policy ("madvise")
// gives 2 MiB pages only to memory that asks for them, which these helpers do before the
// memory is first written.
#pragma once

#include <cstddef>
#include <vector>

namespace snookie::mesh {

// Asks for huge pages over the whole 2 MiB blocks inside [data, data + bytes). A hint: nothing
// happens for a small range, on another system, or when the kernel declines.
void advise_huge_pages(void* data, std::size_t bytes);

// Reserves room for n elements in an empty vector and advises it; the vector's elements are
// written afterwards (resize, assign, push_back), the first touch of that memory.
template <typename T>
void reserve_huge(std::vector<T>& v, std::size_t n) {
  v.reserve(n);
  advise_huge_pages(v.data(), v.capacity() * sizeof(T));
}

}  // namespace snookie::mesh
