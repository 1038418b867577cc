/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 * How MorphGeometry stores its targets for the GPU (MorphGeometryBuffers.cpp): full and half floats, one
 * target a texel or packed in groups, the halves' scale. */
#include "DiffuseSphere.h"
#include "NotifyCapture.h"
#include "TestGeometry.h"

#include <osgShaderFX/MorphGeometry.h>

#include <catch2/catch.hpp>

#include <osg/TextureBuffer>

#include <algorithm>
#include <cmath>

using osgShaderFX::MorphGeometry;
using osgShaderFX::test::NotifyCapture;

namespace {

using osgShaderFX::test::scaled;

osg::ref_ptr<MorphGeometry> sphereMorph()
{
    return new MorphGeometry(*osgShaderFX::scenes::createSphereGeometry(osg::Vec3(), 1.0f, 16, 8),
                             osg::CopyOp::DEEP_COPY_ARRAYS);
}

const osg::Vec3Array& vertices(const osg::Geometry& g)
{
    return *static_cast<const osg::Vec3Array*>(g.getVertexArray());
}

} // namespace

TEST_CASE("HALF_FLOAT stores the targets in 16-bit floats, and a morph beyond 65504 in full ones, with a message",
          "[MorphGeometry][bad-input]")
{
    auto formatOf = [](const osg::StateSet* ss, unsigned int unit) {
        auto* buffer =
            dynamic_cast<const osg::TextureBuffer*>(ss->getTextureAttribute(unit, osg::StateAttribute::TEXTURE));
        return buffer ? GLenum(buffer->getInternalFormat()) : GLenum(0);
    };
    osg::ref_ptr<MorphGeometry> m = sphereMorph();
    const osg::Vec3Array& base = vertices(*m);
    REQUIRE(m->addTarget(scaled(base, 2.0f).get(), scaled(base, -1.0f).get(), MorphGeometry::ABSOLUTE, 0.5f) == 0);
    CHECK(formatOf(m->getMorphStateSet(), 6) == GL_RGBA32F_ARB);
    CHECK(formatOf(m->getMorphStateSet(), 7) == GL_RGBA32F_ARB);
    m->setTargetPrecision(MorphGeometry::HALF_FLOAT);
    CHECK(formatOf(m->getMorphStateSet(), 6) == GL_RGBA16F_ARB);
    CHECK(formatOf(m->getMorphStateSet(), 7) == GL_RGBA16F_ARB);
    // 7e4 is past the largest half, 65504.
    osg::ref_ptr<osg::Vec3Array> far = scaled(base, 1.0f, osg::Vec3(7e4f, 0, 0));
    REQUIRE(m->addTarget(far.get(), nullptr, MorphGeometry::ABSOLUTE, 0.25f, "far") == 1);
    NotifyCapture capture;
    CHECK(formatOf(m->getMorphStateSet(), 6) == GL_RGBA32F_ARB);
    CHECK(capture.contains("target 1 'far' moves a vertex by 70000"));
    CHECK(capture.contains("TargetPrecision HALF_FLOAT not used"));
}

