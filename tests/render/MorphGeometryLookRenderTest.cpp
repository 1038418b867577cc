/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * MorphGeometry's own look under OSMesa: where no program above it draws it, a morph is lit as OSG's fixed
 * function lights the model it was made from (materials, colours, two-sided light model, lights, unit-0
 * texture), compared with OSG's own render of the same model, and keeps that look through a file.
 */
#include "DiffuseSphere.h"
#include "ImageCompare.h"
#include "MorphScene.h"
#include "RenderHelpers.h"

#include <offscreen/OffscreenRenderer.h>
#include <osgShaderFX/MorphGeometry.h>

#include <catch2/catch.hpp>

#include <osg/Geode>
#include <osg/LightModel>
#include <osg/LightSource>
#include <osg/Material>
#include <osg/TexEnv>
#include <osg/TexGen>
#include <osg/TexMat>
#include <osg/Texture2D>
#include <osgDB/ReadFile>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

using namespace osgShaderFX;
using offscreen::GLMode;
using offscreen::PixelFormat;

namespace {

// A model as users bring them: a textured (checker on unit 0, modulated), coloured (per vertex), lit
// (an osg::Material, front and back, colour mode as given; a light 1 of its own beside the headlight)
// mesh. `twoSided` sets a two-sided osg::LightModel.
struct LookScene
{
    osg::ref_ptr<osg::Group> root;   ///< the light source and `holder`
    osg::ref_ptr<osg::Geode> holder; ///< the geometry's parent, with the material and the texture
    osg::ref_ptr<osg::Light> light;  ///< light 1, also given to morphs for aliasing mode
};

// An 8 x 8 checker of 2 x 2 squares with a ramp in s (not symmetric in s and t); with `alpha` the darker
// squares' alpha 90/255 (for DECAL and BLEND), else RGB.
osg::ref_ptr<osg::Image> checkerImage(bool alpha)
{
    osg::ref_ptr<osg::Image> checker = new osg::Image;
    checker->allocateImage(8, 8, 1, alpha ? GL_RGBA : GL_RGB, GL_UNSIGNED_BYTE);
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x)
        {
            unsigned char* p = checker->data(x, y);
            const bool on = (x / 2 + y / 2) % 2 == 0;
            p[0] = on ? 250 : 90, p[1] = on ? 240 : 120, p[2] = static_cast<unsigned char>(40 + 26 * x);
            if (alpha) p[3] = on ? 255 : 90;
        }
    return checker;
}

LookScene lookScene(osg::Material::ColorMode colorMode, bool twoSided, float shininess = 24.0f,
                    float diffuseScale = 1.0f)
{
    LookScene s;
    s.root = new osg::Group;
    osg::ref_ptr<osg::LightSource> source = new osg::LightSource;
    s.light = source->getLight();
    s.light->setLightNum(1);
    s.light->setPosition(osg::Vec4(-3.0f, -2.0f, 2.5f, 1.0f)); // at a point, off to the side of the views
    s.light->setDiffuse(osg::Vec4(0.7f, 0.6f, 0.5f, 1.0f));
    s.light->setSpecular(osg::Vec4(0.8f, 0.8f, 0.8f, 1.0f));
    s.light->setAmbient(osg::Vec4(0.05f, 0.05f, 0.1f, 1.0f));
    s.light->setLinearAttenuation(0.1f);
    source->setStateSetModes(*s.root->getOrCreateStateSet(), osg::StateAttribute::ON);
    s.root->addChild(source.get());
    s.holder = new osg::Geode;
    osg::StateSet* ss = s.holder->getOrCreateStateSet();
    osg::ref_ptr<osg::Material> material = new osg::Material;
    material->setColorMode(colorMode);
    material->setAmbient(osg::Material::FRONT, osg::Vec4(0.3f, 0.2f, 0.2f, 1.0f));
    material->setDiffuse(osg::Material::FRONT, osg::Vec4(0.8f, 0.7f, 0.5f, 1.0f) * diffuseScale);
    material->setSpecular(osg::Material::FRONT, osg::Vec4(0.6f, 0.6f, 0.6f, 1.0f));
    material->setShininess(osg::Material::FRONT, shininess);
    material->setEmission(osg::Material::FRONT, osg::Vec4(0.05f, 0.0f, 0.0f, 1.0f));
    material->setAmbient(osg::Material::BACK, osg::Vec4(0.1f, 0.2f, 0.3f, 1.0f));
    material->setDiffuse(osg::Material::BACK, osg::Vec4(0.2f, 0.5f, 0.9f, 1.0f));
    material->setSpecular(osg::Material::BACK, osg::Vec4(0.0f, 0.0f, 0.0f, 1.0f));
    ss->setAttributeAndModes(material.get());
    if (twoSided)
    {
        osg::ref_ptr<osg::LightModel> model = new osg::LightModel;
        model->setTwoSided(true);
        ss->setAttributeAndModes(model.get());
    }
    osg::ref_ptr<osg::Texture2D> texture = new osg::Texture2D(checkerImage(false).get());
    texture->setFilter(osg::Texture::MIN_FILTER, osg::Texture::NEAREST);
    texture->setFilter(osg::Texture::MAG_FILTER, osg::Texture::NEAREST);
    ss->setTextureAttributeAndModes(0, texture.get());
    s.root->addChild(s.holder.get());
    return s;
}

