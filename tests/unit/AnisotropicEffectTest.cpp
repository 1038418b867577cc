/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE). */
#include "EveryProperty.h"
#include "NotifyCapture.h"
#include "SerializerRoundTrip.h"
#include "UniformSnapshot.h"

#include <osgShaderFX/AnisotropicEffect.h>
#include <osgShaderFX/MorphGeometry.h>

#include <catch2/catch.hpp>

#include <osg/Geode>
#include <osg/Geometry>
#include <osgDB/ReadFile>
#include <osgDB/WriteFile>

#include <algorithm>
#include <cmath>
#include <functional>
#include <initializer_list>
#include <limits>

using osgShaderFX::AnisotropicEffect;
using osgShaderFX::test::NotifyCapture;

namespace {

const double kPi = 3.14159265358979323846;

using osgShaderFX::test::patternImage;

bool sameImage(const osg::Image* a, const osg::Image* b)
{
    if (!a || !b) return a == b;
    return a->s() == b->s() && a->t() == b->t() && a->getTotalSizeInBytes() == b->getTotalSizeInBytes() &&
           std::equal(a->data(), a->data() + a->getTotalSizeInBytes(), b->data());
}

template <class A, class V> osg::ref_ptr<A> arrayOf(std::initializer_list<V> values)
{
    osg::ref_ptr<A> a = new A;
    for (const V& v : values) a->push_back(v);
    return a;
}

template <class A, class V> osg::ref_ptr<A> filled(unsigned int n, const V& value)
{
    osg::ref_ptr<A> a = new A(n);
    std::fill(a->begin(), a->end(), value);
    return a;
}

// A triangle strip quad with texture coordinates (tangents can be generated) or without.
osg::ref_ptr<osg::Geometry> quad(bool texCoords)
{
    osg::ref_ptr<osg::Geometry> g = new osg::Geometry;
    g->setVertexArray(
        arrayOf<osg::Vec3Array>({osg::Vec3(0, 0, 0), osg::Vec3(1, 0, 0), osg::Vec3(0, 1, 0), osg::Vec3(1, 1, 0)})
            .get());
    g->setNormalArray(filled<osg::Vec3Array>(4, osg::Vec3(0, 0, 1)).get(), osg::Array::BIND_PER_VERTEX);
    if (texCoords)
        g->setTexCoordArray(
            0, arrayOf<osg::Vec2Array>({osg::Vec2(0, 0), osg::Vec2(1, 0), osg::Vec2(0, 1), osg::Vec2(1, 1)}).get(),
            osg::Array::BIND_PER_VERTEX);
    g->addPrimitiveSet(new osg::DrawArrays(GL_TRIANGLE_STRIP, 0, 4));
    return g;
}

osg::ref_ptr<AnisotropicEffect> everythingChanged()
{
    return osgShaderFX::test::anisotropicEffectWithEveryProperty();
}

void checkSameProperties(const AnisotropicEffect& a, const AnisotropicEffect& b)
{
    CHECK(a.getEvaluation() == b.getEvaluation());
    CHECK(a.getTableIndexing() == b.getTableIndexing());
    CHECK(a.getTableResolution() == b.getTableResolution());
    CHECK(a.getTableFilter() == b.getTableFilter());
    CHECK(sameImage(a.getLookupImage(), b.getLookupImage()));
    CHECK(a.getTangentSource() == b.getTangentSource());
    CHECK(a.getTangentAttributeIndex() == b.getTangentAttributeIndex());
    CHECK(sameImage(a.getTangentMap(), b.getTangentMap()));
    CHECK(a.getProceduralAxis() == b.getProceduralAxis());
    CHECK(a.getProceduralCenter() == b.getProceduralCenter());
    CHECK(a.getAmbientColor() == b.getAmbientColor());
    CHECK(a.getDiffuseColor() == b.getDiffuseColor());
    CHECK(a.getSpecularColor() == b.getSpecularColor());
    CHECK(a.getExponent() == b.getExponent());
    CHECK(sameImage(a.getDiffuseMap(), b.getDiffuseMap()));
    CHECK(sameImage(a.getSpecularMap(), b.getSpecularMap()));
    CHECK(a.getFirstTextureUnit() == b.getFirstTextureUnit());
    CHECK(a.getEnabled() == b.getEnabled());
    CHECK(a.getUseChildTexture() == b.getUseChildTexture());
    CHECK(a.getMaterialSource() == b.getMaterialSource());
    REQUIRE(a.getNumLights() == b.getNumLights());
    for (unsigned int i = 0; i < a.getNumLights(); ++i)
    {
        CHECK(a.getLight(i)->getLightNum() == b.getLight(i)->getLightNum());
        CHECK(a.getLight(i)->getPosition() == b.getLight(i)->getPosition());
        CHECK(a.getLight(i)->getDiffuse() == b.getLight(i)->getDiffuse());
        CHECK(a.getLight(i)->getSpecular() == b.getLight(i)->getSpecular());
        CHECK(a.getLight(i)->getAmbient() == b.getLight(i)->getAmbient());
        CHECK(a.isLightInEyeSpace(i) == b.isLightInEyeSpace(i));
    }
}

// The osg2 plugin's file type for an extension.
std::string fileType(const std::string& extension)
{
    return extension == "osgt" ? "Ascii" : "Binary";
}

osg::ref_ptr<AnisotropicEffect> readEffect(const std::string& properties)
{
    const std::string text =
        "#Ascii Scene\n#Version 161\n#Generator OpenSceneGraph 3.6.5\nosgShaderFX::AnisotropicEffect {\n"
        "  UniqueID 1\n" +
        properties + "\n}\n";
    osg::ref_ptr<osg::Node> node = osgShaderFX::test::readNodeFromString(text, "Ascii");
    return dynamic_cast<AnisotropicEffect*>(node.get());
}

} // namespace

