/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE). */
#include "FlattenGuard.h"

#include <osgUtil/Optimizer>

namespace osgShaderFX {
namespace detail {

namespace {

// A parent whose walk up goes on from the effect's parents.
class Anchor : public osg::Group
{
public:
    explicit Anchor(osg::Node& effect) : _effect(&effect) { setName("osgShaderFX flatten guard"); }
    void ascend(osg::NodeVisitor& nv) override { _effect->ascend(nv); }

private:
    osg::Node* _effect; ///< the guard's owner, which outlives it
};

// A drawable that takes no transform: osg::Drawable::supports(AttributeFunctor) is false.
class Probe : public osg::Drawable
{
public:
    Probe() { setName("osgShaderFX flatten guard"); }
    Probe(const Probe& copy, const osg::CopyOp& copyop) : osg::Drawable(copy, copyop) {}
    META_Object(osgShaderFX, Probe) void drawImplementation(osg::RenderInfo&) const override {}
};

} // namespace

FlattenGuard::FlattenGuard(osg::Node& effect) : _holder(new osg::Group), _anchor(new Anchor(effect)), _probe(new Probe)
{
    _anchor->addChild(_probe.get());
    _holder->addChild(_anchor.get());
}

void FlattenGuard::apply(osg::NodeVisitor& nv)
{
    if (dynamic_cast<osgUtil::Optimizer::FlattenStaticTransformsVisitor*>(&nv)) nv.apply(*_probe);
}

} // namespace detail
} // namespace osgShaderFX