TEST_CASE("packed targets: groups of 4 floats or 8 halves, an axis a texel, where they save fetches", "[MorphGeometry]")
{
    // Five targets weighted at once (STATIC): packed in groups of K, vertex v's group g in texels
    // 3 (v G + g) + axis, target s of the group in lane s % K. In floats 2 groups of 4 (6 texels a vertex),
    // in halves 1 group of 8 (3 texels), two halves a 32-bit lane, the even target low, each target scaled
    // to the top of the half's range. Three targets stay one a texel (packing starts where 3 fetches a group
    // beat one a target). The halves decoded here from the IEEE 754 layout (sign, 5 exponent bits, 10
    // mantissa bits).
    osg::ref_ptr<MorphGeometry> m = sphereMorph();
    const osg::Vec3Array& base = vertices(*m);
    std::vector<osg::ref_ptr<osg::Vec3Array>> targets;
    auto dataOf = [&]() {
        auto* buffer = dynamic_cast<const osg::TextureBuffer*>(
            m->getMorphStateSet()->getTextureAttribute(6, osg::StateAttribute::TEXTURE));
        REQUIRE(buffer != nullptr);
        return buffer->getBufferData();
    };
    for (int i = 0; i < 5; ++i)
    {
        targets.push_back(scaled(base, 1.5f + 0.25f * float(i), osg::Vec3(0.1f * float(i), -0.3f, 0.05f)));
        REQUIRE(m->addTarget(targets.back().get(), nullptr, MorphGeometry::ABSOLUTE, 0.2f) == i);
        // Three targets: one fetch each, unpacked.
        if (i == 2) CHECK(m->getMorphStateSet()->getDefinePair("SFX_MORPH_PACKED") == nullptr);
    }
    REQUIRE(m->getMorphStateSet()->getDefinePair("SFX_MORPH_PACKED") != nullptr);
    CHECK(m->getMorphStateSet()->getDefinePair("SFX_MORPH_PACKED")->first == "4");
    auto displacement = [&](unsigned int s, unsigned int v, int axis) {
        return (*targets[s])[v][axis] - base[v][axis];
    };
    auto decodeHalf = [](unsigned int h) {
        const int e = int((h >> 10) & 31u), mantissa = int(h & 1023u);
        const double magnitude =
            e == 0 ? std::ldexp(double(mantissa), -24) : std::ldexp(1.0 + double(mantissa) / 1024.0, e - 15);
        return (h & 0x8000u) ? -magnitude : magnitude;
    };
    const unsigned int n = static_cast<unsigned int>(base.size());
    {
        const auto* data = dynamic_cast<const osg::Vec4Array*>(dataOf());
        REQUIRE(data != nullptr);
        REQUIRE(data->size() == 6 * n);
        for (unsigned int v : {0u, n / 2, n - 1})
            for (unsigned int s = 0; s < 8; ++s)
                for (int axis = 0; axis < 3; ++axis)
                {
                    const float stored = (*data)[3 * (v * 2 + s / 4) + unsigned(axis)][int(s % 4)];
                    CHECK(stored == Approx(s < 5 ? displacement(s, v, axis) : 0.0f).margin(1e-6));
                }
    }
    m->setTargetPrecision(MorphGeometry::HALF_FLOAT);
    CHECK(m->getMorphStateSet()->getDefinePair("SFX_MORPH_PACKED")->first == "8");
    const auto* data = dynamic_cast<const osg::Vec4uiArray*>(dataOf());
    REQUIRE(data != nullptr);
    REQUIRE(data->size() == 3 * n);
    // Each target's halves scaled by 2^k, the largest k that keeps its largest component within 65504; its
    // weight (0.2) times 2^-k in the uniform, so the blend is the same.
    const osg::Uniform* weights = m->getMorphStateSet()->getUniform("sfx_morphPackedWeights");
    REQUIRE(weights != nullptr);
    REQUIRE(weights->getNumElements() == 2);
    for (unsigned int s = 0; s < 8; ++s)
    {
        double largest = 0.0, largestStored = 0.0;
        for (unsigned int v = 0; v < n && s < 5; ++v)
            for (int axis = 0; axis < 3; ++axis)
                largest = std::max(largest, std::fabs(double(displacement(s, v, axis))));
        int k = 64;
        while (largest > 0.0 && std::ldexp(largest, k) > 65504.0) --k;
        if (largest == 0.0) k = 0;
        for (unsigned int v = 0; v < n; ++v)
            for (int axis = 0; axis < 3; ++axis)
            {
                const unsigned int word = (*data)[3 * v + unsigned(axis)][int(s / 2)];
                const double value = decodeHalf(s % 2 ? word >> 16 : word & 0xffffu);
                const double exact = s < 5 ? std::ldexp(double(displacement(s, v, axis)), k) : 0.0;
                if (!(std::fabs(value - exact) <= std::fabs(exact) * std::ldexp(1.0, -11) + std::ldexp(1.0, -24)))
                    FAIL_CHECK("target " << s << " vertex " << v << " axis " << axis << ": " << value << " for "
                                         << exact);
                largestStored = std::max(largestStored, std::fabs(value));
            }
        INFO("target " << s << ": scaled by 2^" << k << ", largest stored " << largestStored);
        if (s < 5) CHECK(largestStored > 32768.0 * (1.0 - std::ldexp(1.0, -11)));
        osg::Vec4 w;
        weights->getElement(s / 4, w);
        CHECK(double(w[int(s % 4)]) == Approx(s < 5 ? std::ldexp(0.2, -k) : 0.0).epsilon(1e-7));
    }
    // A target's positions and normals share its weight, so one scale: from the larger of the two (here the
    // normals, 50 times the positions), else the normals would scale past 65504 to infinity.
    {
        osg::ref_ptr<MorphGeometry> both = sphereMorph();
        both->setTargetPrecision(MorphGeometry::HALF_FLOAT);
        osg::ref_ptr<osg::Vec3Array> d = new osg::Vec3Array(n), dn = new osg::Vec3Array(n);
        std::fill(d->begin(), d->end(), osg::Vec3(0.01f, -0.005f, 0.0f));
        std::fill(dn->begin(), dn->end(), osg::Vec3(0.5f, 0.25f, -0.125f));
        for (int i = 0; i < 4; ++i) REQUIRE(both->addTarget(d.get(), dn.get(), MorphGeometry::RELATIVE, 0.25f) == i);
        auto* normals = dynamic_cast<const osg::TextureBuffer*>(
            both->getMorphStateSet()->getTextureAttribute(7, osg::StateAttribute::TEXTURE));
        auto* positions = dynamic_cast<const osg::TextureBuffer*>(
            both->getMorphStateSet()->getTextureAttribute(6, osg::StateAttribute::TEXTURE));
        REQUIRE(normals != nullptr);
        REQUIRE(positions != nullptr);
        const auto* normalData = dynamic_cast<const osg::Vec4uiArray*>(normals->getBufferData());
        const auto* positionData = dynamic_cast<const osg::Vec4uiArray*>(positions->getBufferData());
        REQUIRE(normalData != nullptr);
        REQUIRE(positionData != nullptr);
        const int k = 16; // 0.5 2^16 = 32768
        for (int axis = 0; axis < 3; ++axis)
        {
            const unsigned int nw = (*normalData)[3 * (n / 2) + unsigned(axis)][0];
            const unsigned int pw = (*positionData)[3 * (n / 2) + unsigned(axis)][0];
            CHECK(decodeHalf(nw & 0xffffu) == Approx(std::ldexp(double((*dn)[0][axis]), k)).epsilon(1e-3));
            CHECK(decodeHalf(pw >> 16) == Approx(std::ldexp(double((*d)[0][axis]), k)).epsilon(1e-3).margin(1e-9));
        }
    }
    // A largest component just short of a power of two (1.9999: 2^15 times it would round past 65504 to
    // infinity) takes the step below, 2^14.
    {
        osg::ref_ptr<MorphGeometry> top = sphereMorph();
        top->setTargetPrecision(MorphGeometry::HALF_FLOAT);
        osg::ref_ptr<osg::Vec3Array> d = new osg::Vec3Array(n);
        std::fill(d->begin(), d->end(), osg::Vec3(1.9999f, -1.0f, 0.5f));
        for (int i = 0; i < 4; ++i) REQUIRE(top->addTarget(d.get(), nullptr, MorphGeometry::RELATIVE, 0.25f) == i);
        auto* buffer = dynamic_cast<const osg::TextureBuffer*>(
            top->getMorphStateSet()->getTextureAttribute(6, osg::StateAttribute::TEXTURE));
        REQUIRE(buffer != nullptr);
        const auto* words = dynamic_cast<const osg::Vec4uiArray*>(buffer->getBufferData());
        REQUIRE(words != nullptr);
        for (int axis = 0; axis < 3; ++axis)
            CHECK(decodeHalf((*words)[unsigned(axis)][1] & 0xffffu) ==
                  Approx(std::ldexp(double((*d)[0][axis]), 14)).epsilon(1e-3));
    }
    // Where the weights change by themselves, one target a fetch, in RGBA16F.
    m->setWeightMode(MorphGeometry::ANIMATED);
    CHECK(m->getMorphStateSet()->getDefinePair("SFX_MORPH_PACKED") == nullptr);
}
