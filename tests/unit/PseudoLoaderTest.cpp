/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * The pseudo-loaders MODEL.aniso, MODEL.grass and MODEL.morph, through osgDB::readNodeFile as osgviewer
 * calls it, on models these tests build with OSG's shapes and write with osgDB. Expected values come from
 * the options as written and from the shapes' closed forms (a box's faces, a flat top's height).
 */
#include "NotifyCapture.h"
#include "TestFiles.h"

// The strict read's record, shared by the serializer plugin and the pseudo-loaders (not installed).
#include "../../src/osgPlugins/serializers/StrictValues.h"

#include <osgShaderFX/AnisotropicEffect.h>
#include <osgShaderFX/GrassField.h>
#include <osgShaderFX/MorphGeometry.h>

#include <catch2/catch.hpp>

#include <osg/Geode>
#include <osg/Geometry>
#include <osg/ShapeDrawable>
#include <osgDB/FileUtils>
#include <osgDB/ReadFile>
#include <osgDB/Registry>
#include <osgDB/WriteFile>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

using osgShaderFX::AnisotropicEffect;
using osgShaderFX::GrassField;
using osgShaderFX::MorphGeometry;
using osgShaderFX::test::NotifyCapture;

namespace {

std::string outputDir()
{
    return osgShaderFX::test::outputDir("pseudoloader");
}

osg::ref_ptr<osg::Geode> shapeGeode(osg::Shape* shape)
{
    osg::ref_ptr<osg::TessellationHints> hints = new osg::TessellationHints;
    hints->setDetailRatio(1.0f);
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    geode->addDrawable(new osg::ShapeDrawable(shape, hints.get()));
    return geode;
}

/// The models, written once: a unit sphere, a box of half-size 0.8, a slab whose top is z = 2 over
/// x in [20, 30], y in [-5, 5].
std::string model(const std::string& name)
{
    const std::string path = outputDir() + "/" + name + ".osgt";
    if (osgDB::fileExists(path)) return path;
    osg::ref_ptr<osg::Geode> geode;
    if (name == "sphere") geode = shapeGeode(new osg::Sphere(osg::Vec3(), 1.0f));
    if (name == "box") geode = shapeGeode(new osg::Box(osg::Vec3(), 1.6f));
    if (name == "slab") geode = shapeGeode(new osg::Box(osg::Vec3(25, 0, 1.5f), 10.0f, 10.0f, 1.0f));
    REQUIRE(geode.valid());
    REQUIRE(osgDB::writeNodeFile(*geode, path));
    return path;
}

osg::ref_ptr<osg::Node> load(const std::string& file, const std::string& options)
{
    osg::ref_ptr<osgDB::Options> o = new osgDB::Options(options);
    return osgDB::readRefNodeFile(file, o.get());
}

/// The field MODEL.grass loads: the second child of a group whose first is the model.
GrassField* fieldOf(osg::Node* node)
{
    auto* group = dynamic_cast<osg::Group*>(node);
    REQUIRE(group != nullptr);
    REQUIRE(group->getNumChildren() == 2);
    auto* field = dynamic_cast<GrassField*>(group->getChild(1));
    REQUIRE(field != nullptr);
    return field;
}

/// The one morph MODEL.morph made of the sphere model's one geometry.
MorphGeometry* morphOf(osg::Node* node)
{
    auto* geode = dynamic_cast<osg::Geode*>(node);
    REQUIRE(geode != nullptr);
    REQUIRE(geode->getNumDrawables() == 1);
    auto* morph = dynamic_cast<MorphGeometry*>(geode->getDrawable(0));
    REQUIRE(morph != nullptr);
    return morph;
}

} // namespace

