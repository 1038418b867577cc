/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * MorphGeometry under OSMesa. Positions are read back exactly: a debug
 * variant draws vertex v as a point at pixel v of an RGBA32F target, carrying
 * its morphed position as colour, and the test compares every vertex with
 * p0 + sum w_i d_i computed in double from the test's own arrays and its own
 * closed-form curve.
 */
#include "DiffuseSphere.h"
#include "ImageCompare.h"
#include "MorphScene.h"
#include "RenderHelpers.h"
#include "ReportTable.h"

#include <offscreen/OffscreenRenderer.h>
#include <osgShaderFX/MorphGeometry.h>

#include <catch2/catch.hpp>

#include <osg/Geode>
#include <osg/LightModel>
#include <osg/LightSource>
#include <osg/Material>
#include <osg/Texture2D>
#include <osgDB/ReadFile>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <vector>

using namespace osgShaderFX;
using offscreen::GLMode;
using offscreen::PixelFormat;

namespace {

const int kDebugWidth = 32;

struct Fixture
{
    osg::ref_ptr<osg::Vec3Array> base, big, up; // base; target 0 absolute (x2 on x); target 1 relative (+z)
};

Fixture makeArrays(unsigned int segments = 24)
{
    Fixture f;
    osg::ref_ptr<osg::Geometry> sphere = scenes::createSphereGeometry(osg::Vec3(), 1.0f, segments, segments / 2);
    f.base = static_cast<osg::Vec3Array*>(sphere->getVertexArray());
    f.big = new osg::Vec3Array;
    f.up = new osg::Vec3Array;
    for (const osg::Vec3& p : *f.base)
    {
        f.big->push_back(osg::Vec3(2.0f * p.x(), p.y(), p.z()));
        f.up->push_back(osg::Vec3(0.1f * p.x(), 0.0f, 0.5f));
    }
    return f;
}

osg::ref_ptr<MorphGeometry> makeMorph(const Fixture& f)
{
    osg::ref_ptr<osg::Geometry> sphere = scenes::createSphereGeometry(osg::Vec3(), 1.0f, 24, 12);
    osg::ref_ptr<MorphGeometry> m = new MorphGeometry(*sphere, osg::CopyOp::DEEP_COPY_ARRAYS);
    m->setVertexArray(new osg::Vec3Array(*f.base));
    REQUIRE(m->addTarget(f.big.get(), nullptr, MorphGeometry::ABSOLUTE, 0.0f, "big") == 0);
    REQUIRE(m->addTarget(f.up.get(), nullptr, MorphGeometry::RELATIVE, 0.0f, "up") == 1);
    return m;
}

// `morph` drawn as one point per vertex: the same MorphGeometry object (arrays and targets shared), so
// that weights set on it between renders reach the GPU through its own uniform.
osg::ref_ptr<MorphGeometry> asPoints(const MorphGeometry& morph)
{
    osg::ref_ptr<MorphGeometry> points = new MorphGeometry(morph);
    points->removePrimitiveSet(0, points->getNumPrimitiveSets());
    points->addPrimitiveSet(new osg::DrawArrays(GL_POINTS, 0, int(morph.getVertexArray()->getNumElements())));
    return points;
}

// What the vertex stage computed for every vertex of `points` (drawn with asPoints): its morphed
// position, or with `normals` its blended object-space normal, read back from an RGBA32F target.
std::vector<osg::Vec3> readBack(MorphGeometry& points, GLMode mode, double time, bool normals = false)
{
    const unsigned int n = points.getVertexArray()->getNumElements();
    const int height = int((n + kDebugWidth - 1) / kDebugWidth);
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    geode->addDrawable(&points);
    osg::StateSet* ss = geode->getOrCreateStateSet();
    ss->setDefine(normals ? "SFX_MORPH_DEBUG_NORMALS" : "SFX_MORPH_DEBUG_POSITIONS");
    ss->addUniform(new osg::Uniform("sfx_debugSize", kDebugWidth, height));

    offscreen::RenderSettings settings;
    settings.width = kDebugWidth;
    settings.height = unsigned(height);
    settings.pixelFormat = PixelFormat::RGBA32F;
    settings.glMode = mode;
    settings.time = time;
    settings.clearColor = osg::Vec4(std::nanf(""), 0, 0, 0); // a vertex that is not drawn shows up
    offscreen::OffscreenRenderer renderer;
    osg::ref_ptr<osg::Image> image = renderer.render(geode.get(), settings);
    geode->removeDrawables(0, 1);
    INFO(renderer.error());
    REQUIRE(image.valid());
    std::vector<osg::Vec3> out;
    for (unsigned int v = 0; v < n; ++v)
    {
        const osg::Vec4 c = test::pixelAt(*image, int(v % kDebugWidth), int(v / kDebugWidth));
        out.push_back(osg::Vec3(c.r(), c.g(), c.b()));
    }
    return out;
}

std::vector<osg::Vec3> renderPositions(MorphGeometry& points, GLMode mode, double time)
{
    return readBack(points, mode, time, false);
}

double smoothstep(double e0, double e1, double x)
{
    const double t = std::min(std::max((x - e0) / (e1 - e0), 0.0), 1.0);
    return t * t * (3 - 2 * t);
}

// The weights MorphGeometry.h documents at time t, computed here from the morph's public parameters:
// the curve of fract(t / period); set weights times the curve when time-driven; in a sequence the
// curve walks base, target 0, target 1, ... : u = curve * n, target floor(u) at fract(u), the one
// before it at 1 - fract(u).
std::vector<double> documentedWeights(const MorphGeometry& m, double t)
{
    const std::size_t n = m.getNumTargets();
    std::vector<double> w(n, 0.0);
    const double x = t / m.getPeriod() - std::floor(t / m.getPeriod());
    double curve = 0.0;
    switch (m.getCurve())
    {
    case MorphGeometry::SMOOTH_THERE_AND_BACK:
        curve = smoothstep(0, 0.5, x) - smoothstep(0.5, 1, x);
        break;
    case MorphGeometry::LINEAR_THERE_AND_BACK:
        curve = 1 - std::fabs(2 * x - 1);
        break;
    case MorphGeometry::SMOOTH_ONE_WAY:
        curve = smoothstep(0, 1, x);
        break;
    case MorphGeometry::LINEAR_ONE_WAY:
        curve = x;
        break;
    }
    for (std::size_t i = 0; i < n; ++i)
    {
        if (m.getWeightMode() == MorphGeometry::STATIC) w[i] = m.getWeight(unsigned(i));
        if (m.getWeightMode() == MorphGeometry::TIME_DRIVEN) w[i] = curve * m.getWeight(unsigned(i));
    }
    if (m.getWeightMode() == MorphGeometry::SEQUENCE && n > 0)
    {
        const double u = curve * n;
        const std::size_t k = std::min(std::size_t(u), n - 1);
        w[k] = u - k;
        if (k > 0) w[k - 1] = 1 - (u - k);
    }
    return w;
}

// p0 + w0 (big - p0) + w1 up, in double.
double worstError(const Fixture& f, const std::vector<osg::Vec3>& got, double w0, double w1)
{
    double worst = 0.0;
    for (std::size_t v = 0; v < got.size(); ++v)
        for (int c = 0; c < 3; ++c)
        {
            const double p0 = (*f.base)[v][c];
            const double expected = p0 + w0 * (double((*f.big)[v][c]) - p0) + w1 * double((*f.up)[v][c]);
            const double d = std::fabs(double(got[v][c]) - expected);
            worst = std::max(worst, std::isfinite(d) ? d : 1e30);
        }
    return worst;
}

} // namespace

