/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * The osgShaderFX domain's layouts (OSGSHADERFX_SERIALIZER_VERSION in osgShaderFX/Version.h):
 *
 *   0   the first release; also every file without a `#CustomDomain osgShaderFX` line
 *   1   + Enabled (every class), UseChildTexture and MaterialSource (AnisotropicEffect),
 *       Lights (MorphGeometry); a class with a property table (osgShaderFX/Properties.h) lists
 *       its properties' layouts there, in its rows
 *
 * A MorphGeometry holds osg::Node's fields (StateSet, callbacks) in every layout: MorphGeometry.cpp says why
 * OSG 3.6.5 left them out in some processes.
 *
 * The newest layout is open until the next release: a property added before it joins the newest layout
 * (its row says so) and the layout's pair of files in tests/data/layouts/ is written again. A release
 * closes it; a property after that starts the next layout.
 *
 * Each property after the first release is registered twice: under UPDATE_TO_VERSION_SCOPED(n), and for
 * version 0 with SFX_ADD_VERSION_0_ASCII_SERIALIZER. Builds before versions were recorded wrote these
 * properties unscoped into version-0 files. In .osgt, where a property is found by its name, such a file
 * still reads whole; in .osgb, where properties are read by position, version 0 is the first release's
 * layout, and what those builds wrote after it is skipped with the object's block.
 */
#ifndef OSGSHADERFX_SERIALIZERS_VERSIONS_H
#define OSGSHADERFX_SERIALIZERS_VERSIONS_H 1

#include <osgDB/InputStream>
#include <osgDB/OutputStream>
#include <osgDB/Serializer>

#include <string>

namespace osgShaderFX {
namespace serializers {

/// A user serializer for version 0 only, and only in ASCII (see above).
template <class C> class Version0AsciiSerializer : public osgDB::BaseSerializer
{
public:
    typedef bool (*Checker)(const C&);
    typedef bool (*Reader)(osgDB::InputStream&, C&);
    typedef bool (*Writer)(osgDB::OutputStream&, const C&);

    Version0AsciiSerializer(const char* name, Checker check, Reader read, Writer write)
        : osgDB::BaseSerializer(READ_WRITE_PROPERTY), _name(name), _check(check), _read(read), _write(write)
    {
        _lastVersion = 0;
    }

    bool read(osgDB::InputStream& is, osg::Object& object) override
    {
        if (is.isBinary() || !is.matchString(_name)) return true;
        return _read(is, static_cast<C&>(object));
    }

    bool write(osgDB::OutputStream& os, const osg::Object& object) override
    {
        const C& o = static_cast<const C&>(object);
        if (os.isBinary() || !_check(o)) return true;
        os << os.PROPERTY(_name.c_str());
        return _write(os, o);
    }

    const std::string& getName() const override { return _name; }

private:
    std::string _name;
    Checker _check;
    Reader _read;
    Writer _write;
};

} // namespace serializers
} // namespace osgShaderFX

/// In a wrapper's body, as ADD_USER_SERIALIZER(PROP): the property for version-0 .osgt files.
#define SFX_ADD_VERSION_0_ASCII_SERIALIZER(PROP)                                                                       \
    wrapper->addSerializer(new osgShaderFX::serializers::Version0AsciiSerializer<MyClass>(#PROP, &check##PROP,         \
                                                                                          &read##PROP, &write##PROP),  \
                           osgDB::BaseSerializer::RW_USER)

#endif