TEST_CASE("MODEL.aniso wraps the model in an AnisotropicEffect with the options as properties", "[PseudoLoader]")
{
    // Out of the serializer's order on purpose: it is the loader's job to read them in its order.
    osg::ref_ptr<osg::Node> node = load(model("sphere") + ".aniso", "Exponent=64 TangentSource=PROCEDURAL "
                                                                    "Evaluation=LOOKUP_TEXTURE "
                                                                    "DiffuseColor=1,0.5,0.25,1 Enabled=FALSE");
    auto* effect = dynamic_cast<AnisotropicEffect*>(node.get());
    REQUIRE(effect != nullptr);
    CHECK(effect->getEvaluation() == AnisotropicEffect::LOOKUP_TEXTURE);
    CHECK(effect->getExponent() == 64.0f);
    CHECK(effect->getTangentSource() == AnisotropicEffect::PROCEDURAL);
    CHECK(effect->getDiffuseColor() == osg::Vec4(1.0f, 0.5f, 0.25f, 1.0f));
    CHECK_FALSE(effect->getEnabled());
    // What was not given keeps the class's documented default.
    CHECK(effect->getTableResolution() == 256);
    REQUIRE(effect->getNumChildren() == 1);
    auto* geode = dynamic_cast<osg::Geode*>(effect->getChild(0));
    REQUIRE(geode != nullptr);
    REQUIRE(geode->getNumDrawables() == 1);
    CHECK(geode->getDrawable(0)->asGeometry() != nullptr);

    SECTION("the caller's options come back as they were given: the strict read writes into none")
    {
        osg::ref_ptr<osgDB::Options> given = new osgDB::Options("Exponent=64 DiffuseColor=1,0.5,0.25,1");
        given->setPluginStringData("mine", "1");
        REQUIRE(osgDB::readRefNodeFile(model("sphere") + ".aniso", given.get()).valid());
        CHECK(given->getOptionString() == "Exponent=64 DiffuseColor=1,0.5,0.25,1");
        CHECK(given->getPluginStringData("mine") == "1");
        for (const char* key :
             {"osgShaderFX.StrictValues", "osgShaderFX.read.Exponent", "osgShaderFX.read.DiffuseColor"})
            CHECK(given->getPluginStringData(key).empty());
        CHECK(given->getPluginData("osgShaderFX.ReadRecord") == nullptr);
    }

    SECTION("no options: the class's documented defaults")
    {
        osg::ref_ptr<osg::Node> plain = load(model("sphere") + ".aniso", "");
        auto* e = dynamic_cast<AnisotropicEffect*>(plain.get());
        REQUIRE(e != nullptr);
        CHECK(e->getEvaluation() == AnisotropicEffect::ANALYTIC);
        CHECK(e->getExponent() == 32.0f);
    }
}

TEST_CASE("a strict read counts what each property read into the lent record, never into the options", "[PseudoLoader]")
{
    // The section above cannot fail for this: the pseudo-loader reads with options of its own. Here the
    // serializer plugin reads with options this test lends, as the pseudo-loader does.
    osgShaderFX::serializers::ReadRecord record;
    osg::ref_ptr<osgDB::Options> options = new osgDB::Options;
    options->setPluginStringData("fileType", "Ascii");
    options->setPluginData(osgShaderFX::serializers::readRecordKey(), &record);
    std::istringstream in("#Ascii Scene\n#Version 161\n#Generator OpenSceneGraph 3.6.5\n"
                          "osgShaderFX::AnisotropicEffect {\n  UniqueID 1\n  DiffuseColor 1 0.5 0.25 1\n"
                          "  Exponent 64\n}\n"); // the wrapper's order
    osgDB::ReaderWriter* osgt = osgDB::Registry::instance()->getReaderWriterForExtension("osgt");
    REQUIRE(osgt != nullptr);
    osg::ref_ptr<osg::Object> read = osgt->readObject(in, options.get()).getObject();
    options->removePluginData(osgShaderFX::serializers::readRecordKey());
    auto* effect = dynamic_cast<AnisotropicEffect*>(read.get());
    REQUIRE(effect != nullptr);
    CHECK(effect->getExponent() == 64.0f);
    CHECK(effect->getDiffuseColor() == osg::Vec4(1.0f, 0.5f, 0.25f, 1.0f));
    CHECK(record.tokens == std::map<std::string, int>{{"DiffuseColor", 4}, {"Exponent", 1}});
    // What the reads once wrote into the options (1cb265e): nothing of it now.
    for (const char* key : {"osgShaderFX.read.Exponent", "osgShaderFX.read.DiffuseColor"})
        CHECK(options->getPluginStringData(key).empty());
    CHECK(options->getPluginStringData("fileType") == "Ascii");
}

