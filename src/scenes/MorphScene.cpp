/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE). */
#include "MorphScene.h"

#include "DiffuseSphere.h"

#include <osg/Geode>
#include <osg/Material>
#include <osg/Notify>

namespace osgShaderFX {
namespace scenes {

osg::ref_ptr<osg::Geometry> createBoxGeometry(float h)
{
    osg::ref_ptr<osg::Vec3Array> vertices = new osg::Vec3Array;
    osg::ref_ptr<osg::Vec3Array> normals = new osg::Vec3Array;
    osg::ref_ptr<osg::DrawElementsUShort> triangles = new osg::DrawElementsUShort(GL_TRIANGLES);
    for (int axis = 0; axis < 3; ++axis)
        for (float side : {-1.0f, 1.0f})
        {
            osg::Vec3 n, u, v;
            n[axis] = side;
            u[(axis + 1) % 3] = 1.0f;
            v[(axis + 2) % 3] = 1.0f;
            if (side < 0) std::swap(u, v); // counter-clockwise seen from outside
            const unsigned short first = static_cast<unsigned short>(vertices->size());
            for (float a : {-1.0f, 1.0f})
                for (float b : {-1.0f, 1.0f})
                {
                    vertices->push_back((n + u * a + v * b) * h);
                    normals->push_back(n);
                }
            for (unsigned short i : {0, 2, 1, 1, 2, 3}) triangles->push_back(static_cast<unsigned short>(first + i));
        }
    osg::ref_ptr<osg::Geometry> box = new osg::Geometry;
    box->setVertexArray(vertices.get());
    box->setNormalArray(normals.get(), osg::Array::BIND_PER_VERTEX);
    box->addPrimitiveSet(triangles.get());
    return box;
}

osg::ref_ptr<MorphGeometry> createProjectedMorph(const osg::Geometry& source, osg::Node& target, double period)
{
    osg::ref_ptr<MorphGeometry> morph = new MorphGeometry(source, osg::CopyOp::DEEP_COPY_ARRAYS);
    morph->setName(source.getName().empty() ? "morph" : source.getName());
    osg::ref_ptr<osg::Vec3Array> positions = new osg::Vec3Array, normals = new osg::Vec3Array;
    MorphTargetReport report;
    const osg::Vec3 center = source.getBound().center();
    if (projectOntoTarget(source, target, center, *positions, *normals, &report))
    {
        morph->addTarget(positions.get(), normals.get(), MorphGeometry::ABSOLUTE, 1.0f, "projected");
        OSG_INFO << "projected " << report.vertices << " vertices in " << report.seconds << " s, " << report.misses
                 << " misses" << std::endl;
    }
    morph->setWeightMode(MorphGeometry::TIME_DRIVEN);
    morph->setPeriod(period);
    return morph;
}

osg::ref_ptr<osg::Node> createMorphScene()
{
    osg::ref_ptr<osg::Geometry> sphere = createSphereGeometry(osg::Vec3(), 1.0f, 48, 24);
    sphere->setName("sphere-to-box");
    osg::ref_ptr<osg::Geode> box = new osg::Geode;
    box->addDrawable(createBoxGeometry(1.0f).get());
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    geode->setName("MorphScene");
    geode->addDrawable(createProjectedMorph(*sphere, *box).get());
    // The model's own material: the morph draws with it, as fixed function would.
    osg::ref_ptr<osg::Material> material = new osg::Material;
    material->setAmbient(osg::Material::FRONT_AND_BACK, osg::Vec4(0.85f, 0.75f, 0.55f, 1.0f));
    material->setDiffuse(osg::Material::FRONT_AND_BACK, osg::Vec4(0.85f, 0.75f, 0.55f, 1.0f));
    material->setSpecular(osg::Material::FRONT_AND_BACK, osg::Vec4(0.25f, 0.25f, 0.25f, 1.0f));
    material->setShininess(osg::Material::FRONT_AND_BACK, 24.0f);
    geode->getOrCreateStateSet()->setAttributeAndModes(material.get());
    return geode;
}

} // namespace scenes
} // namespace osgShaderFX
