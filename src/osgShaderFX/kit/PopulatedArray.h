/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 * Internal: an osg::Array's storage made resident at once (page pre-faulting). Not installed. */
#ifndef OSGSHADERFX_POPULATEDARRAY_H
#define OSGSHADERFX_POPULATEDARRAY_H 1

#include <cstddef>
#include <cstdint>

#if defined(__linux__)
#    include <sys/mman.h>
#    include <unistd.h>
#endif

namespace osgShaderFX {
namespace detail {

// Room for `size` elements, its pages made resident in one call where Linux
// can (MADV_POPULATE_WRITE, 5.14+): first touching them one by one costs a
// fault per 4 KiB page, measured here at 14 ms for 4 MiB against 1.4 ms
// populated, more than placing 100k objects takes.
template <typename A> void reservePopulated(A& array, std::size_t size)
{
    array.reserve(size);
#if defined(__linux__) && defined(MADV_POPULATE_WRITE)
    const std::uintptr_t page = std::uintptr_t(sysconf(_SC_PAGESIZE));
    const std::uintptr_t data = reinterpret_cast<std::uintptr_t>(array.asVector().data());
    const std::uintptr_t begin = (data + page - 1) & ~(page - 1);
    const std::uintptr_t end = (data + size * sizeof(typename A::ElementDataType)) & ~(page - 1);
    if (end > begin)
        madvise(reinterpret_cast<void*>(begin), end - begin, MADV_POPULATE_WRITE); // a hint: failure is fine
#endif
}

} // namespace detail
} // namespace osgShaderFX

#endif
