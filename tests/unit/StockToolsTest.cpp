/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * Debian's own osgconv on our files, as an artist runs it: every example scene and one object of each
 * class with every property changed go .osgt -> .osgb -> .osgt through two osgconv processes, and what
 * comes back is what went in, property for property (the text our writer makes of the object before, and
 * the text osgconv's process writes after, are equal line for line but for the DataVariance marks of
 * osgconv's optimizer; the object before holds every property of its class). The pseudo-loader goes through osgconv
 * too. (osgviewer, which needs a display, is tested under Xvfb by tests/stock/; here only its loading path's
 * optimizer, on a scene where the default passes act, captured by the same script.)
 */
#include "EveryProperty.h"
#include "SerializerRoundTrip.h"
#include "TestFiles.h"

#include <osgShaderFX/AnisotropicEffect.h>
#include <osgShaderFX/GrassField.h>
#include <osgShaderFX/MorphGeometry.h>

#include <catch2/catch.hpp>

#include <osg/Geode>
#include <osg/Material>
#include <osg/MatrixTransform>
#include <osg/ShapeDrawable>
#include <osgDB/FileUtils>
#include <osgDB/ObjectWrapper>
#include <osgDB/ReadFile>
#include <osgDB/Registry>
#include <osgDB/WriteFile>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <utility>
#include <vector>

namespace test = osgShaderFX::test;

namespace {

std::string outputDir()
{
    return test::outputDir("stock-osgconv");
}

using test::readText;

/// Runs Debian's osgconv with `arguments`; its output goes to `log`. The exit status.
int osgconv(const std::string& arguments, const std::string& log)
{
    const std::string command = std::string(OSGSHADERFX_OSGCONV) + " " + arguments + " > '" + log + "' 2>&1";
    return std::system(command.c_str());
}

/// The first line where two texts differ, for the report; empty where they are equal.
std::string firstDifference(const std::string& a, const std::string& b)
{
    std::istringstream la(a), lb(b);
    std::string x, y;
    for (int line = 1;; ++line)
    {
        const bool moreA = bool(std::getline(la, x)), moreB = bool(std::getline(lb, y));
        if (!moreA && !moreB) return std::string();
        if (!moreA || !moreB || x != y)
            return "line " + std::to_string(line) + ": '" + (moreA ? x : "<end>") + "' became '" +
                   (moreB ? y : "<end>") + "'";
    }
}

/// `text` without the lines osgconv's optimizer adds (it always runs osgUtil::Optimizer, whose static-object
/// detection marks every object of unspecified DataVariance STATIC); all else is compared as written.
std::string withoutOptimizerMarks(const std::string& text)
{
    std::istringstream lines(text);
    std::string line, kept;
    while (std::getline(lines, line))
        if (line.find_first_not_of(' ') == std::string::npos ||
            line.substr(line.find_first_not_of(' ')) != "DataVariance STATIC ")
            kept += line + "\n";
    return kept;
}

/// The property names our wrapper of `className` reads and writes.
std::vector<std::string> propertyNames(const std::string& className)
{
    std::vector<std::string> names;
    osgDB::ObjectWrapper* wrapper = osgDB::Registry::instance()->getObjectWrapperManager()->findWrapper(className);
    if (wrapper)
        for (const auto& serializer : wrapper->getSerializerList()) names.push_back(serializer->getName());
    return names;
}

} // namespace

TEST_CASE("the stock osgconv round-trips every example and every property of each class", "[stock]")
{
    REQUIRE_FALSE(std::string(OSGSHADERFX_OSGCONV).empty()); // Debian's openscenegraph package, in .ci/install-deps

    struct Case
    {
        std::string name;
        osg::ref_ptr<osg::Node> node;
        std::string className; ///< where every property of the class is to be in the file
    };
    std::vector<Case> cases;
    for (const char* example : {"anisotropic", "grass", "morph"})
    {
        osg::ref_ptr<osg::Node> node =
            osgDB::readRefNodeFile(std::string(OSGSHADERFX_SOURCE_DIR) + "/examples/data/" + example + ".osgt");
        REQUIRE(node.valid());
        cases.push_back({std::string("example-") + example, node, ""});
    }
    osg::ref_ptr<osgShaderFX::AnisotropicEffect> effect = test::anisotropicEffectWithEveryProperty();
    effect->addChild(new osg::Geode);
    cases.push_back({"every-AnisotropicEffect", effect, "osgShaderFX::AnisotropicEffect"});
    osg::ref_ptr<osg::Geode> morphs = new osg::Geode;
    morphs->addDrawable(test::morphGeometryWithEveryProperty().get());
    cases.push_back({"every-MorphGeometry", morphs, "osgShaderFX::MorphGeometry"});
    osg::ref_ptr<osg::Geode> ground = new osg::Geode;
    ground->addDrawable(new osg::ShapeDrawable(new osg::Box(osg::Vec3(0, 0, -0.5f), 4.0f, 4.0f, 1.0f)));
    cases.push_back({"every-GrassField", test::grassFieldWithEveryProperty(ground.get()), "osgShaderFX::GrassField"});

    for (const Case& c : cases)
    {
        INFO(c.name);
        const std::string before = test::writeNodeOrFail(*c.node, "Ascii");
        if (!c.className.empty())
        {
            const std::vector<std::string> names = propertyNames(c.className);
            REQUIRE(names.size() > 5);
            for (const std::string& name : names)
            {
                INFO("property " << name << " is in the file written before");
                CHECK(before.find("  " + name + " ") != std::string::npos);
            }
        }
        const std::string dir = outputDir() + "/" + c.name;
        {
            std::ofstream out(dir + ".osgt", std::ios::binary);
            out << before;
        }
        const int toBinary = osgconv("'" + dir + ".osgt' '" + dir + ".osgb'", dir + "-to-osgb.log");
        INFO("osgconv .osgt -> .osgb printed: " << readText(dir + "-to-osgb.log"));
        REQUIRE(toBinary == 0);
        const int toText = osgconv("'" + dir + ".osgb' '" + dir + "-back.osgt'", dir + "-to-osgt.log");
        INFO("osgconv .osgb -> .osgt printed: " << readText(dir + "-to-osgt.log"));
        REQUIRE(toText == 0);
        const std::string after = withoutOptimizerMarks(readText(dir + "-back.osgt"));
        INFO("first difference: " << firstDifference(withoutOptimizerMarks(before), after));
        CHECK(after == withoutOptimizerMarks(before));
    }
}

TEST_CASE("the stock osgconv writes a pseudo-loader's scene", "[stock][PseudoLoader]")
{
    REQUIRE_FALSE(std::string(OSGSHADERFX_OSGCONV).empty());
    const std::string dir = outputDir();
    osg::ref_ptr<osg::Geode> cow = new osg::Geode; // any model the project did not write as an effect
    cow->addDrawable(new osg::ShapeDrawable(new osg::Sphere(osg::Vec3(), 1.0f)));
    REQUIRE(osgDB::writeNodeFile(*cow, dir + "/cow.osgt"));
    const int status =
        osgconv("'" + dir + "/cow.osgt.aniso' -O 'Evaluation=PER_VERTEX Exponent=64' '" + dir + "/cow-aniso.osgt'",
                dir + "/cow-aniso.log");
    INFO("osgconv printed: " << readText(dir + "/cow-aniso.log"));
    REQUIRE(status == 0);
    osg::ref_ptr<osg::Node> written = osgDB::readRefNodeFile(dir + "/cow-aniso.osgt");
    auto* effect = dynamic_cast<osgShaderFX::AnisotropicEffect*>(written.get());
    REQUIRE(effect != nullptr);
    CHECK(effect->getEvaluation() == osgShaderFX::AnisotropicEffect::PER_VERTEX);
    CHECK(effect->getExponent() == 64.0f);
    REQUIRE(effect->getNumChildren() == 1);
    CHECK(dynamic_cast<osg::Geode*>(effect->getChild(0)) != nullptr);

    // A bad option: osgconv loads nothing and says why.
    const int refused =
        osgconv("'" + dir + "/cow.osgt.aniso' -O 'Exponent=shiny' '" + dir + "/cow-bad.osgt'", dir + "/cow-bad.log");
    const std::string printed = readText(dir + "/cow-bad.log");
    INFO("osgconv printed: " << printed);
    CHECK(refused != 0);
    CHECK(printed.find("property Exponent: 'shiny' is not a valid value") != std::string::npos);
    CHECK_FALSE(osgDB::fileExists(dir + "/cow-bad.osgt"));
}

TEST_CASE("the stock osgconv's optimizer keeps every effect and flattens a morph with its targets",
          "[stock][optimizer]")
{
    // The scene: a morph beside a plain geometry in one Geode under a STATIC transform (osgconv's
    // default passes, which osgviewer runs on every file it opens, merged the two into a plain geometry), an
    // AnisotropicEffect and a GrassField under transforms of their own.
    REQUIRE_FALSE(std::string(OSGSHADERFX_OSGCONV).empty());
    const std::string dir = outputDir();
    const osg::Matrix turn =
        osg::Matrix::rotate(osg::DegreesToRadians(30.0), 0, 0, 1) * osg::Matrix::translate(1, 2, 3);
    osg::ref_ptr<osg::Group> root = new osg::Group;
    osg::ref_ptr<osg::MatrixTransform> left = new osg::MatrixTransform(turn);
    left->setDataVariance(osg::Object::STATIC);
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    osg::ref_ptr<osg::Geometry> quad =
        osg::createTexturedQuadGeometry(osg::Vec3(0, 0, 0), osg::Vec3(1, 0, 0), osg::Vec3(0, 0, 1));
    osg::ref_ptr<osgShaderFX::MorphGeometry> morph = new osgShaderFX::MorphGeometry(*quad, osg::CopyOp::DEEP_COPY_ALL);
    osg::ref_ptr<osg::Vec3Array> target = new osg::Vec3Array;
    for (const osg::Vec3& p : *static_cast<const osg::Vec3Array*>(quad->getVertexArray()))
        target->push_back(p + osg::Vec3(0.0f, 0.5f, 0.0f));
    REQUIRE(morph->addTarget(target.get(), nullptr, osgShaderFX::MorphGeometry::ABSOLUTE, 0.5f) == 0);
    geode->addDrawable(morph.get());
    geode->addDrawable(osg::createTexturedQuadGeometry(osg::Vec3(2, 0, 0), osg::Vec3(1, 0, 0), osg::Vec3(0, 0, 1)));
    left->addChild(geode.get());
    root->addChild(left.get());
    for (osg::Node* effect : {static_cast<osg::Node*>(new osgShaderFX::AnisotropicEffect),
                              static_cast<osg::Node*>(new osgShaderFX::GrassField)})
    {
        osg::ref_ptr<osg::MatrixTransform> t = new osg::MatrixTransform(turn);
        t->setDataVariance(osg::Object::STATIC);
        if (auto* aniso = dynamic_cast<osgShaderFX::AnisotropicEffect*>(effect))
        {
            osg::ref_ptr<osg::Geode> child = new osg::Geode;
            child->addDrawable(new osg::ShapeDrawable(new osg::Sphere(osg::Vec3(), 1.0f)));
            aniso->addChild(child.get());
        }
        t->addChild(effect);
        root->addChild(t.get());
    }
    REQUIRE(osgDB::writeNodeFile(*root, dir + "/optimized-in.osgt"));
    const int status =
        osgconv("'" + dir + "/optimized-in.osgt' '" + dir + "/optimized-out.osgt'", dir + "/optimized.log");
    INFO("osgconv printed: " << readText(dir + "/optimized.log"));
    REQUIRE(status == 0);
    osg::ref_ptr<osg::Node> written = osgDB::readRefNodeFile(dir + "/optimized-out.osgt");
    REQUIRE(written.valid());

    struct Census : osg::NodeVisitor
    {
        Census() : osg::NodeVisitor(TRAVERSE_ALL_CHILDREN) {}
        void apply(osg::Node& node) override
        {
            if (auto* t = node.asTransform())
                for (unsigned int i = 0; i < t->getNumChildren(); ++i)
                {
                    const osg::Node* c = t->getChild(i);
                    if (dynamic_cast<const osgShaderFX::AnisotropicEffect*>(c)) ++effectsUnderTransform;
                    if (dynamic_cast<const osgShaderFX::GrassField*>(c)) ++fieldsUnderTransform;
                }
            traverse(node);
        }
        void apply(osg::Drawable& d) override
        {
            if (auto* m = dynamic_cast<osgShaderFX::MorphGeometry*>(&d)) morphs.push_back(m);
        }
        std::vector<osgShaderFX::MorphGeometry*> morphs;
        int effectsUnderTransform = 0, fieldsUnderTransform = 0;
    } census;
    written->accept(census);
    CHECK(census.effectsUnderTransform == 1);
    CHECK(census.fieldsUnderTransform == 1);
    REQUIRE(census.morphs.size() == 1);
    osgShaderFX::MorphGeometry& m = *census.morphs.front();
    REQUIRE(m.getNumTargets() == 1);
    CHECK(m.getWeight(0) == 0.5f);
    // Flattened (osgconv's FLATTEN_STATIC_TRANSFORMS) or not, the target is the base moved by (0, 0.5, 0)
    // in the quad's own space: in the file's space, that offset turned as the transform turns it.
    const osg::Vec3 expected = osg::Matrix::transform3x3(osg::Vec3(0.0f, 0.5f, 0.0f), turn);
    const osg::Vec3Array& d = *m.getTargetDisplacements(0);
    bool flattened = true;
    for (const osg::Node* p = &m; p->getNumParents() > 0; p = p->getParent(0))
        if (p->asTransform()) flattened = false;
    INFO((flattened ? "flattened" : "kept under its transform"));
    for (const osg::Vec3& v : d) CHECK((v - (flattened ? expected : osg::Vec3(0.0f, 0.5f, 0.0f))).length() < 1e-5f);
}

TEST_CASE("the stock osgviewer's optimizer leaves a morph beside a plain geometry morphing", "[stock][optimizer]")
{
    // osgviewer runs osgUtil::Optimizer's default passes on every file it opens. The scene where they act on a
    // morph: a tan morph at weight 1, its target 2 above its base, beside a blue plain sphere at the base's
    // height, in one Geode under a STATIC transform. osgviewer's home view looks along +y with z up: drawn
    // morphed, the tan lies well above the blue; merged into a plain geometry (before e592ec2) it drew at its
    // base shape, level with the blue.
    REQUIRE_FALSE(std::string(OSGSHADERFX_OSGVIEWER).empty());
    for (const char* tool : {"xvfb-run", "xwd", "convert"})
        if (std::system((std::string("command -v ") + tool + " >/dev/null 2>&1").c_str()) != 0)
        {
            WARN("not run: " << tool << " is not installed (.ci/install-deps installs it)");
            return;
        }
    const std::string dir = outputDir();
    // One state for both (MERGE_GEOMETRY merges only drawables that share it): a material whose colour mode
    // takes each geometry's per-vertex colour.
    const auto coloured = [](osg::Geometry& g, const osg::Vec4& colour) {
        g.setColorArray(new osg::Vec4Array(g.getVertexArray()->getNumElements()), osg::Array::BIND_PER_VERTEX);
        for (osg::Vec4& c : *static_cast<osg::Vec4Array*>(g.getColorArray())) c = colour;
    };
    osg::ref_ptr<osg::MatrixTransform> root = new osg::MatrixTransform(osg::Matrix::translate(0.5, 0.0, 0.0));
    root->setDataVariance(osg::Object::STATIC);
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    // Spheres (OSG's ShapeDrawable, copied as plain geometries), so that the lit frame has the colours the
    // capture script waits for.
    const auto sphere = [](const osg::Vec3& centre) {
        osg::ref_ptr<osg::ShapeDrawable> shape = new osg::ShapeDrawable(new osg::Sphere(centre, 0.5f));
        shape->build();
        osg::ref_ptr<osg::Geometry> g = new osg::Geometry(*shape, osg::CopyOp::DEEP_COPY_ALL);
        g->setTexCoordArray(0, nullptr);
        return g;
    };
    osg::ref_ptr<osg::Geometry> base = sphere(osg::Vec3(0, 0, 0));
    coloured(*base, osg::Vec4(0.85f, 0.75f, 0.55f, 1.0f));
    osg::ref_ptr<osgShaderFX::MorphGeometry> morph = new osgShaderFX::MorphGeometry(*base, osg::CopyOp::DEEP_COPY_ALL);
    osg::ref_ptr<osg::Vec3Array> target = new osg::Vec3Array;
    for (const osg::Vec3& p : *static_cast<const osg::Vec3Array*>(base->getVertexArray()))
        target->push_back(p + osg::Vec3(0.0f, 0.0f, 2.0f));
    REQUIRE(morph->addTarget(target.get(), nullptr, osgShaderFX::MorphGeometry::ABSOLUTE, 1.0f) == 0);
    osg::ref_ptr<osg::Geometry> plain = sphere(osg::Vec3(1.5f, 0, 0));
    coloured(*plain, osg::Vec4(0.2f, 0.3f, 0.9f, 1.0f));
    osg::ref_ptr<osg::Material> material = new osg::Material;
    material->setColorMode(osg::Material::AMBIENT_AND_DIFFUSE);
    geode->getOrCreateStateSet()->setAttribute(material.get());
    geode->addDrawable(morph.get());
    geode->addDrawable(plain.get());
    root->addChild(geode.get());
    const std::string scene = dir + "/viewer-optimized.osgt", png = dir + "/viewer-optimized.png";
    REQUIRE(osgDB::writeNodeFile(*root, scene));
    const int status = std::system(("'" + std::string(OSGSHADERFX_CAPTURE_OSGVIEWER) + "' '" + OSGSHADERFX_OSGVIEWER +
                                    "' '" + scene + "' '" + png + "' > '" + dir + "/viewer-optimized.log' 2>&1")
                                       .c_str());
    INFO("capture printed: " << readText(dir + "/viewer-optimized.log"));
    if (WIFEXITED(status) && WEXITSTATUS(status) == 77)
    {
        WARN("not run: Xvfb cannot start here");
        return;
    }
    REQUIRE(status == 0);
    osg::ref_ptr<osg::Image> image = osgDB::readRefImageFile(png);
    REQUIRE(image.valid());
    // The rows (from the bottom) of the tan and the blue pixels, on average.
    double tanRows = 0.0, blueRows = 0.0;
    int tan = 0, blue = 0;
    for (int y = 0; y < image->t(); ++y)
        for (int x = 0; x < image->s(); ++x)
        {
            const osg::Vec4 c = image->getColor(x, y);
            if (c.r() > c.g() && c.g() > c.b() + 0.05f && c.r() > 0.3f) tanRows += y, ++tan;
            if (c.b() > c.r() + 0.2f && c.b() > c.g() + 0.1f && c.b() > 0.5f) blueRows += y, ++blue;
        }
    INFO(tan << " tan pixels, " << blue << " blue; " << png);
    REQUIRE(tan > 1000);
    REQUIRE(blue > 1000);
    const double rise = (tanRows / tan - blueRows / blue) / image->t();
    INFO("the tan's mean row " << rise << " of the frame's height above the blue's");
    CHECK(rise > 0.15);
}
