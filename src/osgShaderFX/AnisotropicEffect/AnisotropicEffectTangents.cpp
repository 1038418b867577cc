/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 * AnisotropicEffect's preparation of its children, once the effect is complete (at the first cull after
 * they or a tangent property changed, or when asked): their tangents found on the geometry, generated
 * from texture coordinates, or reported, cleaned of wrong-sized arrays and non-finite entries; the texture
 * units their StateSets take; and their StateSets that set unit 0's osg::TexGen or osg::TexEnv marked with
 * SFX_TEXGEN or SFX_TEXENV (kit/DrawState.h), for the child texture. */
#include <osgShaderFX/AnisotropicEffect.h>

#include "kit/DrawState.h"
#include "kit/TextureUnits.h"
#include "kit/Validation.h"

#include <osg/Geometry>
#include <osg/NodeVisitor>
#include <osg/Notify>
#include <osgUtil/TangentSpaceGenerator>

#include <OpenThreads/ScopedLock>

#include <algorithm>
#include <set>

namespace osgShaderFX {

namespace {

// Finds or makes the tangent attribute of every geometry below a node, and
// cleans what it finds: a wrong-sized array is dropped, non-finite entries zeroed.
// Each node once: a geometry shared by several parents is prepared once. A group that holds itself or a
// group above it (aliased UniqueIDs in a file) loses that child, with a message: the cycle would leak and
// overflow the stack of every traversal after this one.
class TangentVisitor : public osg::NodeVisitor
{
public:
    TangentVisitor(const std::string& effect, unsigned int index, bool attributes, bool generate)
        : osg::NodeVisitor(TRAVERSE_ALL_CHILDREN), _effect(effect), _index(index), _attributes(attributes),
          _generate(generate)
    {}

    void apply(osg::Group& group) override
    {
        for (unsigned int i = group.getNumChildren(); i-- > 0;)
        {
            const osg::NodePath& path = getNodePath();
            if (std::find(path.begin(), path.end(), group.getChild(i)) == path.end()) continue;
            OSG_WARN << "osgShaderFX::AnisotropicEffect '" << _effect << "': group '" << group.getName()
                     << "' below it holds itself or a group above it; that child is removed" << std::endl;
            group.removeChildren(i, 1);
        }
        apply(static_cast<osg::Node&>(group));
    }

    void apply(osg::Node& node) override
    {
        if (!_seen.insert(&node).second) return;
        units.add(node.getStateSet());
        unit0.push(node.getStateSet());
        traverse(node);
        unit0.pop();
    }

    void apply(osg::Geometry& geometry) override
    {
        if (!_seen.insert(&geometry).second) return;
        units.add(geometry.getStateSet());
        unit0.push(geometry.getStateSet());
        unit0.pop();
        ++geometries;
        if (!_attributes) return;
        bool changed = false;
        const osg::Array* vertices = geometry.getVertexArray();
        const unsigned int count = vertices ? vertices->getNumElements() : 0;
        osg::Array* tangents = geometry.getVertexAttribArray(_index);
        if (tangents && tangents->getNumElements() != count)
        {
            OSG_WARN << "osgShaderFX::AnisotropicEffect: geometry '" << geometry.getName() << "' has "
                     << tangents->getNumElements() << " tangents for " << count << " vertices; ignoring them"
                     << std::endl;
            geometry.setVertexAttribArray(_index, nullptr);
            tangents = nullptr;
            changed = true;
        }
        if (!tangents && _generate && count > 0 && geometry.getTexCoordArray(0) && geometry.getNormalArray())
        {
            osg::ref_ptr<osgUtil::TangentSpaceGenerator> generator = new osgUtil::TangentSpaceGenerator;
            generator->generate(&geometry, 0);
            osg::Vec4Array* generated = generator->getTangentArray();
            if (generated && generated->size() == count)
            {
                geometry.setVertexAttribArray(_index, generated, osg::Array::BIND_PER_VERTEX);
                tangents = generated;
                ++generatedFor;
                changed = true;
            }
        }
        if (tangents)
        {
            ++withTangents;
            changed = zeroNonFinite(geometry, *tangents) > 0 || changed;
        }
        else
            ++without;
        // Only a geometry whose arrays changed needs its GL objects rebuilt.
        if (changed) geometry.dirtyGLObjects();
    }

    unsigned int geometries = 0, withTangents = 0, generatedFor = 0, without = 0;
    detail::TextureUnitUse units; ///< the units the children's own StateSets set textures on
    detail::Unit0Marks unit0;     ///< their unit-0 TexGen and TexEnv, marked for the child texture

private:
    template <class A> unsigned int zero(A& array)
    {
        unsigned int bad = 0;
        for (auto& v : array)
            if (!detail::finite(v)) v = typename A::ElementDataType(), ++bad;
        if (bad) array.dirty();
        return bad;
    }

    unsigned int zeroNonFinite(osg::Geometry& geometry, osg::Array& tangents)
    {
        unsigned int bad = 0;
        if (auto* v3 = dynamic_cast<osg::Vec3Array*>(&tangents)) bad = zero(*v3);
        if (auto* v4 = dynamic_cast<osg::Vec4Array*>(&tangents)) bad = zero(*v4);
        if (bad)
            OSG_WARN << "osgShaderFX::AnisotropicEffect: geometry '" << geometry.getName() << "' has " << bad
                     << " non-finite tangents; they fall back to the procedural direction" << std::endl;
        return bad;
    }

    std::set<const osg::Node*> _seen;
    std::string _effect;
    unsigned int _index;
    bool _attributes; ///< look at (and clean) tangent attributes: AUTOMATIC and TANGENT_ATTRIBUTE
    bool _generate;
};

} // namespace

unsigned int AnisotropicEffect::prepareTangents()
{
    OpenThreads::ScopedLock<OpenThreads::Mutex> lock(_rebuildMutex);
    return prepareTangentsLocked();
}

unsigned int AnisotropicEffect::prepareTangentsLocked()
{
    _tangentsDirty = false;
    const bool attributes = _properties.TangentSource == AUTOMATIC || _properties.TangentSource == TANGENT_ATTRIBUTE;
    TangentVisitor visitor(getName(), static_cast<unsigned int>(_properties.TangentAttributeIndex), attributes,
                           _properties.TangentSource == AUTOMATIC);
    for (unsigned int i = 0; i < getNumChildren(); ++i)
        if (getChild(i)) getChild(i)->accept(visitor);
    *_childUnits = visitor.units;
    // Normal operation, not for the user to act on: information only.
    if (visitor.generatedFor > 0)
        OSG_INFO << "osgShaderFX::AnisotropicEffect '" << getName()
                 << "': generated tangents from texture coordinates for " << visitor.generatedFor << " geometr"
                 << (visitor.generatedFor == 1 ? "y" : "ies") << std::endl;
    if (visitor.without > 0 && attributes)
        OSG_INFO << "osgShaderFX::AnisotropicEffect '" << getName() << "': " << visitor.without << " geometr"
                 << (visitor.without == 1 ? "y has" : "ies have")
                 << " neither tangents nor texture coordinates; they use procedural tangents around the axis ("
                 << _properties.ProceduralAxis.x() << ", " << _properties.ProceduralAxis.y() << ", "
                 << _properties.ProceduralAxis.z() << ")" << std::endl;
    return visitor.geometries;
}

} // namespace osgShaderFX
