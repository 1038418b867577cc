/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * Internal: the options of an offscreen render, shared by osgshaderfx_render and the examples'
 * --offscreen mode, read with osg::ArgumentParser and described through osg::ApplicationUsage:
 *
 *   --size WxH  --time SECONDS  --frames N  --aliasing  --eye x,y,z --center x,y,z --up x,y,z
 */
#ifndef OSGSHADERFX_OFFSCREEN_RENDEROPTIONS_H
#define OSGSHADERFX_OFFSCREEN_RENDEROPTIONS_H 1

#include "OffscreenRenderer.h"

#include <osg/ApplicationUsage>
#include <osg/ArgumentParser>

#include <string>

namespace osgShaderFX {
namespace offscreen {

/// Adds the options above to `usage` (what --help prints).
void describeRenderOptions(osg::ApplicationUsage& usage);

/// Reads those options from `arguments`, removing them, into `settings` (what is not given keeps its
/// value). Returns false with a one-line `error` naming the option ("--size expects WxH, not '12by5'")
/// when a value is missing or malformed.
bool readRenderOptions(osg::ArgumentParser& arguments, RenderSettings& settings, std::string& error);

/// Reads `--name VALUE` (the last one given) and removes it: 1 when found, 0 when absent, -1 with
/// `error` set when the value is missing.
int readOptionValue(osg::ArgumentParser& arguments, const std::string& name, std::string& value, std::string& error);

/// The first option left in `arguments` (after every known one was read), or an empty string.
std::string firstUnknownOption(osg::ArgumentParser& arguments);

} // namespace offscreen
} // namespace osgShaderFX

#endif
