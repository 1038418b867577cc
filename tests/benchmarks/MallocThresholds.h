/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * Benchmarks only: glibc's malloc thresholds, which decide whether Mesa's per-draw buffers stay in
 * the heap or go back to the kernel and are faulted in again every frame. A process-wide setting, so
 * it lives here and not in a library others link; osgshaderfx_benchmark_offscreen measures it.
 */
#ifndef OSGSHADERFX_BENCHMARKS_MALLOCTHRESHOLDS_H
#define OSGSHADERFX_BENCHMARKS_MALLOCTHRESHOLDS_H 1

namespace osgShaderFX {
namespace benchmarks {

/// Raises the mmap threshold to 32 MiB (glibc's largest on 64-bit) and the trim threshold to 1 GiB,
/// so that freed draw buffers are kept for the next frame. False where the C library refuses.
bool keepMesaBuffersInHeap();

/// glibc's initial thresholds (128 KiB), for the side-by-side comparison.
bool restoreDefaultMallocThresholds();

} // namespace benchmarks
} // namespace osgShaderFX

#endif
