/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 * Internal: the texture units a MorphGeometry's buffers take where nothing else holds them. Not installed. */
#ifndef OSGSHADERFX_MORPHGEOMETRYUNITS_H
#define OSGSHADERFX_MORPHGEOMETRYUNITS_H 1

namespace osgShaderFX {
namespace detail {

/// Units 6 and 7: the geometry's own textures keep the low units (kit/TextureUnits.h moves them when taken).
const int kMorphPositionUnit = 6;
const int kMorphNormalUnit = 7;

} // namespace detail
} // namespace osgShaderFX

#endif