TEST_CASE("morphed positions match the CPU blend at set weights", "[render][MorphGeometry]")
{
    const GLMode mode = GENERATE(GLMode::Compatibility, GLMode::Aliasing);
    const Fixture f = makeArrays();
    osg::ref_ptr<MorphGeometry> m = asPoints(*makeMorph(f));
    // Weights changed on the one object between renders, negative and past 1 allowed.
    m->setAllowWeightsOutsideUnitRange(true);
    const std::pair<double, double> weights[] = {{0, 0},         {1, 0}, {0, 1},      {0.5, 0.25},
                                                 {0.125, 0.875}, {1, 1}, {-0.5, 1.5}, {0.75, -0.25}};
    for (const auto& w : weights)
    {
        m->setWeight(0, float(w.first));
        m->setWeight(1, float(w.second));
        const double worst = worstError(f, renderPositions(*m, mode, 0.0), w.first, w.second);
        INFO("weights " << w.first << ", " << w.second << ": worst " << worst);
        CHECK(worst < 4e-6);
    }
}

TEST_CASE("HALF_FLOAT targets morph within a half float's rounding of each displacement", "[render][MorphGeometry]")
{
    // IEEE 754 half: 11 significant bits, so a displacement component d is stored within 2^-11 |d| (2^-25
    // below the normal range); the blend of such components at weights w within sum |w| 2^-11 |d|, per
    // component, plus float's own 4e-6 (the test above).
    const GLMode mode = GENERATE(GLMode::Compatibility, GLMode::Aliasing);
    const Fixture f = makeArrays();
    osg::ref_ptr<MorphGeometry> m = asPoints(*makeMorph(f));
    m->setTargetPrecision(MorphGeometry::HALF_FLOAT);
    m->setAllowWeightsOutsideUnitRange(true);
    for (const auto& w : {std::pair<double, double>{0.5, 0.25}, {1, 1}, {-0.5, 1.5}})
    {
        m->setWeight(0, float(w.first));
        m->setWeight(1, float(w.second));
        const std::vector<osg::Vec3> got = renderPositions(*m, mode, 0.0);
        double worst = 0.0, worstOverBound = 0.0;
        for (std::size_t v = 0; v < got.size(); ++v)
            for (int c = 0; c < 3; ++c)
            {
                const double p0 = (*f.base)[v][c], d0 = double((*f.big)[v][c]) - p0, d1 = (*f.up)[v][c];
                const double expected = p0 + w.first * d0 + w.second * d1;
                const double halfStep = std::ldexp(1.0, -11), tiny = std::ldexp(1.0, -25);
                const double bound = std::fabs(w.first) * std::max(halfStep * std::fabs(d0), tiny) +
                                     std::fabs(w.second) * std::max(halfStep * std::fabs(d1), tiny) + 4e-6;
                const double e = std::fabs(double(got[v][c]) - expected);
                worst = std::max(worst, std::isfinite(e) ? e : 1e30);
                worstOverBound = std::max(worstOverBound, std::isfinite(e) ? e / bound : 1e30);
            }
        INFO("weights " << w.first << ", " << w.second << ": worst " << worst << ", " << worstOverBound
                        << " of the bound");
        CHECK(worstOverBound <= 1.0);
        // Not by chance: in full floats the worst is under 4e-6.
        CHECK(worst > 1e-5);
    }
    // Displacements below the smallest normal half (6.1e-5) are kept as subnormal halves, not flushed to 0.
    osg::ref_ptr<osg::Vec3Array> tiny = new osg::Vec3Array;
    for (std::size_t v = 0; v < f.base->size(); ++v) tiny->push_back(osg::Vec3(3e-5f, -1.5e-5f, 4e-5f));
    osg::ref_ptr<MorphGeometry> small = new MorphGeometry(*m, osg::CopyOp::SHALLOW_COPY);
    small->removeTargets();
    REQUIRE(small->addTarget(tiny.get(), nullptr, MorphGeometry::RELATIVE, 1.0f) == 0);
    small->setTargetPrecision(MorphGeometry::HALF_FLOAT);
    const std::vector<osg::Vec3> got = renderPositions(*small, mode, 0.0);
    double worst = 0.0;
    for (std::size_t v = 0; v < got.size(); ++v)
        worst = std::max(worst, double((got[v] - ((*f.base)[v] + (*tiny)[v])).length()));
    INFO("subnormal displacements: worst " << worst);
    CHECK(worst < 6e-6);
}