// Per-vertex colours and texture coordinates on `g` (a quad or a sphere from the scenes).
void colourAndMap(osg::Geometry& g)
{
    const osg::Vec3Array& v = *static_cast<const osg::Vec3Array*>(g.getVertexArray());
    osg::ref_ptr<osg::Vec4Array> colours = new osg::Vec4Array;
    osg::ref_ptr<osg::Vec2Array> uv = new osg::Vec2Array;
    for (const osg::Vec3& p : v)
    {
        colours->push_back(osg::Vec4(0.6f + 0.4f * std::fabs(p.x()), 0.9f, 0.5f + 0.5f * std::fabs(p.z()), 1.0f));
        uv->push_back(osg::Vec2(0.5f + 0.5f * p.x(), 0.5f + 0.5f * p.z()));
    }
    g.setColorArray(colours.get(), osg::Array::BIND_PER_VERTEX);
    g.setTexCoordArray(0, uv.get(), osg::Array::BIND_PER_VERTEX);
}

osg::ref_ptr<osg::Geometry> flatQuad(const osg::Vec3& normal)
{
    osg::ref_ptr<osg::Geometry> quad = new osg::Geometry;
    osg::ref_ptr<osg::Vec3Array> corners = new osg::Vec3Array;
    for (const osg::Vec2& c : {osg::Vec2(-1, -1), osg::Vec2(1, -1), osg::Vec2(1, 1), osg::Vec2(-1, 1)})
        corners->push_back(osg::Vec3(c.x(), 0.0f, c.y()));
    quad->setVertexArray(corners.get());
    osg::ref_ptr<osg::Vec3Array> normals = new osg::Vec3Array(4);
    std::fill(normals->begin(), normals->end(), normal);
    quad->setNormalArray(normals.get(), osg::Array::BIND_PER_VERTEX);
    quad->addPrimitiveSet(new osg::DrawArrays(GL_QUADS, 0, 4));
    colourAndMap(*quad);
    return quad;
}

offscreen::RenderSettings lookView(GLMode mode, const osg::Vec3d& eye)
{
    return test::viewFrom(mode, eye, 80);
}

// `drawable` rendered in the look scene: by OSG's fixed function (compatibility mode), or a morph of it.
osg::ref_ptr<osg::Image> renderInLook(LookScene& scene, osg::Drawable* drawable, const offscreen::RenderSettings& s)
{
    scene.holder->removeDrawables(0, scene.holder->getNumDrawables());
    scene.holder->addDrawable(drawable);
    osg::ref_ptr<osg::Image> image = test::renderOrFail(scene.root.get(), s);
    scene.holder->removeDrawables(0, 1);
    return image;
}

// A morph of `model` at weight 0 of a target that would move it (its points times 1.7, plus `offset`), lit
// in aliasing mode by osgViewer's headlight and `light` (compatibility mode reads the lights OSG applied).
osg::ref_ptr<MorphGeometry> morphAtRest(const osg::Geometry& model, osg::Light* light,
                                        const osg::Vec3& offset = osg::Vec3())
{
    osg::ref_ptr<MorphGeometry> morph = new MorphGeometry(model, osg::CopyOp::DEEP_COPY_ARRAYS);
    osg::ref_ptr<osg::Vec3Array> away = new osg::Vec3Array;
    for (const osg::Vec3& p : *static_cast<const osg::Vec3Array*>(model.getVertexArray()))
        away->push_back(p * 1.7f + offset);
    REQUIRE(morph->addTarget(away.get(), nullptr, MorphGeometry::ABSOLUTE, 0.0f) == 0);
    morph->addLight(test::osgViewerHeadlight().get(), true);
    morph->addLight(light, false);
    return morph;
}

} // namespace

