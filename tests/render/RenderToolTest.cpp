/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 * osgshaderfx_render run as a user runs it, on a scene OSG itself wrote. */
#include "ImageCompare.h"

#include <catch2/catch.hpp>

#include <unistd.h>

#include <osg/Geode>
#include <osg/Material>
#include <osg/ShapeDrawable>
#include <osgDB/FileUtils>
#include <osgDB/ReadFile>
#include <osgDB/WriteFile>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <sys/wait.h>

using namespace osgShaderFX;

namespace {

struct ToolRun
{
    int exitCode = -1;
    std::string stderrText;
};

ToolRun runTool(const std::string& arguments)
{
    const std::string folder = test::outputFolder("RenderTool");
    osgDB::makeDirectory(folder);
    // One file per process: CTest runs the test cases side by side.
    const std::string errFile = folder + "/stderr-" + std::to_string(::getpid()) + ".txt";
    const std::string command =
        std::string("'") + OSGSHADERFX_RENDER_TOOL + "' " + arguments + " >/dev/null 2>'" + errFile + "'";
    const int status = std::system(command.c_str());
    ToolRun run;
    run.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    std::ifstream in(errFile);
    std::stringstream text;
    text << in.rdbuf();
    run.stderrText = text.str();
    return run;
}

int lineCount(const std::string& text)
{
    int lines = 0;
    for (char c : text) lines += c == '\n';
    return lines;
}

} // namespace

TEST_CASE("osgshaderfx_render renders a scene it has never seen to a PNG", "[render][tool]")
{
    // A red box under OSG's fixed-function lighting, written by osgDB: no osgShaderFX inside.
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    geode->addDrawable(new osg::ShapeDrawable(new osg::Box(osg::Vec3(), 1.0f)));
    osg::ref_ptr<osg::Material> material = new osg::Material;
    material->setDiffuse(osg::Material::FRONT_AND_BACK, osg::Vec4(0.9f, 0.1f, 0.1f, 1.0f));
    material->setAmbient(osg::Material::FRONT_AND_BACK, osg::Vec4(0.2f, 0.0f, 0.0f, 1.0f));
    geode->getOrCreateStateSet()->setAttributeAndModes(material.get());

    const std::string folder = test::outputFolder("RenderTool");
    osgDB::makeDirectory(folder);
    const std::string scene = folder + "/box.osgt", png = folder + "/box.png";
    REQUIRE(osgDB::writeNodeFile(*geode, scene));
    std::remove(png.c_str());

    const ToolRun run = runTool("'" + scene + "' -o '" + png + "' --size 80x60 --frames 2");
    INFO(run.stderrText);
    REQUIRE(run.exitCode == 0);
    osg::ref_ptr<osg::Image> image = osgDB::readRefImageFile(png);
    REQUIRE(image.valid());
    CHECK(image->s() == 80);
    CHECK(image->t() == 60);
    const osg::Vec4 centre = test::pixelAt(*image, 40, 30);
    INFO("centre " << centre.r() << " " << centre.g() << " " << centre.b());
    CHECK(centre.r() > 0.3f); // the lit face of the red box
    CHECK(centre.g() < 0.15f);
    CHECK(test::probe(*image, 0, 0, osg::Vec4(0, 0, 0, 1), 0.0).passed); // background
}

TEST_CASE("osgshaderfx_render hands -O to the scene's reader: a pseudo-loader's options",
          "[render][tool][PseudoLoader]")
{
    // The same sphere wrapped by MODEL.aniso: the options change what is drawn, a bad one loads nothing.
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    geode->addDrawable(new osg::ShapeDrawable(new osg::Sphere(osg::Vec3(), 1.0f)));
    const std::string folder = test::outputFolder("RenderTool");
    osgDB::makeDirectory(folder);
    const std::string scene = folder + "/ball.osgt";
    REQUIRE(osgDB::writeNodeFile(*geode, scene));
    auto centre = [&](const std::string& options, const std::string& png) {
        std::remove(png.c_str());
        const ToolRun run = runTool("'" + scene + ".aniso' -O '" + options + "' -o '" + png + "' --size 40x40");
        INFO(run.stderrText);
        REQUIRE(run.exitCode == 0);
        osg::ref_ptr<osg::Image> image = osgDB::readRefImageFile(png);
        REQUIRE(image.valid());
        return test::pixelAt(*image, 20, 20);
    };
    // Diffuse and ambient as given, no highlight: the lit centre is the colour's hue.
    const osg::Vec4 green =
        centre("DiffuseColor=0,1,0,1 AmbientColor=0,0.2,0,1 SpecularColor=0,0,0,1", folder + "/ball-green.png");
    const osg::Vec4 blue =
        centre("DiffuseColor=0,0,1,1 AmbientColor=0,0,0.2,1 SpecularColor=0,0,0,1", folder + "/ball-blue.png");
    CHECK(green.g() > 0.2f);
    CHECK(green.r() < 0.02f);
    CHECK(green.b() < 0.02f);
    CHECK(blue.b() > 0.2f);
    CHECK(blue.g() < 0.02f);

    const std::string bad = folder + "/ball-bad.png";
    std::remove(bad.c_str());
    const ToolRun run = runTool("'" + scene + ".aniso' -O 'Exponent=abc' -o '" + bad + "'");
    CHECK(run.exitCode != 0);
    CHECK(lineCount(run.stderrText) == 1);
    CHECK(run.stderrText.find("property Exponent: 'abc' is not a valid value") != std::string::npos);
    CHECK_FALSE(osgDB::fileExists(bad));
}

