/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * The effects as parts of somebody else's scene: a MorphGeometry under an AnisotropicEffect, under a
 * user's own program calling the morph module (ShaderLoader.h's documented snippet), a GrassField under
 * an AnisotropicEffect, the effect keeping its children's texture and material, and each switched off.
 * References are the same shapes drawn without the feature in question (a static target mesh, a
 * plain child, fixed function) and closed forms of the modulation.
 */
#include "DiffuseSphere.h"
#include "ImageCompare.h"
#include "NotifyCapture.h"
#include "RenderHelpers.h"

#include <offscreen/OffscreenRenderer.h>
#include <osgShaderFX/AnisotropicEffect.h>
#include <osgShaderFX/GrassField.h>
#include <osgShaderFX/MorphGeometry.h>
#include <osgShaderFX/ShaderLoader.h>

#include <catch2/catch.hpp>

#include <osg/Geode>
#include <osg/Material>
#include <osg/Program>
#include <osg/Texture2D>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>

using namespace osgShaderFX;
using offscreen::GLMode;

namespace {

const char* modeName(GLMode mode)
{
    return mode == GLMode::Compatibility ? "compatibility" : "aliasing";
}

offscreen::RenderSettings view(GLMode mode, const osg::Vec3d& eye = osg::Vec3d(3.0, -4.0, 2.0), int size = 96)
{
    offscreen::RenderSettings settings;
    settings.width = settings.height = size;
    settings.glMode = mode;
    settings.frameFromBound = false;
    settings.view = {eye, osg::Vec3d(0, 0, 0), osg::Vec3d(0, 0, 1)};
    return settings;
}

// The unit sphere stretched to an ellipsoid (1.3, 1, 0.8): positions scaled, normals by the inverse.
void toEllipsoid(const osg::Geometry& sphere, osg::Vec3Array& positions, osg::Vec3Array& normals)
{
    const osg::Vec3 s(1.3f, 1.0f, 0.8f);
    for (const osg::Vec3& p : *static_cast<const osg::Vec3Array*>(sphere.getVertexArray()))
    {
        positions.push_back(osg::Vec3(p.x() * s.x(), p.y() * s.y(), p.z() * s.z()));
        osg::Vec3 n(p.x() / s.x(), p.y() / s.y(), p.z() / s.z());
        n.normalize();
        normals.push_back(n);
    }
}

struct MorphPair
{
    osg::ref_ptr<osg::Geometry> base;   ///< the sphere
    osg::ref_ptr<osg::Geometry> target; ///< the ellipsoid as a plain mesh
    osg::ref_ptr<MorphGeometry> morph;  ///< the sphere morphing to the ellipsoid, at weight 1
};

MorphPair morphPair()
{
    MorphPair p;
    p.base = scenes::createSphereGeometry(osg::Vec3(), 1.0f, 48, 24);
    p.target = new osg::Geometry(*p.base, osg::CopyOp::DEEP_COPY_ARRAYS);
    osg::ref_ptr<osg::Vec3Array> positions = new osg::Vec3Array, normals = new osg::Vec3Array;
    toEllipsoid(*p.base, *positions, *normals);
    p.target->setVertexArray(positions.get());
    p.target->setNormalArray(normals.get(), osg::Array::BIND_PER_VERTEX);
    p.morph = new MorphGeometry(*p.base, osg::CopyOp::DEEP_COPY_ARRAYS);
    REQUIRE(p.morph->addTarget(positions.get(), normals.get(), MorphGeometry::ABSOLUTE, 1.0f) == 0);
    return p;
}

osg::ref_ptr<osg::Geode> holding(osg::Drawable* drawable)
{
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    geode->addDrawable(drawable);
    return geode;
}

// The morph under `effect` against the static target under it: the mean difference over the pixels either
// covers; `reference` is the target's frame. The effect holds the morph afterwards.
double morphAgainstTarget(AnisotropicEffect& effect, const MorphPair& p, GLMode mode,
                          osg::ref_ptr<osg::Image>& reference, int& covered)
{
    effect.removeChildren(0, effect.getNumChildren());
    effect.addChild(holding(p.target.get()));
    reference = test::renderOrFail(&effect, view(mode));
    effect.removeChildren(0, effect.getNumChildren());
    effect.addChild(holding(p.morph.get()));
    osg::ref_ptr<osg::Image> composed = test::renderOrFail(&effect, view(mode));
    return test::coveredMeanDifference(*composed, *reference, covered);
}

// An effect whose strand tangents circle z through the origin, computed from the (morphed) vertex, so
// the morph and the static target get the same tangents.
osg::ref_ptr<AnisotropicEffect> proceduralEffect()
{
    osg::ref_ptr<AnisotropicEffect> effect = new AnisotropicEffect;
    effect->setTangentSource(AnisotropicEffect::PROCEDURAL);
    effect->setExponent(24.0f);
    return effect;
}

// The documented snippet of ShaderLoader.h, word for word, with a fragment stage showing the normal.
const char* const kUserVertexBody = "out vec3 normal;\n"
                                    "void main()\n"
                                    "{\n"
                                    "    vec4 vertex = sfx_Vertex;\n"
                                    "    vec3 n = sfx_Normal;\n"
                                    "    sfx_morph(vertex, n);\n"
                                    "    normal = sfx_NormalMatrix * n;\n"
                                    "    gl_Position = sfx_ModelViewProjectionMatrix * vertex;\n"
                                    "}\n";
const char* const kUserFragmentBody = "in vec3 normal;\n"
                                      "void main()\n"
                                      "{\n"
                                      "    gl_FragColor = vec4(normalize(normal) * 0.5 + 0.5, 1.0);\n"
                                      "}\n";

osg::ref_ptr<osg::Program> userProgram()
{
    osg::ref_ptr<osg::Program> program = new osg::Program;
    program->addShader(createShader(osg::Shader::VERTEX, "mine.vert", kUserVertexBody, {"MorphGeometry.glsl"}));
    program->addShader(createShader(osg::Shader::FRAGMENT, "mine.frag", kUserFragmentBody, {}));
    return program;
}

// An 8 x 8 checker of 1.0 and 0.25 (grey), 2 x 2 texels a square, nearest filtered.
// An 8 x 8 checker of 2 x 2 squares, white and grey (64/255), the grey squares' alpha `greyAlpha`.
osg::ref_ptr<osg::Texture2D> checkerTexture(unsigned char greyAlpha = 255)
{
    osg::ref_ptr<osg::Image> image = new osg::Image;
    image->allocateImage(8, 8, 1, GL_RGBA, GL_UNSIGNED_BYTE);
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x)
        {
            unsigned char* p = image->data(x, y);
            const unsigned char v = (x / 2 + y / 2) % 2 == 0 ? 255 : 64;
            p[0] = p[1] = p[2] = v, p[3] = v == 255 ? 255 : greyAlpha;
        }
    osg::ref_ptr<osg::Texture2D> texture = new osg::Texture2D(image.get());
    texture->setFilter(osg::Texture::MIN_FILTER, osg::Texture::NEAREST);
    texture->setFilter(osg::Texture::MAG_FILTER, osg::Texture::NEAREST);
    return texture;
}