TEST_CASE("at weight 0 a morph renders as OSG's fixed function renders the model", "[render][MorphGeometry]")
{
    // Both sides of a flat quad (one-sided and two-sided lighting), a curved mesh, each colour mode that
    // matters; the morph at weight 0 of a target that would move it. Fixed function lights per vertex,
    // and so does the morph's own look: the same interpolation, so the bound is 3/255 mean on the flat
    // quad (the issue's) and on the curved mesh alike (per-vertex against per-vertex: no interpolation
    // error to allow for, only rounding and llvmpipe's float pow); measured 0 to 1.63/255.
    struct Case
    {
        const char* name;
        osg::Material::ColorMode colorMode;
        bool twoSided;
        bool curved;
        osg::Vec3d eye;
        bool overallLightsOff = false; ///< one overall colour; every light off (compatibility mode only)
        float shininess = 24.0f;
    };
    const Case cases[] = {
        {"flat quad, overall colour, every light off", osg::Material::DIFFUSE, false, false, {0.5, -4.5, 0.8}, true},
        {"flat quad, front, AMBIENT_AND_DIFFUSE", osg::Material::AMBIENT_AND_DIFFUSE, false, false, {0.5, -4.5, 0.8}},
        {"flat quad, front, colour material OFF", osg::Material::OFF, false, false, {0.5, -4.5, 0.8}},
        {"flat quad, back, one-sided", osg::Material::DIFFUSE, false, false, {-0.5, 4.5, 0.8}},
        {"flat quad, back, two-sided", osg::Material::OFF, true, false, {-0.5, 4.5, 0.8}},
        {"sphere, EMISSION", osg::Material::EMISSION, false, true, {2.5, -3.5, 1.5}},
        {"sphere, AMBIENT, two-sided", osg::Material::AMBIENT, true, true, {2.5, -3.5, 1.5}},
        // A broad highlight of the light to the side, where the half vector is far from the light's,
        // on a dim diffuse colour so that nothing saturates.
        {"sphere, shininess 2, dim", osg::Material::OFF, false, true, {2.5, -3.5, 1.5}, false, 2.0f},
    };
    const GLMode mode = GENERATE(GLMode::Compatibility, GLMode::Aliasing);
    for (const Case& c : cases)
    {
        if (c.overallLightsOff && mode == GLMode::Aliasing) continue; // lights there are the ones given
        INFO(c.name << " in " << (mode == GLMode::Compatibility ? "compatibility" : "aliasing") << " mode");
        LookScene scene = lookScene(c.colorMode, c.twoSided, c.shininess, c.shininess < 10.0f ? 0.25f : 1.0f);
        osg::ref_ptr<osg::Geometry> model =
            c.curved ? scenes::createSphereGeometry(osg::Vec3(), 1.0f, 48, 24) : flatQuad(osg::Vec3(0, -1, 0));
        if (c.curved) colourAndMap(*model);
        if (c.overallLightsOff)
        {
            osg::ref_ptr<osg::Vec4Array> overall = new osg::Vec4Array;
            overall->push_back(osg::Vec4(0.3f, 0.9f, 0.6f, 1.0f));
            model->setColorArray(overall.get(), osg::Array::BIND_OVERALL);
            for (GLenum light : {GL_LIGHT0, GL_LIGHT1})
                scene.holder->getOrCreateStateSet()->setMode(light,
                                                             osg::StateAttribute::OFF | osg::StateAttribute::OVERRIDE);
        }
        // Fixed function can only draw in compatibility mode: the reference for both.
        osg::ref_ptr<osg::Image> reference = renderInLook(scene, model.get(), lookView(GLMode::Compatibility, c.eye));
        // Aliasing mode has no gl_LightSource: the morph is given the scene's lights.
        osg::ref_ptr<MorphGeometry> morph = morphAtRest(*model, scene.light.get(), osg::Vec3(0.3f, 0, 0));
        osg::ref_ptr<osg::Image> morphed = renderInLook(scene, morph.get(), lookView(mode, c.eye));
        int covered = 0;
        const double mean = test::coveredMeanDifference(*morphed, *reference, covered);
        INFO("mean difference " << mean << "/255 over " << covered << " pixels");
        CHECK(covered > 400);
        CHECK(mean <= 3.0);
        // And it is the morph's program that drew it (fixed function would also match, had it failed):
        // at weight 1 the shape moves.
        morph->setWeight(0, 1.0f);
        osg::ref_ptr<osg::Image> moved = renderInLook(scene, morph.get(), lookView(mode, c.eye));
        int changed = 0;
        for (int y = 0; y < moved->t(); ++y)
            for (int x = 0; x < moved->s(); ++x)
            {
                const osg::Vec4 d = test::pixelAt(*moved, x, y) - test::pixelAt(*reference, x, y);
                if (std::max({std::fabs(d.r()), std::fabs(d.g()), std::fabs(d.b())}) > 8.0f / 255.0f) ++changed;
            }
        INFO("weight 1 changes " << changed << " pixels");
        CHECK(changed > 400);
    }
}

