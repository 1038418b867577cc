/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE). */
#include "TestGeometry.h"

#include <osg/Geometry>

#include <algorithm>

namespace osgShaderFX {
namespace test {

osg::ref_ptr<osg::Geode> quad(float z0, float z1, bool up, float size)
{
    osg::ref_ptr<osg::Geometry> g = new osg::Geometry;
    osg::ref_ptr<osg::Vec3Array> v = new osg::Vec3Array;
    v->push_back(osg::Vec3(-size, -size, z0));
    v->push_back(osg::Vec3(size, -size, z0));
    v->push_back(osg::Vec3(size, size, z1));
    v->push_back(osg::Vec3(-size, size, z1));
    if (!up) std::reverse(v->begin(), v->end());
    g->setVertexArray(v.get());
    g->addPrimitiveSet(new osg::DrawArrays(GL_QUADS, 0, 4));
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    geode->addDrawable(g.get());
    return geode;
}

osg::ref_ptr<osg::Vec3Array> scaled(const osg::Vec3Array& a, float s, const osg::Vec3& offset)
{
    osg::ref_ptr<osg::Vec3Array> out = new osg::Vec3Array;
    for (const osg::Vec3& v : a) out->push_back(v * s + offset);
    return out;
}

} // namespace test
} // namespace osgShaderFX