// A flat quad in the xz plane facing -y, texture coordinates 0..1 over it.
osg::ref_ptr<osg::Geometry> texturedQuad()
{
    osg::ref_ptr<osg::Geometry> quad = new osg::Geometry;
    osg::ref_ptr<osg::Vec3Array> corners = new osg::Vec3Array;
    osg::ref_ptr<osg::Vec2Array> uv = new osg::Vec2Array;
    for (const osg::Vec2& c : {osg::Vec2(0, 0), osg::Vec2(1, 0), osg::Vec2(1, 1), osg::Vec2(0, 1)})
    {
        corners->push_back(osg::Vec3(2.0f * c.x() - 1.0f, 0.0f, 2.0f * c.y() - 1.0f));
        uv->push_back(c);
    }
    quad->setVertexArray(corners.get());
    osg::ref_ptr<osg::Vec3Array> normals = new osg::Vec3Array(4);
    std::fill(normals->begin(), normals->end(), osg::Vec3(0, -1, 0));
    quad->setNormalArray(normals.get(), osg::Array::BIND_PER_VERTEX);
    quad->setTexCoordArray(0, uv.get(), osg::Array::BIND_PER_VERTEX);
    quad->addPrimitiveSet(new osg::DrawArrays(GL_QUADS, 0, 4));
    return quad;
}

