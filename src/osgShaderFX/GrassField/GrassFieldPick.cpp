/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE). */
#include "GrassFieldPick.h"

#include "GrassFieldRecord.h"

#include <vector>

namespace osgShaderFX {
namespace grass {

namespace {

// Object i's root, the quads' horizontal axes and its size, as GrassField.vert decodes them.
struct Blade
{
    osg::Vec3 root, facing, turned;
    float width, height;
};

Blade bladeOf(const osg::Vec4ui& o, const osg::Vec4& scale)
{
    Blade b;
    b.root.set(bitsFloat(o.x()), bitsFloat(o.y()), bitsFloat(o.z()));
    float cosine;
    decodeShape(o.w(), scale, cosine, b.width, b.height);
    const float sine = rotationSine(cosine);
    b.facing.set(cosine, sine, 0.0f);
    b.turned.set(-sine, cosine, 0.0f);
    return b;
}

} // namespace

PickTile::PickTile(const osg::Vec4uiArray* objects, unsigned int first, unsigned int count, const osg::Vec4& scale)
    : _objects(objects), _first(first), _count(count), _scale(scale)
{
    setName("GrassField pick tile");
    setUseDisplayList(false);
}

PickTile::PickTile(const PickTile& copy, const osg::CopyOp& copyop)
    : osg::Drawable(copy, copyop), _objects(copy._objects), _first(copy._first), _count(copy._count),
      _scale(copy._scale)
{}

osg::BoundingBox PickTile::computeBoundingBox() const
{
    osg::BoundingBox box;
    if (!_objects) return box;
    for (unsigned int i = _first; i < _first + _count && i < _objects->size(); ++i)
    {
        const Blade b = bladeOf((*_objects)[i], _scale);
        const osg::Vec3 side(0.5f * b.width, 0.5f * b.width, 0.0f);
        box.expandBy(b.root - side);
        box.expandBy(b.root + side + osg::Vec3(0.0f, 0.0f, b.height));
    }
    return box;
}

void PickTile::accept(osg::PrimitiveFunctor& functor) const
{
    if (!_objects || _count == 0) return;
    std::vector<osg::Vec3> corners;
    corners.reserve(8 * std::size_t(_count));
    for (unsigned int i = _first; i < _first + _count && i < _objects->size(); ++i)
    {
        const Blade b = bladeOf((*_objects)[i], _scale);
        const osg::Vec3 up(0.0f, 0.0f, b.height);
        for (const osg::Vec3& axis : {b.facing, b.turned})
        {
            const osg::Vec3 half = axis * (0.5f * b.width);
            corners.push_back(b.root - half);
            corners.push_back(b.root + half);
            corners.push_back(b.root + half + up);
            corners.push_back(b.root - half + up);
        }
    }
    functor.setVertexArray(static_cast<unsigned int>(corners.size()), corners.data());
    functor.drawArrays(GL_QUADS, 0, static_cast<GLsizei>(corners.size()));
}

} // namespace grass
} // namespace osgShaderFX