TEST_CASE("an OVERRIDE material above the model is the one a morph lights with", "[render][MorphGeometry]")
{
    // As in fixed function: a Material set above with OVERRIDE wins over the model's own.
    const GLMode mode = GENERATE(GLMode::Compatibility, GLMode::Aliasing);
    INFO((mode == GLMode::Compatibility ? "compatibility" : "aliasing") << " mode");
    LookScene scene = lookScene(osg::Material::OFF, false);
    osg::ref_ptr<osg::Material> above = new osg::Material;
    above->setDiffuse(osg::Material::FRONT_AND_BACK, osg::Vec4(0.1f, 0.9f, 0.3f, 1.0f));
    above->setAmbient(osg::Material::FRONT_AND_BACK, osg::Vec4(0.1f, 0.3f, 0.1f, 1.0f));
    scene.root->getOrCreateStateSet()->setAttributeAndModes(above.get(),
                                                            osg::StateAttribute::ON | osg::StateAttribute::OVERRIDE);
    osg::ref_ptr<osg::Geometry> model = flatQuad(osg::Vec3(0, -1, 0));
    const osg::Vec3d eye(0.5, -4.5, 0.8);
    osg::ref_ptr<osg::Image> reference = renderInLook(scene, model.get(), lookView(GLMode::Compatibility, eye));
    osg::ref_ptr<MorphGeometry> morph = new MorphGeometry(*model, osg::CopyOp::DEEP_COPY_ARRAYS);
    osg::ref_ptr<osg::Light> headlight = test::osgViewerHeadlight();
    morph->addLight(headlight.get(), true);
    morph->addLight(scene.light.get(), false);
    osg::ref_ptr<osg::Image> morphed = renderInLook(scene, morph.get(), lookView(mode, eye));
    int covered = 0;
    const double mean = test::coveredMeanDifference(*morphed, *reference, covered);
    INFO("mean difference " << mean << "/255 over " << covered << " pixels");
    CHECK(covered > 400);
    CHECK(mean <= 3.0);
}

TEST_CASE("at weight 1 a morph draws as the target shape drawn by fixed function", "[render][MorphGeometry]")
{
    // The quad's target turns it by 75 degrees about z, normals with it, and the eye turns with it: the
    // morph at weight 1 is lit from its blended normal exactly as the static target would be (the point
    // light stays, so the turned quad is lit quite differently from the base one).
    const GLMode mode = GENERATE(GLMode::Compatibility, GLMode::Aliasing);
    LookScene scene = lookScene(osg::Material::AMBIENT_AND_DIFFUSE, false);
    osg::ref_ptr<osg::Geometry> base = flatQuad(osg::Vec3(0, -1, 0));
    const osg::Matrix turn = osg::Matrix::rotate(osg::DegreesToRadians(75.0), osg::Z_AXIS);
    osg::ref_ptr<osg::Geometry> target = new osg::Geometry(*base, osg::CopyOp::DEEP_COPY_ARRAYS);
    for (osg::Vec3& p : *static_cast<osg::Vec3Array*>(target->getVertexArray())) p = p * turn;
    for (osg::Vec3& n : *static_cast<osg::Vec3Array*>(target->getNormalArray())) n = osg::Matrix::transform3x3(n, turn);
    const osg::Vec3d eye = osg::Vec3d(0.8, -4.5, 1.0) * turn;
    osg::ref_ptr<osg::Image> reference = renderInLook(scene, target.get(), lookView(GLMode::Compatibility, eye));
    // Not by chance: the turned shape with the base's normals is lit otherwise.
    osg::ref_ptr<osg::Geometry> unturnedNormals = new osg::Geometry(*target, osg::CopyOp::DEEP_COPY_ARRAYS);
    unturnedNormals->setNormalArray(new osg::Vec3Array(*static_cast<const osg::Vec3Array*>(base->getNormalArray())),
                                    osg::Array::BIND_PER_VERTEX);
    int differing = 0;
    const double normalsMatter = test::coveredMeanDifference(
        *renderInLook(scene, unturnedNormals.get(), lookView(GLMode::Compatibility, eye)), *reference, differing);
    INFO("the base normals would be off by " << normalsMatter << "/255");
    CHECK(normalsMatter > 10.0);
    osg::ref_ptr<MorphGeometry> morph = new MorphGeometry(*base, osg::CopyOp::DEEP_COPY_ARRAYS);
    REQUIRE(morph->addTarget(static_cast<osg::Vec3Array*>(target->getVertexArray()),
                             static_cast<osg::Vec3Array*>(target->getNormalArray()), MorphGeometry::ABSOLUTE,
                             1.0f) == 0);
    osg::ref_ptr<osg::Light> headlight = test::osgViewerHeadlight();
    morph->addLight(headlight.get(), true);
    morph->addLight(scene.light.get(), false);
    osg::ref_ptr<osg::Image> morphed = renderInLook(scene, morph.get(), lookView(mode, eye));
    int covered = 0;
    const double mean = test::coveredMeanDifference(*morphed, *reference, covered);
    INFO("mean difference " << mean << "/255 over " << covered << " pixels");
    CHECK(covered > 400);
    CHECK(mean <= 3.0);
}