TEST_CASE("time-driven morphs follow the curve at its knees, also after 1e7 s", "[render][MorphGeometry]")
{
    const GLMode mode = GENERATE(GLMode::Compatibility, GLMode::Aliasing);
    const Fixture f = makeArrays();
    osg::ref_ptr<MorphGeometry> m = asPoints(*makeMorph(f));
    m->setWeight(0, 1.0f);
    m->setWeight(1, 0.5f);
    m->setWeightMode(MorphGeometry::TIME_DRIVEN);
    m->setPeriod(4.0);
    // Times that are not exact in float among them: a phase wrapped in float is off at 1e7 + 0.3 s.
    for (double t : {0.0, 0.5, 1.0, 2.0, 3.0, 3.75, 1e5 + 0.7, 123456.789, 1e7 + 0.3, 1e7 + 2.0})
    {
        const double phase = std::fmod(t, 4.0) / 4.0;
        const double curve = smoothstep(0, 0.5, phase) - smoothstep(0.5, 1, phase);
        const double worst = worstError(f, renderPositions(*m, mode, t), curve, 0.5 * curve);
        INFO("t = " << t << " s, curve " << curve << ": worst " << worst);
        CHECK(worst < 2e-6);
    }
}

TEST_CASE("morphed normals match the blend n0 + sum w dn in double, cancelling ones keep the base normal",
          "[render][MorphGeometry]")
{
    const GLMode mode = GENERATE(GLMode::Compatibility, GLMode::Aliasing);
    osg::ref_ptr<osg::Geometry> sphere = scenes::createSphereGeometry(osg::Vec3(), 1.0f, 24, 12);
    const osg::Vec3Array& base = *static_cast<const osg::Vec3Array*>(sphere->getVertexArray());
    const osg::Vec3Array& n0 = *static_cast<const osg::Vec3Array*>(sphere->getNormalArray());
    // Target 0: an ellipsoid's positions with its own normals (absolute); target 1: a relative tilt.
    osg::ref_ptr<osg::Vec3Array> ellipsoid = new osg::Vec3Array, ellipsoidNormals = new osg::Vec3Array;
    osg::ref_ptr<osg::Vec3Array> tilt = new osg::Vec3Array, tiltNormals = new osg::Vec3Array;
    for (std::size_t v = 0; v < base.size(); ++v)
    {
        const osg::Vec3& p = base[v];
        ellipsoid->push_back(osg::Vec3(2.0f * p.x(), p.y(), p.z()));
        osg::Vec3 n(p.x() / 2.0f, p.y(), p.z());
        n.normalize();
        ellipsoidNormals->push_back(n);
        tilt->push_back(osg::Vec3());
        tiltNormals->push_back(osg::Vec3(0.25f, -0.5f * p.z(), 0.125f));
    }
    osg::ref_ptr<MorphGeometry> m = new MorphGeometry(*sphere, osg::CopyOp::DEEP_COPY_ARRAYS);
    REQUIRE(m->addTarget(ellipsoid.get(), ellipsoidNormals.get(), MorphGeometry::ABSOLUTE) == 0);
    REQUIRE(m->addTarget(tilt.get(), tiltNormals.get(), MorphGeometry::RELATIVE) == 1);
    m->setAllowWeightsOutsideUnitRange(true);
    osg::ref_ptr<MorphGeometry> points = asPoints(*m);
    const std::pair<double, double> weights[] = {{0, 0}, {1, 0}, {0, 1}, {0.5, 0.25}, {-0.5, 1.5}};
    for (const auto& w : weights)
    {
        points->setWeight(0, float(w.first));
        points->setWeight(1, float(w.second));
        const std::vector<osg::Vec3> got = readBack(*points, mode, 0.0, true);
        double worst = 0.0;
        for (std::size_t v = 0; v < got.size(); ++v)
        {
            const osg::Vec3d expected = osg::Vec3d(n0[v]) +
                                        (osg::Vec3d((*ellipsoidNormals)[v]) - osg::Vec3d(n0[v])) * w.first +
                                        osg::Vec3d((*tiltNormals)[v]) * w.second;
            const double d = (osg::Vec3d(got[v]) - expected).length();
            worst = std::max(worst, std::isfinite(d) ? d : 1e30);
        }
        INFO("weights " << w.first << ", " << w.second << ": worst " << worst);
        CHECK(worst < 4e-6);
    }

    // n and -n at weight 0.5 sum to zero: the base normal is kept, not a zero vector (a black pixel).
    osg::ref_ptr<osg::Vec3Array> flipped = new osg::Vec3Array;
    for (const osg::Vec3& n : n0) flipped->push_back(-n);
    osg::ref_ptr<MorphGeometry> cancel = new MorphGeometry(*sphere, osg::CopyOp::DEEP_COPY_ARRAYS);
    REQUIRE(cancel->addTarget(new osg::Vec3Array(base), flipped.get(), MorphGeometry::ABSOLUTE, 0.5f) == 0);
    osg::ref_ptr<MorphGeometry> cancelPoints = asPoints(*cancel);
    const std::vector<osg::Vec3> kept = readBack(*cancelPoints, mode, 0.0, true);
    double worst = 0.0;
    for (std::size_t v = 0; v < kept.size(); ++v)
    {
        const double d = (kept[v] - n0[v]).length();
        worst = std::max(worst, std::isfinite(d) ? d : 1e30);
    }
    INFO("cancelling normals: worst distance from the base normal " << worst);
    CHECK(worst < 1e-6);
}