// Pixel (x, y) of the quad seen straight on from (0, -4, 0) at 64 x 64: the quad covers the middle.
osg::Vec4 at(const osg::Image& image, int x, int y)
{
    return test::pixelAt(image, x, y);
}

} // namespace

TEST_CASE("a morph under an AnisotropicEffect draws as its target shape under the same effect", "[render][composition]")
{
    const GLMode mode = GENERATE(GLMode::Compatibility, GLMode::Aliasing);
    INFO(modeName(mode) << " mode");
    MorphPair p = morphPair();
    osg::ref_ptr<AnisotropicEffect> effect = proceduralEffect();
    osg::ref_ptr<osg::Image> reference;
    int covered = 0;
    const double mean = morphAgainstTarget(*effect, p, mode, reference, covered);
    INFO("morph under the effect against the static ellipsoid under it: mean " << mean << "/255 over " << covered
                                                                               << " pixels");
    CHECK(covered > 1500);
    CHECK(mean <= 3.0);

    // Not by chance: the sphere under the effect, and the morph in its own look, both differ.
    effect->removeChildren(0, effect->getNumChildren());
    effect->addChild(holding(p.base.get()));
    osg::ref_ptr<osg::Image> sphere = test::renderOrFail(effect.get(), view(mode));
    CHECK(test::coveredMeanDifference(*sphere, *reference, covered) > 5.0);
    osg::ref_ptr<osg::Image> ownLook = test::renderOrFail(holding(p.morph.get()).get(), view(mode));
    CHECK(test::coveredMeanDifference(*ownLook, *reference, covered) > 5.0);

    SECTION("a disabled effect draws the morph in its own look")
    {
        effect->removeChildren(0, effect->getNumChildren());
        effect->addChild(holding(p.morph.get()));
        effect->setEnabled(false);
        osg::ref_ptr<osg::Image> off = test::renderOrFail(effect.get(), view(mode));
        CHECK(test::compareImages(*off, *ownLook, test::Tolerance::identical()).passed);
    }
}

TEST_CASE("a user's program calling the morph module morphs, as ShaderLoader.h shows", "[render][composition]")
{
    const GLMode mode = GENERATE(GLMode::Compatibility, GLMode::Aliasing);
    INFO(modeName(mode) << " mode");
    MorphPair p = morphPair();
    osg::ref_ptr<osg::Group> mine = new osg::Group;
    mine->getOrCreateStateSet()->setAttributeAndModes(userProgram().get());

    mine->addChild(holding(p.target.get())); // no MorphGeometry: sfx_morph does nothing
    osg::ref_ptr<osg::Image> reference = test::renderOrFail(mine.get(), view(mode));
    mine->removeChildren(0, mine->getNumChildren());
    mine->addChild(holding(p.morph.get()));
    osg::ref_ptr<osg::Image> composed = test::renderOrFail(mine.get(), view(mode));
    int covered = 0;
    const double mean = test::coveredMeanDifference(*composed, *reference, covered);
    INFO("morph under the user's program against the ellipsoid under it: mean " << mean << "/255 over " << covered
                                                                                << " pixels");
    CHECK(covered > 1500);
    CHECK(mean <= 3.0);
    // The normal colours are the user's: the centre pixel shows the ellipsoid's normal towards the eye.
    mine->removeChildren(0, mine->getNumChildren());
    mine->addChild(holding(p.base.get()));
    osg::ref_ptr<osg::Image> sphere = test::renderOrFail(mine.get(), view(mode));
    CHECK(test::coveredMeanDifference(*sphere, *reference, covered) > 3.0);

    SECTION("a disabled morph draws its base shape under the user's program")
    {
        p.morph->setEnabled(false);
        mine->removeChildren(0, mine->getNumChildren());
        mine->addChild(holding(p.morph.get()));
        osg::ref_ptr<osg::Image> off = test::renderOrFail(mine.get(), view(mode));
        CHECK(test::coveredMeanDifference(*off, *sphere, covered) <= 0.5);
    }
}

