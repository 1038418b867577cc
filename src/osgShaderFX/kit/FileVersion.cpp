/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * OSG's osg2 writer takes a custom domain's version only from the options it is given
 * ("CustomDomains=osgShaderFX:N") and otherwise writes version 0 without saying so: the first release's
 * layout, in which the binary format has no room for what came later. Nothing of ours runs between the
 * writer's options and its header, so the Registry's write-file callback is where the version is added.
 * Reading is left alone: a file says its own version, and one without says 0.
 */
#include "FileVersion.h"

#include <osgShaderFX/Version.h>

#include <osg/Notify>
#include <osgDB/Registry>

#include <mutex>
#include <string>

namespace osgShaderFX {
namespace detail {

namespace {

class RecordFileVersion : public osgDB::Registry::WriteFileCallback
{
public:
    explicit RecordFileVersion(osgDB::Registry::WriteFileCallback* next) : _next(next) {}

    osgDB::ReaderWriter::WriteResult writeObject(const osg::Object& object, const std::string& file,
                                                 const osgDB::Options* options) override
    {
        osg::ref_ptr<const osgDB::Options> versioned = withVersion(options);
        return _next.valid() ? _next->writeObject(object, file, versioned.get())
                             : osgDB::Registry::instance()->writeObjectImplementation(object, file, versioned.get());
    }

    osgDB::ReaderWriter::WriteResult writeNode(const osg::Node& node, const std::string& file,
                                               const osgDB::Options* options) override
    {
        osg::ref_ptr<const osgDB::Options> versioned = withVersion(options);
        return _next.valid() ? _next->writeNode(node, file, versioned.get())
                             : osgDB::Registry::instance()->writeNodeImplementation(node, file, versioned.get());
    }

    // Images, height fields, shaders and scripts hold none of our objects: the next callback, or OSG's own.
    osgDB::ReaderWriter::WriteResult writeImage(const osg::Image& image, const std::string& file,
                                                const osgDB::Options* options) override
    {
        return _next.valid() ? _next->writeImage(image, file, options)
                             : osgDB::Registry::instance()->writeImageImplementation(image, file, options);
    }

    osgDB::ReaderWriter::WriteResult writeHeightField(const osg::HeightField& field, const std::string& file,
                                                      const osgDB::Options* options) override
    {
        return _next.valid() ? _next->writeHeightField(field, file, options)
                             : osgDB::Registry::instance()->writeHeightFieldImplementation(field, file, options);
    }

    osgDB::ReaderWriter::WriteResult writeShader(const osg::Shader& shader, const std::string& file,
                                                 const osgDB::Options* options) override
    {
        return _next.valid() ? _next->writeShader(shader, file, options)
                             : osgDB::Registry::instance()->writeShaderImplementation(shader, file, options);
    }

    osgDB::ReaderWriter::WriteResult writeScript(const osg::Script& script, const std::string& file,
                                                 const osgDB::Options* options) override
    {
        return _next.valid() ? _next->writeScript(script, file, options)
                             : osgDB::Registry::instance()->writeScriptImplementation(script, file, options);
    }

private:
    /// The caller's options, or a copy of them that also asks for this build's layout.
    static osg::ref_ptr<const osgDB::Options> withVersion(const osgDB::Options* options)
    {
        const std::string domains = options ? options->getPluginStringData("CustomDomains") : std::string();
        // A writer that names a version of ours (an older layout, on purpose) keeps it.
        if (domains.rfind("osgShaderFX:", 0) == 0) return options;
        if (!domains.empty())
        {
            // OSG 3.6.5's OutputStream takes one "name:N" only: of two, it gives the first name the second's
            // number and drops the second name (its split appends to the list it is given).
            OSG_WARN << "osgShaderFX: the writer's CustomDomains '" << domains << "' name another domain, and "
                     << "OSG reads one only; osgShaderFX objects are written in layout 0 (README, File versions)"
                     << std::endl;
            return options;
        }
        osg::ref_ptr<osgDB::Options> copy = options ? options->cloneOptions() : new osgDB::Options;
        copy->setPluginStringData("CustomDomains", OSGSHADERFX_CUSTOM_DOMAINS);
        return copy;
    }

    osg::ref_ptr<osgDB::Registry::WriteFileCallback> _next;
};

} // namespace

void recordFileVersionOnWrite()
{
    static std::once_flag once;
    std::call_once(once, [] {
        osgDB::Registry* registry = osgDB::Registry::instance();
        registry->setWriteFileCallback(new RecordFileVersion(registry->getWriteFileCallback()));
    });
}

} // namespace detail
} // namespace osgShaderFX