TEST_CASE("packed targets: ten weighted at once morph positions and normals as the blend in double",
          "[render][MorphGeometry]")
{
    // Ten targets (RELATIVE, with normals), the first at weight 0 (not stored: the others' slots start at 0),
    // nine weighted at once, one of them negative: packed in 3 groups of 4 floats or 2 groups of 8 halves (the
    // last partly empty). Against p0 + sum w_i d_i and n0 + sum w_i dn_i in double: float's 4e-6 per unit of
    // sum |w|, and in halves also each component's rounding, sum |w_i| max(2^-11 |d_i|, 2^-25).
    const GLMode mode = GENERATE(GLMode::Compatibility, GLMode::Aliasing);
    const bool half = GENERATE(false, true);
    INFO((half ? "HALF_FLOAT" : "FULL_FLOAT")
         << " in " << (mode == GLMode::Compatibility ? "compatibility" : "aliasing"));
    osg::ref_ptr<osg::Geometry> sphere = scenes::createSphereGeometry(osg::Vec3(), 1.0f, 24, 12);
    const osg::Vec3Array& base = *static_cast<const osg::Vec3Array*>(sphere->getVertexArray());
    const osg::Vec3Array& n0 = *static_cast<const osg::Vec3Array*>(sphere->getNormalArray());
    osg::ref_ptr<MorphGeometry> m = new MorphGeometry(*sphere, osg::CopyOp::DEEP_COPY_ARRAYS);
    m->setAllowWeightsOutsideUnitRange(true);
    if (half) m->setTargetPrecision(MorphGeometry::HALF_FLOAT);
    std::vector<osg::ref_ptr<osg::Vec3Array>> d, dn;
    std::vector<double> w;
    for (int i = 0; i < 10; ++i)
    {
        d.push_back(new osg::Vec3Array);
        dn.push_back(new osg::Vec3Array);
        for (const osg::Vec3& p : base)
        {
            d.back()->push_back(osg::Vec3(0.3f * std::sin(float(i) + 2.0f * p.x()), 0.2f * std::cos(float(i) * p.y()),
                                          0.05f * float(i) * p.z()));
            dn.back()->push_back(osg::Vec3(0.1f * float(i % 3), -0.2f * p.z(), 0.05f * float(i)));
        }
        w.push_back(i == 0 ? 0.0 : (i == 4 ? -0.35 : 0.04 * i));
        REQUIRE(m->addTarget(d.back().get(), dn.back().get(), MorphGeometry::RELATIVE, float(w.back())) == i);
    }
    REQUIRE(m->getMorphStateSet()->getDefinePair("SFX_MORPH_PACKED") != nullptr);
    CHECK(m->getMorphStateSet()->getDefinePair("SFX_MORPH_PACKED")->first == (half ? "8" : "4"));
    osg::ref_ptr<MorphGeometry> points = asPoints(*m);
    // Then one weight changed on the static morph: its next frame draws the new blend.
    for (int pass = 0; pass < 4; ++pass)
    {
        const bool normals = pass % 2 == 1;
        if (pass == 2) points->setWeight(6, float(w[6] = 0.6));
        const std::vector<osg::Vec3> got = readBack(*points, mode, 0.0, normals);
        double worstOverBound = 0.0, worst = 0.0;
        for (std::size_t v = 0; v < got.size(); ++v)
            for (int c = 0; c < 3; ++c)
            {
                double expected = normals ? n0[v][c] : base[v][c], bound = 4e-6;
                for (std::size_t i = 0; i < w.size(); ++i)
                {
                    const double di = normals ? (*dn[i])[v][c] : (*d[i])[v][c];
                    expected += float(w[i]) * di;
                    bound += std::fabs(w[i]) *
                             (4e-6 + (half ? std::max(std::ldexp(std::fabs(di), -11), std::ldexp(1.0, -25)) : 0.0));
                }
                const double e = std::fabs(double(got[v][c]) - expected);
                worst = std::max(worst, std::isfinite(e) ? e : 1e30);
                worstOverBound = std::max(worstOverBound, std::isfinite(e) ? e / bound : 1e30);
            }
        INFO((normals ? "normals" : "positions") << (pass >= 2 ? " after a weight changed" : "") << ": worst " << worst
                                                 << ", " << worstOverBound << " of the bound");
        CHECK(worstOverBound <= 1.0);
    }
    // Four displacements below the smallest normal half (6.1e-5), packed: scaled into the half's normal
    // range, not left subnormal (which llvmpipe's shader flushes to 0: a miss of 3.6e-5).
    osg::ref_ptr<MorphGeometry> small = new MorphGeometry(*points, osg::CopyOp::SHALLOW_COPY);
    small->removeTargets();
    osg::ref_ptr<osg::Vec3Array> tiny = new osg::Vec3Array(static_cast<unsigned int>(base.size()));
    std::fill(tiny->begin(), tiny->end(), osg::Vec3(3e-5f, -1.5e-5f, 4e-5f));
    for (unsigned int i = 0; i < 4; ++i)
        REQUIRE(small->addTarget(tiny.get(), nullptr, MorphGeometry::RELATIVE, 0.225f) == int(i));
    REQUIRE(small->getMorphStateSet()->getDefinePair("SFX_MORPH_PACKED") != nullptr);
    const std::vector<osg::Vec3> kept = readBack(*small, mode, 0.0, false);
    double worst = 0.0;
    for (std::size_t v = 0; v < kept.size(); ++v)
        worst = std::max(worst, double((kept[v] - (base[v] + (*tiny)[v] * 0.9f)).length()));
    INFO("subnormal displacements: worst " << worst);
    CHECK(worst < 6e-6);
}

