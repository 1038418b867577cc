/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 * .osgt/.osgb through osgDB's own reader and writer, in memory. */
#ifndef OSGSHADERFX_TESTS_SERIALIZERROUNDTRIP_H
#define OSGSHADERFX_TESTS_SERIALIZERROUNDTRIP_H 1

#include <osgShaderFX/Version.h>

#include <osg/Node>
#include <osg/ref_ptr>

#include <string>

namespace osgShaderFX {
namespace test {

/// `node` as OSG's osg2 plugin writes it; fileType "Ascii" (.osgt) or "Binary" (.osgb); `domains` the
/// options' "CustomDomains" (this build's osgShaderFX layout; "" for none, which writes version 0).
std::string writeNodeToString(const osg::Node& node, const std::string& fileType,
                              const std::string& domains = OSGSHADERFX_CUSTOM_DOMAINS);

/// The node read back from `data`, or null.
osg::ref_ptr<osg::Node> readNodeFromString(const std::string& data, const std::string& fileType);

/// writeNodeToString, failing the test (REQUIRE) where nothing was written.
std::string writeNodeOrFail(const osg::Node& node, const std::string& fileType);

/// `node` written and read back in memory: null where reading failed.
osg::ref_ptr<osg::Node> roundTrip(const osg::Node& node, const std::string& fileType);

} // namespace test
} // namespace osgShaderFX

#endif