TEST_CASE("the strand model satisfies its angle identities", "[AnisotropicEffect]")
{
    // L.N' = sin(thetaL) and V.R' = -cos(thetaL + thetaV), with theta the angles to T.
    for (double thetaL = 0.0; thetaL <= kPi; thetaL += kPi / 7.0)
        for (double thetaV = 0.0; thetaV <= kPi; thetaV += kPi / 9.0)
        {
            double diffuse = 0.0, specular = 0.0;
            AnisotropicEffect::strandTerms(std::cos(thetaL), std::cos(thetaV), diffuse, specular);
            CHECK(diffuse == Approx(std::sin(thetaL)).margin(1e-12));
            CHECK(specular == Approx(-std::cos(thetaL + thetaV)).margin(1e-12));
        }
    double d = 0.0, s = 0.0;
    AnisotropicEffect::strandTerms(1.5, -7.0, d, s); // outside [-1,1]: clamped, never NaN
    CHECK(d == 0.0);
    CHECK(std::isfinite(s));
}

TEST_CASE("generated tables hold the model at texel centres", "[AnisotropicEffect]")
{
    const int n = 33;
    const float exponent = 8.0f;
    SECTION("angle-indexed strand table")
    {
        osg::ref_ptr<osg::Image> t =
            AnisotropicEffect::createTable(AnisotropicEffect::LOOKUP_TEXTURE, AnisotropicEffect::ANGLE, n, exponent);
        REQUIRE(t->s() == n);
        REQUIRE(t->getDataType() == GLenum(GL_FLOAT));
        for (int j : {0, 5, 16, 32})
            for (int i : {0, 7, 16, 32})
            {
                const double thetaL = kPi * i / (n - 1), thetaV = kPi * j / (n - 1);
                const float* texel = reinterpret_cast<const float*>(t->data(i, j));
                CHECK(texel[0] == Approx(std::sin(thetaL)).margin(1e-6));
                CHECK(texel[3] == Approx(std::pow(std::max(-std::cos(thetaL + thetaV), 0.0), exponent)).margin(1e-6));
            }
    }
    SECTION("dot-product strand table")
    {
        osg::ref_ptr<osg::Image> t = AnisotropicEffect::createTable(AnisotropicEffect::LOOKUP_TEXTURE,
                                                                    AnisotropicEffect::DOT_PRODUCT, n, exponent);
        const float* first = reinterpret_cast<const float*>(t->data(0, 0));    // L.T = V.T = -1
        const float* middle = reinterpret_cast<const float*>(t->data(16, 16)); // L.T = V.T = 0
        CHECK(first[0] == Approx(0.0).margin(1e-6));
        CHECK(first[3] == Approx(0.0).margin(1e-6)); // V.R' = -1
        CHECK(middle[0] == Approx(1.0));
        CHECK(middle[3] == Approx(1.0));
    }
    SECTION("per-vertex Blinn-Phong table")
    {
        osg::ref_ptr<osg::Image> t =
            AnisotropicEffect::createTable(AnisotropicEffect::PER_VERTEX, AnisotropicEffect::DOT_PRODUCT, n, exponent);
        const float* texel = reinterpret_cast<const float*>(t->data(24, 28)); // L.N = 0.5, N.H = 0.75
        CHECK(texel[0] == Approx(0.5));
        CHECK(texel[3] == Approx(std::pow(0.75, 8.0)));
        CHECK(reinterpret_cast<const float*>(t->data(3, 3))[0] == 0.0f); // L.N < 0
    }
    SECTION("a 1-texel table and exponent 0 stay finite")
    {
        osg::ref_ptr<osg::Image> t =
            AnisotropicEffect::createTable(AnisotropicEffect::LOOKUP_TEXTURE, AnisotropicEffect::ANGLE, 1, 0.0f);
        const float* texel = reinterpret_cast<const float*>(t->data(0, 0));
        CHECK(texel[0] == Approx(1.0)); // theta = pi/2
        CHECK(texel[3] == Approx(1.0)); // 0^0 = 1
    }
}