TEST_CASE("a sequence walks the key shapes in order", "[render][MorphGeometry]")
{
    const Fixture f = makeArrays();
    osg::ref_ptr<MorphGeometry> m = asPoints(*makeMorph(f));
    m->setWeightMode(MorphGeometry::SEQUENCE);
    m->setCurve(MorphGeometry::LINEAR_ONE_WAY);
    m->setPeriod(2.0);
    // u = 2 t / period... with two targets u in [0, 2]: t = 0.5 -> u = 0.5 (halfway to target 0), t = 1.5 -> u = 1.5.
    CHECK(worstError(f, renderPositions(*m, GLMode::Compatibility, 0.5), 0.5, 0.0) < 2e-6);
    CHECK(worstError(f, renderPositions(*m, GLMode::Compatibility, 1.5), 0.5, 0.5) < 2e-6);
}

TEST_CASE("the bound reaches the target: a camera framing only the target shape sees it", "[render][MorphGeometry]")
{
    const Fixture f = makeArrays();
    osg::ref_ptr<osg::Geometry> sphere = scenes::createSphereGeometry(osg::Vec3(), 1.0f, 48, 24);
    osg::ref_ptr<MorphGeometry> m = new MorphGeometry(*sphere, osg::CopyOp::DEEP_COPY_ARRAYS);
    // A long bar along x: its tips at x = +-4, far outside the base sphere's bound.
    osg::ref_ptr<osg::Vec3Array> bar = new osg::Vec3Array;
    for (const osg::Vec3& p : *static_cast<osg::Vec3Array*>(m->getVertexArray()))
        bar->push_back(osg::Vec3(4.0f * p.x(), 0.3f * p.y(), 0.3f * p.z()));
    m->addTarget(bar.get(), nullptr, MorphGeometry::ABSOLUTE, 1.0f);
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    geode->addDrawable(m.get());

    offscreen::RenderSettings settings;
    settings.width = settings.height = 64;
    settings.frameFromBound = false;
    // Looking at the tip from close by: the base sphere is wholly outside this view.
    settings.view = {osg::Vec3d(3.6, -1.5, 0.0), osg::Vec3d(3.6, 0.0, 0.0), osg::Vec3d(0, 0, 1)};
    settings.fovy = 20.0;
    offscreen::OffscreenRenderer renderer;
    osg::ref_ptr<osg::Image> image = renderer.render(geode.get(), settings);
    REQUIRE(image.valid());
    int covered = 0;
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x)
        {
            const osg::Vec4 c = test::pixelAt(*image, x, y);
            covered += c.r() + c.g() + c.b() > 0.05f;
        }
    // The bar's cross-section at x = 3.6 has radius 0.3 sqrt(1 - 0.81) = 0.13: at 1.5 away and
    // a 20 degree field of view that is about 0.33 of the image height across.
    INFO("covered " << covered << " pixels");
    CHECK(covered > 200);
    CHECK(m->getBoundingBox().xMax() >= 4.0f - 1e-4f);
}