TEST_CASE("a morph with every property changed draws the same frame after .osgt and .osgb",
          "[render][MorphGeometry][serializer]")
{
    // A box (coordinates exact in six decimal digits, what .osgt writes) with two targets with normals.
    osg::ref_ptr<osg::Geometry> box = scenes::createBoxGeometry(1.0f);
    const osg::Vec3Array& base = *static_cast<const osg::Vec3Array*>(box->getVertexArray());
    osg::ref_ptr<osg::Vec3Array> wide = new osg::Vec3Array, wideNormals = new osg::Vec3Array;
    osg::ref_ptr<osg::Vec3Array> lift = new osg::Vec3Array, liftNormals = new osg::Vec3Array;
    for (const osg::Vec3& p : base)
    {
        wide->push_back(osg::Vec3(1.5f * p.x() + 0.25f, 0.75f * p.y(), p.z()));
        wideNormals->push_back(osg::Vec3(0.5f, 0.25f, 0.75f));
        lift->push_back(osg::Vec3(0.0f, 0.0f, 0.5f + 0.25f * p.x()));
        liftNormals->push_back(osg::Vec3(-0.25f, 0.0f, 0.5f));
    }
    osg::ref_ptr<MorphGeometry> m = new MorphGeometry(*box, osg::CopyOp::DEEP_COPY_ARRAYS);
    m->setAllowWeightsOutsideUnitRange(true);
    REQUIRE(m->addTarget(wide.get(), wideNormals.get(), MorphGeometry::ABSOLUTE, 1.25f, "wide") == 0);
    REQUIRE(m->addTarget(lift.get(), liftNormals.get(), MorphGeometry::RELATIVE, -0.5f, "lift \"up\"") == 1);
    m->setWeightMode(MorphGeometry::SEQUENCE);
    m->setCurve(MorphGeometry::LINEAR_THERE_AND_BACK);
    m->setPeriod(7.25);
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    geode->addDrawable(m.get());
    offscreen::RenderSettings settings;
    settings.width = settings.height = 64;
    settings.glMode = GENERATE(GLMode::Compatibility, GLMode::Aliasing);
    settings.frameFromBound = false;
    settings.view = {osg::Vec3d(3, -5, 2.5), osg::Vec3d(0, 0, 0), osg::Vec3d(0, 0, 1)};
    for (double t : {1.5, 2.75})
    {
        settings.time = t;
        INFO("t = " << t);
        test::checkRoundTripsDrawTheSame(*geode, settings);
    }
    // Static weights, normals not morphed: the other branch of each property.
    m->setWeightMode(MorphGeometry::STATIC);
    m->setMorphNormals(false);
    test::checkRoundTripsDrawTheSame(*geode, settings);
}

TEST_CASE("under each osg::TexGen on unit 0 a morph at weight 0 textures the model as fixed function does",
          "[render][MorphGeometry][texgen]")
{
    // A sphere without texture coordinates (as OSG's cow.osgt: a sphere-mapped environment) under the look
    // scene's checker, its coordinates generated in each mode; OBJECT_LINEAR and EYE_LINEAR with planes of
    // their own. Before, the morph sampled the checker at the coordinates the model does not have.
    struct Case
    {
        const char* name;
        osg::TexGen::Mode mode;
    };
    const Case cases[] = {{"SPHERE_MAP", osg::TexGen::SPHERE_MAP},
                          {"OBJECT_LINEAR", osg::TexGen::OBJECT_LINEAR},
                          {"EYE_LINEAR", osg::TexGen::EYE_LINEAR},
                          {"NORMAL_MAP", osg::TexGen::NORMAL_MAP},
                          {"REFLECTION_MAP", osg::TexGen::REFLECTION_MAP}};
    const GLMode mode = GENERATE(GLMode::Compatibility, GLMode::Aliasing);
    const osg::Vec3d eye(2.5, -3.5, 1.5);
    for (const Case& c : cases)
    {
        INFO(c.name << " in " << (mode == GLMode::Compatibility ? "compatibility" : "aliasing") << " mode");
        LookScene scene = lookScene(osg::Material::OFF, false);
        osg::ref_ptr<osg::TexGen> texGen = new osg::TexGen;
        texGen->setMode(c.mode);
        texGen->setPlane(osg::TexGen::S, osg::Plane(0.4, 0.1, 0.0, 0.5));
        texGen->setPlane(osg::TexGen::T, osg::Plane(0.0, 0.2, 0.45, 0.5));
        scene.holder->getOrCreateStateSet()->setTextureAttributeAndModes(0, texGen.get());
        osg::ref_ptr<osg::Geometry> model = scenes::createSphereGeometry(osg::Vec3(), 1.0f, 48, 24);
        model->setTexCoordArray(0, nullptr);
        osg::ref_ptr<osg::Image> reference = renderInLook(scene, model.get(), lookView(GLMode::Compatibility, eye));
        osg::ref_ptr<MorphGeometry> morph = morphAtRest(*model, scene.light.get());
        osg::ref_ptr<osg::Image> morphed = renderInLook(scene, morph.get(), lookView(mode, eye));
        int covered = 0;
        const double mean = test::coveredMeanDifference(*morphed, *reference, covered);
        INFO("mean difference " << mean << "/255 over " << covered << " pixels");
        CHECK(covered > 1500);
        CHECK(mean <= 3.0);
        // Drawn by the morph's program (fixed function would match too, had it failed): at weight 1 it grows.
        morph->setWeight(0, 1.0f);
        int grown = 0;
        CHECK(test::coveredMeanDifference(*renderInLook(scene, morph.get(), lookView(mode, eye)), *reference, grown) >
              5.0);
        CHECK(grown > covered + 1000);
        // Not by chance: the checker varies over the sphere (the same sphere without the TexGen is one colour).
        scene.holder->getOrCreateStateSet()->removeTextureAttribute(0, texGen.get());
        osg::ref_ptr<osg::Image> untextured = renderInLook(scene, model.get(), lookView(GLMode::Compatibility, eye));
        CHECK(test::coveredMeanDifference(*untextured, *reference, covered) > 5.0);
    }
}