TEST_CASE("the bilinear angle table's error matches its resolution", "[AnisotropicEffect]")
{
    // Bilinear interpolation errs by at most h^2/8 (|f_xx| + |f_yy|); for the
    // specular term max(-cos(thetaL + thetaV), 0)^n both second derivatives are
    // at most n, so the bound is h^2 n / 4 with h = pi / (N - 1).
    const int n = 256;
    const double exponent = 32.0;
    osg::ref_ptr<osg::Image> t =
        AnisotropicEffect::createTable(AnisotropicEffect::LOOKUP_TEXTURE, AnisotropicEffect::ANGLE, n, float(exponent));
    double worst = 0.0;
    for (int a = 0; a < 997; ++a)
        for (int b = 0; b < 997; b += 3)
        {
            const double x = a / 996.0 * (n - 1), y = b / 996.0 * (n - 1);
            const int i = std::min(int(x), n - 2), j = std::min(int(y), n - 2);
            const double fx = x - i, fy = y - j;
            auto spec = [&](int u, int v) { return double(reinterpret_cast<const float*>(t->data(u, v))[3]); };
            const double interpolated = (1 - fx) * (1 - fy) * spec(i, j) + fx * (1 - fy) * spec(i + 1, j) +
                                        (1 - fx) * fy * spec(i, j + 1) + fx * fy * spec(i + 1, j + 1);
            const double exact = std::pow(std::max(-std::cos(kPi * (x + y) / (n - 1)), 0.0), exponent);
            worst = std::max(worst, std::fabs(interpolated - exact));
        }
    const double h = kPi / (n - 1);
    INFO("max error " << worst << ", bound " << h * h * exponent / 4.0);
    CHECK(worst <= h * h * exponent / 4.0);
    CHECK(worst < 0.002); // the "about 0.001" at 256^2, n = 32
}

TEST_CASE("AnisotropicEffect setters validate and report by property name", "[AnisotropicEffect]")
{
    osg::ref_ptr<AnisotropicEffect> e = new AnisotropicEffect;
    CHECK(e->getEvaluation() == AnisotropicEffect::ANALYTIC);
    CHECK(e->getTableResolution() == 256);
    CHECK(e->getExponent() == 32.0f);
    CHECK(e->getTangentAttributeIndex() == 6);

    NotifyCapture capture;
    e->setExponent(std::numeric_limits<float>::quiet_NaN());
    CHECK(e->getExponent() == 32.0f);
    CHECK(capture.contains("Exponent"));
    e->setExponent(1e9f);
    CHECK(e->getExponent() == 10000.0f);
    e->setTableResolution(-5);
    CHECK(e->getTableResolution() == 1);
    CHECK(capture.contains("TableResolution -5"));
    e->setTangentAttributeIndex(2); // gl_Normal's slot under aliasing
    CHECK(e->getTangentAttributeIndex() == 6);
    CHECK(capture.contains("TangentAttributeIndex"));
    e->setDiffuseColor(osg::Vec4(std::numeric_limits<float>::infinity(), 0, 0, 1));
    CHECK(e->getDiffuseColor() == osg::Vec4(0.55f, 0.1f, 0.1f, 1.0f));
    CHECK(capture.contains("DiffuseColor"));
    e->setProceduralAxis(osg::Vec3());
    CHECK(e->getProceduralAxis() == osg::Vec3(0, 0, 1));
    e->addLight(nullptr);
    CHECK(e->getNumLights() == 0);
    for (int i = 0; i < 9; ++i) e->addLight(new osg::Light(i));
    CHECK(e->getNumLights() == 8);
    CHECK(capture.contains("at most 8 lights"));
}