TEST_CASE("the morph example matches its golden", "[render][MorphGeometry][golden]")
{
    offscreen::RenderSettings settings;
    settings.width = settings.height = 128;
    settings.time = 1.0; // a quarter period: halfway between sphere and box
    osg::ref_ptr<osg::Image> compat = test::renderOrFail(scenes::createMorphScene().get(), settings);
    std::string report;
    const bool matched = test::matchesGolden(*compat, "MorphGeometry/sphere_to_box", test::Tolerance(), report);
    INFO(report);
    CHECK(matched);
}

TEST_CASE("the morph example renders alike in both GL modes and from its .osgt", "[render][MorphGeometry]")
{
    offscreen::RenderSettings settings;
    settings.width = settings.height = 128;
    settings.time = 1.0;
    osg::ref_ptr<osg::Node> scene = scenes::createMorphScene();
    osg::ref_ptr<osg::Image> compat = test::renderOrFail(scene.get(), settings);
    settings.glMode = GLMode::Aliasing;
    osg::ref_ptr<osg::Image> aliasing = test::renderOrFail(scene.get(), settings);
    test::Tolerance tight;
    tight.maxDelta = 1.0;
    tight.meanDelta = 0.05;
    CHECK(test::compareImages(*aliasing, *compat, tight).passed);

    osg::ref_ptr<osg::Node> loaded = osgDB::readRefNodeFile(std::string(OSGSHADERFX_EXAMPLE_DATA_DIR) + "/morph.osgt");
    REQUIRE(loaded.valid());
    settings.glMode = GLMode::Compatibility;
    osg::ref_ptr<osg::Image> fromFile = test::renderOrFail(loaded.get(), settings);
    // The file stores floats with 7 digits: a rounding step at most.
    CHECK(test::compareImages(*fromFile, *compat, tight).passed);
}

