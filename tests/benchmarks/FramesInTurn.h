/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 * Frame times of several scenes drawn in turn in one context, and their ratios: how the benchmarks compare
 * scenes on these noisy shared cores. */
#ifndef OSGSHADERFX_BENCHMARKS_FRAMESINTURN_H
#define OSGSHADERFX_BENCHMARKS_FRAMESINTURN_H 1

#include <offscreen/OffscreenRenderer.h>

#include <osg/Node>

#include <vector>

namespace osgShaderFX {
namespace benchmarks {

/// The median (the upper one of an even count); 0 for none.
double median(std::vector<double> v);

/// ms of `cycles` frames of each scene, drawn in turn one frame each in one context at 512 x 512 from `view`
/// ([scene][cycle]). These machines are noisy (+-5-10 % between runs of a few seconds): drawn in turn, a
/// drift falls on every scene alike, and each cycle's ratio compares frames drawn within a second of each
/// other. The first two cycles (compiling, uploading) are left out. Exits the process if the renderer fails.
std::vector<std::vector<double>> framesInTurn(const std::vector<osg::Node*>& scenes, unsigned int cycles,
                                              const offscreen::CameraView& view);

/// Scene a's frame over scene b's in each cycle, sorted.
std::vector<double> sortedRatios(const std::vector<double>& a, const std::vector<double>& b);

/// Median over the cycles of scene a's frame over scene b's.
double medianRatio(const std::vector<double>& a, const std::vector<double>& b);

} // namespace benchmarks
} // namespace osgShaderFX

#endif
