/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE). */
#include "GrassFieldGround.h"
#include "GrassFieldTextures.h"

#include <osgShaderFX/ShaderLoader.h>

#include <osg/Geometry>
#include <osg/Program>

#include <algorithm>

namespace osgShaderFX {
namespace grass {

osg::ref_ptr<osg::Geode> createGround(const osg::Vec2& corner, const osg::Vec2& opposite, float z)
{
    const osg::Vec2 lo(std::min(corner.x(), opposite.x()), std::min(corner.y(), opposite.y()));
    const osg::Vec2 hi(std::max(corner.x(), opposite.x()), std::max(corner.y(), opposite.y()));
    osg::ref_ptr<osg::Geometry> quad = new osg::Geometry;
    osg::ref_ptr<osg::Vec3Array> v = new osg::Vec3Array;
    osg::ref_ptr<osg::Vec2Array> uv = new osg::Vec2Array;
    const float repeat = 0.5f; // the texture every two metres
    for (const osg::Vec2& c : {osg::Vec2(0, 0), osg::Vec2(1, 0), osg::Vec2(1, 1), osg::Vec2(0, 1)})
    {
        const osg::Vec2 p(lo.x() + (hi.x() - lo.x()) * c.x(), lo.y() + (hi.y() - lo.y()) * c.y());
        v->push_back(osg::Vec3(p, z));
        uv->push_back(p * repeat);
    }
    quad->setVertexArray(v.get());
    quad->setTexCoordArray(0, uv.get());
    quad->setNormalArray(new osg::Vec3Array(1, &osg::Z_AXIS), osg::Array::BIND_OVERALL);
    quad->addPrimitiveSet(new osg::DrawArrays(GL_QUADS, 0, 4));
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    geode->setName("GrassField ground");
    geode->addDrawable(quad.get());
    osg::StateSet* ss = geode->getOrCreateStateSet();
    osg::ref_ptr<osg::Program> program = new osg::Program;
    program->setName("osgShaderFX::GrassField ground");
    program->addShader(loadShader(osg::Shader::VERTEX, "GrassFieldGround.vert").get());
    program->addShader(
        loadShaderFiles(osg::Shader::FRAGMENT, {"Fog.glsl", "Shadow.glsl", "GrassFieldGround.frag"}).get());
    ss->setAttributeAndModes(program.get());
    ss->setTextureAttribute(0, createGrassTexture(createGroundImage().get(), true).get());
    ss->addUniform(new osg::Uniform("sfx_groundTexture", 0));
    return geode;
}

} // namespace grass
} // namespace osgShaderFX