TEST_CASE("a GrassField under an AnisotropicEffect keeps its own look", "[render][composition]")
{
    // The field sets its own program on its tiles and ground: the effect's program, set above, never
    // reaches them, so the frame is the field's alone.
    const GLMode mode = GENERATE(GLMode::Compatibility, GLMode::Aliasing);
    INFO(modeName(mode) << " mode");
    osg::ref_ptr<GrassField> field = new GrassField;
    field->setAreaMin(osg::Vec2(-3, -3));
    field->setAreaMax(osg::Vec2(3, 3));
    field->setCount(400);
    offscreen::RenderSettings settings = view(mode, osg::Vec3d(0.0, -7.0, 3.0), 96);
    settings.time = 1.5;
    osg::ref_ptr<osg::Image> alone = test::renderOrFail(field.get(), settings);
    osg::ref_ptr<AnisotropicEffect> effect = new AnisotropicEffect;
    effect->addChild(field.get());
    osg::ref_ptr<osg::Image> under = test::renderOrFail(effect.get(), settings);
    const test::Comparison c = test::compareImages(*under, *alone, test::Tolerance::identical());
    INFO(c.summary());
    CHECK(c.passed);

    SECTION("a disabled field draws nothing")
    {
        field->setEnabled(false);
        osg::ref_ptr<osg::Image> off = test::renderOrFail(effect.get(), settings);
        int covered = 0;
        test::coveredMeanDifference(*off, *off, covered);
        CHECK(covered == 0);
    }
}