namespace {

struct StabilityCase
{
    const char* name;
    std::function<osg::ref_ptr<MorphGeometry>()> build;
    double time = 0.0;
};

osg::ref_ptr<osg::Vec3Array> transformed(const osg::Vec3Array& a, const std::function<osg::Vec3(const osg::Vec3&)>& f)
{
    osg::ref_ptr<osg::Vec3Array> out = new osg::Vec3Array;
    for (const osg::Vec3& v : a) out->push_back(f(v));
    return out;
}

osg::ref_ptr<MorphGeometry> sphereMorph(unsigned int segments = 16)
{
    return new MorphGeometry(*scenes::createSphereGeometry(osg::Vec3(), 1.0f, segments, segments / 2),
                             osg::CopyOp::DEEP_COPY_ARRAYS);
}

const osg::Vec3Array& baseOf(const MorphGeometry& m)
{
    return *static_cast<const osg::Vec3Array*>(m.getVertexArray());
}

osg::ref_ptr<MorphGeometry> withWeight(float weight, bool allowOutside)
{
    osg::ref_ptr<MorphGeometry> m = sphereMorph();
    m->setAllowWeightsOutsideUnitRange(allowOutside);
    m->addTarget(transformed(baseOf(*m), [](const osg::Vec3& p) { return p * 2.0f; }).get(), nullptr,
                 MorphGeometry::ABSOLUTE, weight);
    return m;
}

osg::ref_ptr<MorphGeometry> timeDriven()
{
    osg::ref_ptr<MorphGeometry> m = withWeight(1.0f, false);
    m->setWeightMode(MorphGeometry::TIME_DRIVEN);
    return m;
}

std::vector<StabilityCase> stabilityCases()
{
    std::vector<StabilityCase> cases;
    auto add = [&](const char* name, std::function<osg::ref_ptr<MorphGeometry>()> build, double time = 0.0) {
        cases.push_back({name, build, time});
    };
    add("weight 0", [] { return withWeight(0.0f, false); });
    add("weight 1", [] { return withWeight(1.0f, false); });
    add("weight -1 clamped", [] { return withWeight(-1.0f, false); });
    add("weight 2 clamped", [] { return withWeight(2.0f, false); });
    add("weight -1 allowed", [] { return withWeight(-1.0f, true); });
    add("weight 2 allowed", [] { return withWeight(2.0f, true); });
    add("weight NaN rejected", [] {
        osg::ref_ptr<MorphGeometry> m = withWeight(0.5f, false);
        m->setWeight(0, std::numeric_limits<float>::quiet_NaN());
        return m;
    });
    add("normals that cancel (n and -n at 0.5)", [] {
        osg::ref_ptr<MorphGeometry> m = sphereMorph();
        const osg::Vec3Array& normals = *static_cast<const osg::Vec3Array*>(m->getNormalArray());
        m->addTarget(new osg::Vec3Array(baseOf(*m)), transformed(normals, [](const osg::Vec3& n) { return -n; }).get(),
                     MorphGeometry::ABSOLUTE, 0.5f);
        return m;
    });
    add("degenerate triangles (a target collapsing every vertex to one point)", [] {
        osg::ref_ptr<MorphGeometry> m = sphereMorph();
        m->addTarget(transformed(baseOf(*m), [](const osg::Vec3&) { return osg::Vec3(0.2f, 0, 0); }).get(), nullptr,
                     MorphGeometry::ABSOLUTE, 1.0f);
        return m;
    });
    add("time 0", timeDriven, 0.0);
    add("time 1e5 s", timeDriven, 1e5 + 0.7);
    add("time 1e7 s", timeDriven, 1e7 + 0.3);
    add(
        "time-driven weight 2 allowed",
        [] {
            osg::ref_ptr<MorphGeometry> m = withWeight(2.0f, true);
            m->setWeightMode(MorphGeometry::TIME_DRIVEN);
            return m;
        },
        2.0);
    add("eight targets at once", [] {
        osg::ref_ptr<MorphGeometry> m = sphereMorph();
        for (int i = 0; i < 8; ++i)
            m->addTarget(transformed(baseOf(*m), [i](const osg::Vec3& p) { return p * (0.1f * i); }).get(), nullptr,
                         MorphGeometry::RELATIVE, 0.125f);
        return m;
    });
    add("32 targets", [] {
        osg::ref_ptr<MorphGeometry> m = sphereMorph();
        for (unsigned int i = 0; i < MorphGeometry::getMaxNumTargets(); ++i)
            m->addTarget(transformed(baseOf(*m), [](const osg::Vec3& p) { return p * 0.01f; }).get(), nullptr,
                         MorphGeometry::RELATIVE, 1.0f);
        return m;
    });
    add(
        "sequence halfway",
        [] {
            osg::ref_ptr<MorphGeometry> m = withWeight(1.0f, false);
            m->addTarget(new osg::Vec3Array(baseOf(*m)), nullptr, MorphGeometry::ABSOLUTE, 1.0f);
            m->setWeightMode(MorphGeometry::SEQUENCE);
            return m;
        },
        1.5);
    add("no normals", [] {
        osg::ref_ptr<osg::Geometry> g = scenes::createSphereGeometry(osg::Vec3(), 1.0f, 16, 8);
        g->setNormalArray(nullptr);
        osg::ref_ptr<MorphGeometry> m = new MorphGeometry(*g, osg::CopyOp::DEEP_COPY_ARRAYS);
        m->addTarget(transformed(baseOf(*m), [](const osg::Vec3& p) { return p * 1.5f; }).get(),
                     transformed(baseOf(*m), [](const osg::Vec3& p) { return p; }).get(), MorphGeometry::ABSOLUTE,
                     1.0f);
        return m;
    });
    add("triangle strip and fan, not indexed", [] {
        osg::ref_ptr<osg::Geometry> g = new osg::Geometry;
        osg::ref_ptr<osg::Vec3Array> v = new osg::Vec3Array;
        for (int i = 0; i < 8; ++i) v->push_back(osg::Vec3(float(i % 4) - 1.5f, 0, float(i / 4) - 0.5f));
        g->setVertexArray(v.get());
        g->addPrimitiveSet(new osg::DrawArrays(GL_TRIANGLE_STRIP, 0, 4));
        g->addPrimitiveSet(new osg::DrawArrays(GL_TRIANGLE_FAN, 4, 4));
        osg::ref_ptr<MorphGeometry> m = new MorphGeometry(*g, osg::CopyOp::DEEP_COPY_ARRAYS);
        m->addTarget(transformed(*v, [](const osg::Vec3& p) { return p + osg::Vec3(0, 0, 0.5f); }).get(), nullptr,
                     MorphGeometry::ABSOLUTE, 0.7f);
        return m;
    });
    add("huge displacement (3e13, the largest accepted is 1e15 / 33)", [] {
        osg::ref_ptr<MorphGeometry> m = sphereMorph();
        REQUIRE(m->addTarget(transformed(baseOf(*m), [](const osg::Vec3& p) { return p * 3e13f; }).get(), nullptr,
                             MorphGeometry::RELATIVE, 1e-13f) == 0);
        return m;
    });
    for (bool relative : {true, false})
        add(relative ? "offset 1e6, relative small displacements" : "offset 1e6, absolute small displacements",
            [relative] {
                osg::ref_ptr<osg::Geometry> g = scenes::createSphereGeometry(osg::Vec3(1e6f, 0, 0), 1.0f, 16, 8);
                osg::ref_ptr<MorphGeometry> m = new MorphGeometry(*g, osg::CopyOp::DEEP_COPY_ARRAYS);
                auto d = [](const osg::Vec3& p) { return osg::Vec3(0.001f * float(p.y()), 0, 0); };
                m->addTarget(relative ? transformed(baseOf(*m), d).get()
                                      : transformed(baseOf(*m), [d](const osg::Vec3& p) { return p + d(p); }).get(),
                             nullptr, relative ? MorphGeometry::RELATIVE : MorphGeometry::ABSOLUTE, 1.0f);
                return m;
            });
    return cases;
}

} // namespace

