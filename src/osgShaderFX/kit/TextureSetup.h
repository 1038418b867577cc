/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 * Internal: the 2D textures the effects make from their images. Not installed. */
#ifndef OSGSHADERFX_TEXTURESETUP_H
#define OSGSHADERFX_TEXTURESETUP_H 1

#include <osg/Image>
#include <osg/Texture2D>

namespace osgShaderFX {
namespace detail {

/// A texture of `image` with the same wrap mode on both axes and the given filters. Unless
/// `powerOfTwo`, OSG keeps the image's size (tables of any resolution are sampled at their texels).
inline osg::ref_ptr<osg::Texture2D> createTexture2D(osg::Image* image, osg::Texture::WrapMode wrap,
                                                    osg::Texture::FilterMode minFilter,
                                                    osg::Texture::FilterMode magFilter, bool powerOfTwo)
{
    osg::ref_ptr<osg::Texture2D> texture = new osg::Texture2D(image);
    texture->setWrap(osg::Texture::WRAP_S, wrap);
    texture->setWrap(osg::Texture::WRAP_T, wrap);
    texture->setFilter(osg::Texture::MIN_FILTER, minFilter);
    texture->setFilter(osg::Texture::MAG_FILTER, magFilter);
    if (!powerOfTwo) texture->setResizeNonPowerOfTwoHint(false);
    return texture;
}

} // namespace detail
} // namespace osgShaderFX

#endif