TEST_CASE("an AnisotropicEffect modulates its diffuse term by the child's texture", "[render][composition]")
{
    // Lit by a directional light along the view, the flat quad has one diffuse term everywhere, so a
    // pixel is k_d T I_d L.N' with T the texel: the 0.25 squares are a quarter of the white ones. No
    // ambient and no specular, so nothing else adds.
    const GLMode mode = GENERATE(GLMode::Compatibility, GLMode::Aliasing);
    INFO(modeName(mode) << " mode");
    osg::ref_ptr<osg::Geometry> quad = texturedQuad();
    osg::ref_ptr<osg::Geode> child = holding(quad.get());
    osg::ref_ptr<AnisotropicEffect> effect = new AnisotropicEffect;
    effect->setTangentSource(AnisotropicEffect::PROCEDURAL);
    effect->setProceduralAxis(osg::Vec3(0, 1, 0)); // tangents circle the view axis: across the quad
    effect->setAmbientColor(osg::Vec4(0, 0, 0, 1));
    effect->setSpecularColor(osg::Vec4(0, 0, 0, 1));
    effect->setDiffuseColor(osg::Vec4(0.9f, 0.9f, 0.9f, 1));
    effect->addChild(child.get());
    offscreen::RenderSettings settings = view(mode, osg::Vec3d(0.0, -4.0, 0.0), 64);

    osg::ref_ptr<osg::Image> plain = test::renderOrFail(effect.get(), settings);
    child->getOrCreateStateSet()->setTextureAttributeAndModes(0, checkerTexture().get());
    osg::ref_ptr<osg::Image> textured = test::renderOrFail(effect.get(), settings);

    // The checker squares are a quarter of the quad's side; the quad spans the middle of the view.
    // Probe the centres of squares (0, 0) and (1, 0) of the checker, i.e. texture (1/8, 1/8), (3/8, 1/8).
    const osg::BoundingBox box = quad->getBoundingBox();
    (void)box;
    int x0 = -1, x1 = -1, y0 = -1;
    for (int x = 0; x < 64 && x1 < 0; ++x)
    {
        const osg::Vec4 p = at(*plain, x, 32);
        if (p.r() > 0.0f && x0 < 0) x0 = x;
        if (x0 >= 0 && p.r() == 0.0f) x1 = x;
    }
    for (int y = 0; y < 64 && y0 < 0; ++y)
        if (at(*plain, 32, y).r() > 0.0f) y0 = y;
    REQUIRE(x0 > 0);
    REQUIRE(x1 > x0 + 16);
    const int side = x1 - x0;
    const int sy = y0 + side / 8, bx = x0 + side / 8, dx = x0 + 3 * side / 8;
    const osg::Vec4 bright = at(*textured, bx, sy), dark = at(*textured, dx, sy), without = at(*plain, bx, sy);
    INFO("untextured " << without.r() << ", white square " << bright.r() << ", grey square " << dark.r());
    CHECK(std::fabs(bright.r() - without.r()) <= 2.0f / 255.0f); // white texel: unchanged
    CHECK(std::fabs(dark.r() - without.r() * 64.0f / 255.0f) <= 2.0f / 255.0f);
    CHECK(without.r() > 0.3f);

    SECTION("the texel's alpha modulates the fragment's alpha, as MODULATE does")
    {
        // No blending: the framebuffer keeps the fragment's alpha, DiffuseColor's (1) times the texel's.
        child->getStateSet()->setTextureAttributeAndModes(0, checkerTexture(128).get());
        osg::ref_ptr<osg::Image> translucent = test::renderOrFail(effect.get(), settings);
        const osg::Vec4 opaque = at(*translucent, bx, sy), half = at(*translucent, dx, sy);
        INFO("alpha on the white square " << opaque.a() << ", on the grey square " << half.a());
        CHECK(std::fabs(opaque.a() - 1.0f) <= 1.0f / 255.0f);
        CHECK(std::fabs(half.a() - 128.0f / 255.0f) <= 1.0f / 255.0f);
        CHECK(std::fabs(half.r() - dark.r()) <= 1.0f / 255.0f); // the colour as before
    }
    SECTION("a texture set above the effect modulates the same, not hidden by the stand-in texel")
    {
        child->getStateSet()->removeTextureAttribute(0, osg::StateAttribute::TEXTURE);
        osg::ref_ptr<osg::Group> above = new osg::Group;
        above->getOrCreateStateSet()->setTextureAttributeAndModes(0, checkerTexture().get());
        above->addChild(effect.get());
        osg::ref_ptr<osg::Image> fromAbove = test::renderOrFail(above.get(), settings);
        CHECK(test::compareImages(*fromAbove, *textured, test::Tolerance::identical()).passed);
    }
    SECTION("UseChildTexture false ignores it")
    {
        effect->setUseChildTexture(false);
        osg::ref_ptr<osg::Image> off = test::renderOrFail(effect.get(), settings);
        CHECK(test::compareImages(*off, *plain, test::Tolerance::identical()).passed);
    }
    SECTION("a disabled effect draws the child as fixed function does")
    {
        effect->setEnabled(false);
        osg::ref_ptr<osg::Image> off = test::renderOrFail(effect.get(), settings);
        osg::ref_ptr<osg::Image> bare = test::renderOrFail(child.get(), settings);
        CHECK(test::compareImages(*off, *bare, test::Tolerance::identical()).passed);
    }
}

