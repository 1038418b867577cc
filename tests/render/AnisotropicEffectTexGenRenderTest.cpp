/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * The children's texture under an AnisotropicEffect at the coordinates fixed function gives unit 0: generated
 * under an osg::TexGen (the children's own, or one above the effect) and through an osg::TexMat. Each frame is
 * compared with the same effect over the same sphere whose texture coordinates the test computed from the
 * TexGen's formula (OpenGL 2.1, section 2.11.4) and the view, with no TexGen: the lighting is the same in
 * both, so only the coordinates can differ. And combined as unit 0's osg::TexEnv says (table 3.22), each
 * pixel against the formula applied here to the frame lit without the texture. Both GL modes.
 */
#include "DiffuseSphere.h"
#include "ImageCompare.h"
#include "RenderHelpers.h"

#include <offscreen/OffscreenRenderer.h>
#include <osgShaderFX/AnisotropicEffect.h>

#include <catch2/catch.hpp>

#include <osg/Geode>
#include <osg/TexEnv>
#include <osg/TexGen>
#include <osg/TexMat>
#include <osg/Texture2D>

#include <algorithm>
#include <cmath>
#include <functional>

using namespace osgShaderFX;
using offscreen::GLMode;

namespace {

const osg::Vec3d kEye(2.5, -3.5, 1.5);
const osg::Plane kPlaneS(0.4, 0.1, 0.0, 0.5), kPlaneT(0.0, 0.2, 0.45, 0.5);

// An 8 x 8 checker of 2 x 2 squares with a ramp in s, repeated (coordinates leave [0, 1]).
osg::ref_ptr<osg::Texture2D> checker()
{
    osg::ref_ptr<osg::Image> image = new osg::Image;
    image->allocateImage(8, 8, 1, GL_RGB, GL_UNSIGNED_BYTE);
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x)
        {
            unsigned char* p = image->data(x, y);
            const bool on = (x / 2 + y / 2) % 2 == 0;
            p[0] = on ? 250 : 60, p[1] = on ? 240 : 110, p[2] = static_cast<unsigned char>(40 + 26 * x);
        }
    osg::ref_ptr<osg::Texture2D> texture = new osg::Texture2D(image.get());
    texture->setWrap(osg::Texture::WRAP_S, osg::Texture::REPEAT);
    texture->setWrap(osg::Texture::WRAP_T, osg::Texture::REPEAT);
    texture->setFilter(osg::Texture::MIN_FILTER, osg::Texture::NEAREST);
    texture->setFilter(osg::Texture::MAG_FILTER, osg::Texture::NEAREST);
    return texture;
}

// The coordinate fixed function generates for object-space vertex v with normal n in `mode`, the model
// at the origin seen through `view` (OpenGL 2.1, section 2.11.4). EYE_LINEAR's planes are given while the
// drawable's modelview is loaded (osgUtil::RenderLeaf applies it before the StateSets), so in eye space
// they are p M^-1 and the coordinate is p . v, as OBJECT_LINEAR's.
osg::Vec2 generated(osg::TexGen::Mode mode, const osg::Vec3d& v, const osg::Vec3d& n, const osg::Matrixd& view)
{
    if (mode == osg::TexGen::OBJECT_LINEAR || mode == osg::TexGen::EYE_LINEAR)
    {
        const osg::Vec4d h(v, 1.0);
        return osg::Vec2(float(kPlaneS.asVec4() * h), float(kPlaneT.asVec4() * h));
    }
    const osg::Vec4d pe = osg::Vec4d(v, 1.0) * view;
    const osg::Vec4d nv = osg::Vec4d(n, 0.0) * view;
    osg::Vec3d ne(nv.x(), nv.y(), nv.z());
    ne.normalize();
    osg::Vec3d u(pe.x(), pe.y(), pe.z());
    u.normalize();
    const osg::Vec3d r = u - ne * (2.0 * (ne * u));
    if (mode == osg::TexGen::NORMAL_MAP) return osg::Vec2(float(ne.x()), float(ne.y()));
    if (mode == osg::TexGen::REFLECTION_MAP) return osg::Vec2(float(r.x()), float(r.y()));
    const double m = 2.0 * std::sqrt(r.x() * r.x() + r.y() * r.y() + (r.z() + 1.0) * (r.z() + 1.0));
    return osg::Vec2(float(r.x() / m + 0.5), float(r.y() / m + 0.5));
}

osg::ref_ptr<osg::Geometry> sphere()
{
    return scenes::createSphereGeometry(osg::Vec3(), 1.0f, 48, 24);
}

// The effect (procedural tangents, the child's texture) over a Geode holding `model` with the checker.
struct Scene
{
    osg::ref_ptr<osg::Group> root;
    osg::ref_ptr<AnisotropicEffect> effect;
    osg::ref_ptr<osg::Geode> geode;
};

Scene scene(osg::Geometry* model)
{
    Scene s;
    s.root = new osg::Group;
    s.effect = new AnisotropicEffect;
    s.effect->setTangentSource(AnisotropicEffect::PROCEDURAL);
    s.geode = new osg::Geode;
    s.geode->addDrawable(model);
    s.geode->getOrCreateStateSet()->setTextureAttributeAndModes(0, checker().get());
    s.effect->addChild(s.geode.get());
    s.root->addChild(s.effect.get());
    return s;
}

osg::ref_ptr<osg::TexGen> texGen(osg::TexGen::Mode mode)
{
    osg::ref_ptr<osg::TexGen> t = new osg::TexGen;
    t->setMode(mode);
    t->setPlane(osg::TexGen::S, kPlaneS);
    t->setPlane(osg::TexGen::T, kPlaneT);
    return t;
}

// A row: what it sets on the scene, and the coordinates the reference sphere gets from the model's.
struct Row
{
    const char* name;
    std::function<void(Scene&)> set;
    std::function<osg::Vec2(const osg::Vec3d& v, const osg::Vec3d& n, const osg::Vec2& own)> coordinate;
    bool modelCoordinates; ///< the sphere keeps its own texture coordinates (else none, as cow.osgt's)
    /// What the frame must differ from (not matched by chance): the scene with this set instead of `set`
    std::function<void(Scene&)> contrast = [](Scene&) {};
};

std::function<osg::Vec2(const osg::Vec3d&, const osg::Vec3d&, const osg::Vec2&)> generatedIn(osg::TexGen::Mode mode)
{
    const osg::Matrixd view = osg::Matrixd::lookAt(kEye, osg::Vec3d(), osg::Vec3d(0, 0, 1));
    return [mode, view](const osg::Vec3d& v, const osg::Vec3d& n, const osg::Vec2&) {
        return generated(mode, v, n, view);
    };
}

const osg::Matrixd kTexMat = osg::Matrixd::translate(-0.5, -0.5, 0.0) * osg::Matrixd::rotate(osg::PI_2, 0, 0, 1) *
                             osg::Matrixd::scale(1.7, 1.7, 1.0) * osg::Matrixd::translate(0.5, 0.5, 0.0);

osg::Vec2 throughTexMat(const osg::Vec2& c)
{
    const osg::Vec4d t = osg::Vec4d(c.x(), c.y(), 0.0, 1.0) * kTexMat;
    return osg::Vec2(float(t.x() / t.w()), float(t.y() / t.w()));
}

const Row kRows[] = {
    {"SPHERE_MAP on the child (cow.osgt's)",
     [](Scene& s) { s.geode->getOrCreateStateSet()->setTextureAttributeAndModes(0, texGen(osg::TexGen::SPHERE_MAP)); },
     generatedIn(osg::TexGen::SPHERE_MAP), false},
    {"OBJECT_LINEAR on the child",
     [](Scene& s) {
         s.geode->getOrCreateStateSet()->setTextureAttributeAndModes(0, texGen(osg::TexGen::OBJECT_LINEAR));
     },
     generatedIn(osg::TexGen::OBJECT_LINEAR), false},
    {"EYE_LINEAR on the child",
     [](Scene& s) { s.geode->getOrCreateStateSet()->setTextureAttributeAndModes(0, texGen(osg::TexGen::EYE_LINEAR)); },
     generatedIn(osg::TexGen::EYE_LINEAR), false},
    {"NORMAL_MAP on the geometry",
     [](Scene& s) {
         s.geode->getDrawable(0)->getOrCreateStateSet()->setTextureAttributeAndModes(0,
                                                                                     texGen(osg::TexGen::NORMAL_MAP));
     },
     generatedIn(osg::TexGen::NORMAL_MAP), false},
    {"REFLECTION_MAP on the child",
     [](Scene& s) {
         s.geode->getOrCreateStateSet()->setTextureAttributeAndModes(0, texGen(osg::TexGen::REFLECTION_MAP));
     },
     generatedIn(osg::TexGen::REFLECTION_MAP), false},
    {"SPHERE_MAP on the child, then OBJECT_LINEAR, prepared again (the mark follows)",
     [](Scene& s) {
         osg::StateSet* ss = s.geode->getOrCreateStateSet();
         ss->setTextureAttributeAndModes(0, texGen(osg::TexGen::SPHERE_MAP));
         s.effect->prepareTangents();
         ss->setTextureAttributeAndModes(0, texGen(osg::TexGen::OBJECT_LINEAR));
         s.effect->prepareTangents();
     },
     generatedIn(osg::TexGen::OBJECT_LINEAR), false},
    {"SPHERE_MAP above the effect",
     [](Scene& s) { s.root->getOrCreateStateSet()->setTextureAttributeAndModes(0, texGen(osg::TexGen::SPHERE_MAP)); },
     generatedIn(osg::TexGen::SPHERE_MAP), false},
    {"SPHERE_MAP above, switched off on the geometry: the model's coordinates",
     [](Scene& s) {
         s.root->getOrCreateStateSet()->setTextureAttributeAndModes(0, texGen(osg::TexGen::SPHERE_MAP));
         for (GLenum m : {GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R, GL_TEXTURE_GEN_Q})
             s.geode->getDrawable(0)->getOrCreateStateSet()->setTextureMode(0, m, osg::StateAttribute::OFF);
     },
     [](const osg::Vec3d&, const osg::Vec3d&, const osg::Vec2& own) { return own; }, true,
     [](Scene& s) { s.root->getOrCreateStateSet()->setTextureAttributeAndModes(0, texGen(osg::TexGen::SPHERE_MAP)); }},
    {"an osg::TexMat on the child",
     [](Scene& s) { s.geode->getOrCreateStateSet()->setTextureAttribute(0, new osg::TexMat(kTexMat)); },
     [](const osg::Vec3d&, const osg::Vec3d&, const osg::Vec2& own) { return throughTexMat(own); }, true},
    {"SPHERE_MAP with a DiffuseMap: the child's coordinates apart from the map's",
     [](Scene& s) {
         s.geode->getOrCreateStateSet()->setTextureAttributeAndModes(0, texGen(osg::TexGen::SPHERE_MAP));
         osg::ref_ptr<osg::Image> tint = new osg::Image;
         tint->allocateImage(1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE);
         tint->data()[0] = 255, tint->data()[1] = 200, tint->data()[2] = 150, tint->data()[3] = 255;
         s.effect->setDiffuseMap(tint.get());
     },
     generatedIn(osg::TexGen::SPHERE_MAP), false},
};

// The reference for `row`: the same scene, its sphere's coordinates computed here, no TexGen or TexMat.
osg::ref_ptr<osg::Geometry> referenceSphere(const Row& row)
{
    osg::ref_ptr<osg::Geometry> model = sphere();
    const auto* vertices = static_cast<const osg::Vec3Array*>(model->getVertexArray());
    const auto* normals = static_cast<const osg::Vec3Array*>(model->getNormalArray());
    const auto* own = static_cast<const osg::Vec2Array*>(model->getTexCoordArray(0));
    REQUIRE(own);
    osg::ref_ptr<osg::Vec2Array> coordinates = new osg::Vec2Array;
    for (unsigned int i = 0; i < vertices->size(); ++i)
        coordinates->push_back(row.coordinate(osg::Vec3d((*vertices)[i]), osg::Vec3d((*normals)[i]), (*own)[i]));
    model->setTexCoordArray(0, coordinates.get(), osg::Array::BIND_PER_VERTEX);
    return model;
}

} // namespace

