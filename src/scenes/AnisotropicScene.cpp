/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE). */
#include "AnisotropicScene.h"

#include <osg/Geode>
#include <osg/Geometry>
#include <osg/MatrixTransform>
#include <osg/ShapeDrawable>

#include <cmath>
#include <cstdint>
#include <vector>

namespace osgShaderFX {
namespace scenes {

osg::ref_ptr<AnisotropicEffect> createOrnament(AnisotropicEffect::Evaluation evaluation, float radius,
                                               unsigned int segments)
{
    osg::ref_ptr<AnisotropicEffect> effect = new AnisotropicEffect;
    effect->setEvaluation(evaluation);
    // A ShapeDrawable: its .osgt form is the shape alone, and its texture
    // coordinates give the effect tangents along the parallels at load.
    osg::ref_ptr<osg::TessellationHints> hints = new osg::TessellationHints;
    hints->setDetailRatio(segments / 20.0f);
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    geode->addDrawable(new osg::ShapeDrawable(new osg::Sphere(osg::Vec3(), radius), hints.get()));
    effect->addChild(geode.get());
    return effect;
}

osg::ref_ptr<osg::Group> createAnisotropicScene()
{
    osg::ref_ptr<osg::Group> root = new osg::Group;
    root->setName("AnisotropicScene");
    const AnisotropicEffect::Evaluation evaluations[] = {
        AnisotropicEffect::PER_VERTEX, AnisotropicEffect::LOOKUP_TEXTURE, AnisotropicEffect::ANALYTIC};
    const char* names[] = {"per-vertex", "lookup-texture", "analytic"};
    for (int i = 0; i < 3; ++i)
    {
        osg::ref_ptr<osg::MatrixTransform> transform =
            new osg::MatrixTransform(osg::Matrix::translate((i - 1) * 2.4, 0, 0));
        osg::ref_ptr<AnisotropicEffect> ornament = createOrnament(evaluations[i]);
        ornament->setName(names[i]);
        transform->addChild(ornament.get());
        root->addChild(transform.get());
    }
    return root;
}

namespace {

const float kPi = 3.14159265f;

// A fixed-seed generator (splitmix64), so the tuft is the same on every machine.
struct Random
{
    std::uint64_t state;
    float next()
    {
        std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return float((z ^ (z >> 31)) >> 40) / float(1ull << 24);
    }
};

// The tuft's shift map: R varies across a card (each strand's own shift, 0.5 +- 0.25), G is a sparkle noise
// along it that masks the secondary lobe.
osg::ref_ptr<osg::Image> createShiftMap()
{
    const int size = 64;
    osg::ref_ptr<osg::Image> image = new osg::Image;
    image->allocateImage(size, size, 1, GL_RGBA, GL_UNSIGNED_BYTE);
    image->setFileName("hair shift map");
    Random random{7};
    std::vector<float> strand(size);
    for (float& s : strand) s = random.next();
    for (int t = 0; t < size; ++t)
        for (int s = 0; s < size; ++s)
        {
            unsigned char* p = image->data(s, t);
            p[0] = static_cast<unsigned char>(64 + 128 * strand[s]);
            p[1] = static_cast<unsigned char>(255 * (0.35f + 0.65f * random.next()));
            p[2] = 0;
            p[3] = 255;
        }
    return image;
}

} // namespace

osg::ref_ptr<AnisotropicEffect> createHairTuft()
{
    const int cards = 36, segments = 12;
    osg::ref_ptr<osg::Vec3Array> vertices = new osg::Vec3Array, normals = new osg::Vec3Array;
    osg::ref_ptr<osg::Vec3Array> tangents = new osg::Vec3Array;
    osg::ref_ptr<osg::Vec2Array> coords = new osg::Vec2Array;
    osg::ref_ptr<osg::Geometry> geometry = new osg::Geometry;
    Random random{2009};
    for (int k = 0; k < cards; ++k)
    {
        const float around = 2.0f * kPi * (k + 0.5f * random.next()) / cards;
        const osg::Vec3 outward(std::cos(around), std::sin(around), 0.0f), up(0.0f, 0.0f, 1.0f);
        const osg::Vec3 root = outward * (0.12f + 0.08f * random.next());
        const float length = 1.3f + 0.4f * random.next(), bend = 0.5f + 0.6f * random.next(), width = 0.09f;
        const osg::Vec3 side = up ^ outward; // across the card
        const unsigned int first = unsigned(vertices->size());
        for (int i = 0; i <= segments; ++i)
        {
            // The strand bends outwards as it rises: p(s) = root + length (up sin(b s) / b + outward (1 - cos(b s)) /
            // b).
            const float s = float(i) / segments, a = bend * s;
            const osg::Vec3 centre = root + (up * std::sin(a) + outward * (1.0f - std::cos(a))) * (length / bend);
            osg::Vec3 direction = up * std::cos(a) + outward * std::sin(a); // d p / d s, unit
            osg::Vec3 normal = side ^ direction;
            normal.normalize();
            const float taper = width * (1.0f - 0.7f * s);
            for (int edge = 0; edge < 2; ++edge)
            {
                vertices->push_back(centre + side * (edge == 0 ? -taper : taper));
                normals->push_back(normal);
                tangents->push_back(direction);
                coords->push_back(osg::Vec2((k + float(edge)) / cards, s));
            }
        }
        geometry->addPrimitiveSet(new osg::DrawArrays(GL_TRIANGLE_STRIP, first, 2 * (segments + 1)));
    }
    geometry->setName("hair cards");
    geometry->setVertexArray(vertices.get());
    geometry->setNormalArray(normals.get(), osg::Array::BIND_PER_VERTEX);
    geometry->setTexCoordArray(0, coords.get(), osg::Array::BIND_PER_VERTEX);
    geometry->setVertexAttribArray(6, tangents.get(), osg::Array::BIND_PER_VERTEX);
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    geode->addDrawable(geometry.get());

    osg::ref_ptr<AnisotropicEffect> effect = new AnisotropicEffect;
    effect->setName("hair");
    effect->setModel(AnisotropicEffect::HAIR);
    effect->setTangentSource(AnisotropicEffect::TANGENT_ATTRIBUTE);
    effect->setAmbientColor(osg::Vec4(0.06f, 0.035f, 0.015f, 1.0f));
    effect->setDiffuseColor(osg::Vec4(0.42f, 0.24f, 0.1f, 1.0f));
    effect->setSpecularColor(osg::Vec4(0.55f, 0.5f, 0.45f, 1.0f));
    effect->setExponent(80.0f);
    effect->setHairPrimaryShift(0.05f);
    effect->setHairSecondaryShift(-0.2f);
    effect->setHairSecondaryExponent(16.0f);
    effect->setHairSecondaryTint(osg::Vec4(0.5f, 0.32f, 0.14f, 1.0f));
    effect->setHairShiftMap(createShiftMap().get());
    effect->setHairNoise(0.7f);
    effect->addChild(geode.get());
    return effect;
}

osg::ref_ptr<AnisotropicEffect> createBrushedDisc()
{
    const int rings = 16, sectors = 64;
    osg::ref_ptr<osg::Vec3Array> vertices = new osg::Vec3Array, normals = new osg::Vec3Array;
    for (int r = 0; r <= rings; ++r)
        for (int k = 0; k <= sectors; ++k)
        {
            const float radius = float(r) / rings, angle = 2.0f * kPi * k / sectors;
            vertices->push_back(osg::Vec3(radius * std::cos(angle), 0.0f, radius * std::sin(angle)));
        }
    normals->push_back(osg::Vec3(0.0f, -1.0f, 0.0f)); // flat: one normal
    osg::ref_ptr<osg::DrawElementsUShort> triangles = new osg::DrawElementsUShort(GL_TRIANGLES);
    for (int r = 0; r < rings; ++r)
        for (int k = 0; k < sectors; ++k)
        {
            const unsigned short a = static_cast<unsigned short>(r * (sectors + 1) + k), b = a + 1,
                                 c = static_cast<unsigned short>(a + sectors + 1), d = c + 1;
            for (unsigned short v : {a, c, d, a, d, b}) triangles->push_back(v);
        }
    osg::ref_ptr<osg::Geometry> geometry = new osg::Geometry;
    geometry->setName("brushed disc");
    geometry->setVertexArray(vertices.get());
    geometry->setNormalArray(normals.get(), osg::Array::BIND_OVERALL);
    geometry->addPrimitiveSet(triangles.get());
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    geode->addDrawable(geometry.get());

    osg::ref_ptr<AnisotropicEffect> effect = new AnisotropicEffect;
    effect->setName("brushed disc");
    effect->setModel(AnisotropicEffect::GGX);
    effect->setTangentSource(AnisotropicEffect::PROCEDURAL);
    effect->setProceduralAxis(osg::Vec3(0.0f, 1.0f, 0.0f));
    effect->setAmbientColor(osg::Vec4(0.04f, 0.04f, 0.045f, 1.0f));
    effect->setDiffuseColor(osg::Vec4(0.9f, 0.88f, 0.85f, 1.0f)); // the metal's base colour
    effect->setMetallic(1.0f);
    effect->setRoughness(0.3f);
    effect->setAnisotropyStrength(0.8f);
    effect->setAnisotropyRotation(0.5f * kPi);
    effect->addChild(geode.get());
    return effect;
}

osg::ref_ptr<osg::Group> createAnisotropicModelsScene()
{
    osg::ref_ptr<osg::Group> root = new osg::Group;
    root->setName("AnisotropicModelsScene");
    osg::ref_ptr<osg::MatrixTransform> hair = new osg::MatrixTransform(osg::Matrix::translate(-1.4, 0, -0.8));
    hair->addChild(createHairTuft().get());
    root->addChild(hair.get());
    // Tilted back a little, so the headlight's highlight falls off its centre.
    osg::ref_ptr<osg::MatrixTransform> disc = new osg::MatrixTransform(
        osg::Matrix::rotate(osg::DegreesToRadians(20.0), osg::X_AXIS) * osg::Matrix::translate(1.4, 0, 0));
    disc->addChild(createBrushedDisc().get());
    root->addChild(disc.get());
    return root;
}

} // namespace scenes
} // namespace osgShaderFX
