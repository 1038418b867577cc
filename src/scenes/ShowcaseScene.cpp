/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE). */
#include "ShowcaseScene.h"

#include "AnisotropicScene.h"
#include "DiffuseSphere.h"
#include "MorphScene.h"

#include <osgShaderFX/AnisotropicEffect.h>
#include <osgShaderFX/GrassField.h>

#include <osg/Geode>
#include <osg/Geometry>
#include <osg/Material>
#include <osg/ShapeDrawable>

#include <cmath>

namespace osgShaderFX {
namespace scenes {

namespace {

const float kHalfSize = 6.0f;
const int kCells = 40;

osg::ref_ptr<osg::Geode> createTerrain()
{
    osg::ref_ptr<osg::Vec3Array> vertices = new osg::Vec3Array, normals = new osg::Vec3Array;
    for (int j = 0; j <= kCells; ++j)
        for (int i = 0; i <= kCells; ++i)
        {
            const float x = -kHalfSize + 2.0f * kHalfSize * i / kCells, y = -kHalfSize + 2.0f * kHalfSize * j / kCells;
            vertices->push_back(osg::Vec3(x, y, showcaseGroundHeight(x, y)));
            // The surface's normal from its partial derivatives.
            const float dx = 0.21f * std::cos(0.6f * x) * std::cos(0.5f * y) + 0.06f * std::cos(0.3f * (x + y));
            const float dy = -0.175f * std::sin(0.6f * x) * std::sin(0.5f * y) + 0.06f * std::cos(0.3f * (x + y));
            osg::Vec3 n(-dx, -dy, 1.0f);
            n.normalize();
            normals->push_back(n);
        }
    osg::ref_ptr<osg::DrawElementsUShort> triangles = new osg::DrawElementsUShort(GL_TRIANGLES);
    for (int j = 0; j < kCells; ++j)
        for (int i = 0; i < kCells; ++i)
        {
            const unsigned short a = static_cast<unsigned short>(j * (kCells + 1) + i), b = a + 1,
                                 c = static_cast<unsigned short>(a + kCells + 1), d = c + 1;
            for (unsigned short v : {a, b, d, a, d, c}) triangles->push_back(v);
        }
    osg::ref_ptr<osg::Geometry> terrain = new osg::Geometry;
    terrain->setName("terrain");
    terrain->setVertexArray(vertices.get());
    terrain->setNormalArray(normals.get(), osg::Array::BIND_PER_VERTEX);
    terrain->addPrimitiveSet(triangles.get());
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    geode->setName("terrain");
    geode->addDrawable(terrain.get());
    osg::ref_ptr<osg::Material> soil = new osg::Material;
    soil->setAmbient(osg::Material::FRONT_AND_BACK, osg::Vec4(0.30f, 0.24f, 0.12f, 1.0f));
    soil->setDiffuse(osg::Material::FRONT_AND_BACK, osg::Vec4(0.36f, 0.29f, 0.15f, 1.0f));
    geode->getOrCreateStateSet()->setAttributeAndModes(soil.get());
    return geode;
}

osg::ref_ptr<osg::MatrixTransform> standing(osg::Node* node, float x, float y, float above)
{
    osg::ref_ptr<osg::MatrixTransform> t =
        new osg::MatrixTransform(osg::Matrix::translate(x, y, showcaseGroundHeight(x, y) + above));
    t->addChild(node);
    return t;
}

} // namespace

float showcaseGroundHeight(float x, float y)
{
    return 0.35f * std::sin(0.6f * x) * std::cos(0.5f * y) + 0.2f * std::sin(0.3f * (x + y));
}

osg::ref_ptr<osg::MatrixTransform> createShowcaseScene(unsigned int grassCount)
{
    osg::ref_ptr<osg::MatrixTransform> root =
        new osg::MatrixTransform(osg::Matrix::rotate(osg::DegreesToRadians(35.0), osg::X_AXIS));
    root->setName("Showcase");

    // The user's terrain, and grass growing on it.
    osg::ref_ptr<osg::Geode> terrain = createTerrain();
    root->addChild(terrain.get());
    osg::ref_ptr<GrassField> grass = new GrassField;
    grass->setName("grass");
    grass->setAreaMin(osg::Vec2(-kHalfSize, -kHalfSize));
    grass->setAreaMax(osg::Vec2(kHalfSize, kHalfSize));
    grass->setCount(grassCount);
    grass->setSeed(3);
    grass->setGroundNode(terrain.get());
    grass->setWindStrength(1.2f);
    root->addChild(grass.get());

    // Three brushed-gold ornaments on the left, one effect over all three.
    osg::ref_ptr<AnisotropicEffect> ornaments = new AnisotropicEffect;
    ornaments->setName("ornaments");
    ornaments->setAmbientColor(osg::Vec4(0.12f, 0.08f, 0.02f, 1.0f));
    ornaments->setDiffuseColor(osg::Vec4(0.75f, 0.52f, 0.12f, 1.0f));
    ornaments->setSpecularColor(osg::Vec4(1.0f, 0.92f, 0.7f, 1.0f));
    ornaments->setExponent(48.0f);
    osg::ref_ptr<osg::TessellationHints> hints = new osg::TessellationHints;
    hints->setDetailRatio(1.6f);
    const float places[3][3] = {{-3.4f, -2.2f, 1.0f}, {-1.2f, 1.6f, 1.25f}, {-4.0f, 2.6f, 0.8f}};
    for (const auto& p : places)
    {
        osg::ref_ptr<osg::Geode> ball = new osg::Geode;
        ball->addDrawable(new osg::ShapeDrawable(new osg::Sphere(osg::Vec3(), p[2]), hints.get()));
        ornaments->addChild(standing(ball.get(), p[0], p[1], p[2] + 0.5f).get());
    }
    root->addChild(ornaments.get());

    // A sphere morphing into a box and back on the right, lit anisotropically as it morphs.
    osg::ref_ptr<osg::Geometry> sphere = createSphereGeometry(osg::Vec3(), 1.5f, 48, 24);
    sphere->setName("sphere-to-box");
    osg::ref_ptr<osg::Geode> box = new osg::Geode;
    box->addDrawable(createBoxGeometry(1.3f).get());
    osg::ref_ptr<osg::Geode> morph = new osg::Geode;
    morph->addDrawable(createProjectedMorph(*sphere, *box, 6.0).get());
    osg::ref_ptr<AnisotropicEffect> steel = new AnisotropicEffect;
    steel->setName("brushed-steel");
    steel->setEvaluation(AnisotropicEffect::LOOKUP_TEXTURE);
    steel->setTangentSource(AnisotropicEffect::PROCEDURAL);
    steel->setAmbientColor(osg::Vec4(0.06f, 0.07f, 0.09f, 1.0f));
    steel->setDiffuseColor(osg::Vec4(0.25f, 0.32f, 0.45f, 1.0f));
    steel->setSpecularColor(osg::Vec4(0.7f, 0.75f, 0.8f, 1.0f));
    steel->setExponent(24.0f);
    steel->addChild(standing(morph.get(), 2.9f, 0.8f, 2.0f).get());
    root->addChild(steel.get());

    // Beyond the strands: a tuft of hair cards (HAIR) in front and a brushed disc (GGX) on the right.
    root->addChild(standing(createHairTuft().get(), 0.9f, -3.4f, -0.05f).get());
    osg::ref_ptr<osg::MatrixTransform> disc =
        new osg::MatrixTransform(osg::Matrix::rotate(osg::DegreesToRadians(-50.0), osg::X_AXIS) *
                                 osg::Matrix::rotate(osg::DegreesToRadians(-25.0), osg::Z_AXIS));
    disc->addChild(createBrushedDisc().get());
    root->addChild(standing(disc.get(), 4.1f, -2.8f, 1.0f).get());
    return root;
}

} // namespace scenes
} // namespace osgShaderFX
