#pragma once
// Growth for the per-step buffers whose length creeps up from step to step (a pile being poured).
// std::vector grows geometrically on push_back, but reserve, assign and a resize far past the
// current size grow to the exact length, so such a buffer would be reallocated at nearly every
// step; its blocks are large enough for the allocator to hand them back to the system, and each
// new one is faulted in page by page (measured: a third of a 1,000-sphere pour's step).

#include <algorithm>
#include <cstddef>
#include <vector>

namespace tumble::detail {

/// Makes room for `length` elements, at least doubling the capacity when it must grow.
template <typename T, typename Allocator>
void reserveGrowing(std::vector<T, Allocator>& buffer, std::size_t length) {
  if (buffer.capacity() < length) buffer.reserve(std::max(length, 2 * buffer.capacity()));
}

}  // namespace tumble::detail