TEST_CASE("an AnisotropicEffect samples its children's texture where unit 0's TexGen and TexMat put it",
          "[render][AnisotropicEffect][texgen]")
{
    // Before, the effect sampled the child's texture at the model's own coordinates: a sphere without them
    // (OSG's cow.osgt, sphere-mapped) drew one texel's colour, near-black on the cow.
    const GLMode mode = GENERATE(GLMode::Compatibility, GLMode::Aliasing);
    const offscreen::RenderSettings settings = test::viewFrom(mode, kEye, 128);
    for (const Row& row : kRows)
    {
        INFO(row.name << " in " << (mode == GLMode::Compatibility ? "compatibility" : "aliasing") << " mode");
        osg::ref_ptr<osg::Geometry> model = sphere();
        if (!row.modelCoordinates) model->setTexCoordArray(0, nullptr);
        Scene drawn = scene(model.get());
        row.set(drawn);
        osg::ref_ptr<osg::Image> frame = test::renderOrFail(drawn.root.get(), settings);

        Scene computed = scene(referenceSphere(row).get());
        row.set(computed);
        // The reference draws the coordinates as given: no TexGen or TexMat anywhere on its path.
        for (osg::StateSet* ss : {computed.root->getStateSet(), computed.geode->getStateSet(),
                                  computed.geode->getDrawable(0)->getStateSet()})
            if (ss)
            {
                ss->removeTextureAttribute(0, osg::StateAttribute::TEXGEN);
                ss->removeTextureAttribute(0, osg::StateAttribute::TEXMAT);
                for (GLenum m : {GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R, GL_TEXTURE_GEN_Q})
                    ss->removeTextureMode(0, m);
                ss->removeDefine("SFX_TEXGEN"); // a mark a row's own preparation made
            }
        osg::ref_ptr<osg::Image> reference = test::renderOrFail(computed.root.get(), settings);
        int covered = 0;
        const double mean = test::coveredMeanDifference(*frame, *reference, covered);
        INFO("mean difference " << mean << "/255 over " << covered << " pixels");
        CHECK(covered > 2000);
        CHECK(mean <= 0.5); // measured 0 (nearest texels at the same coordinates)

        // Not by chance: without what the row sets (the sphere at its own coordinates, or none), or with
        // what it undoes, the frame is another.
        osg::ref_ptr<osg::Geometry> other = sphere();
        if (!row.modelCoordinates) other->setTexCoordArray(0, nullptr);
        Scene contrast = scene(other.get());
        row.contrast(contrast);
        int same = 0;
        CHECK(test::coveredMeanDifference(*test::renderOrFail(contrast.root.get(), settings), *reference, same) > 5.0);
    }
}

