/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * The property tables (osgShaderFX/AnisotropicEffectProperties.h) against what is made from them and what
 * users read: the README's property table row by row, the every-property object away from every default,
 * and the setters' bad values (the bad-input catalogue holds them too). */
#include "PropertyTable.h"
#include "EveryProperty.h"
#include "NotifyCapture.h"
#include "TestFiles.h"

#include <catch2/catch.hpp>

#include <iostream>

using namespace osgShaderFX;

TEST_CASE("the README's AnisotropicEffect table is its property table", "[properties]")
{
    const std::vector<std::string> readme =
        test::markdownTableAfter(test::readText(OSGSHADERFX_SOURCE_DIR "/README.md"), "## AnisotropicEffect");
    const std::vector<test::PropertyRow> table = test::anisotropicEffectProperties();
    REQUIRE(table.size() >= 21);
    CHECK(readme.size() == table.size());
    for (std::size_t i = 0; i < table.size(); ++i)
    {
        INFO("row " << i << " of the table: " << table[i].markdown());
        REQUIRE(i < readme.size());
        CHECK(readme[i] == table[i].markdown());
    }
}

TEST_CASE("the every-property effect differs from a new one in every row of the table", "[properties]")
{
    // What the round-trip tests write and compare: a property left at its default there is never tested.
    osg::ref_ptr<AnisotropicEffect> every = test::anisotropicEffectWithEveryProperty();
    for (const test::PropertyRow& row : test::anisotropicEffectProperties())
    {
        INFO(row.name);
        CHECK(test::anisotropicEffectDiffersIn(*every, row.name));
    }
}

TEST_CASE("each setter the table makes refuses a bad value by name and takes the safe one", "[properties]")
{
    const std::vector<test::BadValueRow> rows = test::anisotropicEffectBadValues();
    CHECK(rows.size() >= 15);
    for (const test::BadValueRow& row : rows)
    {
        INFO(row.input << " -> " << row.safe);
        test::NotifyCapture capture;
        const bool safe = row.run();
        INFO("notified: " << capture.text());
        CHECK(capture.contains("osgShaderFX::AnisotropicEffect: " + row.message));
        CHECK(safe);
    }
}

// Prints the README's table: ./osgShaderFXUnitTests "[.properties]"
TEST_CASE("print the AnisotropicEffect property table for the README", "[.properties]")
{
    std::cout << "| property | type | default | unit | what it does |\n| --- | --- | --- | --- | --- |\n";
    for (const test::PropertyRow& row : test::anisotropicEffectProperties()) std::cout << row.markdown() << "\n";
}