TEST_CASE("under an osg::TexMat on unit 0 a morph at weight 0 textures the model as fixed function does",
          "[render][MorphGeometry][texgen]")
{
    // The flat quad's checker turned by 90 degrees and scaled about its centre; and shifted, over
    // coordinates from an OBJECT_LINEAR TexGen, which go through the texture matrix too (OpenGL 2.1,
    // section 2.11.2). Affine matrices: per-vertex and per-fragment division agree.
    struct Case
    {
        const char* name;
        osg::Matrix matrix;
        bool texGen;
    };
    const osg::Matrix aboutCentre = osg::Matrix::translate(-0.5, -0.5, 0.0);
    const Case cases[] = {
        {"turned and scaled",
         aboutCentre * osg::Matrix::rotate(osg::PI_2, 0, 0, 1) * osg::Matrix::scale(0.7, 0.7, 1.0) *
             osg::Matrix::translate(0.5, 0.5, 0.0),
         false},
        {"shifted, with a TexGen", osg::Matrix::translate(0.25, 0.125, 0.0), true},
    };
    const GLMode mode = GENERATE(GLMode::Compatibility, GLMode::Aliasing);
    const osg::Vec3d eye(0.5, -4.5, 0.8);
    for (const Case& c : cases)
    {
        INFO(c.name << " in " << (mode == GLMode::Compatibility ? "compatibility" : "aliasing") << " mode");
        LookScene scene = lookScene(osg::Material::OFF, false);
        osg::ref_ptr<osg::Geometry> model = flatQuad(osg::Vec3(0, -1, 0));
        osg::StateSet* ss = scene.holder->getOrCreateStateSet();
        if (c.texGen)
        {
            osg::ref_ptr<osg::TexGen> texGen = new osg::TexGen;
            texGen->setMode(osg::TexGen::OBJECT_LINEAR);
            texGen->setPlane(osg::TexGen::S, osg::Plane(0.4, 0.1, 0.0, 0.5));
            texGen->setPlane(osg::TexGen::T, osg::Plane(0.0, 0.2, 0.45, 0.5));
            ss->setTextureAttributeAndModes(0, texGen.get());
        }
        osg::ref_ptr<osg::Image> untransformed = renderInLook(scene, model.get(), lookView(GLMode::Compatibility, eye));
        ss->setTextureAttribute(0, new osg::TexMat(c.matrix));
        osg::ref_ptr<osg::Image> reference = renderInLook(scene, model.get(), lookView(GLMode::Compatibility, eye));
        osg::ref_ptr<MorphGeometry> morph = morphAtRest(*model, scene.light.get(), osg::Vec3(0.3f, 0, 0));
        osg::ref_ptr<osg::Image> morphed = renderInLook(scene, morph.get(), lookView(mode, eye));
        int covered = 0;
        const double mean = test::coveredMeanDifference(*morphed, *reference, covered);
        INFO("mean difference " << mean << "/255 over " << covered << " pixels");
        CHECK(covered > 1500);
        CHECK(mean <= 3.0);
        // Not by chance: the matrix moves the checker (OSG's own render with and without it differs).
        int same = 0;
        CHECK(test::coveredMeanDifference(*untransformed, *reference, same) > 5.0);
    }
}