TEST_CASE("each feature is a define, and only what the scene uses", "[AnisotropicEffect]")
{
    struct Case
    {
        const char* name;
        std::function<void(AnisotropicEffect&)> setup;
        std::vector<std::string> defined;
        std::vector<std::string> absent;
    };
    const std::vector<Case> cases = {
        {"defaults",
         [](AnisotropicEffect&) {},
         {"SFX_ANISO_LIGHT_COUNT"},
         {"SFX_ANISO_LOOKUP", "SFX_ANISO_PER_VERTEX", "SFX_ANISO_ANGLE", "SFX_ANISO_DIFFUSE_MAP",
          "SFX_ANISO_SPECULAR_MAP", "SFX_ANISO_TANGENT_MAP", "SFX_ANISO_TANGENT_PROCEDURAL", "SFX_ALIASING"}},
        {"angle table",
         [](AnisotropicEffect& e) { e.setEvaluation(AnisotropicEffect::LOOKUP_TEXTURE); },
         {"SFX_ANISO_LOOKUP", "SFX_ANISO_ANGLE"},
         {"SFX_ANISO_PER_VERTEX"}},
        {"dot table",
         [](AnisotropicEffect& e) {
             e.setEvaluation(AnisotropicEffect::LOOKUP_TEXTURE);
             e.setTableIndexing(AnisotropicEffect::DOT_PRODUCT);
         },
         {"SFX_ANISO_LOOKUP"},
         {"SFX_ANISO_ANGLE"}},
        {"per vertex",
         [](AnisotropicEffect& e) { e.setEvaluation(AnisotropicEffect::PER_VERTEX); },
         {"SFX_ANISO_PER_VERTEX"},
         {"SFX_ANISO_LOOKUP", "SFX_ANISO_ANGLE"}},
        {"maps",
         [](AnisotropicEffect& e) {
             e.setDiffuseMap(patternImage(2, 2, 0).get());
             e.setSpecularMap(patternImage(2, 2, 0).get());
         },
         {"SFX_ANISO_DIFFUSE_MAP", "SFX_ANISO_SPECULAR_MAP"},
         {}},
        {"tangent map",
         [](AnisotropicEffect& e) {
             e.setTangentSource(AnisotropicEffect::TANGENT_MAP);
             e.setTangentMap(patternImage(2, 2, 0).get());
         },
         {"SFX_ANISO_TANGENT_MAP"},
         {"SFX_ANISO_TANGENT_PROCEDURAL"}},
        {"procedural",
         [](AnisotropicEffect& e) { e.setTangentSource(AnisotropicEffect::PROCEDURAL); },
         {"SFX_ANISO_TANGENT_PROCEDURAL"},
         {"SFX_ANISO_TANGENT_MAP"}},
    };
    for (const Case& c : cases)
    {
        INFO(c.name);
        osg::ref_ptr<AnisotropicEffect> e = new AnisotropicEffect;
        c.setup(*e);
        const osg::StateSet* ss = e->getEffectStateSet();
        REQUIRE(ss != nullptr);
        for (const std::string& d : c.defined) CHECK(ss->getDefinePair(d) != nullptr);
        for (const std::string& d : c.absent) CHECK(ss->getDefinePair(d) == nullptr);
        // The children's texture units stay theirs: nothing below FirstTextureUnit.
        const osg::StateSet::TextureAttributeList& units = ss->getTextureAttributeList();
        for (unsigned int u = 0; u < units.size() && u < unsigned(e->getFirstTextureUnit()); ++u)
            CHECK(units[u].empty());
        // One unit per texture the scene needs, the table (if any) on FirstTextureUnit, the maps after it.
        const bool table = e->getEvaluation() != AnisotropicEffect::ANALYTIC;
        const unsigned int wanted =
            unsigned(table) + unsigned(e->getDiffuseMap() != nullptr) + unsigned(e->getSpecularMap() != nullptr) +
            unsigned(e->getTangentSource() == AnisotropicEffect::TANGENT_MAP && e->getTangentMap() != nullptr);
        unsigned int textures = 0;
        for (unsigned int u = 0; u < units.size(); ++u)
            if (ss->getTextureAttribute(u, osg::StateAttribute::TEXTURE)) ++textures;
        CHECK(textures == wanted);
        if (table) CHECK(ss->getTextureAttribute(e->getFirstTextureUnit(), osg::StateAttribute::TEXTURE) != nullptr);
        CHECK((e->getTable() != nullptr) == table);
    }

    osg::ref_ptr<AnisotropicEffect> two = new AnisotropicEffect;
    two->addLight(new osg::Light(0));
    two->addLight(new osg::Light(3));
    CHECK(two->getEffectStateSet()->getDefinePair("SFX_ANISO_LIGHT_COUNT")->first == "2");
}