TEST_CASE("CHILD_MATERIAL lights with the child's osg::Material", "[render][composition]")
{
    // The child's material (no ambient, an emission) against the effect given the same colours: the
    // emission is what fixed function's scene colour is without ambient.
    const GLMode mode = GENERATE(GLMode::Compatibility, GLMode::Aliasing);
    INFO(modeName(mode) << " mode");
    const osg::Vec4 emission(0.05f, 0.1f, 0.15f, 1), diffuse(0.2f, 0.6f, 0.9f, 1), specular(0.7f, 0.5f, 0.3f, 1);
    MorphPair p = morphPair();
    osg::ref_ptr<osg::Geode> child = holding(p.target.get());
    osg::ref_ptr<osg::Material> material = new osg::Material;
    material->setAmbient(osg::Material::FRONT_AND_BACK, osg::Vec4(0, 0, 0, 1));
    material->setEmission(osg::Material::FRONT_AND_BACK, emission);
    material->setDiffuse(osg::Material::FRONT_AND_BACK, diffuse);
    material->setSpecular(osg::Material::FRONT_AND_BACK, specular);
    child->getOrCreateStateSet()->setAttributeAndModes(material.get());
    osg::ref_ptr<AnisotropicEffect> effect = proceduralEffect();
    effect->setMaterialSource(AnisotropicEffect::CHILD_MATERIAL);
    effect->addChild(child.get());
    osg::ref_ptr<osg::Image> fromChild = test::renderOrFail(effect.get(), view(mode));

    osg::ref_ptr<AnisotropicEffect> given = proceduralEffect();
    given->setAmbientColor(emission);
    given->setDiffuseColor(diffuse);
    given->setSpecularColor(specular);
    given->addChild(holding(p.target.get()));
    osg::ref_ptr<osg::Image> fromEffect = test::renderOrFail(given.get(), view(mode));
    int covered = 0;
    const double mean = test::coveredMeanDifference(*fromChild, *fromEffect, covered);
    INFO("mean " << mean << "/255 over " << covered << " pixels");
    CHECK(covered > 1500);
    CHECK(mean <= 0.5);
    // And the child's material is not the effect's default.
    osg::ref_ptr<AnisotropicEffect> defaults = proceduralEffect();
    defaults->addChild(holding(p.target.get()));
    CHECK(test::coveredMeanDifference(*test::renderOrFail(defaults.get(), view(mode)), *fromEffect, covered) > 5.0);
}

namespace {

// An effect with every texture it can have: the table, the diffuse, specular and tangent maps (four
// units from FirstTextureUnit 4, where a morph's buffers would be on 6 and 7).
osg::ref_ptr<AnisotropicEffect> everyMapEffect()
{
    osg::ref_ptr<AnisotropicEffect> effect = new AnisotropicEffect;
    effect->setEvaluation(AnisotropicEffect::LOOKUP_TEXTURE);
    effect->setExponent(24.0f);
    osg::ref_ptr<osg::Image> diffuse = new osg::Image, specular = new osg::Image, tangents = new osg::Image;
    for (osg::Image* image : {diffuse.get(), specular.get(), tangents.get()})
        image->allocateImage(4, 4, 1, GL_RGBA, GL_UNSIGNED_BYTE);
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 4; ++x)
        {
            unsigned char* d = diffuse->data(x, y);
            d[0] = 255, d[1] = static_cast<unsigned char>(120 + 40 * x), d[2] = static_cast<unsigned char>(90 + 50 * y);
            d[3] = 255;
            unsigned char* s = specular->data(x, y);
            s[0] = s[1] = s[2] = 255, s[3] = static_cast<unsigned char>(255 - 40 * ((x + y) % 3));
            unsigned char* t = tangents->data(x, y); // object-space directions in the xy plane, tilted a little
            t[0] = static_cast<unsigned char>(128 + 100 * std::cos(0.4 * (x + 4 * y))),
            t[1] = static_cast<unsigned char>(128 + 100 * std::sin(0.4 * (x + 4 * y))), t[2] = 150, t[3] = 255;
        }
    effect->setDiffuseMap(diffuse.get());
    effect->setSpecularMap(specular.get());
    effect->setTangentSource(AnisotropicEffect::TANGENT_MAP);
    effect->setTangentMap(tangents.get());
    return effect;
}

} // namespace

