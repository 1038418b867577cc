/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 * Image properties in files (StrictValues.h, imageBlockFits): inline images come back in .osgt and .osgb,
 * one image under two properties too; an image block whose sizes the file cannot hold, or whose string the
 * file cuts off, is refused with one message before OSG's reader allocates or reads on without end
 * (tests/fuzz/KNOWN_OSG_ISSUES.md, OSG-4 and OSG-6). The .osgt rows are in the bad-input catalogue. */
#include "NotifyCapture.h"
#include "SerializerRoundTrip.h"

#include <osgShaderFX/GrassField.h>

#include <catch2/catch.hpp>

#include <osg/Image>

#include <cstdint>
#include <cstring>
#include <string>

using osgShaderFX::GrassField;
using osgShaderFX::test::NotifyCapture;

namespace {

// 4 x 4 luminance texels 7, 17, ... 157: a run of bytes found again in the written file.
osg::ref_ptr<osg::Image> texels(const std::string& fileName = std::string())
{
    osg::ref_ptr<osg::Image> image = new osg::Image;
    image->allocateImage(4, 4, 1, GL_LUMINANCE, GL_UNSIGNED_BYTE);
    for (int i = 0; i < 16; ++i) image->data()[i] = static_cast<unsigned char>(7 + 10 * i);
    image->setFileName(fileName);
    image->setWriteHint(osg::Image::STORE_INLINE);
    return image;
}

std::string pixelBytes()
{
    std::string s;
    for (int i = 0; i < 16; ++i) s += static_cast<char>(7 + 10 * i);
    return s;
}

std::string le32(std::uint32_t v)
{
    char b[4];
    for (int i = 0; i < 4; ++i) b[i] = static_cast<char>((v >> (8 * i)) & 0xffu);
    return std::string(b, 4);
}

// `data` with the 4 bytes before `after` (which must occur once) replaced by `value`, little-endian.
std::string withSizeBefore(std::string data, const std::string& after, std::uint32_t value)
{
    const std::size_t at = data.find(after);
    REQUIRE(at != std::string::npos);
    REQUIRE(at >= 4);
    REQUIRE(data.find(after, at + 1) == std::string::npos);
    data.replace(at - 4, 4, le32(value));
    return data;
}

osg::ref_ptr<GrassField> readField(const std::string& data, const std::string& type)
{
    osg::ref_ptr<osg::Node> node = osgShaderFX::test::readNodeFromString(data, type);
    return dynamic_cast<GrassField*>(node.get());
}

} // namespace

TEST_CASE("inline images come back from .osgt and .osgb, one image under two properties too", "[SerializerPlugin]")
{
    const std::string type = GENERATE(std::string("Ascii"), std::string("Binary"));
    INFO(type);
    osg::ref_ptr<GrassField> f = new GrassField;
    osg::ref_ptr<osg::Image> image = texels();
    f->setGrassImage(image.get());
    f->setDensityImage(image.get());
    f->setSlopeLimit(30.0f); // written after the images: the file is read on past them
    NotifyCapture capture;
    osg::ref_ptr<GrassField> back = readField(osgShaderFX::test::writeNodeOrFail(*f, type), type);
    REQUIRE(back.valid());
    CHECK_FALSE(capture.contains("more than the file holds"));
    CHECK_FALSE(capture.contains("closing quote is missing"));
    for (const osg::Image* got : {back->getGrassImage(), back->getDensityImage()})
    {
        REQUIRE(got != nullptr);
        REQUIRE(got->s() == 4);
        REQUIRE(got->t() == 4);
        CHECK(std::string(reinterpret_cast<const char*>(got->data()), 16) == pixelBytes());
    }
    // The second property names the first's image by its UniqueID: the same object again.
    CHECK(back->getGrassImage() == back->getDensityImage());
    CHECK(back->getSlopeLimit() == 30.0f);
}

TEST_CASE("an .osgb image block whose sizes the file cannot hold is refused before OSG allocates them",
          "[SerializerPlugin][bad-input]")
{
    osg::ref_ptr<GrassField> f = new GrassField;
    f->setDensityImage(texels("tile.png").get());
    f->setSlopeLimit(30.0f); // written after the image: read only where the image block is
    const std::string good = osgShaderFX::test::writeNodeOrFail(*f, "Binary");
    REQUIRE(readField(good, "Binary")->getDensityImage() != nullptr);
    REQUIRE(readField(good, "Binary")->getSlopeLimit() == 30.0f);
    struct Case
    {
        const char* what;
        std::string data;
        const char* message;
    };
    // In .osgb an inline image is its file name (length, bytes), the write hint and decision, nine ints,
    // the data's size and bytes, then the number of mipmap levels (0 here) and their sizes.
    std::string levels = good;
    const std::size_t pixelsAt = good.find(pixelBytes() + le32(0));
    REQUIRE(pixelsAt != std::string::npos);
    levels.replace(pixelsAt + 16, 4, le32(1000000000u));
    const Case cases[] = {
        {"a data size of 2^31 - 1", withSizeBefore(good, pixelBytes(), 0x7fffffffu),
         "its data's size 2147483647 is more than the file holds"},
        {"a file name 4e9 bytes long", withSizeBefore(good, "tile.png", 4000000000u),
         "its file name's size 4000000000 is more than the file holds"},
        {"a billion mipmap levels", levels, "its mipmap count 1000000000 is more than the file holds"},
    };
    for (const Case& c : cases)
    {
        INFO(c.what);
        NotifyCapture capture;
        osg::ref_ptr<GrassField> back = readField(c.data, "Binary");
        CHECK(capture.contains("property DensityImage: " + std::string(c.message)));
        CHECK(capture.contains("the density is the same everywhere"));
        // The file is read no further: OSG's binary reader then gives up on the field; where a reader keeps
        // it, the properties after the image are as made, not read from the image's bytes.
        if (back.valid())
        {
            CHECK(back->getDensityImage() == nullptr);
            CHECK(back->getSlopeLimit() == 60.0f);
        }
    }
}