TEST_CASE("a static effect does no per-frame work, given lights are mirrored", "[AnisotropicEffect]")
{
    osg::ref_ptr<AnisotropicEffect> e = new AnisotropicEffect;
    e->setEvaluation(AnisotropicEffect::LOOKUP_TEXTURE);
    e->addChild(new osg::Geode);
    CHECK(e->getUpdateCallback() == nullptr);
    CHECK(e->getNumChildrenRequiringUpdateTraversal() == 0);
    CHECK(e->getEffectStateSet()->getDataVariance() != osg::Object::DYNAMIC);

    e->addLight(new osg::Light(1));
    CHECK(e->getNumChildrenRequiringUpdateTraversal() == 1);
    CHECK(e->getEffectStateSet()->getDataVariance() == osg::Object::DYNAMIC);
    e->removeLights();
    CHECK(e->getNumChildrenRequiringUpdateTraversal() == 0);
}

TEST_CASE("changing a colour rebuilds no table, changing the exponent does", "[AnisotropicEffect]")
{
    osg::ref_ptr<AnisotropicEffect> e = new AnisotropicEffect;
    e->setEvaluation(AnisotropicEffect::LOOKUP_TEXTURE);
    const osg::Image* table = e->getTable();
    e->setDiffuseColor(osg::Vec4(0.2f, 0.3f, 0.4f, 1.0f));
    CHECK(e->getTable() == table);
    e->setExponent(5.0f);
    CHECK(e->getTable() != table);
}

TEST_CASE("tangents: found, generated from texture coordinates, or reported", "[AnisotropicEffect]")
{
    osg::ref_ptr<osg::Geometry> textured = quad(true), bare = quad(false);
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    geode->addDrawable(textured.get());
    geode->addDrawable(bare.get());

    // Adding a child does nothing yet: the effect may still be being read from a file.
    NotifyCapture capture;
    osg::setNotifyLevel(osg::INFO);
    osg::ref_ptr<AnisotropicEffect> e = new AnisotropicEffect;
    e->addChild(geode.get());
    CHECK(textured->getVertexAttribArray(6) == nullptr);
    CHECK_FALSE(capture.contains("generated tangents"));

    CHECK(e->prepareTangents() == 2);
    osg::setNotifyLevel(osg::WARN);
    osg::Array* generated = textured->getVertexAttribArray(6);
    REQUIRE(generated != nullptr);
    CHECK(generated->getNumElements() == 4);
    const osg::Vec4 t = (*static_cast<osg::Vec4Array*>(generated))[0];
    CHECK(osg::Vec3(t.x(), t.y(), t.z()) * osg::Vec3(1, 0, 0) == Approx(1.0)); // along +u = +x
    CHECK(bare->getVertexAttribArray(6) == nullptr);
    CHECK(capture.contains("generated tangents from texture coordinates for 1 geometry"));
    CHECK(capture.contains("1 geometry has neither tangents nor texture coordinates"));

    // Normal operation is information, not a notice: nothing at OSG's default level.
    capture.clear();
    osg::setNotifyLevel(osg::NOTICE);
    osg::ref_ptr<osg::Geode> second = new osg::Geode;
    second->addDrawable(quad(true).get());
    e->addChild(second.get());
    e->prepareTangents();
    osg::setNotifyLevel(osg::WARN);
    CHECK(static_cast<osg::Geometry*>(second->getDrawable(0))->getVertexAttribArray(6) != nullptr);
    CHECK_FALSE(capture.contains("tangents"));

    SECTION("under TANGENT_ATTRIBUTE nothing is added to the user's geometry")
    {
        osg::ref_ptr<osg::Geometry> user = quad(true);
        osg::ref_ptr<AnisotropicEffect> strict = new AnisotropicEffect;
        strict->addChild(user.get());
        strict->setTangentSource(AnisotropicEffect::TANGENT_ATTRIBUTE);
        strict->prepareTangents();
        CHECK(user->getVertexAttribArray(6) == nullptr);
    }
    SECTION("a tangent array of the wrong size is dropped with a message")
    {
        bare->setVertexAttribArray(6, new osg::Vec3Array(3), osg::Array::BIND_PER_VERTEX);
        e->prepareTangents();
        CHECK(bare->getVertexAttribArray(6) == nullptr);
        CHECK(capture.contains("has 3 tangents for 4 vertices"));
    }
    SECTION("non-finite tangents are zeroed with a message")
    {
        osg::ref_ptr<osg::Vec3Array> tangents = filled<osg::Vec3Array>(4, osg::Vec3(1, 0, 0));
        (*tangents)[2].y() = std::numeric_limits<float>::quiet_NaN();
        bare->setVertexAttribArray(6, tangents.get(), osg::Array::BIND_PER_VERTEX);
        e->prepareTangents();
        CHECK((*tangents)[2] == osg::Vec3());
        CHECK((*tangents)[1] == osg::Vec3(1, 0, 0));
        CHECK(capture.contains("1 non-finite tangents"));
    }
}

