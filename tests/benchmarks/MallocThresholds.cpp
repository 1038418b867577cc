/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE). */
#include "MallocThresholds.h"

#include <malloc.h>

namespace osgShaderFX {
namespace benchmarks {

bool keepMesaBuffersInHeap()
{
    const bool mmapSet = mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024) == 1;
    const bool trimSet = mallopt(M_TRIM_THRESHOLD, 1024 * 1024 * 1024) == 1;
    return mmapSet && trimSet;
}

bool restoreDefaultMallocThresholds()
{
    const bool mmapSet = mallopt(M_MMAP_THRESHOLD, 128 * 1024) == 1;
    const bool trimSet = mallopt(M_TRIM_THRESHOLD, 128 * 1024) == 1;
    return mmapSet && trimSet;
}

} // namespace benchmarks
} // namespace osgShaderFX
