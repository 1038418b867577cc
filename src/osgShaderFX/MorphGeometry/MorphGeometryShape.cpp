/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * A MorphGeometry's shapes as the CPU sees them: the blend at given weights, the box every reachable shape
 * stays in, the primitives intersection visitors pick (the shape drawn), and the arrays osgUtil::Optimizer's
 * functors transform (the base and each target). The GPU's side is MorphGeometry.cpp.
 */
#include <osgShaderFX/MorphGeometry.h>

#include <OpenThreads/ScopedLock>

#include <algorithm>
#include <cmath>

namespace osgShaderFX {

osg::Vec3 MorphGeometry::blendedPosition(unsigned int v, const std::vector<float>& weights) const
{
    const osg::Vec3Array* base = dynamic_cast<const osg::Vec3Array*>(getVertexArray());
    if (!base || v >= base->size()) return osg::Vec3();
    osg::Vec3 p = (*base)[v];
    for (std::size_t i = 0; i < _targets.size() && i < weights.size(); ++i)
        if (fitsBase(_targets[i])) p += (*_targets[i].displacements)[v] * weights[i];
    return p;
}

osg::BoundingBox MorphGeometry::computeBoundingBox() const
{
    const osg::Vec3Array* base = dynamic_cast<const osg::Vec3Array*>(getVertexArray());
    if (!base || _targets.empty()) return osg::Geometry::computeBoundingBox();
    // Over every vertex, not through the primitive sets: their indices may lie past a base array changed
    // since addTarget (osg::Geometry's bound would read beyond it), and the box stays conservative.
    osg::BoundingBox box;
    // Weight range each target can take: [0,1], or wider when weights may leave it.
    std::vector<std::pair<float, float>> range(_targets.size(), {0.0f, 1.0f});
    if (_properties.AllowWeightsOutsideUnitRange && _properties.WeightMode != SEQUENCE)
        for (std::size_t i = 0; i < _targets.size(); ++i)
            range[i] = {std::min(0.0f, _targets[i].weight), std::max(1.0f, _targets[i].weight)};
    // Per vertex the reachable set is a box sum: per axis, add each target's extreme.
    // A target the base arrays no longer fit (they were changed after addTarget) is dropped at the next
    // traversal; until then it is left out, never read past its end.
    std::vector<std::size_t> fitting;
    for (std::size_t i = 0; i < _targets.size(); ++i)
        if (fitsBase(_targets[i])) fitting.push_back(i);
    for (std::size_t v = 0; v < base->size(); ++v)
    {
        osg::Vec3 lo = (*base)[v], hi = (*base)[v];
        for (std::size_t i : fitting)
        {
            const osg::Vec3& d = (*_targets[i].displacements)[v];
            for (int c = 0; c < 3; ++c)
            {
                const float a = d[c] * range[i].first, b = d[c] * range[i].second;
                lo[c] += std::min(a, b);
                hi[c] += std::max(a, b);
            }
        }
        box.expandBy(lo);
        box.expandBy(hi);
    }
    return box;
}

void MorphGeometry::accept(osg::PrimitiveFunctor& functor) const
{
    const osg::Vec3Array* base = dynamic_cast<const osg::Vec3Array*>(getVertexArray());
    std::vector<float> weights = effectiveWeights(_lastTime);
    const bool morphed =
        _properties.Enabled && base && std::any_of(weights.begin(), weights.end(), [](float w) { return w != 0.0f; });
    if (!morphed)
    {
        osg::Geometry::accept(functor);
        return;
    }
    osg::ref_ptr<osg::Vec3Array> picked;
    {
        OpenThreads::ScopedLock<OpenThreads::Mutex> lock(_pickMutex);
        if (!_picked || _pickedWeights != weights || _picked->size() != base->size())
        {
            osg::ref_ptr<osg::Vec3Array> blend = new osg::Vec3Array(base->size());
            for (unsigned int v = 0; v < base->size(); ++v) (*blend)[v] = blendedPosition(v, weights);
            _picked = blend;
            _pickedWeights = weights;
        }
        picked = _picked;
    }
    functor.setVertexArray(picked->size(), static_cast<const osg::Vec3*>(picked->getDataPointer()));
    for (unsigned int i = 0; i < getNumPrimitiveSets(); ++i) getPrimitiveSet(i)->accept(functor);
}

void MorphGeometry::accept(osg::Drawable::AttributeFunctor& functor)
{
    osg::Vec3Array* base = dynamic_cast<osg::Vec3Array*>(getVertexArray());
    osg::Vec3Array* baseNormals = dynamic_cast<osg::Vec3Array*>(getNormalArray());
    if (!base || _targets.empty()) return osg::Geometry::accept(functor);
    const bool perVertexNormals = baseNormals && baseNormals->size() == base->size();
    OpenThreads::ScopedLock<OpenThreads::Mutex> lock(_mutex);
    // Each target as a shape, before the functor changes the base.
    std::vector<std::vector<osg::Vec3>> shapes(_targets.size()), normalShapes(_targets.size());
    for (std::size_t i = 0; i < _targets.size(); ++i)
    {
        const Target& t = _targets[i];
        if (!fitsBase(t)) continue;
        shapes[i].resize(base->size());
        for (std::size_t v = 0; v < base->size(); ++v) shapes[i][v] = (*base)[v] + (*t.displacements)[v];
        if (!t.normalDisplacements.valid() || !perVertexNormals) continue;
        normalShapes[i].resize(base->size());
        for (std::size_t v = 0; v < base->size(); ++v)
            normalShapes[i][v] = (*baseNormals)[v] + (*t.normalDisplacements)[v];
    }
    osg::Geometry::accept(functor);
    for (std::size_t i = 0; i < _targets.size(); ++i)
    {
        Target& t = _targets[i];
        if (shapes[i].empty()) continue;
        functor.apply(osg::Drawable::VERTICES, static_cast<unsigned int>(shapes[i].size()), shapes[i].data());
        // New arrays: a copy of the morph (CopyOp) shares the old ones.
        t.displacements = new osg::Vec3Array(base->size());
        t.reach = 0.0f;
        for (std::size_t v = 0; v < base->size(); ++v)
        {
            const osg::Vec3 d = shapes[i][v] - (*base)[v];
            (*t.displacements)[v] = d;
            t.reach = std::max({t.reach, std::fabs(d.x()), std::fabs(d.y()), std::fabs(d.z())});
        }
        if (normalShapes[i].empty()) continue;
        functor.apply(osg::Drawable::NORMALS, static_cast<unsigned int>(normalShapes[i].size()),
                      normalShapes[i].data());
        t.normalDisplacements = new osg::Vec3Array(base->size());
        for (std::size_t v = 0; v < base->size(); ++v)
            (*t.normalDisplacements)[v] = normalShapes[i][v] - (*baseNormals)[v];
    }
    _dirty = true;
    dirtyBound();
    OpenThreads::ScopedLock<OpenThreads::Mutex> pickLock(_pickMutex);
    _picked = nullptr;
}

} // namespace osgShaderFX
