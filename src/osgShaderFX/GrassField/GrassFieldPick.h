/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 * Internal: what intersection visitors see of a GrassField. The drawn tiles share one template near
 * the origin and the vertex stage places the blades, so intersectors are shown pick tiles instead: one
 * drawable per drawn tile, bounded by its blades at rest, whose accept(PrimitiveFunctor&) gives those
 * blades' two crossed quads from the object records. Never drawn. Not installed. */
#ifndef OSGSHADERFX_GRASSFIELDPICK_H
#define OSGSHADERFX_GRASSFIELDPICK_H 1

#include <osg/Array>
#include <osg/Drawable>

namespace osgShaderFX {
namespace grass {

class PickTile : public osg::Drawable
{
public:
    PickTile() = default;
    /// Objects first .. first + count - 1 of `objects` (the field's records, not changed after the
    /// build that made them), decoded with `scale` (sfx_grassShape).
    PickTile(const osg::Vec4uiArray* objects, unsigned int first, unsigned int count, const osg::Vec4& scale);
    PickTile(const PickTile& copy, const osg::CopyOp& copyop = osg::CopyOp::SHALLOW_COPY);
    META_Object(osgShaderFX, PickTile);

    /// The blades at rest: their roots, half a width sideways, their height up.
    osg::BoundingBox computeBoundingBox() const override;
    /// The blades at rest, two GL_QUADS each (what the vertex stage draws without wind).
    void accept(osg::PrimitiveFunctor& functor) const override;
    bool supports(const osg::PrimitiveFunctor&) const override { return true; }
    /// Never drawn: only intersection visitors traverse pick tiles.
    void drawImplementation(osg::RenderInfo&) const override {}

protected:
    ~PickTile() override = default;

    osg::ref_ptr<const osg::Vec4uiArray> _objects;
    unsigned int _first = 0, _count = 0;
    osg::Vec4 _scale;
};

} // namespace grass
} // namespace osgShaderFX

#endif
