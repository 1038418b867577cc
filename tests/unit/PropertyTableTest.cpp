/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * The property tables (osgShaderFX/AnisotropicEffectProperties.h, GrassFieldProperties.h,
 * MorphGeometryProperties.h) against what is
 * made from them and what users read, a row per class: the README's property table row by row, the
 * every-property object away from every default, and the setters' bad values (the bad-input catalogue
 * holds them too). */
#include "PropertyTable.h"
#include "EveryProperty.h"
#include "NotifyCapture.h"
#include "TestFiles.h"

#include <catch2/catch.hpp>

#include <iostream>

using namespace osgShaderFX;

namespace {

struct TabledClass
{
    const char* name;
    std::function<std::vector<test::PropertyRow>()> properties;
    std::function<std::vector<test::BadValueRow>()> badValues;
    std::function<osg::ref_ptr<osg::Object>()> everyProperty;
    std::function<bool(const osg::Object&, const std::string&)> differsIn;
    std::size_t rows; ///< the least number of rows its table has
};

const TabledClass kClasses[] = {
    {"AnisotropicEffect", test::propertiesOf<AnisotropicEffect>, test::badValuesOf<AnisotropicEffect>,
     [] { return osg::ref_ptr<osg::Object>(test::anisotropicEffectWithEveryProperty()); },
     test::differsIn<AnisotropicEffect>, 22},
    {"GrassField", test::propertiesOf<GrassField>, test::badValuesOf<GrassField>,
     [] { return osg::ref_ptr<osg::Object>(test::grassFieldWithEveryProperty(new osg::Group)); },
     test::differsIn<GrassField>, 24},
    {"MorphGeometry", test::propertiesOf<MorphGeometry>, test::badValuesOf<MorphGeometry>,
     [] { return osg::ref_ptr<osg::Object>(test::morphGeometryWithEveryProperty()); }, test::differsIn<MorphGeometry>,
     8},
};

} // namespace

TEST_CASE("the README's property table of each class is its property table", "[properties]")
{
    const std::string readme = test::readText(OSGSHADERFX_SOURCE_DIR "/README.md");
    for (const TabledClass& c : kClasses)
    {
        INFO(c.name);
        const std::vector<std::string> rows = test::markdownTableAfter(readme, std::string("## ") + c.name);
        const std::vector<test::PropertyRow> table = c.properties();
        REQUIRE(table.size() >= c.rows);
        CHECK(rows.size() == table.size());
        for (std::size_t i = 0; i < table.size(); ++i)
        {
            INFO("row " << i << " of the table: " << table[i].markdown());
            REQUIRE(i < rows.size());
            CHECK(rows[i] == table[i].markdown());
        }
    }
}

TEST_CASE("the every-property object differs from a new one in every row of its table", "[properties]")
{
    // What the round-trip tests write and compare: a property left at its default there is never tested.
    for (const TabledClass& c : kClasses)
    {
        osg::ref_ptr<osg::Object> every = c.everyProperty();
        for (const test::PropertyRow& row : c.properties())
        {
            if (row.kind == "OBJECT") continue; // lights, waves, a ground: the class's own tests
            INFO(c.name << "::" << row.name);
            CHECK(c.differsIn(*every, row.name));
        }
    }
}

TEST_CASE("each setter a table makes refuses a bad value by name and takes the safe one", "[properties]")
{
    for (const TabledClass& c : kClasses)
    {
        const std::vector<test::BadValueRow> rows = c.badValues();
        CHECK(rows.size() >= 2);
        for (const test::BadValueRow& row : rows)
        {
            INFO(c.name << ": " << row.input << " -> " << row.safe);
            test::NotifyCapture capture;
            const bool safe = row.run();
            INFO("notified: " << capture.text());
            CHECK(capture.contains(std::string("osgShaderFX::") + c.name + ": " + row.message));
            CHECK(safe);
        }
    }
}

// Prints the README's tables: ./osgShaderFXUnitTests "[.properties]"
TEST_CASE("print the property tables for the README", "[.properties]")
{
    for (const TabledClass& c : kClasses)
    {
        std::cout << "## " << c.name << "\n\n| property | type | default | unit | what it does |\n"
                  << "| --- | --- | --- | --- | --- |\n";
        for (const test::PropertyRow& row : c.properties()) std::cout << row.markdown() << "\n";
        std::cout << "\n";
    }
}
