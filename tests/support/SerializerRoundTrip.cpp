/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE). */
#include "SerializerRoundTrip.h"

#include <catch2/catch.hpp>

#include <osgDB/Registry>

#include <sstream>

namespace osgShaderFX {
namespace test {

namespace {

osg::ref_ptr<osgDB::Options> optionsFor(const std::string& fileType)
{
    // Streams carry no extension: the plugin reads the type from this option.
    osg::ref_ptr<osgDB::Options> options = new osgDB::Options;
    options->setPluginStringData("fileType", fileType);
    return options;
}

} // namespace

std::string writeNodeToString(const osg::Node& node, const std::string& fileType, const std::string& domains)
{
    osgDB::ReaderWriter* rw = osgDB::Registry::instance()->getReaderWriterForExtension("osgt");
    if (!rw) return std::string();
    std::stringstream out;
    osg::ref_ptr<osgDB::Options> options = optionsFor(fileType);
    // A stream has no Registry callback to add the layout (osgShaderFX/Version.h): asked for, as users do.
    if (!domains.empty()) options->setPluginStringData("CustomDomains", domains);
    if (!rw->writeNode(node, out, options.get()).success()) return std::string();
    return out.str();
}

osg::ref_ptr<osg::Node> readNodeFromString(const std::string& data, const std::string& fileType)
{
    osgDB::ReaderWriter* rw = osgDB::Registry::instance()->getReaderWriterForExtension("osgt");
    if (!rw) return nullptr;
    std::stringstream in(data);
    return rw->readNode(in, optionsFor(fileType).get()).getNode();
}

std::string writeNodeOrFail(const osg::Node& node, const std::string& fileType)
{
    const std::string data = writeNodeToString(node, fileType);
    REQUIRE_FALSE(data.empty());
    return data;
}

osg::ref_ptr<osg::Node> roundTrip(const osg::Node& node, const std::string& fileType)
{
    return readNodeFromString(writeNodeOrFail(node, fileType), fileType);
}

} // namespace test
} // namespace osgShaderFX
