/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * Internal: the texture units the effects give their own textures, from one allocator. A unit holds one
 * texture for everything drawn below the StateSet that sets it, so an effect's texture on a unit a
 * StateSet above it (another effect's, the user's) or below it (a child's own) also uses is lost: the
 * lower one wins. Each effect asks for the units it needs at the point of the cull where it pushes them,
 * with the units already taken there: the effect higher in the graph chooses first, those below avoid
 * its units, and a child's own textures are avoided by the effect above them. Not installed.
 */
#ifndef OSGSHADERFX_TEXTUREUNITS_H
#define OSGSHADERFX_TEXTUREUNITS_H 1

#include <osg/StateSet>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace osgShaderFX {
namespace detail {

/// Units 0..31 (llvmpipe's GL_MAX_TEXTURE_IMAGE_UNITS; OpenGL 3 promises 16, also to the vertex stage,
/// where the morph reads its buffers from unit 6 up).
const unsigned int kMaxTextureUnits = 32;

/// Which units hold a texture at some point of a graph, and who set each (for messages).
struct TextureUnitUse
{
    std::uint32_t mask = 0;                                              ///< bit u: unit u holds a texture
    std::array<osg::ref_ptr<const osg::Object>, kMaxTextureUnits> users; ///< who set each, named in messages

    /// Adds the units `ss` sets a texture on.
    void add(const osg::StateSet* ss);
    void add(unsigned int unit, const osg::Object* user);
    void add(const TextureUnitUse& other);
    bool taken(unsigned int unit) const { return unit < kMaxTextureUnits && (mask & (1u << unit)); }
    /// "unit 6 (by 'osgShaderFX::MorphGeometry'), unit 7 (by ...)" for the taken units from `first` on.
    std::string describe(unsigned int first = 0) const;
};

/// `count` distinct units none of which is taken in `used`: the first free ones from `first` up, then (if
/// those run out) from 1 up below `first` (unit 0 is the model's own texture, which the effects read).
/// True with `units` filled; false with `units` empty when fewer than `count` are free.
bool allocateTextureUnits(const TextureUnitUse& used, unsigned int first, unsigned int count, std::vector<int>& units);

} // namespace detail
} // namespace osgShaderFX

#endif
