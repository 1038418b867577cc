/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * Internal: keeps osgUtil::Optimizer's FLATTEN_STATIC_TRANSFORMS from folding the static transforms above an
 * effect into the geometry below it. An AnisotropicEffect's procedural tangent field and its generated
 * tangents are in its children's object space, a GrassField's area and objects in its own: the pass would
 * rewrite the children's vertices (or nothing, for a field) and drop the transform, and the effect would
 * draw elsewhere or otherwise. The pass keeps a transform when any drawable below it cannot take the
 * transform (osg::Drawable::supports(AttributeFunctor) false): the effect shows the pass such a drawable,
 * a probe whose parent ascends from the effect, so the pass finds the transforms above the effect and keeps
 * them (and leaves the rest of what they hold as it was). Nothing else sees the probe; it is never drawn.
 * Not installed.
 */
#ifndef OSGSHADERFX_FLATTENGUARD_H
#define OSGSHADERFX_FLATTENGUARD_H 1

#include <osg/Group>
#include <osg/NodeVisitor>

namespace osgShaderFX {
namespace detail {

class FlattenGuard
{
public:
    explicit FlattenGuard(osg::Node& effect);
    FlattenGuard(const FlattenGuard&) = delete;
    FlattenGuard& operator=(const FlattenGuard&) = delete;
    /// Shows `nv` the probe when it is the optimizer's FlattenStaticTransformsVisitor; nothing otherwise.
    /// Call at the start of the effect's traverse().
    void apply(osg::NodeVisitor& nv);

private:
    osg::ref_ptr<osg::Group> _holder; ///< the anchor's parent: a node without parents ends the pass's walk up
    osg::ref_ptr<osg::Group> _anchor; ///< the probe's parent; its walk up continues from the effect
    osg::ref_ptr<osg::Drawable> _probe;
};

} // namespace detail
} // namespace osgShaderFX

#endif