TEST_CASE("a pseudo-loader's bad option, value or model gives one message and loads nothing", "[PseudoLoader]")
{
    struct Case
    {
        const char* what;
        std::string file;
        const char* options;
        const char* message;
    };
    const Case cases[] = {
        {"unknown option", model("sphere") + ".aniso", "Shiny=1", "unknown option Shiny"},
        {"a word for a number", model("sphere") + ".aniso", "Exponent=abc",
         "property Exponent: 'abc' is not a valid value"},
        {"an unknown enum name", model("sphere") + ".aniso", "Evaluation=SHINY", "property Evaluation: 'SHINY'"},
        {"too few components", model("sphere") + ".aniso", "DiffuseColor=1,0", "property DiffuseColor"},
        {"too many components", model("sphere") + ".aniso", "Exponent=1,2 FirstTextureUnit=5",
         "option Exponent: '1,2' is 2 values, the property takes 1"},
        {"too many components, last", model("sphere") + ".aniso", "MaterialSource=CHILD_MATERIAL,EFFECT_MATERIAL",
         "the property takes 1"},
        {"a colour of five", model("sphere") + ".aniso", "DiffuseColor=1,0,0,1,1", "the property takes 4"},
        {"a value the setter refuses", model("sphere") + ".aniso", "Exponent=-3", "property Exponent"},
        {"NaN", model("sphere") + ".aniso", "Exponent=nan", "property Exponent"},
        {"an object property", model("sphere") + ".aniso", "LookupImage=x.png", "option LookupImage is not a single"},
        {"a block in a value", model("sphere") + ".aniso", "Exponent={", "'{' is not a valid value"},
        {"given twice", model("sphere") + ".aniso", "Exponent=2 Exponent=3", "option Exponent is given twice"},
        {"a count beyond its type", model("slab") + ".grass", "Count=99999999999", "property Count: '99999999999'"},
        {"a count the class refuses", model("slab") + ".grass", "Count=20000000", "property Count"},
        {"a missing model", outputDir() + "/absent.osgt.aniso", "", "the model"},
        {"no model before the extension", outputDir() + "/sphere.aniso", "", "no model named"},
        {"no target", model("sphere") + ".morph", "Period=4", "option Target=FILE"},
        {"an unreadable target", model("sphere") + ".morph", "Target=absent.osgt", "the target 'absent.osgt'"},
        {"a bad centre", model("sphere") + ".morph", "Target=box.osgt Center=1,2", "option Center"},
        {"a bad morph property", model("sphere") + ".morph", "Target=box.osgt Period=0", "property Period"},
    };
    for (const Case& c : cases)
    {
        INFO(c.what << ": " << c.file << " -O '" << c.options << "'");
        NotifyCapture capture;
        osg::ref_ptr<osg::Node> node = load(c.file, c.options);
        CHECK_FALSE(node.valid());
        INFO("printed: " << capture.text());
        CHECK(capture.contains(c.message));
        CHECK(capture.contains("nothing loaded"));
    }
}

TEST_CASE("MODEL.grass grows a field on the model's upward faces, over its bound", "[PseudoLoader]")
{
    osg::ref_ptr<osg::Node> node = load(model("slab") + ".grass", "Count=300 Seed=7");
    GrassField* field = fieldOf(node.get());
    CHECK(node->asGroup()->getChild(0) ==
          field->getGroundNode()); // the model, drawn, and the ground the field grows on
    CHECK(field->getCount() == 300);
    CHECK(field->getSeed() == 7);
    // The slab spans x 20..30, y -5..5: the area is its bound's.
    CHECK(field->getAreaMin().x() == Approx(20.0f));
    CHECK(field->getAreaMin().y() == Approx(-5.0f));
    CHECK(field->getAreaMax().x() == Approx(30.0f));
    CHECK(field->getAreaMax().y() == Approx(5.0f));
    // Every object stands on the slab's top, z = 2.
    REQUIRE(field->getNumObjects() > 250);
    float worst = 0.0f;
    for (unsigned int i = 0; i < field->getNumObjects(); ++i)
    {
        osg::Vec4 root, size;
        field->getObject(i, root, size);
        worst = std::max(worst, std::fabs(root.z() - 2.0f));
        CHECK(root.x() >= 20.0f);
        CHECK(root.x() <= 30.0f);
    }
    CHECK(worst < 1e-4f);

    SECTION("an area given as options wins over the bound")
    {
        osg::ref_ptr<osg::Node> n = load(model("slab") + ".grass", "Count=10 AreaMin=21,-1 AreaMax=22,1");
        GrassField* f = fieldOf(n.get());
        CHECK(f->getAreaMin() == osg::Vec2(21, -1));
        CHECK(f->getAreaMax() == osg::Vec2(22, 1));
    }
}