TEST_CASE("every AnisotropicEffect map above a morph with normals: no texture unit shared, the static target's "
          "frame",
          "[render][composition][units]")
{
    const GLMode mode = GENERATE(GLMode::Compatibility, GLMode::Aliasing);
    INFO(modeName(mode) << " mode");
    MorphPair p = morphPair();
    osg::ref_ptr<AnisotropicEffect> effect = everyMapEffect();
    osg::ref_ptr<osg::Image> reference;
    int covered = 0;
    const double mean = morphAgainstTarget(*effect, p, mode, reference, covered);
    INFO("morph under every map against the static ellipsoid under them: mean " << mean << "/255 over " << covered
                                                                                << " pixels");
    CHECK(covered > 1500); // the frame was black where the buffers and the maps shared units 6 and 7
    CHECK(mean <= 3.0);
    // Not by chance: the sphere itself under the effect differs.
    effect->removeChildren(0, effect->getNumChildren());
    effect->addChild(holding(p.base.get()));
    CHECK(test::coveredMeanDifference(*test::renderOrFail(effect.get(), view(mode)), *reference, covered) > 5.0);
}

TEST_CASE("a child's own texture on the effect's units moves the effect's textures past it",
          "[render][composition][units]")
{
    // The child carries a texture of its own on unit 4 (FirstTextureUnit), which it does not draw with (no
    // texture mode): the lower StateSet would win there, and the effect read it as its table.
    const GLMode mode = GENERATE(GLMode::Compatibility, GLMode::Aliasing);
    INFO(modeName(mode) << " mode");
    MorphPair p = morphPair();
    osg::ref_ptr<AnisotropicEffect> effect = everyMapEffect();
    effect->addChild(holding(p.target.get()));
    osg::ref_ptr<osg::Image> reference = test::renderOrFail(effect.get(), view(mode));
    osg::ref_ptr<osg::Geode> child = holding(p.target.get());
    child->getOrCreateStateSet()->setTextureAttribute(4, checkerTexture().get());
    effect->removeChildren(0, effect->getNumChildren());
    effect->addChild(child.get());
    osg::ref_ptr<osg::Image> moved = test::renderOrFail(effect.get(), view(mode));
    int covered = 0;
    const double mean = test::coveredMeanDifference(*moved, *reference, covered);
    INFO("mean " << mean << "/255 over " << covered << " pixels");
    CHECK(covered > 1500);
    CHECK(mean <= 0.5);
    const osg::StateSet* ss = effect->getEffectStateSet();
    CHECK(ss->getTextureAttribute(4, osg::StateAttribute::TEXTURE) == nullptr);
}

TEST_CASE("a morph with every texture unit taken above it says so once, naming who took them, and draws its base "
          "shape",
          "[render][composition][units]")
{
    const GLMode mode = GENERATE(GLMode::Compatibility, GLMode::Aliasing);
    INFO(modeName(mode) << " mode");
    MorphPair p = morphPair();
    osg::ref_ptr<osg::Group> crowded = new osg::Group;
    crowded->getOrCreateStateSet()->setName("every unit");
    for (unsigned int unit = 1; unit < 32; ++unit)
        crowded->getOrCreateStateSet()->setTextureAttribute(unit, checkerTexture().get());
    crowded->addChild(holding(p.morph.get()));
    test::NotifyCapture capture;
    osg::ref_ptr<osg::Image> refused = test::renderOrFail(crowded.get(), view(mode));
    const std::string says = "MorphGeometry '': no free texture unit for its two displacement buffers";
    const std::size_t first = capture.text().find(says);
    CHECK(first != std::string::npos);
    CHECK(capture.text().find(says, first + 1) == std::string::npos); // once, not once a frame
    CHECK(capture.contains("unit 6 (by 'every unit')"));
    // The base shape, as the morph draws it at weight 0.
    p.morph->setWeight(0, 0.0f);
    osg::ref_ptr<osg::Image> base = test::renderOrFail(holding(p.morph.get()).get(), view(mode));
    int covered = 0;
    const double mean = test::coveredMeanDifference(*refused, *base, covered);
    INFO("mean " << mean << "/255 over " << covered << " pixels");
    CHECK(covered > 1500);
    CHECK(mean <= 0.5);
}

