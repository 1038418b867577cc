/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * Internal: files written through osgDB's Registry record the osgShaderFX layout they hold. */
#ifndef OSGSHADERFX_FILEVERSION_H
#define OSGSHADERFX_FILEVERSION_H 1

namespace osgShaderFX {
namespace detail {

/// Once per process, the first time an effect is made: wraps the Registry's write-file callback so that
/// every osgDB::writeNodeFile/writeObjectFile asks OSG's osg2 writer for OSGSHADERFX_CUSTOM_DOMAINS (a
/// `#CustomDomain osgShaderFX N` header and the properties of layout N) unless its options name an
/// osgShaderFX version already. A callback set on the Registry before is called in turn.
void recordFileVersionOnWrite();

} // namespace detail
} // namespace osgShaderFX

#endif
