/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE). */
#include "EveryProperty.h"

#include "DiffuseSphere.h"

#include <osg/Light>

namespace osgShaderFX {
namespace test {

osg::ref_ptr<osg::Image> patternImage(int w, int h, unsigned char seed)
{
    osg::ref_ptr<osg::Image> image = new osg::Image;
    image->allocateImage(w, h, 1, GL_RGBA, GL_UNSIGNED_BYTE);
    for (unsigned int i = 0; i < image->getTotalSizeInBytes(); ++i) image->data()[i] = (unsigned char)(seed + 7 * i);
    return image;
}

osg::ref_ptr<osg::Image> flatImage(unsigned char r, unsigned char g, unsigned char b, unsigned char a)
{
    osg::ref_ptr<osg::Image> image = new osg::Image;
    image->allocateImage(4, 4, 1, GL_RGBA, GL_UNSIGNED_BYTE);
    for (unsigned int i = 0; i < 16; ++i)
    {
        unsigned char* p = image->data() + 4 * i;
        p[0] = r, p[1] = g, p[2] = b, p[3] = a;
    }
    return image;
}

osg::ref_ptr<AnisotropicEffect> anisotropicEffectWithEveryProperty()
{
    osg::ref_ptr<AnisotropicEffect> e = new AnisotropicEffect;
    e->setEvaluation(AnisotropicEffect::LOOKUP_TEXTURE);
    e->setTableIndexing(AnisotropicEffect::DOT_PRODUCT);
    e->setTableResolution(64);
    e->setTableFilter(AnisotropicEffect::NEAREST);
    e->setLookupImage(patternImage(8, 4, 1).get());
    e->setTangentSource(AnisotropicEffect::TANGENT_MAP);
    e->setTangentAttributeIndex(7);
    e->setTangentMap(patternImage(4, 4, 2).get());
    e->setProceduralAxis(osg::Vec3(1, 2, 3));
    e->setProceduralCenter(osg::Vec3(-1, 0.5f, 4));
    e->setAmbientColor(osg::Vec4(0.1f, 0.2f, 0.3f, 0.4f));
    e->setDiffuseColor(osg::Vec4(0.5f, 0.6f, 0.7f, 0.8f));
    e->setSpecularColor(osg::Vec4(0.9f, 0.8f, 0.7f, 0.6f));
    e->setExponent(12.5f);
    e->setDiffuseMap(patternImage(2, 2, 3).get());
    e->setSpecularMap(patternImage(2, 2, 4).get());
    e->setFirstTextureUnit(9);
    osg::ref_ptr<osg::Light> a = new osg::Light(2);
    a->setPosition(osg::Vec4(1, 2, 3, 0));
    a->setDiffuse(osg::Vec4(0.3f, 0.2f, 0.1f, 1));
    a->setSpecular(osg::Vec4(0.5f, 0.25f, 0.75f, 1));
    osg::ref_ptr<osg::Light> b = new osg::Light(5);
    b->setPosition(osg::Vec4(0, 0, 4, 1));
    b->setAmbient(osg::Vec4(0.125f, 0, 0, 1));
    e->addLight(a.get(), false);
    e->addLight(b.get(), true);
    e->setEnabled(false);
    e->setUseChildTexture(false);
    e->setMaterialSource(AnisotropicEffect::CHILD_MATERIAL);
    e->setOpacity(0.75f);
    e->setModel(AnisotropicEffect::GGX);
    e->setHairPrimaryShift(0.25f);
    e->setHairSecondaryShift(-0.5f);
    e->setHairSecondaryExponent(20.0f);
    e->setHairSecondaryTint(osg::Vec4(0.4f, 0.3f, 0.2f, 0.9f));
    e->setHairShiftMap(patternImage(2, 4, 5).get());
    e->setHairNoise(0.25f);
    e->setMetallic(0.5f);
    e->setRoughness(0.125f);
    e->setAnisotropyStrength(-0.75f);
    e->setAnisotropyRotation(1.5f);
    e->setAnisotropyTexture(patternImage(4, 2, 6).get());
    e->setDielectricF0(0.08f);
    e->setWardRoughnessX(0.2f);
    e->setWardRoughnessY(0.05f);
    return e;
}

osg::ref_ptr<MorphGeometry> morphGeometryWithEveryProperty()
{
    osg::ref_ptr<MorphGeometry> m =
        new MorphGeometry(*scenes::createSphereGeometry(osg::Vec3(), 1.0f, 16, 8), osg::CopyOp::DEEP_COPY_ARRAYS);
    const osg::Vec3Array& base = *static_cast<const osg::Vec3Array*>(m->getVertexArray());
    auto scaled = [&](float s, const osg::Vec3& offset) {
        osg::ref_ptr<osg::Vec3Array> out = new osg::Vec3Array;
        for (const osg::Vec3& v : base) out->push_back(v * s + offset);
        return out;
    };
    m->setAllowWeightsOutsideUnitRange(true);
    m->addTarget(scaled(2.0f, osg::Vec3()).get(), scaled(-1.0f, osg::Vec3()).get(), MorphGeometry::ABSOLUTE, 1.5f,
                 "big \"one\"");
    m->addTarget(scaled(0.0f, osg::Vec3(0, 1, 0)).get(), nullptr, MorphGeometry::RELATIVE, -0.5f, "");
    m->setWeightMode(MorphGeometry::SEQUENCE);
    m->setCurve(MorphGeometry::LINEAR_ONE_WAY);
    m->setPeriod(7.25);
    m->setMorphNormals(false);
    m->setTargetPrecision(MorphGeometry::HALF_FLOAT);
    m->setEnabled(false);
    osg::ref_ptr<osg::Light> light = new osg::Light(3);
    light->setPosition(osg::Vec4(1, -2, 3, 1));
    light->setDiffuse(osg::Vec4(0.25f, 0.5f, 0.75f, 1));
    m->addLight(light.get(), true);
    return m;
}

osg::ref_ptr<GrassField> grassFieldWithEveryProperty(osg::Node* ground)
{
    osg::ref_ptr<GrassField> f = new GrassField;
    f->setAreaMin(osg::Vec2(-3, -4));
    f->setAreaMax(osg::Vec2(5, 6));
    f->setGroundHeight(0.25f);
    f->setCount(123);
    f->setDensity(0.5f);
    f->setSeed(77);
    f->setWidthRange(osg::Vec2(0.1f, 0.2f));
    f->setHeightRange(osg::Vec2(0.5f, 1.5f));
    f->setRandomRotation(false);
    f->setGroundMode(GrassField::GROUND_OFF);
    f->setColorShift(0.25f);
    f->setWindDirection(osg::Vec2(0, 1));
    f->setWindStrength(2.0f);
    GrassField::Wave w, v;
    w.amplitude = 0.2f, w.frequency = 2.0f, w.wavelength = 3.0f, w.phase = 0.5f;
    v.amplitude = -0.125f, v.frequency = 0.75f, v.wavelength = 11.5f, v.phase = -2.25f;
    f->setWaves({w, v});
    osg::ref_ptr<osg::Image> blades = new osg::Image;
    blades->allocateImage(8, 16, 1, GL_RGBA, GL_UNSIGNED_BYTE);
    for (unsigned int i = 0; i < blades->getTotalSizeInBytes(); ++i) blades->data()[i] = (unsigned char)(31 * i + 7);
    f->setGrassImage(blades.get());
    f->setSineMethod(GrassField::TAYLOR);
    f->setTaylorOrder(9);
    f->setTransparency(GrassField::SORTED_BLEND);
    f->setAlphaCutoff(0.3f);
    f->setFadeRange(osg::Vec2(10, 20));
    GrassField::Obstacle ball, leg;
    ball.start = ball.end = osg::Vec3(1.5f, -2.0f, 0.5f);
    ball.radius = 0.5f;
    leg.start = osg::Vec3(-3.0f, 1.0f, 0.0f), leg.end = osg::Vec3(-3.0f, 1.25f, 0.9f);
    leg.radius = 0.125f;
    f->setObstacles({ball, leg});
    f->setYieldRecovery(3.5f);
    f->setPaging(GrassField::PAGING_OFF);
    f->setMemoryBudget(96.5f);
    f->setPageRange(75.0f);
    f->setPageSize(12.5f);
    osg::ref_ptr<osg::Image> density = new osg::Image;
    density->allocateImage(4, 2, 1, GL_LUMINANCE, GL_UNSIGNED_BYTE);
    for (unsigned int i = 0; i < density->getTotalSizeInBytes(); ++i) density->data()[i] = (unsigned char)(37 * i + 3);
    f->setDensityImage(density.get());
    f->setSlopeLimit(35.0f);
    f->setLodDistance(42.5f);
    f->setThinning(true);
    f->setTileSize(4.0f);
    if (ground) f->setGroundNode(ground);
    f->setEnabled(false);
    return f;
}

} // namespace test
} // namespace osgShaderFX