TEST_CASE("clone copies every property", "[AnisotropicEffect]")
{
    osg::ref_ptr<AnisotropicEffect> e = everythingChanged();
    osg::ref_ptr<AnisotropicEffect> copy = static_cast<AnisotropicEffect*>(e->clone(osg::CopyOp::SHALLOW_COPY));
    checkSameProperties(*e, *copy);
}

TEST_CASE("every property survives .osgt and .osgb", "[AnisotropicEffect][serializer]")
{
    const std::string extension = GENERATE(std::string("osgt"), std::string("osgb"));
    INFO(extension);
    osg::ref_ptr<AnisotropicEffect> e = everythingChanged();
    e->addChild(new osg::Geode);
    osg::ref_ptr<osg::Node> node = osgShaderFX::test::roundTrip(*e, fileType(extension));
    auto* back = dynamic_cast<AnisotropicEffect*>(node.get());
    REQUIRE(back != nullptr);
    checkSameProperties(*e, *back);
    CHECK(back->getNumChildren() == 1);

    osg::ref_ptr<AnisotropicEffect> plain = new AnisotropicEffect;
    osg::ref_ptr<osg::Node> plainBack = osgShaderFX::test::roundTrip(*plain, fileType(extension));
    REQUIRE(dynamic_cast<AnisotropicEffect*>(plainBack.get()) != nullptr);
    checkSameProperties(*plain, *static_cast<AnisotropicEffect*>(plainBack.get()));
}

TEST_CASE("defaults are not written, the derived table never is", "[AnisotropicEffect][serializer]")
{
    osg::ref_ptr<AnisotropicEffect> e = new AnisotropicEffect;
    e->setEvaluation(AnisotropicEffect::LOOKUP_TEXTURE);
    e->getTable();
    const std::string text = osgShaderFX::test::writeNodeOrFail(*e, "Ascii");
    CHECK(text.find("Evaluation LOOKUP_TEXTURE") != std::string::npos);
    for (const char* p : {"Exponent", "TableResolution", "DiffuseColor", "LookupImage", "Lights"})
    {
        INFO(p);
        CHECK(text.find(p) == std::string::npos);
    }
}

TEST_CASE("bad values in a file are reported by property and replaced by safe ones", "[AnisotropicEffect][serializer]")
{
    struct Case
    {
        const char* name;
        const char* properties;
        const char* message;
        std::function<bool(const AnisotropicEffect&)> safe;
    };
    const std::vector<Case> cases = {
        {"NaN exponent", "Exponent nan", "Exponent",
         [](const AnisotropicEffect& e) { return e.getExponent() == 32.0f; }},
        {"word for a number", "Exponent abc", "property Exponent: 'abc'",
         [](const AnisotropicEffect& e) { return e.getExponent() == 32.0f; }},
        {"negative resolution", "TableResolution -5", "TableResolution -5",
         [](const AnisotropicEffect& e) { return e.getTableResolution() == 1; }},
        {"unknown mode", "Evaluation SHINY", "property Evaluation: 'SHINY'",
         [](const AnisotropicEffect& e) { return e.getEvaluation() == AnisotropicEffect::ANALYTIC; }},
        {"bad colour", "DiffuseColor 1 x 0 1", "property DiffuseColor",
         [](const AnisotropicEffect& e) { return e.getDiffuseColor() == osg::Vec4(0.55f, 0.1f, 0.1f, 1.0f); }},
        {"absurd light count", "Lights 4000000000 {\n }", "Lights",
         [](const AnisotropicEffect& e) { return e.getNumLights() == 0; }},
        {"missing texture file",
         "Evaluation LOOKUP_TEXTURE\n LookupImage TRUE {\n UniqueID 2\n FileName \"no_such_table.png\"\n WriteHint 0 "
         "2\n }",
         "property LookupImage",
         [](const AnisotropicEffect& e) { return e.getLookupImage() == nullptr && e.getEvaluation() == 1; }},
    };
    for (const Case& c : cases)
    {
        INFO(c.name);
        NotifyCapture capture;
        osg::ref_ptr<AnisotropicEffect> e = readEffect(c.properties);
        REQUIRE(e.valid());
        INFO("notified: " << capture.text());
        CHECK(capture.contains(c.message));
        CHECK(c.safe(*e));
    }
}

