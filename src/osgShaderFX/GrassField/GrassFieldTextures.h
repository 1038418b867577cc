/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 * Internal: GrassField's procedural textures and how its textures are set up. Not installed. */
#ifndef OSGSHADERFX_GRASSFIELDTEXTURES_H
#define OSGSHADERFX_GRASSFIELDTEXTURES_H 1

#include <osg/Image>
#include <osg/Texture2D>

namespace osgShaderFX {
namespace grass {

/// Whether an image has pixels to draw: data, and a size of at least 1x1x1.
inline bool usableImage(const osg::Image& image)
{
    return image.data() != nullptr && image.s() > 0 && image.t() > 0 && image.r() > 0;
}

/// A few dozen blades on a 64x128 RGBA8 texture: alpha is coverage, green darker at the root.
osg::ref_ptr<osg::Image> createGrassImage();

/// Mottled earth and moss, 64x64 RGB8, tiling.
osg::ref_ptr<osg::Image> createGroundImage();

/// A trilinearly filtered texture of `image`, repeated (the ground) or clamped (the blades).
osg::ref_ptr<osg::Texture2D> createGrassTexture(osg::Image* image, bool repeat);

} // namespace grass
} // namespace osgShaderFX

#endif
