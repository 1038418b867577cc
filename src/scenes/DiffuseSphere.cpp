/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE). */
#include "DiffuseSphere.h"

#include <osgShaderFX/ShaderLoader.h>

#include <osg/Geode>
#include <osg/Math>
#include <osg/Program>
#include <osg/Uniform>

#include <cmath>

namespace osgShaderFX {
namespace scenes {
// Generated from shaders/scenes/ by osgshaderfx_embed_shaders().
const char* findSceneShader(const std::string& fileName);

osg::ref_ptr<osg::Geometry> createSphereGeometry(const osg::Vec3& center, float radius, unsigned int segments,
                                                 unsigned int rings)
{
    segments = std::max(3u, segments);
    rings = std::max(2u, rings);

    osg::ref_ptr<osg::Vec3Array> vertices = new osg::Vec3Array;
    osg::ref_ptr<osg::Vec3Array> normals = new osg::Vec3Array;
    osg::ref_ptr<osg::Vec2Array> texCoords = new osg::Vec2Array;
    for (unsigned int r = 0; r <= rings; ++r)
    {
        const double theta = osg::PI * r / rings; // from the +z pole down
        for (unsigned int s = 0; s <= segments; ++s)
        {
            const double phi = 2.0 * osg::PI * s / segments;
            const osg::Vec3 n(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
            vertices->push_back(center + n * radius);
            normals->push_back(n);
            texCoords->push_back(osg::Vec2(float(s) / segments, 1.0f - float(r) / rings));
        }
    }

    osg::ref_ptr<osg::DrawElementsUInt> triangles = new osg::DrawElementsUInt(GL_TRIANGLES);
    const unsigned int row = segments + 1;
    for (unsigned int r = 0; r < rings; ++r)
    {
        for (unsigned int s = 0; s < segments; ++s)
        {
            const unsigned int a = r * row + s, b = a + row;
            // Counter-clockwise seen from outside.
            triangles->push_back(a), triangles->push_back(b), triangles->push_back(a + 1);
            triangles->push_back(a + 1), triangles->push_back(b), triangles->push_back(b + 1);
        }
    }

    osg::ref_ptr<osg::Geometry> geometry = new osg::Geometry;
    geometry->setUseDisplayList(false);
    geometry->setUseVertexBufferObjects(true);
    geometry->setVertexArray(vertices.get());
    geometry->setNormalArray(normals.get(), osg::Array::BIND_PER_VERTEX);
    geometry->setTexCoordArray(0, texCoords.get(), osg::Array::BIND_PER_VERTEX);
    geometry->addPrimitiveSet(triangles.get());
    return geometry;
}

osg::ref_ptr<osg::Node> createDiffuseSphere(const DiffuseSphereParameters& parameters)
{
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    geode->setName("DiffuseSphere");
    geode->addDrawable(
        createSphereGeometry(parameters.center, parameters.radius, parameters.segments, parameters.rings).get());

    osg::ref_ptr<osg::Program> program = new osg::Program;
    program->setName("DiffuseSphere");
    program->addShader(
        loadShader(osg::Shader::VERTEX, "DiffuseSphere.vert", findSceneShader("DiffuseSphere.vert")).get());
    program->addShader(
        loadShader(osg::Shader::FRAGMENT, "DiffuseSphere.frag", findSceneShader("DiffuseSphere.frag")).get());

    osg::StateSet* stateSet = geode->getOrCreateStateSet();
    stateSet->setAttributeAndModes(program.get());
    stateSet->addUniform(new osg::Uniform("sfx_lightDirection", parameters.lightDirection));
    stateSet->addUniform(new osg::Uniform("sfx_ambient", parameters.ambient));
    stateSet->addUniform(new osg::Uniform("sfx_diffuse", parameters.diffuse));
    return geode;
}

} // namespace scenes
} // namespace osgShaderFX