namespace {

// Counts its own destruction: shows whether a refused addLight frees what it was given.
struct CountedLight : osg::Light
{
    CountedLight(int number, int& destroyed) : osg::Light(number), _destroyed(destroyed) {}
    ~CountedLight() override { ++_destroyed; }
    int& _destroyed;
};

} // namespace

TEST_CASE("lights numbered outside gl_LightSource's 0..7 are refused, a refused light is freed",
          "[AnisotropicEffect][MorphGeometry][reliability]")
{
    osg::ref_ptr<AnisotropicEffect> e = new AnisotropicEffect;
    osg::ref_ptr<osgShaderFX::MorphGeometry> m = new osgShaderFX::MorphGeometry;
    NotifyCapture capture;
    int destroyed = 0;
    for (int number : {8, 100, -1})
    {
        INFO(number);
        e->addLight(new CountedLight(number, destroyed));
        m->addLight(new CountedLight(number, destroyed));
        CHECK(capture.contains("light number " + std::to_string(number) + " is outside 0..7; the light is ignored"));
    }
    CHECK(e->getNumLights() == 0);
    CHECK(m->getNumLights() == 0);
    CHECK(destroyed == 6);
    e->addLight(new CountedLight(7, destroyed));
    CHECK(e->getNumLights() == 1);
    CHECK(destroyed == 6);
    // Nine lights: the ninth is refused and freed.
    for (int i = 0; i < 8; ++i) m->addLight(new CountedLight(i, destroyed));
    CHECK(m->getNumLights() == 8);
    m->addLight(new CountedLight(0, destroyed));
    CHECK(destroyed == 7);
}

TEST_CASE("an effect refuses a child that would make a cycle and survives one made behind its back",
          "[AnisotropicEffect][reliability]")
{
    osg::ref_ptr<AnisotropicEffect> e = new AnisotropicEffect;
    e->setName("fx");
    osg::ref_ptr<osg::Group> inner = new osg::Group;
    REQUIRE(e->addChild(inner.get()));
    NotifyCapture capture;
    CHECK_FALSE(e->addChild(e.get()));
    CHECK(
        capture.contains("AnisotropicEffect 'fx': addChild('fx') refused: the node is the effect itself or holds it"));
    osg::ref_ptr<osg::Group> outer = new osg::Group;
    outer->addChild(e.get());
    CHECK_FALSE(e->insertChild(0, outer.get()));
    CHECK_FALSE(e->setChild(0, outer.get()));
    CHECK_FALSE(e->replaceChild(inner.get(), outer.get()));
    CHECK(e->getNumChildren() == 1);
    CHECK(e->getChild(0) == inner.get());

    // osg::Group lets the cycle close below the effect: traversals and the bound stop there, and once the
    // traversal is over the child that leads back is removed (its references would keep the cycle alive),
    // the other child kept.
    osg::ref_ptr<osg::Group> plain = new osg::Group;
    REQUIRE(e->addChild(plain.get()));
    inner->addChild(e.get());
    capture.clear();
    e->dirtyBound();
    CHECK_NOTHROW(e->getBound());
    CHECK(e->getNumChildren() == 2); // a bound changes no child
    osg::NodeVisitor all(osg::NodeVisitor::TRAVERSE_ALL_CHILDREN);
    e->accept(all);
    CHECK(capture.contains("reached again from below itself"));
    CHECK(capture.contains("AnisotropicEffect 'fx': child '' leads back to the effect; that child is removed"));
    REQUIRE(e->getNumChildren() == 1);
    CHECK(e->getChild(0) == plain.get());
    CHECK(inner->getNumChildren() == 1); // the user's group keeps the effect: nothing else changed
    inner->removeChild(e.get());
}