TEST_CASE("an AnisotropicEffect combines its children's texture as unit 0's osg::TexEnv says",
          "[render][AnisotropicEffect][texgen]")
{
    // One texel t (alpha 0.4, for DECAL) on the child; the frame lit with a white texel instead is L, the
    // lit colour, ambient and diffuse (specular colour black). Each mode's frame against its formula of L
    // and t, pixel by pixel (MODULATE, the default, is the other tests' and CompositionRenderTest's). Then,
    // with a specular colour, the highlight added after the texture: REPLACE draws t + S, S the highlight
    // the white-texel frames with and without it differ by.
    const GLMode mode = GENERATE(GLMode::Compatibility, GLMode::Aliasing);
    const offscreen::RenderSettings settings = test::viewFrom(mode, kEye, 96);
    const osg::Vec4 t(0.9f, 0.3f, 0.6f, 0.4f), env(0.2f, 0.7f, 0.9f, 1.0f);
    const auto texel = [](const osg::Vec4& c) {
        osg::ref_ptr<osg::Image> image = new osg::Image;
        image->allocateImage(1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE);
        for (int i = 0; i < 4; ++i) image->data()[i] = static_cast<unsigned char>(std::lround(c[i] * 255.0f));
        // Not mipmapped: with OSG's default LINEAR_MIPMAP_LINEAR this 1 x 1 texture drew at an alpha varying
        // over the sphere (0.39 to 0.63 where its texel is 1; not looked into further).
        osg::ref_ptr<osg::Texture2D> texture = new osg::Texture2D(image.get());
        texture->setFilter(osg::Texture::MIN_FILTER, osg::Texture::NEAREST);
        texture->setFilter(osg::Texture::MAG_FILTER, osg::Texture::NEAREST);
        return texture;
    };
    // `set` on the scene: where its TexEnv goes.
    const auto frame = [&](const osg::Vec4& colour, const osg::Vec4& specular, const std::function<void(Scene&)>& set) {
        Scene s = scene(sphere().get());
        s.geode->getOrCreateStateSet()->setTextureAttributeAndModes(0, texel(colour).get());
        s.effect->setSpecularColor(specular);
        set(s);
        return test::renderOrFail(s.root.get(), settings);
    };
    const auto onChild = [](osg::TexEnv::Mode m, const osg::Vec4& c) {
        return [m, c](Scene& s) {
            osg::ref_ptr<osg::TexEnv> e = new osg::TexEnv(m);
            e->setColor(c);
            s.geode->getOrCreateStateSet()->setTextureAttribute(0, e.get());
        };
    };
    const osg::Vec4 black(0, 0, 0, 1), white(1, 1, 1, 1);
    const osg::ref_ptr<osg::Image> lit = frame(white, black, [](Scene&) {});

    struct Row
    {
        const char* name;
        std::function<void(Scene&)> set;
        std::function<osg::Vec3(const osg::Vec3& l)> expected;
    };
    const osg::Vec3 tc(t.r(), t.g(), t.b()), ec(env.r(), env.g(), env.b());
    const auto mix = [](const osg::Vec3& a, const osg::Vec3& b, const osg::Vec3& w) {
        return osg::Vec3(a.x() + (b.x() - a.x()) * w.x(), a.y() + (b.y() - a.y()) * w.y(),
                         a.z() + (b.z() - a.z()) * w.z());
    };
    const Row rows[] = {
        {"REPLACE on the child", onChild(osg::TexEnv::REPLACE, env), [&](const osg::Vec3&) { return tc; }},
        {"DECAL on the child", onChild(osg::TexEnv::DECAL, env),
         [&](const osg::Vec3& l) { return mix(l, tc, osg::Vec3(t.a(), t.a(), t.a())); }},
        {"BLEND on the child", onChild(osg::TexEnv::BLEND, env), [&](const osg::Vec3& l) { return mix(l, ec, tc); }},
        {"ADD on the child", onChild(osg::TexEnv::ADD, env),
         [&](const osg::Vec3& l) {
             const osg::Vec3 sum = l + tc;
             return osg::Vec3(std::min(sum.x(), 1.0f), std::min(sum.y(), 1.0f), std::min(sum.z(), 1.0f));
         }},
        {"REPLACE above the effect",
         [](Scene& s) { s.root->getOrCreateStateSet()->setTextureAttribute(0, new osg::TexEnv(osg::TexEnv::REPLACE)); },
         [&](const osg::Vec3&) { return tc; }},
    };
    for (const Row& row : rows)
    {
        INFO(row.name << " in " << (mode == GLMode::Compatibility ? "compatibility" : "aliasing") << " mode");
        const osg::ref_ptr<osg::Image> drawn = frame(t, black, row.set);
        int covered = 0, off = 0;
        double worst = 0.0;
        for (int y = 0; y < lit->t(); ++y)
            for (int x = 0; x < lit->s(); ++x)
            {
                const osg::Vec4 l = test::pixelAt(*lit, x, y);
                if (l.r() + l.g() + l.b() <= 0.0f) continue;
                ++covered;
                const osg::Vec3 want = row.expected(osg::Vec3(l.r(), l.g(), l.b()));
                const osg::Vec4 got = test::pixelAt(*drawn, x, y);
                const double d = 255.0 * std::max({std::fabs(got.r() - want.x()), std::fabs(got.g() - want.y()),
                                                   std::fabs(got.b() - want.z())});
                worst = std::max(worst, d);
                off += d > 2.0;
            }
        INFO(covered << " pixels, worst " << worst << "/255, " << off << " over 2/255");
        CHECK(covered > 1000);
        CHECK(off == 0);
    }

    SECTION("the highlight is added after the texture")
    {
        const osg::Vec4 specular(0.9f, 0.85f, 0.8f, 1.0f);
        const osg::ref_ptr<osg::Image> highlighted = frame(white, specular, [](Scene&) {});
        const osg::ref_ptr<osg::Image> drawn = frame(t, specular, onChild(osg::TexEnv::REPLACE, env));
        int shining = 0, off = 0;
        for (int y = 0; y < lit->t(); ++y)
            for (int x = 0; x < lit->s(); ++x)
            {
                const osg::Vec4 l = test::pixelAt(*lit, x, y);
                if (l.r() + l.g() + l.b() <= 0.0f) continue;
                const osg::Vec4 h = test::pixelAt(*highlighted, x, y), got = test::pixelAt(*drawn, x, y);
                shining += h.g() - l.g() > 0.1f;
                for (int c = 0; c < 3; ++c)
                    off += 255.0 * std::fabs(got[c] - std::min(tc[c] + h[c] - l[c], 1.0f)) > 3.0;
            }
        INFO(shining << " pixels in the highlight, " << off << " channels over 3/255 from t + S");
        CHECK(shining > 100);
        CHECK(off == 0);
    }
}
