/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * The bad-input catalogue (README.md, "Bad input"): one row per bad input tried on each class and on
 * the plugin, each run here. A row gives what the user does, a fragment of the one message they see
 * (through osg::notify, naming the class and the property), and the safe result, checked. The README's
 * table is printed by this file (the hidden test "[.catalogue]") and checked against it, so the two
 * cannot drift apart. The render tool's rows are RenderToolTest's bad-input cases.
 */
#include "NotifyCapture.h"
#include "PropertyTable.h"
#include "SerializerRoundTrip.h"

#include <osgShaderFX/AnisotropicEffect.h>
#include <osgShaderFX/GrassField.h>
#include <osgShaderFX/MorphGeometry.h>

#include <catch2/catch.hpp>

#include <osg/Geode>
#include <osg/Geometry>
#include <osg/Light>
#include <osg/ShapeDrawable>
#include <osgDB/FileUtils>
#include <osgDB/ReadFile>
#include <osgDB/WriteFile>

#include <cmath>
#include <fstream>
#include <functional>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

using namespace osgShaderFX;
using osgShaderFX::test::NotifyCapture;

namespace {

const float kNaN = std::numeric_limits<float>::quiet_NaN();
const float kInf = std::numeric_limits<float>::infinity();

struct Row
{
    std::string subject;       ///< the class or the plugin
    std::string input;         ///< what the user does, as the README shows it
    std::string message;       ///< a fragment of the one message they see
    std::string safe;          ///< the safe result, in words
    std::function<bool()> run; ///< does it; true when the result is the safe one
};

osg::ref_ptr<osg::Vec3Array> sphereVertices(MorphGeometry& m)
{
    return static_cast<osg::Vec3Array*>(m.getVertexArray());
}

osg::ref_ptr<MorphGeometry> triangleMorph()
{
    osg::ref_ptr<MorphGeometry> m = new MorphGeometry;
    osg::ref_ptr<osg::Vec3Array> v = new osg::Vec3Array;
    v->push_back(osg::Vec3(0, 0, 0));
    v->push_back(osg::Vec3(1, 0, 0));
    v->push_back(osg::Vec3(0, 1, 0));
    m->setVertexArray(v.get());
    osg::ref_ptr<osg::Vec3Array> n = new osg::Vec3Array(3);
    for (osg::Vec3& x : *n) x = osg::Vec3(0, 0, 1);
    m->setNormalArray(n.get(), osg::Array::BIND_PER_VERTEX);
    m->addPrimitiveSet(new osg::DrawArrays(GL_TRIANGLES, 0, 3));
    return m;
}

osg::ref_ptr<osg::Vec3Array> filled(unsigned int count, const osg::Vec3& value)
{
    osg::ref_ptr<osg::Vec3Array> a = new osg::Vec3Array;
    a->resize(count, value);
    return a;
}

std::string header()
{
    return "#Ascii Scene\n#Version 161\n#Generator OpenSceneGraph 3.6.5\n";
}

template <class T> osg::ref_ptr<T> readAs(const std::string& className, const std::string& body)
{
    osg::ref_ptr<osg::Node> node = osgShaderFX::test::readNodeFromString(
        header() + "osgShaderFX::" + className + " {\n  UniqueID 1\n" + body + "\n}\n", "Ascii");
    return dynamic_cast<T*>(node.get());
}

const char* const kMorphBody = "  PrimitiveSetList 1 {\n osg::DrawArrays {\n UniqueID 2\n Mode TRIANGLES\n First 0\n"
                               " Count 3\n }\n }\n  VertexArray TRUE {\n osg::Vec3Array {\n UniqueID 3\n"
                               " Binding BIND_PER_VERTEX\n vector 3 {\n 0 0 0\n 1 0 0\n 0 1 0\n }\n }\n }\n";

std::vector<Row> rows()
{
    using Effect = AnisotropicEffect;
    using Field = GrassField;
    std::vector<Row> r;
    // --- AnisotropicEffect, C++: a bad value of each property its table makes a setter for, then the rest ---
    for (const test::BadValueRow& bad : test::badValuesOf<AnisotropicEffect>())
        r.push_back({"AnisotropicEffect", bad.input, bad.message, bad.safe, bad.run});
    r.push_back({"AnisotropicEffect", "`setProceduralAxis(0, 0, 0)`", "ProceduralAxis", "keeps (0, 0, 1)", [] {
                     osg::ref_ptr<Effect> e = new Effect;
                     e->setProceduralAxis(osg::Vec3());
                     return e->getProceduralAxis() == osg::Vec3(0, 0, 1);
                 }});
    r.push_back({"AnisotropicEffect", "`setTangentAttributeIndex(2)` (gl_Normal's slot)", "TangentAttributeIndex",
                 "keeps 6", [] {
                     osg::ref_ptr<Effect> e = new Effect;
                     e->setTangentAttributeIndex(2);
                     return e->getTangentAttributeIndex() == 6;
                 }});
    r.push_back({"AnisotropicEffect", "`setHairShiftMap(new osg::Image)` (no pixels)",
                 "HairShiftMap '' holds no pixels", "no map (the image freed)", [] {
                     osg::ref_ptr<Effect> e = new Effect;
                     e->setHairShiftMap(new osg::Image);
                     return e->getHairShiftMap() == nullptr;
                 }});
    r.push_back({"AnisotropicEffect", "`setAnisotropyTexture(new osg::Image)` (no pixels)",
                 "AnisotropyTexture '' holds no pixels", "no texture: the tangent's direction (the image freed)", [] {
                     osg::ref_ptr<Effect> e = new Effect;
                     e->setAnisotropyTexture(new osg::Image);
                     return e->getAnisotropyTexture() == nullptr;
                 }});
    r.push_back({"AnisotropicEffect", "`addLight(nullptr)`", "addLight(null) ignored", "no light", [] {
                     osg::ref_ptr<Effect> e = new Effect;
                     e->addLight(nullptr);
                     return e->getNumLights() == 0;
                 }});
    r.push_back({"AnisotropicEffect", "`addLight(new osg::Light(8))`", "light number 8 is outside 0..7",
                 "ignored (and freed)", [] {
                     osg::ref_ptr<Effect> e = new Effect;
                     e->addLight(new osg::Light(8));
                     return e->getNumLights() == 0;
                 }});
    r.push_back({"AnisotropicEffect", "a ninth `addLight`", "at most 8 lights", "eight lights", [] {
                     osg::ref_ptr<Effect> e = new Effect;
                     for (int i = 0; i < 9; ++i) e->addLight(new osg::Light(i % 8));
                     return e->getNumLights() == 8;
                 }});
    r.push_back(
        {"AnisotropicEffect", "`addChild(effect itself)`", "refused: the node is the effect itself", "no child", [] {
             osg::ref_ptr<Effect> e = new Effect;
             return !e->addChild(e.get()) && e->getNumChildren() == 0;
         }});
    r.push_back({"AnisotropicEffect", "`addChild` of a group that holds the effect",
                 "refused: the node is the effect itself or holds it", "no child", [] {
                     osg::ref_ptr<Effect> e = new Effect;
                     osg::ref_ptr<osg::Group> parent = new osg::Group;
                     parent->addChild(e.get());
                     return !e->addChild(parent.get()) && e->getNumChildren() == 0;
                 }});
    r.push_back({"AnisotropicEffect", "a cycle closed below it with `osg::Group::addChild`",
                 "reached again from below itself", "traversed once, empty bound there", [] {
                     osg::ref_ptr<Effect> e = new Effect;
                     osg::ref_ptr<osg::Group> inner = new osg::Group;
                     e->addChild(inner.get());
                     inner->addChild(e.get());
                     osg::NodeVisitor all(osg::NodeVisitor::TRAVERSE_ALL_CHILDREN);
                     e->accept(all);
                     inner->removeChild(e.get());
                     return true;
                 }});
    // --- AnisotropicEffect, file ---
    r.push_back({"AnisotropicEffect file", "`Exponent abc`", "property Exponent: 'abc' is not a valid value",
                 "keeps 32",
                 [] { return readAs<Effect>("AnisotropicEffect", "Exponent abc")->getExponent() == 32.0f; }});
    r.push_back({"AnisotropicEffect file", "`Exponent 1e39`", "property Exponent: '1e39' is out of range", "keeps 32",
                 [] { return readAs<Effect>("AnisotropicEffect", "Exponent 1e39")->getExponent() == 32.0f; }});
    r.push_back({"AnisotropicEffect file", "`TableResolution 3e9`",
                 "property TableResolution: '3e9' is not a valid value", "keeps 256", [] {
                     return readAs<Effect>("AnisotropicEffect", "TableResolution 3e9")->getTableResolution() == 256;
                 }});
    r.push_back({"AnisotropicEffect file", "`TableResolution 3000000000`",
                 "'3000000000' is outside -2147483648..2147483647", "keeps 256", [] {
                     return readAs<Effect>("AnisotropicEffect", "TableResolution 3000000000")->getTableResolution() ==
                            256;
                 }});
    r.push_back({"AnisotropicEffect file", "a group among its children that names its own UniqueID again",
                 "holds itself or a group above it; that child is removed", "the group without it", [] {
                     osg::ref_ptr<Effect> e = readAs<Effect>(
                         "AnisotropicEffect",
                         "Children 1 {\n osg::Group {\n UniqueID 2\n Children 2 {\n osg::Group {\n UniqueID 2\n }\n"
                         " osg::Geode {\n UniqueID 3\n }\n }\n }\n }");
                     osg::Group* group = e->getNumChildren() == 1 ? e->getChild(0)->asGroup() : nullptr;
                     return group && group->getNumChildren() == 1 && group->getChild(0)->asGeode();
                 }});
    r.push_back({"AnisotropicEffect file", "`Evaluation SHINY`", "property Evaluation: 'SHINY'", "ANALYTIC", [] {
                     return readAs<Effect>("AnisotropicEffect", "Evaluation SHINY")->getEvaluation() ==
                            Effect::ANALYTIC;
                 }});
    r.push_back(
        {"AnisotropicEffect file", "`DiffuseColor 1 x 0 1`", "property DiffuseColor: 'x'", "keeps the colour", [] {
             return readAs<Effect>("AnisotropicEffect", "DiffuseColor 1 x 0 1")->getDiffuseColor() ==
                    osg::Vec4(0.55f, 0.1f, 0.1f, 1.0f);
         }});
    r.push_back({"AnisotropicEffect file", "`Lights 4000000000 { }`", "4000000000 lights is absurd", "no light",
                 [] { return readAs<Effect>("AnisotropicEffect", "Lights 4000000000 {\n }")->getNumLights() == 0; }});
    r.push_back({"AnisotropicEffect file", "`LookupImage` naming a missing file", "property LookupImage",
                 "the generated table", [] {
                     osg::ref_ptr<Effect> e = readAs<Effect>(
                         "AnisotropicEffect", "Evaluation LOOKUP_TEXTURE\n LookupImage TRUE {\n UniqueID 2\n FileName "
                                              "\"no_such_table.png\"\n WriteHint 0 2\n }");
                     return e->getLookupImage() == nullptr;
                 }});
    r.push_back({"AnisotropicEffect file", "a child aliasing the effect's own UniqueID",
                 "refused: the node is the effect itself", "no child", [] {
                     osg::ref_ptr<Effect> e = readAs<Effect>(
                         "AnisotropicEffect", "Children 1 {\n osgShaderFX::AnisotropicEffect {\n UniqueID 1\n }\n }");
                     return e->getNumChildren() == 0;
                 }});
    // --- MorphGeometry, C++ ---
    r.push_back({"MorphGeometry", "`addTarget` with 2 positions for 3 vertices", "2 positions for 3 vertices",
                 "refused (-1)", [] {
                     osg::ref_ptr<MorphGeometry> m = triangleMorph();
                     return m->addTarget(filled(2, osg::Vec3()).get()) == -1 && m->getNumTargets() == 0;
                 }});
    r.push_back({"MorphGeometry", "`addTarget` with a NaN coordinate", "it has NaN or infinite coordinates",
                 "refused (-1)", [] {
                     osg::ref_ptr<MorphGeometry> m = triangleMorph();
                     return m->addTarget(filled(3, osg::Vec3(kNaN, 0, 0)).get()) == -1;
                 }});
    r.push_back({"MorphGeometry", "`addTarget(nullptr)`", "0 positions for 3 vertices", "refused (-1)", [] {
                     osg::ref_ptr<MorphGeometry> m = triangleMorph();
                     return m->addTarget(nullptr) == -1;
                 }});
    r.push_back({"MorphGeometry", "`addTarget` on a geometry without vertices", "no Vec3Array vertices to morph",
                 "refused (-1)", [] {
                     osg::ref_ptr<MorphGeometry> m = new MorphGeometry;
                     return m->addTarget(filled(3, osg::Vec3()).get()) == -1;
                 }});
    r.push_back({"MorphGeometry", "a 33rd `addTarget`", "at most 32 targets", "32 targets", [] {
                     osg::ref_ptr<MorphGeometry> m = triangleMorph();
                     for (int i = 0; i < 33; ++i) m->addTarget(filled(3, osg::Vec3(0, 0, 0.01f * i)).get());
                     return m->getNumTargets() == 32;
                 }});
    r.push_back({"MorphGeometry", "`addTarget` with 2 normals for 3 vertices", "2 normals for 3 vertices",
                 "the target without normals", [] {
                     osg::ref_ptr<MorphGeometry> m = triangleMorph();
                     return m->addTarget(filled(3, osg::Vec3()).get(), filled(2, osg::Vec3()).get()) == 0 &&
                            m->getTargetNormalDisplacements(0) == nullptr;
                 }});
    r.push_back(
        {"MorphGeometry", "`addTarget` with coordinates of 1e18", "coordinates beyond 1e+15", "refused (-1)", [] {
             osg::ref_ptr<MorphGeometry> m = triangleMorph();
             return m->addTarget(filled(3, osg::Vec3(1e18f, 0, 0)).get()) == -1;
         }});
    r.push_back(
        {"MorphGeometry", "`addTarget(..., weight NaN)`", "weight nan is not a number; using 0", "weight 0", [] {
             osg::ref_ptr<MorphGeometry> m = triangleMorph();
             return m->addTarget(filled(3, osg::Vec3(0, 0, 1)).get(), nullptr, MorphGeometry::RELATIVE, kNaN) == 0 &&
                    m->getWeight(0) == 0.0f;
         }});
    r.push_back({"MorphGeometry", "`addTarget(..., weight 1e30)` with weights outside [0, 1] allowed",
                 "would move vertices beyond", "weight 0", [] {
                     osg::ref_ptr<MorphGeometry> m = triangleMorph();
                     m->setAllowWeightsOutsideUnitRange(true);
                     m->addTarget(filled(3, osg::Vec3(0, 0, 1)).get(), nullptr, MorphGeometry::RELATIVE, 1e30f);
                     return m->getWeight(0) == 0.0f && std::isfinite(m->getBoundingBox().radius());
                 }});
    // --- MorphGeometry, C++: a bad value of each property its table makes a setter for, then the rest ---
    for (const test::BadValueRow& bad : test::badValuesOf<MorphGeometry>())
        r.push_back({"MorphGeometry", bad.input, bad.message, bad.safe, bad.run});
    r.push_back({"MorphGeometry", "`setWeight(0, NaN)`", "rejected; keeping", "keeps the weight", [] {
                     osg::ref_ptr<MorphGeometry> m = triangleMorph();
                     m->addTarget(filled(3, osg::Vec3(0, 0, 1)).get(), nullptr, MorphGeometry::RELATIVE, 0.5f);
                     m->setWeight(0, kNaN);
                     return m->getWeight(0) == 0.5f;
                 }});
    r.push_back({"MorphGeometry", "`setWeight(0, infinity)` with weights outside [0, 1] allowed", "rejected; keeping",
                 "keeps the weight", [] {
                     osg::ref_ptr<MorphGeometry> m = triangleMorph();
                     m->setAllowWeightsOutsideUnitRange(true);
                     m->addTarget(filled(3, osg::Vec3(0, 0, 1)).get(), nullptr, MorphGeometry::RELATIVE, 0.5f);
                     m->setWeight(0, kInf);
                     return m->getWeight(0) == 0.5f;
                 }});
    r.push_back(
        {"MorphGeometry", "`setWeight(5, 1)` without a target 5", "no target 5 to weight", "nothing changes", [] {
             osg::ref_ptr<MorphGeometry> m = triangleMorph();
             m->setWeight(5, 1.0f);
             return m->getNumTargets() == 0;
         }});
    r.push_back(
        {"MorphGeometry", "`setPeriod(1e-320)`", "must be a number of seconds of at least 1e-06", "keeps 4 s", [] {
             osg::ref_ptr<MorphGeometry> m = triangleMorph();
             m->setPeriod(1e-320);
             return m->getPeriod() == 4.0;
         }});
    r.push_back({"MorphGeometry", "`setPeriod(-1)`", "Period -1 must be a number of seconds", "keeps 4 s", [] {
                     osg::ref_ptr<MorphGeometry> m = triangleMorph();
                     m->setPeriod(-1.0);
                     return m->getPeriod() == 4.0;
                 }});
    r.push_back({"MorphGeometry", "the base vertex array shrunk after `addTarget`", "and is dropped",
                 "the targets dropped, the base drawn", [] {
                     osg::ref_ptr<MorphGeometry> m = triangleMorph();
                     m->addTarget(filled(3, osg::Vec3(0, 0, 1)).get(), nullptr, MorphGeometry::RELATIVE, 1.0f);
                     sphereVertices(*m)->resize(2);
                     m->getMorphStateSet();
                     return m->getNumTargets() == 0;
                 }});
    r.push_back({"MorphGeometry", "the base vertex array replaced by a longer one", "and is dropped",
                 "the targets dropped, the base drawn", [] {
                     osg::ref_ptr<MorphGeometry> m = triangleMorph();
                     m->addTarget(filled(3, osg::Vec3(0, 0, 1)).get(), nullptr, MorphGeometry::RELATIVE, 1.0f);
                     m->setVertexArray(filled(9, osg::Vec3()).get());
                     m->getMorphStateSet();
                     return m->getNumTargets() == 0;
                 }});
    r.push_back({"MorphGeometry", "`addLight(new osg::Light(100))`", "light number 100 is outside 0..7",
                 "ignored (and freed)", [] {
                     osg::ref_ptr<MorphGeometry> m = triangleMorph();
                     m->addLight(new osg::Light(100));
                     return m->getNumLights() == 0;
                 }});
    // --- MorphGeometry, file ---
    r.push_back(
        {"MorphGeometry file", "`Period 1e-305`", "must be a number of seconds of at least 1e-06", "keeps 4 s", [] {
             return readAs<MorphGeometry>("MorphGeometry", std::string(kMorphBody) + "Period 1e-305")->getPeriod() ==
                    4.0;
         }});
    r.push_back(
        {"MorphGeometry file", "`Period abc`", "property Period: 'abc' is not a valid value", "keeps 4 s", [] {
             return readAs<MorphGeometry>("MorphGeometry", std::string(kMorphBody) + "Period abc")->getPeriod() == 4.0;
         }});
    r.push_back({"MorphGeometry file", "`WeightMode WOBBLY`", "property WeightMode: 'WOBBLY'", "STATIC", [] {
                     return readAs<MorphGeometry>("MorphGeometry", std::string(kMorphBody) + "WeightMode WOBBLY")
                                ->getWeightMode() == MorphGeometry::STATIC;
                 }});
    r.push_back({"MorphGeometry file", "`Targets 5000 { }`", "5000 targets is absurd", "no target", [] {
                     return readAs<MorphGeometry>("MorphGeometry", std::string(kMorphBody) + "Targets 5000 {\n }")
                                ->getNumTargets() == 0;
                 }});
    r.push_back({"MorphGeometry file", "a target's `Name \"` whose closing quote is missing",
                 "its closing quote is missing", "the file read no further: the base drawn", [] {
                     osg::ref_ptr<MorphGeometry> m = readAs<MorphGeometry>(
                         "MorphGeometry", std::string(kMorphBody) + "Targets 1 {\n Target {\n Name \"t\n Weight 1");
                     return m.valid() && m->getNumTargets() == 0;
                 }});
    r.push_back({"MorphGeometry file", "a target of 2 displacements for 3 vertices", "2 positions for 3 vertices",
                 "the target dropped", [] {
                     return readAs<MorphGeometry>(
                                "MorphGeometry",
                                std::string(kMorphBody) +
                                    "Targets 1 {\n Target {\n Name \"t\"\n Weight 1\n Displacements osg::Vec3Array {\n"
                                    " UniqueID 9\n Binding BIND_PER_VERTEX\n vector 2 {\n 0 0 1\n 0 0 1\n }\n }\n"
                                    " Normals FALSE\n }\n }")
                                ->getNumTargets() == 0;
                 }});
    // --- GrassField, C++ ---
    // --- GrassField, C++: a bad value of each property its table makes a setter for, then the rest ---
    for (const test::BadValueRow& bad : test::badValuesOf<GrassField>())
        r.push_back({"GrassField", bad.input, bad.message, bad.safe, bad.run});
    r.push_back({"GrassField", "`setCount(4000000000)`", "refused: the limit is 16777216 objects", "keeps 2000", [] {
                     osg::ref_ptr<Field> f = new Field;
                     f->setCount(4000000000u);
                     return f->getCount() == 2000;
                 }});
    r.push_back({"GrassField", "`setAreaMax(1e30, 10)`", "must be finite and within +-1e6 m", "keeps (10, 10)", [] {
                     osg::ref_ptr<Field> f = new Field;
                     f->setAreaMax(osg::Vec2(1e30f, 10.0f));
                     return f->getAreaMax() == osg::Vec2(10.0f, 10.0f);
                 }});
    r.push_back({"GrassField", "`setGroundHeight(NaN)`", "GroundHeight nan must be finite", "keeps 0", [] {
                     osg::ref_ptr<Field> f = new Field;
                     f->setGroundHeight(kNaN);
                     return f->getGroundHeight() == 0.0f;
                 }});
    r.push_back({"GrassField", "`setGroundHeight(1e30)`", "GroundHeight 1e+30 must be finite and within +-1e6 m",
                 "keeps 0", [] {
                     osg::ref_ptr<Field> f = new Field;
                     f->setGroundHeight(1e30f);
                     return f->getGroundHeight() == 0.0f;
                 }});
    r.push_back({"GrassField", "`setWidthRange(5, 1)`", "must satisfy 0 <= min <= max", "(5, 5)", [] {
                     osg::ref_ptr<Field> f = new Field;
                     f->setWidthRange(osg::Vec2(5.0f, 1.0f));
                     return f->getWidthRange().x() <= f->getWidthRange().y();
                 }});
    r.push_back(
        {"GrassField", "`setWindDirection(0, 0)`", "WindDirection must be finite and non-zero", "keeps (1, 0.3)", [] {
             osg::ref_ptr<Field> f = new Field;
             f->setWindDirection(osg::Vec2());
             return f->getWindDirection() == osg::Vec2(1.0f, 0.3f);
         }});
    r.push_back({"GrassField", "a wave of wavelength 1e-40 m", "needs finite values", "the wave dropped", [] {
                     osg::ref_ptr<Field> f = new Field;
                     Field::Wave w;
                     w.wavelength = 1e-40f;
                     f->setWaves({w});
                     return f->getWaves().empty();
                 }});
    r.push_back({"GrassField", "a wave of frequency 1e30 Hz", "a frequency of 0..1000 Hz", "the wave dropped", [] {
                     osg::ref_ptr<Field> f = new Field;
                     Field::Wave w;
                     w.frequency = 1e30f;
                     f->setWaves({w});
                     return f->getWaves().empty();
                 }});
    r.push_back({"GrassField", "nine waves", "holds at most 8 waves", "the first eight", [] {
                     osg::ref_ptr<Field> f = new Field;
                     f->setWaves(std::vector<Field::Wave>(9));
                     return f->getWaves().size() == 8;
                 }});
    auto ball = [](float x, float radius) {
        Field::Obstacle o;
        o.start = o.end = osg::Vec3(x, 0.0f, 0.5f);
        o.radius = radius;
        return o;
    };
    auto densityImage = [](int s, int t, int r, GLenum format) {
        osg::ref_ptr<osg::Image> image = new osg::Image;
        image->allocateImage(s, t, r, format, GL_UNSIGNED_BYTE);
        return image;
    };
    r.push_back({"GrassField", "`setDensityImage(new osg::Image)` (no pixels)", "DensityImage '' has no pixels",
                 "no density image (the image freed)", [] {
                     osg::ref_ptr<Field> f = new Field;
                     f->setDensityImage(new osg::Image);
                     return f->getDensityImage() == nullptr;
                 }});
    r.push_back({"GrassField", "a density image of 5000 x 2 texels", "is 5000x2, beyond 4096 texels a side",
                 "keeps the previous one", [densityImage] {
                     osg::ref_ptr<Field> f = new Field;
                     f->setDensityImage(densityImage(5000, 2, 1, GL_LUMINANCE).get());
                     return f->getDensityImage() == nullptr;
                 }});
    r.push_back({"GrassField", "a 3D density image", "is 3D (depth 4)", "keeps the previous one", [densityImage] {
                     osg::ref_ptr<Field> f = new Field;
                     f->setDensityImage(densityImage(4, 4, 4, GL_LUMINANCE).get());
                     return f->getDensityImage() == nullptr;
                 }});
    r.push_back(
        {"GrassField", "a compressed (DXT1) density image", "is compressed", "keeps the previous one", [densityImage] {
             osg::ref_ptr<Field> f = new Field;
             f->setDensityImage(densityImage(4, 4, 1, GL_COMPRESSED_RGB_S3TC_DXT1_EXT).get());
             return f->getDensityImage() == nullptr;
         }});
    r.push_back({"GrassField", "an area of 10⁷ m (`setAreaMin(-5e6, -5e6)`, `setAreaMax(5e6, 5e6)`)",
                 "must be finite and within +-1e6 m", "keeps (-10, -10)..(10, 10)", [] {
                     osg::ref_ptr<Field> f = new Field;
                     f->setAreaMin(osg::Vec2(-5e6f, -5e6f));
                     f->setAreaMax(osg::Vec2(5e6f, 5e6f));
                     return f->getAreaMin() == osg::Vec2(-10, -10) && f->getAreaMax() == osg::Vec2(10, 10);
                 }});
    r.push_back({"GrassField", "`setMemoryBudget(1)` at 50 blades per m² in pages of 32 m",
                 "1 MiB holds no page of 51200 blades", "no blades drawn", [] {
                     osg::ref_ptr<Field> f = new Field;
                     f->setAreaMin(osg::Vec2(-5000.0f, -5000.0f));
                     f->setAreaMax(osg::Vec2(5000.0f, 5000.0f));
                     f->setDensity(50.0f);
                     f->setMemoryBudget(1.0f);
                     return f->isPaged() && f->getPageBudget() == 0 && f->getNumPages() == 0;
                 }});
    r.push_back({"GrassField", "an obstacle with a NaN coordinate", "obstacle 0 (start nan", "dropped: the others kept",
                 [ball] {
                     osg::ref_ptr<Field> f = new Field;
                     f->setObstacles({ball(std::nanf(""), 0.5f), ball(1.0f, 0.5f)});
                     return f->getObstacles().size() == 1 && f->getObstacles()[0].start.x() == 1.0f;
                 }});
    r.push_back({"GrassField", "an obstacle of radius 0",
                 "needs finite coordinates within 1e7 m and a radius in (0, 1e6]", "dropped", [ball] {
                     osg::ref_ptr<Field> f = new Field;
                     f->setObstacles({ball(1.0f, 0.0f)});
                     return f->getObstacles().empty();
                 }});
    r.push_back({"GrassField", "seventeen obstacles", "holds at most 16 obstacles", "the first sixteen", [ball] {
                     osg::ref_ptr<Field> f = new Field;
                     f->setObstacles(std::vector<Field::Obstacle>(17, ball(0.0f, 0.5f)));
                     return f->getObstacles().size() == 16;
                 }});
    r.push_back({"GrassField", "`setObstacle(3, ...)` of a field with one", "setObstacle(3): the field has 1 obstacles",
                 "ignored", [ball] {
                     osg::ref_ptr<Field> f = new Field;
                     f->setObstacles({ball(1.0f, 0.5f)});
                     f->setObstacle(3, ball(2.0f, 0.5f));
                     return f->getObstacles().size() == 1 && f->getObstacles()[0].start.x() == 1.0f;
                 }});
    r.push_back({"GrassField", "`setObstacle(0, ...)` with a radius of 1e30", "the obstacle stays where it was",
                 "the obstacle stays", [ball] {
                     osg::ref_ptr<Field> f = new Field;
                     f->setObstacles({ball(1.0f, 0.5f)});
                     f->setObstacle(0, ball(2.0f, 1e30f));
                     return f->getObstacles()[0].start.x() == 1.0f && f->getObstacles()[0].radius == 0.5f;
                 }});
    r.push_back({"GrassField", "`setTaylorOrder(4)`", "TaylorOrder 4 must be odd, 1..15; using 5", "5", [] {
                     osg::ref_ptr<Field> f = new Field;
                     f->setTaylorOrder(4);
                     return f->getTaylorOrder() == 5;
                 }});
    r.push_back({"GrassField", "`setFadeRange(5, 1)`", "FadeRange must satisfy 0 <= start <= end", "no fading", [] {
                     osg::ref_ptr<Field> f = new Field;
                     f->setFadeRange(osg::Vec2(5.0f, 1.0f));
                     return f->getFadeRange() == osg::Vec2();
                 }});
    r.push_back(
        {"GrassField", "`setGroundNode(field itself)`", "is the field itself or holds it", "no ground node", [] {
             osg::ref_ptr<Field> f = new Field;
             f->setGroundNode(f.get());
             return f->getGroundNode() == nullptr;
         }});
    r.push_back({"GrassField", "`setGroundNode` of a group that holds the field", "is the field itself or holds it",
                 "no ground node", [] {
                     osg::ref_ptr<Field> f = new Field;
                     osg::ref_ptr<osg::Group> parent = new osg::Group;
                     parent->addChild(f.get());
                     f->setGroundNode(parent.get());
                     return f->getGroundNode() == nullptr;
                 }});
    r.push_back(
        {"GrassField", "`setGrassImage` of an RGBA8 image without data", "has no pixels", "the procedural blades", [] {
             osg::ref_ptr<Field> f = new Field;
             osg::ref_ptr<osg::Image> empty = new osg::Image;
             empty->setImage(64, 64, 1, GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE, nullptr, osg::Image::NO_DELETE);
             f->setGrassImage(empty.get());
             return f->getGrassImage() == nullptr;
         }});
    // --- GrassField, file ---
    r.push_back({"GrassField file", "`Count lots`", "property Count: 'lots' is not a valid value", "keeps 2000",
                 [] { return readAs<Field>("GrassField", "Count lots")->getCount() == 2000; }});
    r.push_back({"GrassField file", "`Count 4294967296`", "'4294967296' is outside 0..4294967295", "keeps 2000",
                 [] { return readAs<Field>("GrassField", "Count 4294967296")->getCount() == 2000; }});
    r.push_back({"GrassField file", "`Count -1`", "'-1' is outside 0..4294967295", "keeps 2000",
                 [] { return readAs<Field>("GrassField", "Count -1")->getCount() == 2000; }});
    r.push_back({"GrassField file", "`Count 99999999999`", "'99999999999' is outside 0..4294967295", "keeps 2000",
                 [] { return readAs<Field>("GrassField", "Count 99999999999")->getCount() == 2000; }});
    r.push_back({"GrassField file", "`Seed -5`", "'-5' is outside 0..4294967295", "keeps 1",
                 [] { return readAs<Field>("GrassField", "Seed -5")->getSeed() == 1u; }});
    r.push_back({"GrassField file", "`WindStrength nan`", "WindStrength", "the default, 1",
                 [] { return readAs<Field>("GrassField", "WindStrength nan")->getWindStrength() == 1.0f; }});
    r.push_back({"GrassField file", "`Waves 4000000000 { }`", "4000000000 waves is absurd", "the default waves",
                 [] { return readAs<Field>("GrassField", "Waves 4000000000 {\n }")->getWaves().size() == 2; }});
    r.push_back({"GrassField file", "`Obstacles 4000000000 { }`", "4000000000 obstacles is absurd", "none",
                 [] { return readAs<Field>("GrassField", "Obstacles 4000000000 {\n }")->getObstacles().empty(); }});
    r.push_back({"GrassField file", "`Obstacles 1 { 0 0 x 0 0 1 0.5 }`", "property Obstacles", "none", [] {
                     return readAs<Field>("GrassField", "Obstacles 1 {\n 0 0 x 0 0 1 0.5\n }")->getObstacles().empty();
                 }});
    // An inline image as OSG writes it, up to its Data count (tests/unit/SerializerImageTest.cpp: .osgb).
    const std::string image = " ClassName osg::Image\n UniqueID 2\n FileName \"\"\n WriteHint 0 0\n Origin 0\n"
                              " Size 2 1 1\n InternalTextureFormat 6409\n PixelFormat 6409\n DataType 5121\n"
                              " Packing 1\n AllocationMode 1\n Data ";
    r.push_back({"GrassField file", "an inline `DensityImage` of `Data 0 { }`, then `SlopeLimit 30`",
                 "its Data count is 0", "the file read no further: no density image, `SlopeLimit` 60", [image] {
                     osg::ref_ptr<Field> f =
                         readAs<Field>("GrassField", " DensityImage" + image + "0 {\n }\n SlopeLimit 30\n");
                     return f.valid() && f->getDensityImage() == nullptr && f->getSlopeLimit() == 60.0f;
                 }});
    r.push_back(
        {"GrassField file", "an inline `DensityImage` of `Data 99999999 {` in a file of some 400 bytes",
         "its Data count 99999999 is more than the file holds", "the file read no further: no density image", [image] {
             osg::ref_ptr<Field> f = readAs<Field>("GrassField", " DensityImage" + image + "99999999 {\n \"AAA=\" }\n");
             return f.valid() && f->getDensityImage() == nullptr;
         }});
    r.push_back({"GrassField file", "an inline `GrassImage` whose data string's closing quote is missing",
                 "its data string's closing quote is missing", "the file read no further: the procedural grass",
                 [image] {
                     osg::ref_ptr<Field> f = readAs<Field>("GrassField", " GrassImage" + image + "1 {\n \"AAA=");
                     return f.valid() && f->getGrassImage() == nullptr;
                 }});
    r.push_back({"GrassField file", "a `GrassImage` whose `FileName \"` closing quote is missing",
                 "its file name's closing quote is missing", "the file read no further: the procedural grass", [] {
                     osg::ref_ptr<Field> f = readAs<Field>(
                         "GrassField", " GrassImage ClassName osg::Image\n UniqueID 2\n FileName \"grass.png");
                     return f.valid() && f->getGrassImage() == nullptr;
                 }});
    r.push_back({"GrassField file", "`SineMethod WOBBLY`", "property SineMethod: 'WOBBLY'", "POLYNOMIAL", [] {
                     return readAs<Field>("GrassField", "SineMethod WOBBLY")->getSineMethod() == Field::POLYNOMIAL;
                 }});
    r.push_back({"GrassField file", "`AreaMax 1e30 1`", "AreaMax (1e+30, 1) must be finite and within +-1e6 m",
                 "keeps (10, 10)",
                 [] { return readAs<Field>("GrassField", "AreaMax 1e30 1")->getAreaMax() == osg::Vec2(10, 10); }});
    r.push_back({"GrassField file", "`GroundNode` naming the field's own UniqueID", "is the field itself or holds it",
                 "no ground node", [] {
                     return readAs<Field>("GrassField", "GroundNode {\n osgShaderFX::GrassField {\n UniqueID 1\n }\n }")
                                ->getGroundNode() == nullptr;
                 }});
    // --- Object-valued properties whose UniqueID names an object of another type read before them: the
    // object itself (UniqueID 1), its own StateSet (5), or a morph's primitive set (2). OSG hands such an
    // object back unchecked; each reader checks its type.
    const std::string stateSet = "  StateSet TRUE {\n osg::StateSet {\n UniqueID 5\n }\n }\n";
    auto aliasedImage = [](const char* cls, const char* property) {
        return [=] {
            osg::ref_ptr<osg::Node> n =
                readAs<osg::Node>(cls, std::string(property) + " ClassName osg::Image UniqueID 1");
            if (Effect* e = dynamic_cast<Effect*>(n.get()))
                return !e->getLookupImage() && !e->getTangentMap() && !e->getDiffuseMap() && !e->getSpecularMap() &&
                       !e->getHairShiftMap() && !e->getAnisotropyTexture();
            Field* f = dynamic_cast<Field*>(n.get());
            return f && !f->getGrassImage();
        };
    };
    const std::pair<const char*, const char*> maps[] = {
        {"LookupImage", "`LookupImage` naming the effect's own UniqueID"},
        {"TangentMap", "`TangentMap` likewise"},
        {"DiffuseMap", "`DiffuseMap` likewise"},
        {"SpecularMap", "`SpecularMap` likewise"},
        {"HairShiftMap", "`HairShiftMap` likewise"},
        {"AnisotropyTexture", "`AnisotropyTexture` likewise"}};
    for (const auto& map : maps)
        r.push_back({"AnisotropicEffect file", map.second, "names an osgShaderFX::AnisotropicEffect here, not an image",
                     "no image", aliasedImage("AnisotropicEffect", map.first)});
    r.push_back({"AnisotropicEffect file", "a `Lights` entry naming a StateSet's UniqueID",
                 "entry 0 is an osg::StateSet, not an osg::Light", "no light", [=] {
                     return readAs<Effect>("AnisotropicEffect", stateSet +
                                                                    "Lights 1 {\n Light osg::Light {\n UniqueID 5\n }\n"
                                                                    " EyeSpace FALSE\n }")
                                ->getNumLights() == 0;
                 }});
    r.push_back({"MorphGeometry file", "a `Lights` entry naming the primitive set's UniqueID",
                 "entry 0 is an osg::DrawArrays, not an osg::Light", "no light", [] {
                     return readAs<MorphGeometry>("MorphGeometry", std::string(kMorphBody) +
                                                                       "Lights 1 {\n Light osg::Light {\n UniqueID 2\n"
                                                                       " }\n EyeSpace FALSE\n }")
                                ->getNumLights() == 0;
                 }});
    auto aliasedTarget = [](const std::string& displacements, const std::string& normals) {
        return [=] {
            const std::string target = "Targets 1 {\n Target {\n Name \"t\"\n Weight 1\n Displacements " +
                                       displacements + "\n Normals " + normals + "\n }\n }";
            osg::ref_ptr<MorphGeometry> m = readAs<MorphGeometry>("MorphGeometry", kMorphBody + target);
            return m.valid() && m->getNumTargets() == 0 && m->getVertexArray()->getNumElements() == 3;
        };
    };
    const char* const vec3 = "osg::Vec3Array {\n UniqueID 7\n Binding BIND_PER_VERTEX\n vector 3 {\n 0 0 1\n"
                             " 0 0 1\n 0 0 1\n }\n }";
    const char* const primitives = "osg::Vec3Array {\n UniqueID 2\n }";
    r.push_back({"MorphGeometry file", "a target's `Displacements` naming the primitive set's UniqueID",
                 "has no Vec3Array of displacements (the file names an osg::DrawArrays)", "the base shape",
                 aliasedTarget(primitives, "FALSE")});
    r.push_back({"MorphGeometry file", "a target's `Normals` naming the primitive set's UniqueID",
                 "holds no Vec3Array of them (the file names an osg::DrawArrays)", "the base shape",
                 aliasedTarget(vec3, std::string("TRUE ") + primitives)});
    r.push_back({"GrassField file", "`GrassImage` naming the field's own UniqueID",
                 "names an osgShaderFX::GrassField here, not an image", "the procedural blades",
                 aliasedImage("GrassField", "GrassImage")});
    r.push_back({"GrassField file", "`GroundNode` naming a StateSet's UniqueID",
                 "the file names an osg::StateSet here, not a node", "no ground node", [=] {
                     return readAs<Field>("GrassField", stateSet + "GroundNode {\n osg::Geode {\n UniqueID 5\n }\n }")
                                ->getGroundNode() == nullptr;
                 }});
    // The pseudo-loaders, on a sphere written by osgDB: each refuses and loads nothing.
    auto pseudo = [](const std::string& name, const std::string& options) {
        const std::string dir = std::string(OSGSHADERFX_TEST_OUTPUT_DIR) + "/catalogue";
        osgDB::makeDirectory(dir);
        osg::ref_ptr<osg::Geode> model = new osg::Geode;
        model->addDrawable(new osg::ShapeDrawable(new osg::Sphere(osg::Vec3(), 1.0f)));
        osgDB::writeNodeFile(*model, dir + "/model.osgt");
        osg::ref_ptr<osgDB::Options> o = new osgDB::Options(options);
        return !osgDB::readRefNodeFile(dir + "/" + name, o.get()).valid();
    };
    r.push_back({"pseudo-loader", "`model.osgt.aniso -O Shiny=1`", "unknown option Shiny", "nothing loaded",
                 [=] { return pseudo("model.osgt.aniso", "Shiny=1"); }});
    r.push_back({"pseudo-loader", "`model.osgt.aniso -O Exponent=abc`", "property Exponent: 'abc' is not a valid value",
                 "nothing loaded", [=] { return pseudo("model.osgt.aniso", "Exponent=abc"); }});
    r.push_back({"pseudo-loader", "`model.osgt.aniso -O Exponent=-3`", "did not take the value as given",
                 "nothing loaded", [=] { return pseudo("model.osgt.aniso", "Exponent=-3"); }});
    r.push_back({"pseudo-loader", "`model.osgt.aniso -O LookupImage=t.png`", "option LookupImage is not a single value",
                 "nothing loaded", [=] { return pseudo("model.osgt.aniso", "LookupImage=t.png"); }});
    r.push_back({"pseudo-loader", "`model.osgt.grass -O Count=99999999999`", "'99999999999' is outside 0..4294967295",
                 "nothing loaded", [=] { return pseudo("model.osgt.grass", "Count=99999999999"); }});
    r.push_back({"pseudo-loader", "`model.osgt.morph` without `Target`", "option Target=FILE", "nothing loaded",
                 [=] { return pseudo("model.osgt.morph", "Period=4"); }});
    r.push_back({"pseudo-loader", "`absent.osgt.aniso`", "the model", "nothing loaded",
                 [=] { return pseudo("absent.osgt.aniso", ""); }});
    return r;
}

} // namespace