TEST_CASE("aliased UniqueIDs in a file do not make an effect its own child", "[AnisotropicEffect][reliability]")
{
    NotifyCapture capture;
    // The child refers back to the effect being read (UniqueID 1), directly and through a group.
    osg::ref_ptr<AnisotropicEffect> direct =
        readEffect("Children 1 {\n osgShaderFX::AnisotropicEffect {\n UniqueID 1\n }\n }");
    REQUIRE(direct.valid());
    CHECK(direct->getNumChildren() == 0);
    CHECK(capture.contains("the node is the effect itself or holds it"));
    osg::ref_ptr<AnisotropicEffect> through = readEffect(
        "Children 1 {\n osg::Group {\n UniqueID 2\n Children 1 {\n osgShaderFX::AnisotropicEffect {\n UniqueID 1\n"
        " }\n }\n }\n }");
    REQUIRE(through.valid());
    // The group holds the effect, so the effect refuses the group; whatever OSG kept, nothing recurses.
    CHECK(through->getNumChildren() == 0);
    CHECK_NOTHROW(through->getBound());
    osg::NodeVisitor all(osg::NodeVisitor::TRAVERSE_ALL_CHILDREN);
    through->accept(all);
}

TEST_CASE("integers in a file are parsed as integers and floats written with all their digits",
          "[AnisotropicEffect][serializer][reliability]")
{
    NotifyCapture capture;
    osg::ref_ptr<AnisotropicEffect> e = readEffect("TableResolution 3e9");
    REQUIRE(e.valid());
    CHECK(capture.contains("property TableResolution: '3e9' is not a valid value; keeping the default"));
    CHECK(e->getTableResolution() == 256);
    capture.clear();
    e = readEffect("TableResolution 3000000000");
    CHECK(capture.contains("property TableResolution: '3000000000' is outside -2147483648..2147483647"));
    capture.clear();
    e = readEffect("Exponent 1e39");
    CHECK(capture.contains("property Exponent: '1e39' is out of range"));
    CHECK(e->getExponent() == 32.0f);

    osg::ref_ptr<AnisotropicEffect> original = new AnisotropicEffect;
    original->setExponent(32.123456789f);
    original->setDiffuseColor(osg::Vec4(1.0f / 3.0f, 0.1f, 0.7f, 1.0f));
    for (const char* type : {"Ascii", "Binary"})
    {
        osg::ref_ptr<osg::Node> back = osgShaderFX::test::roundTrip(*original, type);
        auto* r = dynamic_cast<AnisotropicEffect*>(back.get());
        REQUIRE(r != nullptr);
        CHECK(r->getExponent() == original->getExponent());
        CHECK(r->getDiffuseColor() == original->getDiffuseColor());
    }
}

TEST_CASE("effect setters after realize change no STATIC uniform in place",
          "[AnisotropicEffect][reliability][threading]")
{
    osg::ref_ptr<AnisotropicEffect> e = new AnisotropicEffect;
    e->setEvaluation(AnisotropicEffect::LOOKUP_TEXTURE);
    const std::vector<std::pair<const char*, std::function<void(AnisotropicEffect&)>>> setters = {
        {"setAmbientColor", [](AnisotropicEffect& x) { x.setAmbientColor(osg::Vec4(0.2f, 0.1f, 0.0f, 1.0f)); }},
        {"setDiffuseColor", [](AnisotropicEffect& x) { x.setDiffuseColor(osg::Vec4(0.1f, 0.5f, 0.1f, 1.0f)); }},
        {"setSpecularColor", [](AnisotropicEffect& x) { x.setSpecularColor(osg::Vec4(1.0f, 0.9f, 0.8f, 1.0f)); }},
        {"setExponent", [](AnisotropicEffect& x) { x.setExponent(64.0f); }},
        {"setTableResolution", [](AnisotropicEffect& x) { x.setTableResolution(64); }},
        {"setProceduralAxis", [](AnisotropicEffect& x) { x.setProceduralAxis(osg::Vec3(1.0f, 0.0f, 0.0f)); }},
        {"setProceduralCenter", [](AnisotropicEffect& x) { x.setProceduralCenter(osg::Vec3(0.0f, 1.0f, 0.0f)); }},
        {"addLight", [](AnisotropicEffect& x) { x.addLight(new osg::Light(1)); }},
        {"setEvaluation", [](AnisotropicEffect& x) { x.setEvaluation(AnisotropicEffect::ANALYTIC); }},
    };
    osgShaderFX::test::checkSettersChangeNoStaticUniform<AnisotropicEffect>(
        *e, [](AnisotropicEffect& x) { return x.getEffectStateSet(); }, setters);
}