TEST_CASE("a morph follows osg::LightModel's local viewer and separate specular, and unit 0's osg::TexEnv",
          "[render][MorphGeometry]")
{
    // Each row sets one thing on the model's StateSet; the morph at weight 0 against OSG's fixed-function
    // render of the model with it (1/255 mean, tighter than the 3: the local viewer moves the
    // highlight by 2/255 on average), and that render against the one without it (the row
    // changes the frame: not matched by chance). A lit, textured sphere; for DECAL and BLEND the checker
    // gets an alpha.
    struct Row
    {
        const char* name;
        std::function<void(osg::StateSet&)> set;
        double changes; ///< the least mean difference the row makes in OSG's render, /255
    };
    const auto lightModel = [](bool localViewer, bool separate) {
        return [localViewer, separate](osg::StateSet& ss) {
            osg::ref_ptr<osg::LightModel> model = new osg::LightModel;
            model->setLocalViewer(localViewer);
            if (separate) model->setColorControl(osg::LightModel::SEPARATE_SPECULAR_COLOR);
            ss.setAttributeAndModes(model.get());
        };
    };
    const auto texEnv = [](osg::TexEnv::Mode mode) {
        return [mode](osg::StateSet& ss) {
            osg::ref_ptr<osg::TexEnv> env = new osg::TexEnv(mode);
            env->setColor(osg::Vec4(0.2f, 0.4f, 0.9f, 1.0f));
            ss.setTextureAttribute(0, env.get());
        };
    };
    const Row rows[] = {{"LightModel local viewer", lightModel(true, false), 0.3},
                        {"LightModel SEPARATE_SPECULAR_COLOR", lightModel(false, true), 2.0},
                        {"both", lightModel(true, true), 2.0},
                        {"TexEnv REPLACE", texEnv(osg::TexEnv::REPLACE), 5.0},
                        {"TexEnv DECAL", texEnv(osg::TexEnv::DECAL), 5.0},
                        {"TexEnv BLEND", texEnv(osg::TexEnv::BLEND), 5.0},
                        {"TexEnv ADD", texEnv(osg::TexEnv::ADD), 5.0}};
    const osg::ref_ptr<osg::Image> checker = checkerImage(true);
    const GLMode mode = GENERATE(GLMode::Compatibility, GLMode::Aliasing);
    const osg::Vec3d eye(2.5, -3.5, 1.5);
    // One morph through every row: the look made for one row's state is not the next row's.
    osg::ref_ptr<osg::Geometry> model = scenes::createSphereGeometry(osg::Vec3(), 1.0f, 48, 24);
    colourAndMap(*model);
    // Each scene's light 1 is alike: the first one's for all.
    osg::ref_ptr<MorphGeometry> morph = morphAtRest(*model, lookScene(osg::Material::OFF, false).light.get());
    for (const Row& row : rows)
    {
        INFO(row.name << " in " << (mode == GLMode::Compatibility ? "compatibility" : "aliasing") << " mode");
        LookScene scene = lookScene(osg::Material::OFF, false, 12.0f);
        osg::StateSet* ss = scene.holder->getOrCreateStateSet();
        osg::ref_ptr<osg::Texture2D> texture = new osg::Texture2D(checker.get());
        texture->setFilter(osg::Texture::MIN_FILTER, osg::Texture::NEAREST);
        texture->setFilter(osg::Texture::MAG_FILTER, osg::Texture::NEAREST);
        ss->setTextureAttributeAndModes(0, texture.get());
        osg::ref_ptr<osg::Image> without = renderInLook(scene, model.get(), lookView(GLMode::Compatibility, eye));
        row.set(*ss);
        osg::ref_ptr<osg::Image> reference = renderInLook(scene, model.get(), lookView(GLMode::Compatibility, eye));
        osg::ref_ptr<osg::Image> morphed = renderInLook(scene, morph.get(), lookView(mode, eye));
        int covered = 0;
        const double mean = test::coveredMeanDifference(*morphed, *reference, covered);
        const double made = test::coveredMeanDifference(*without, *reference, covered);
        INFO("mean difference " << mean << "/255 over " << covered << " pixels; the row changes OSG's render by "
                                << made << "/255");
        CHECK(covered > 1500);
        CHECK(mean <= 1.0); // measured 0/255 in every row and mode: the same per-vertex sums as fixed function
        CHECK(made >= row.changes);
    }
}

namespace {

// Records the SFX_MORPH_LIGHT_KINDS define of the program the drawable is drawn with ("" for none), then
// draws it.
class KindsAtDraw : public osg::Drawable::DrawCallback
{
public:
    mutable std::string kinds = "(not drawn)";
    void drawImplementation(osg::RenderInfo& renderInfo, const osg::Drawable* drawable) const override
    {
        const osg::Program::PerContextProgram* program = renderInfo.getState()->getLastAppliedProgramObject();
        const std::string defines = program ? program->getDefineString() : std::string();
        const std::string name = "#define SFX_MORPH_LIGHT_KINDS ";
        const std::string::size_type at = defines.find(name);
        kinds = at == std::string::npos ? std::string()
                                        : defines.substr(at + name.size(), defines.find('\n', at) - at - name.size());
        drawable->drawImplementation(renderInfo);
    }
};

// The parts of OpenGL 2.1's per-vertex lighting (section 2.14.1) a light can contribute, written from its
// parameters: 1 the position's w not 0, 2 a cutoff under 180 degrees, 4 a specular colour where a material
// has one too.
unsigned int partsFromParameters(const osg::Light& light, bool materialSpecular)
{
    const osg::Vec4 s = light.getSpecular();
    return (light.getPosition().w() != 0.0f ? 1u : 0u) + (light.getSpotCutoff() < 180.0f ? 2u : 0u) +
           (materialSpecular && (s.r() > 0.0f || s.g() > 0.0f || s.b() > 0.0f) ? 4u : 0u);
}

} // namespace