TEST_CASE("the bad-input catalogue: every row gives its message and its safe result", "[catalogue]")
{
    const std::vector<Row> all = rows();
    CHECK(all.size() >= 60);
    for (const Row& row : all)
    {
        INFO(row.subject << ": " << row.input);
        NotifyCapture capture;
        bool safe = false;
        REQUIRE_NOTHROW(safe = row.run());
        INFO("notified: " << capture.text());
        CHECK(capture.contains(row.message));
        CHECK(capture.contains("osgShaderFX::"));
        CHECK(safe);
    }
}

TEST_CASE("the README's bad-input table is this catalogue", "[catalogue]")
{
    std::ifstream readme(OSGSHADERFX_SOURCE_DIR "/README.md");
    REQUIRE(readme);
    std::stringstream text;
    text << readme.rdbuf();
    for (const Row& row : rows())
    {
        const std::string line =
            std::string("| ") + row.subject + " | " + row.input + " | " + row.message + " | " + row.safe + " |";
        INFO(line);
        CHECK(text.str().find(line) != std::string::npos);
    }
}

// Prints the README's table: ./osgShaderFXUnitTests "[.catalogue]"
TEST_CASE("print the bad-input table for the README", "[.catalogue]")
{
    std::cout << "| Subject | Input | Message (a fragment) | Safe result |\n|---|---|---|---|\n";
    for (const Row& row : rows())
        std::cout << "| " << row.subject << " | " << row.input << " | " << row.message << " | " << row.safe << " |\n";
}