TEST_CASE("MODEL.morph morphs every geometry of the model onto the target's surface", "[PseudoLoader]")
{
    model("box");
    osg::ref_ptr<osg::Node> node = load(model("sphere") + ".morph", "Target=box.osgt Period=4");
    MorphGeometry* morph = morphOf(node.get());
    CHECK(morph->getPeriod() == 4.0);
    CHECK(morph->getWeightMode() == MorphGeometry::TIME_DRIVEN); // the loader plays the morph
    REQUIRE(morph->getNumTargets() == 1);
    CHECK(morph->getWeight(0) == 1.0f);
    // base + displacement is on the box of half-size 0.8 (rays from the centre, the box is convex): the
    // largest coordinate's magnitude is 0.8 at every vertex.
    const auto* base = dynamic_cast<const osg::Vec3Array*>(morph->getVertexArray());
    const osg::Vec3Array* displacement = morph->getTargetDisplacements(0);
    REQUIRE(base != nullptr);
    REQUIRE(displacement != nullptr);
    REQUIRE(displacement->size() == base->size());
    float worst = 0.0f;
    for (std::size_t i = 0; i < base->size(); ++i)
    {
        const osg::Vec3 p = (*base)[i] + (*displacement)[i];
        const float face = std::max({std::fabs(p.x()), std::fabs(p.y()), std::fabs(p.z())});
        worst = std::max(worst, std::fabs(face - 0.8f));
    }
    CHECK(worst < 1e-4f);

    SECTION("static weights and the target's weight as options")
    {
        osg::ref_ptr<osg::Node> n = load(model("sphere") + ".morph", "Target=box.osgt WeightMode=STATIC Weight=0.25");
        MorphGeometry* m = morphOf(n.get());
        CHECK(m->getWeightMode() == MorphGeometry::STATIC);
        CHECK(m->getWeight(0) == 0.25f);
    }
}

TEST_CASE("a pseudo-loader wraps a model of another format, read by its own plugin", "[PseudoLoader]")
{
    // A unit cube as Wavefront OBJ text, written here as any modelling tool writes one: OSG's obj plugin
    // reads it, not ours.
    const std::string path = outputDir() + "/cube.obj";
    {
        std::ofstream obj(path);
        obj << "# a unit cube\n";
        for (int i = 0; i < 8; ++i) obj << "v " << (i & 1) << " " << ((i >> 1) & 1) << " " << ((i >> 2) & 1) << "\n";
        obj << "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\n";
    }
    osg::ref_ptr<osg::Node> wrapped = load(path + ".aniso", "Exponent=8");
    auto* effect = dynamic_cast<AnisotropicEffect*>(wrapped.get());
    REQUIRE(effect != nullptr);
    CHECK(effect->getExponent() == 8.0f);
    REQUIRE(effect->getNumChildren() == 1);
    CHECK(effect->getBound().radius() == Approx(std::sqrt(3.0) / 2.0).epsilon(1e-3));

    // Grass on its top face, z = 1, over x, y in [0, 1].
    osg::ref_ptr<osg::Node> grown = load(path + ".grass", "Count=40");
    GrassField* field = fieldOf(grown.get());
    REQUIRE(field->getNumObjects() == 40);
    for (unsigned int i = 0; i < field->getNumObjects(); ++i)
    {
        osg::Vec4 root, size;
        field->getObject(i, root, size);
        CHECK(root.z() == Approx(1.0f).margin(1e-5));
    }
}