TEST_CASE("a morph's look leaves out the parts its lights and material lack, and lights as fixed function does",
          "[render][MorphGeometry]")
{
    // Light 1 a spot light, or a directional one without specular colour; the material with or without a
    // specular colour. The define the morph is drawn with names each light's parts as the light's parameters
    // have them, and the frame matches OSG's fixed-function render of the model (3/255 mean).
    struct Case
    {
        const char* name;
        bool spot;
        bool materialSpecular;
        bool specularFromColours = false; ///< colour mode SPECULAR: the vertex colours are the specular colour
    };
    const Case cases[] = {
        {"spot light, specular material", true, true},
        {"spot light, material without specular", true, false},
        {"directional light without specular colour, specular material", false, true},
        {"spot light, material without specular, colour mode SPECULAR", true, false, true},
    };
    const GLMode mode = GENERATE(GLMode::Compatibility, GLMode::Aliasing);
    for (const Case& c : cases)
    {
        INFO(c.name << " in " << (mode == GLMode::Compatibility ? "compatibility" : "aliasing") << " mode");
        LookScene scene = lookScene(c.specularFromColours ? osg::Material::SPECULAR : osg::Material::OFF, false);
        if (c.spot)
        {
            scene.light->setPosition(osg::Vec4(-1.5f, -2.5f, 1.5f, 1.0f));
            scene.light->setDirection(osg::Vec3(1.5f, 2.5f, -1.5f));
            scene.light->setSpotCutoff(20.0f);
            scene.light->setSpotExponent(6.0f);
        }
        else
        {
            scene.light->setPosition(osg::Vec4(-1.0f, -1.0f, 0.5f, 0.0f));
            scene.light->setSpecular(osg::Vec4(0, 0, 0, 1));
        }
        osg::Material* material =
            static_cast<osg::Material*>(scene.holder->getStateSet()->getAttribute(osg::StateAttribute::MATERIAL));
        if (!c.materialSpecular) material->setSpecular(osg::Material::FRONT_AND_BACK, osg::Vec4(0, 0, 0, 1));
        osg::ref_ptr<osg::Geometry> model = scenes::createSphereGeometry(osg::Vec3(), 1.0f, 48, 24);
        if (c.specularFromColours) colourAndMap(*model);
        const osg::Vec3d eye(2.5, -3.5, 1.5);
        osg::ref_ptr<osg::Image> reference = renderInLook(scene, model.get(), lookView(GLMode::Compatibility, eye));
        osg::ref_ptr<MorphGeometry> morph = morphAtRest(*model, scene.light.get());
        osg::ref_ptr<KindsAtDraw> kinds = new KindsAtDraw;
        morph->setDrawCallback(kinds.get());
        osg::ref_ptr<osg::Image> morphed = renderInLook(scene, morph.get(), lookView(mode, eye));
        const std::string expected =
            std::to_string(
                partsFromParameters(*test::osgViewerHeadlight(), c.materialSpecular || c.specularFromColours)) +
            ", " + std::to_string(partsFromParameters(*scene.light, c.materialSpecular || c.specularFromColours));
        CHECK(kinds->kinds == expected);
        int covered = 0;
        const double mean = test::coveredMeanDifference(*morphed, *reference, covered);
        INFO("mean difference " << mean << "/255 over " << covered << " pixels");
        CHECK(covered > 400);
        CHECK(mean <= 3.0);
    }
}

TEST_CASE("a light positioned after a morph's cull is seen at its draw: every part from the next frame on",
          "[render][MorphGeometry]")
{
    // A LightSource for light 0 (a spot light) after the morph in the graph: at the morph's cull only the
    // view's headlight is positioned as light 0, but the stage applies the LightSource's last, so fixed
    // function draws with the spot. From the frame after the first, the morph is drawn with every part
    // of its lights and matches fixed function (3/255 mean).
    LookScene scene = lookScene(osg::Material::OFF, false);
    osg::ref_ptr<osg::LightSource> late = new osg::LightSource;
    late->getLight()->setLightNum(0);
    late->getLight()->setPosition(osg::Vec4(1.5f, -2.5f, 1.0f, 1.0f));
    late->getLight()->setDirection(osg::Vec3(-1.5f, 2.5f, -1.0f));
    late->getLight()->setSpotCutoff(25.0f);
    late->getLight()->setDiffuse(osg::Vec4(0.9f, 0.9f, 0.9f, 1.0f));
    scene.root->addChild(late.get()); // after the holder of the drawable
    osg::ref_ptr<osg::Geometry> model = scenes::createSphereGeometry(osg::Vec3(), 1.0f, 48, 24);
    offscreen::RenderSettings s = lookView(GLMode::Compatibility, osg::Vec3d(2.5, -3.5, 1.5));
    s.warmupFrames = 3;
    osg::ref_ptr<osg::Image> reference = renderInLook(scene, model.get(), s);
    osg::ref_ptr<MorphGeometry> morph = morphAtRest(*model, scene.light.get());
    osg::ref_ptr<KindsAtDraw> kinds = new KindsAtDraw;
    morph->setDrawCallback(kinds.get());
    osg::ref_ptr<osg::Image> morphed = renderInLook(scene, morph.get(), s);
    CHECK(kinds->kinds == "7, 7");
    int covered = 0;
    const double mean = test::coveredMeanDifference(*morphed, *reference, covered);
    INFO("mean difference " << mean << "/255 over " << covered << " pixels");
    CHECK(covered > 400);
    CHECK(mean <= 3.0);
}