TEST_CASE("MorphGeometry stays finite on stiff and extreme inputs", "[render][MorphGeometry][RGBA32F]")
{
    const std::vector<StabilityCase> cases = stabilityCases();
    REQUIRE(cases.size() >= 20);
    for (const StabilityCase& c : cases)
    {
        INFO(c.name);
        osg::ref_ptr<MorphGeometry> m = c.build();
        REQUIRE(m.valid());
        // Shaded, framed from the bound: every texel finite.
        osg::ref_ptr<osg::Geode> geode = new osg::Geode;
        geode->addDrawable(m.get());
        offscreen::RenderSettings settings;
        settings.width = settings.height = 48;
        settings.pixelFormat = PixelFormat::RGBA32F;
        settings.time = c.time;
        offscreen::OffscreenRenderer renderer;
        osg::ref_ptr<osg::Image> image = renderer.render(geode.get(), settings);
        REQUIRE(image.valid());
        const test::NonFiniteScan scan = test::scanNonFinite(*image);
        INFO("first non-finite texel (" << scan.firstX << ", " << scan.firstY << ")");
        CHECK(scan.clean());
        CHECK(std::isfinite(m->getBoundingBox().radius()));

        // And every vertex's position as the GPU computed it, against p0 + sum w_i d_i in double with
        // the stored displacements and the documented weights.
        osg::ref_ptr<MorphGeometry> points = asPoints(*m);
        const std::vector<osg::Vec3> positions = renderPositions(*points, GLMode::Compatibility, c.time);
        const std::vector<double> weights = documentedWeights(*m, c.time);
        const osg::Vec3Array& base = *static_cast<const osg::Vec3Array*>(m->getVertexArray());
        double worst = 0.0;
        for (std::size_t v = 0; v < positions.size(); ++v)
        {
            osg::Vec3d expected = base[v];
            for (unsigned int i = 0; i < m->getNumTargets(); ++i)
                expected += osg::Vec3d((*m->getTargetDisplacements(i))[v]) * weights[i];
            CHECK(std::isfinite(positions[v].x() + positions[v].y() + positions[v].z()));
            const double scale = std::max(1.0, expected.length());
            worst = std::max(worst, (osg::Vec3d(positions[v]) - expected).length() / scale);
        }
        INFO("worst relative position difference " << worst);
        CHECK(worst < 1e-6);
        float largest = 0.0f;
        for (int y = 0; y < image->t(); ++y)
            for (int x = 0; x < image->s(); ++x)
            {
                const osg::Vec4 p = test::pixelAt(*image, x, y);
                for (int i = 0; i < 3; ++i)
                    if (std::isfinite(p[i])) largest = std::max(largest, std::fabs(p[i]));
            }
        test::ReportTable("stability", {"effect", "case", "variant", "largest value", "bound", "non-finite texels"},
                          true)
            .row({"MorphGeometry", c.name, "position error " + test::ReportTable::number(worst, 2),
                  test::ReportTable::number(largest), "-", std::to_string(scan.nanTexels + scan.infTexels)});
    }
}