namespace {

// The mean colour of the pixels that are not the black background.
osg::Vec3 coveredMean(const osg::Image& image, int& covered)
{
    osg::Vec3 sum;
    covered = 0;
    for (int y = 0; y < image.t(); ++y)
        for (int x = 0; x < image.s(); ++x)
        {
            const osg::Vec4 p = test::pixelAt(image, x, y);
            if (p.r() + p.g() + p.b() == 0.0f) continue;
            sum += osg::Vec3(p.r(), p.g(), p.b());
            ++covered;
        }
    return covered ? sum / float(covered) : sum;
}

} // namespace

TEST_CASE("the lights given to a lit class light it in aliasing mode, compatibility mode reads gl_LightSource",
          "[render][composition][lights]")
{
    // A red light 3 given to the class and never put into the scene. Aliasing mode has no gl_LightSource: the
    // class's aliasing variant (pushed in such a context only) reads the given light's uniforms. Compatibility
    // mode reads gl_LightSource, where OSG applied only the viewer's white headlight (light 0).
    struct Lit
    {
        const char* name;
        std::function<osg::ref_ptr<osg::Node>(osg::Light*)> make;
    };
    const Lit classes[] = {{"AnisotropicEffect",
                            [](osg::Light* light) {
                                osg::ref_ptr<AnisotropicEffect> effect = proceduralEffect();
                                effect->addLight(light);
                                effect->addChild(holding(morphPair().target.get()));
                                return osg::ref_ptr<osg::Node>(effect);
                            }},
                           {"MorphGeometry", [](osg::Light* light) {
                                MorphPair p = morphPair();
                                p.morph->addLight(light);
                                return osg::ref_ptr<osg::Node>(holding(p.morph.get()));
                            }}};
    for (const Lit& c : classes)
    {
        INFO(c.name);
        osg::ref_ptr<osg::Light> red = new osg::Light(3);
        red->setPosition(osg::Vec4(3.0f, -4.0f, 2.0f, 0.0f));
        red->setAmbient(osg::Vec4(0, 0, 0, 1));
        red->setDiffuse(osg::Vec4(1, 0, 0, 1));
        red->setSpecular(osg::Vec4(0, 0, 0, 1));
        int covered = 0;
        const osg::Vec3 aliasing =
            coveredMean(*test::renderOrFail(c.make(red.get()).get(), view(GLMode::Aliasing)), covered);
        INFO("aliasing mode: mean colour " << aliasing.x() << " " << aliasing.y() << " " << aliasing.z() << " over "
                                           << covered << " pixels");
        CHECK(covered > 1500);
        CHECK(aliasing.x() > 0.1f);
        CHECK(aliasing.y() < 0.25f * aliasing.x()); // red: the given light alone
        const osg::Vec3 compatibility =
            coveredMean(*test::renderOrFail(c.make(red.get()).get(), view(GLMode::Compatibility)), covered);
        INFO("compatibility mode: mean colour " << compatibility.x() << " " << compatibility.y() << " "
                                                << compatibility.z());
        // Not the given light's red: the headlight (the morph's look) or an unlit light 3 (the effect).
        CHECK(std::fabs(compatibility.x() - aliasing.x()) * 255.0f > 10.0f);
    }
}