TEST_CASE("the README's pictures are what the command renders", "[render][tool][pictures]")
{
    // examples/pictures/pictures.txt is what `cmake --build --preset readme-pictures` runs; each picture
    // rendered again by the tool with the same options matches the committed one (so none was edited by
    // hand, and none went stale when a scene changed).
    const std::string dir = std::string(OSGSHADERFX_EXAMPLE_DATA_DIR) + "/../pictures";
    std::ifstream list(dir + "/pictures.txt");
    REQUIRE(list.good());
    std::string line;
    int pictures = 0;
    while (std::getline(list, line))
    {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream words(line);
        std::string name, file, option, options;
        words >> name >> file;
        while (words >> option) options += " '" + option + "'";
        INFO(name << ": " << file << options);
        const std::string png = test::outputFolder("RenderTool") + "/picture-" + name + ".png";
        std::remove(png.c_str());
        const ToolRun run =
            runTool("'" + std::string(OSGSHADERFX_EXAMPLE_DATA_DIR) + "/" + file + "' -o '" + png + "'" + options);
        INFO(run.stderrText);
        REQUIRE(run.exitCode == 0);
        osg::ref_ptr<osg::Image> rendered = osgDB::readRefImageFile(png);
        osg::ref_ptr<osg::Image> committed = osgDB::readRefImageFile(dir + "/" + name + ".png");
        REQUIRE(rendered.valid());
        REQUIRE(committed.valid());
        const test::Comparison c = test::compareImages(*rendered, *committed, test::Tolerance());
        INFO(c.summary() << "; regenerate with cmake --build --preset readme-pictures and commit");
        CHECK(c.passed);
        ++pictures;
    }
    CHECK(pictures == 5); // the showcase, one per effect and the anisotropic models
}

TEST_CASE("osgshaderfx_render fails with one line and no PNG on bad input", "[render][tool]")
{
    const std::string folder = test::outputFolder("RenderTool");
    osgDB::makeDirectory(folder);
    const std::string png = folder + "/never.png";
    const std::string garbage = folder + "/garbage.osgt";
    {
        std::ofstream out(garbage);
        out << "#Ascii Scene\n#Version 161\n#Generator nobody\nthis is not a scene {\n";
    }

    // What OSG's own reader does not survive: a quote cut off (it loops
    // forever) and an absurd array size (std::bad_alloc escapes).
    const std::string cut = folder + "/cut.osgt", huge = folder + "/huge.osgt";
    {
        std::ofstream out(cut);
        out << "#Ascii Scene\n#Version 161\n#Generator OpenSceneGraph 3.6.5\n\nosg::Geode {\n  UniqueID 1\n  Name "
               "\"cut";
    }
    {
        std::ofstream out(huge);
        out << "#Ascii Scene\n#Version 161\n#Generator OpenSceneGraph 3.6.5\n\nosg::Geometry {\n  UniqueID 1\n"
               "  VertexArray TRUE {\n    osg::Vec3Array {\n      UniqueID 2\n      vector 4000000000 {\n";
    }

    struct Case
    {
        const char* name;
        std::string arguments;
        int exitCode;
        const char* message;
    };
    const Case cases[] = {
        {"missing file", "'" + folder + "/missing.osgt' -o '" + png + "'", 1, "no such file"},
        {"unreadable file", "'" + garbage + "' -o '" + png + "'", 1, "could not read a scene"},
        {"quote cut off", "'" + cut + "' -o '" + png + "'", 1, "a quoted string runs to the end"},
        {"absurd array size", "'" + huge + "' -o '" + png + "'", 1,
         "an array size in it is absurd: 4000000000 elements"},
        {"unknown option", "scene.osgt -o '" + png + "' --shiny", 2, "unknown option --shiny"},
        {"malformed size", "scene.osgt -o '" + png + "' --size 12by5", 2, "--size expects WxH"},
        {"malformed vector", "scene.osgt -o '" + png + "' --eye 1,2 --center 0,0,0 --up 0,0,1", 2,
         "--eye expects x,y,z"},
        {"eye without centre", "scene.osgt -o '" + png + "' --eye 1,2,3", 2, "go together"},
        {"NaN time", "scene.osgt -o '" + png + "' --time nan", 2, "finite number"},
        {"negative pager limit", "scene.osgt -o '" + png + "' --pager-limit -1", 2, "--pager-limit must be 0..3600"},
        {"no output", "scene.osgt", 2, "no output given"},
    };
    for (const Case& c : cases)
    {
        std::remove(png.c_str());
        const ToolRun run = runTool(c.arguments);
        INFO(c.name << ": exit " << run.exitCode << ", stderr: " << run.stderrText);
        CHECK(run.exitCode == c.exitCode);
        CHECK(run.stderrText.find(c.message) != std::string::npos);
        CHECK(run.stderrText.rfind("osgshaderfx_render: ", 0) == 0);
        CHECK(lineCount(run.stderrText) == 1);
        CHECK_FALSE(osgDB::fileExists(png));
    }
}
