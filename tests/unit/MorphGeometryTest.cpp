/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE). */
#include "DiffuseSphere.h"
#include "EveryProperty.h"
#include "MorphScene.h"
#include "NotifyCapture.h"
#include "SerializerRoundTrip.h"
#include "TestGeometry.h"
#include "UniformSnapshot.h"

#include <osgShaderFX/MorphGeometry.h>

#include <catch2/catch.hpp>

#include <osg/Geode>
#include <osg/MatrixTransform>

#include <cmath>
#include <functional>
#include <limits>

using osgShaderFX::MorphGeometry;
using osgShaderFX::MorphTargetReport;
using osgShaderFX::test::NotifyCapture;

namespace {

using osgShaderFX::test::scaled;

osg::ref_ptr<MorphGeometry> sphereMorph(unsigned int segments = 16)
{
    return new MorphGeometry(*osgShaderFX::scenes::createSphereGeometry(osg::Vec3(), 1.0f, segments, segments / 2),
                             osg::CopyOp::DEEP_COPY_ARRAYS);
}

const osg::Vec3Array& vertices(const osg::Geometry& g)
{
    return *static_cast<const osg::Vec3Array*>(g.getVertexArray());
}

double smoothstep(double e0, double e1, double x)
{
    const double t = std::min(std::max((x - e0) / (e1 - e0), 0.0), 1.0);
    return t * t * (3 - 2 * t);
}

} // namespace

TEST_CASE("absolute targets are stored as displacements and blend as p0 + sum w d", "[MorphGeometry]")
{
    osg::ref_ptr<MorphGeometry> m = sphereMorph();
    const osg::Vec3Array& base = vertices(*m);
    REQUIRE(m->addTarget(scaled(base, 2.0f).get(), nullptr, MorphGeometry::ABSOLUTE, 0.0f, "double") == 0);
    REQUIRE(m->addTarget(scaled(base, 0.0f, osg::Vec3(0, 0, 1)).get(), nullptr, MorphGeometry::RELATIVE, 0.0f, "up") ==
            1);
    CHECK((*m->getTargetDisplacements(0))[5] == base[5]);
    CHECK((*m->getTargetDisplacements(1))[5] == osg::Vec3(0, 0, 1));
    for (unsigned int v : {0u, 5u, 77u})
    {
        const osg::Vec3 p = m->blendedPosition(v, {0.5f, 0.25f});
        const osg::Vec3 expected = base[v] * 1.5f + osg::Vec3(0, 0, 0.25f);
        CHECK((p - expected).length() < 1e-6f);
    }
}

TEST_CASE("bad targets are refused with a message naming them", "[MorphGeometry]")
{
    osg::ref_ptr<MorphGeometry> m = sphereMorph();
    const osg::Vec3Array& base = vertices(*m);
    NotifyCapture capture;
    osg::ref_ptr<osg::Vec3Array> shortArray = new osg::Vec3Array(3);
    CHECK(m->addTarget(shortArray.get(), nullptr, MorphGeometry::ABSOLUTE, 0.0f, "short") == -1);
    CHECK(capture.contains("target 0 'short' ignored: 3 positions for"));
    osg::ref_ptr<osg::Vec3Array> nan = scaled(base, 1.0f);
    (*nan)[4].y() = std::numeric_limits<float>::quiet_NaN();
    CHECK(m->addTarget(nan.get(), nullptr, MorphGeometry::ABSOLUTE, 0.0f, "nan") == -1);
    CHECK(capture.contains("'nan' ignored: it has NaN or infinite coordinates"));
    osg::ref_ptr<osg::Vec3Array> inf = scaled(base, 1.0f);
    (*inf)[0].x() = std::numeric_limits<float>::infinity();
    CHECK(m->addTarget(inf.get()) == -1);
    CHECK(m->addTarget(nullptr) == -1);
    CHECK(m->getNumTargets() == 0);

    osg::ref_ptr<MorphGeometry> empty = new MorphGeometry;
    CHECK(empty->addTarget(shortArray.get()) == -1);
    CHECK(capture.contains("no Vec3Array vertices to morph"));

    for (unsigned int i = 0; i < MorphGeometry::getMaxNumTargets(); ++i)
        REQUIRE(m->addTarget(scaled(base, 1.0f).get()) >= 0);
    CHECK(m->addTarget(scaled(base, 1.0f).get()) == -1);
    CHECK(capture.contains("at most 32 targets"));

    SECTION("normals of the wrong size are dropped, the target kept")
    {
        osg::ref_ptr<MorphGeometry> n = sphereMorph();
        osg::ref_ptr<osg::Vec3Array> fewNormals = new osg::Vec3Array(2);
        CHECK(n->addTarget(scaled(vertices(*n), 2.0f).get(), fewNormals.get()) == 0);
        CHECK(n->getTargetNormalDisplacements(0) == nullptr);
    }
}

TEST_CASE("weights: NaN rejected, clamped to [0,1] unless allowed", "[MorphGeometry]")
{
    osg::ref_ptr<MorphGeometry> m = sphereMorph();
    m->addTarget(scaled(vertices(*m), 2.0f).get(), nullptr, MorphGeometry::ABSOLUTE, 0.5f);
    NotifyCapture capture;
    m->setWeight(0, std::numeric_limits<float>::quiet_NaN());
    CHECK(m->getWeight(0) == 0.5f);
    CHECK(capture.contains("rejected"));
    m->setWeight(0, 2.0f);
    CHECK(m->getWeight(0) == 1.0f);
    m->setWeight(0, -1.0f);
    CHECK(m->getWeight(0) == 0.0f);
    m->setAllowWeightsOutsideUnitRange(true);
    m->setWeight(0, 2.0f);
    CHECK(m->getWeight(0) == 2.0f);
    m->setWeight(0, -1.0f);
    CHECK(m->getWeight(0) == -1.0f);
}

TEST_CASE("the time curves, wrapped in double", "[MorphGeometry]")
{
    osg::ref_ptr<MorphGeometry> m = sphereMorph();
    m->setPeriod(4.0);
    const double knees[] = {0.0, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0};
    for (double t : knees)
    {
        const double phase = std::fmod(t / 4.0, 1.0);
        m->setCurve(MorphGeometry::SMOOTH_THERE_AND_BACK);
        CHECK(m->curveValue(t) == Approx(smoothstep(0, 0.5, phase) - smoothstep(0.5, 1, phase)).margin(1e-12));
        m->setCurve(MorphGeometry::LINEAR_THERE_AND_BACK);
        CHECK(m->curveValue(t) == Approx(1 - std::fabs(2 * phase - 1)).margin(1e-12));
        m->setCurve(MorphGeometry::SMOOTH_ONE_WAY);
        CHECK(m->curveValue(t) == Approx(smoothstep(0, 1, phase)).margin(1e-12));
        m->setCurve(MorphGeometry::LINEAR_ONE_WAY);
        CHECK(m->curveValue(t) == Approx(phase).margin(1e-12));
    }
    m->setCurve(MorphGeometry::SMOOTH_THERE_AND_BACK);
    CHECK(m->curveValue(2.0) == Approx(1.0)); // the peak at half the period
    CHECK(m->curveValue(1.0) == Approx(0.5)); // the knee
    // Late, at times not exact in float: against the curve of fmod(t, period) / period (fmod is exact
    // in double), not against the morph's own value at an early time.
    for (double t : {1e5 + 0.3, 1e7 + 0.3, 1e7 + 2.7, 3.3e7 + 0.05, 123456.789})
    {
        const double phase = std::fmod(t, 4.0) / 4.0;
        INFO("t = " << t);
        CHECK(m->curveValue(t) == Approx(smoothstep(0, 0.5, phase) - smoothstep(0.5, 1, phase)).margin(1e-9));
    }

    NotifyCapture capture;
    m->setPeriod(0.0);
    m->setPeriod(std::numeric_limits<double>::quiet_NaN());
    CHECK(m->getPeriod() == 4.0);
    CHECK(capture.contains("Period"));
}

TEST_CASE("time-driven and sequence weights", "[MorphGeometry]")
{
    osg::ref_ptr<MorphGeometry> m = sphereMorph();
    for (int i = 0; i < 3; ++i)
        m->addTarget(scaled(vertices(*m), 1.0f + i).get(), nullptr, MorphGeometry::ABSOLUTE, 0.8f);
    m->setWeightMode(MorphGeometry::TIME_DRIVEN);
    m->setPeriod(2.0);
    std::vector<float> w = m->effectiveWeights(0.5); // the knee: curve 0.5
    CHECK(w[0] == Approx(0.4));
    CHECK(w[2] == Approx(0.4));

    m->setWeightMode(MorphGeometry::SEQUENCE);
    m->setCurve(MorphGeometry::LINEAR_ONE_WAY);
    w = m->effectiveWeights(2.0 * 0.5); // u = 1.5: halfway from target 0 to target 1
    CHECK(w[0] == Approx(0.5));
    CHECK(w[1] == Approx(0.5));
    CHECK(w[2] == 0.0f);
    w = m->effectiveWeights(2.0 * 0.1); // u = 0.3: base towards target 0
    CHECK(w[0] == Approx(0.3));
    CHECK(w[1] == 0.0f);
}

TEST_CASE("a static morph does no per-frame work, a driven one asks for update traversal", "[MorphGeometry]")
{
    osg::ref_ptr<MorphGeometry> m = sphereMorph();
    m->addTarget(scaled(vertices(*m), 2.0f).get(), nullptr, MorphGeometry::ABSOLUTE, 0.3f);
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    geode->addDrawable(m.get());
    CHECK(m->getUpdateCallback() == nullptr);
    CHECK(geode->getNumChildrenRequiringUpdateTraversal() == 0);
    CHECK(m->getMorphStateSet()->getDataVariance() != osg::Object::DYNAMIC);
    m->setWeightMode(MorphGeometry::TIME_DRIVEN);
    CHECK(geode->getNumChildrenRequiringUpdateTraversal() == 1);
    CHECK(m->getMorphStateSet()->getDataVariance() == osg::Object::DYNAMIC);
    CHECK(m->getUpdateCallback() == nullptr);
    m->setWeightMode(MorphGeometry::STATIC);
    CHECK(geode->getNumChildrenRequiringUpdateTraversal() == 0);
}

TEST_CASE("defines: the targets that can be weighted at once, normal morphing only with normals", "[MorphGeometry]")
{
    osg::ref_ptr<MorphGeometry> m = sphereMorph();
    const osg::Vec3Array& base = vertices(*m);
    m->addTarget(scaled(base, 2.0f).get());
    m->addTarget(scaled(base, 3.0f).get());
    const osg::StateSet* ss = m->getMorphStateSet();
    // Both at weight 0: nothing to blend, no buffer bound.
    CHECK(ss->getDefinePair("SFX_MORPH_TARGETS")->first == "0");
    CHECK(ss->getTextureAttributeList().empty());
    m->setWeight(1, 0.5f);
    CHECK(m->getMorphStateSet()->getDefinePair("SFX_MORPH_TARGETS")->first == "1");
    m->setWeight(0, 0.5f);
    ss = m->getMorphStateSet();
    CHECK(ss->getDefinePair("SFX_MORPH_TARGETS")->first == "2");
    // Where the weights change by themselves, every target.
    m->setWeight(1, 0.0f);
    m->setWeightMode(MorphGeometry::ANIMATED);
    CHECK(m->getMorphStateSet()->getDefinePair("SFX_MORPH_TARGETS")->first == "2");
    m->setWeightMode(MorphGeometry::STATIC);
    CHECK(m->getMorphStateSet()->getDefinePair("SFX_MORPH_TARGETS")->first == "1");
    ss = m->getMorphStateSet();
    CHECK(ss->getDefinePair("SFX_MORPH_NORMALS") == nullptr);
    CHECK(ss->getDefinePair("SFX_MORPH_VERTEX_COLORS") == nullptr);
    m->addTarget(scaled(base, 3.0f).get(), scaled(base, -1.0f).get(), MorphGeometry::ABSOLUTE, 0.25f);
    CHECK(m->getMorphStateSet()->getDefinePair("SFX_MORPH_NORMALS") != nullptr);
    m->setMorphNormals(false);
    CHECK(m->getMorphStateSet()->getDefinePair("SFX_MORPH_NORMALS") == nullptr);
    // The geometry's own texture units stay free.
    const osg::StateSet::TextureAttributeList& units = m->getMorphStateSet()->getTextureAttributeList();
    for (unsigned int u = 0; u < units.size() && u < 6; ++u) CHECK(units[u].empty());
}

TEST_CASE("the bounding box covers every reachable shape", "[MorphGeometry]")
{
    osg::ref_ptr<MorphGeometry> m = sphereMorph();
    const osg::Vec3Array& base = vertices(*m);
    m->addTarget(scaled(base, 1.0f, osg::Vec3(5, 0, 0)).get(), nullptr, MorphGeometry::ABSOLUTE, 0.0f);
    m->addTarget(scaled(base, 3.0f).get(), nullptr, MorphGeometry::ABSOLUTE, 0.0f);
    const osg::BoundingBox box = m->getBoundingBox();
    // Union of base [-1,1]^3, the moved copy [4,6]x[-1,1]^2, the 3x copy [-3,3]^3, and their sums:
    // the per-axis sum of extremes: x up to 1 + 5 + 2 = 8, down to -1 - 2 = -3.
    CHECK(box.xMax() >= 8.0f - 1e-4f);
    CHECK(box.xMin() <= -3.0f + 1e-4f);
    CHECK(box.zMax() >= 3.0f - 1e-4f);
    CHECK(box.xMax() <= 8.0f + 1e-3f); // and not much more

    m->setAllowWeightsOutsideUnitRange(true);
    m->setWeight(0, -2.0f);
    CHECK(m->getBoundingBox().xMin() <= -1.0f - 10.0f + 1e-3f - 2.0f);
}

TEST_CASE("meshes as they come: strips, fans, no normals, colours and texcoords kept", "[MorphGeometry]")
{
    osg::ref_ptr<osg::Geometry> g = new osg::Geometry;
    osg::ref_ptr<osg::Vec3Array> v = new osg::Vec3Array;
    for (int i = 0; i < 6; ++i) v->push_back(osg::Vec3(float(i % 3), float(i / 3), 0));
    g->setVertexArray(v.get());
    g->setColorArray(new osg::Vec4Array(6), osg::Array::BIND_PER_VERTEX);
    g->setTexCoordArray(0, new osg::Vec2Array(6), osg::Array::BIND_PER_VERTEX);
    g->addPrimitiveSet(new osg::DrawArrays(GL_TRIANGLE_STRIP, 0, 6));
    g->addPrimitiveSet(new osg::DrawArrays(GL_TRIANGLE_FAN, 0, 4));
    osg::ref_ptr<MorphGeometry> m = new MorphGeometry(*g);
    CHECK(m->getColorArray() != nullptr);
    CHECK(m->getTexCoordArray(0) != nullptr);
    CHECK(m->getNumPrimitiveSets() == 2);
    NotifyCapture capture;
    osg::setNotifyLevel(osg::NOTICE);
    CHECK(m->addTarget(scaled(*v, 2.0f).get(), scaled(*v, 1.0f).get()) == 0);
    osg::setNotifyLevel(osg::WARN);
    CHECK(m->getTargetNormalDisplacements(0) == nullptr); // no normals to morph: ignored, no crash
    CHECK(capture.contains("no per-vertex normals"));
    CHECK(m->getMorphStateSet()->getDefinePair("SFX_MORPH_VERTEX_COLORS") != nullptr);
}

TEST_CASE("the builder projects a unit sphere onto a cube of side 2 at known points", "[MorphGeometry][builder]")
{
    osg::ref_ptr<osg::Geometry> sphere = osgShaderFX::scenes::createSphereGeometry(osg::Vec3(), 1.0f, 24, 12);
    osg::ref_ptr<osg::Geode> cube = new osg::Geode;
    cube->addDrawable(osgShaderFX::scenes::createBoxGeometry(1.0f).get());
    osg::ref_ptr<osg::Vec3Array> positions = new osg::Vec3Array, normals = new osg::Vec3Array;
    MorphTargetReport report;
    unsigned int calls = 0;
    REQUIRE(osgShaderFX::projectOntoTarget(*sphere, *cube, osg::Vec3(), *positions, *normals, &report,
                                           [&](unsigned int, unsigned int) { return ++calls > 0; }));
    CHECK(calls >= 1);
    CHECK(report.vertices == vertices(*sphere).size());
    CHECK(report.misses == 0);
    CHECK(report.multipleHits == 0);
    for (std::size_t i = 0; i < positions->size(); ++i)
    {
        const osg::Vec3 d = vertices(*sphere)[i];
        // From the centre, direction d meets the cube at d / max|d_i|; the normal is that face's axis.
        const float m = std::max({std::fabs(d.x()), std::fabs(d.y()), std::fabs(d.z())});
        INFO("vertex " << i);
        CHECK(((*positions)[i] - d / m).length() < 1e-4f);
        int axis = 0;
        for (int c = 1; c < 3; ++c)
            if (std::fabs(d[c]) > std::fabs(d[axis])) axis = c;
        float second = 0.0f;
        for (int c = 0; c < 3; ++c)
            if (c != axis) second = std::max(second, std::fabs(d[c]));
        if (std::fabs(d[axis]) - second > 1e-3f) // not on an edge: one face, one normal
        {
            osg::Vec3 n;
            n[axis] = d[axis] > 0 ? 1.0f : -1.0f;
            CHECK(((*normals)[i] - n).length() < 1e-4f);
        }
    }
}

TEST_CASE("the builder's normals on a rotated and stretched target are its faces' normals", "[MorphGeometry][builder]")
{
    // A cube turned by 30 degrees about z, then stretched 2x along x: its faces are no longer at right
    // angles, and a normal carried like a direction (not by the inverse transpose) leaves its face.
    const osg::Matrix m = osg::Matrix::rotate(osg::DegreesToRadians(30.0), osg::Z_AXIS) * osg::Matrix::scale(2, 1, 1);
    osg::ref_ptr<osg::MatrixTransform> target = new osg::MatrixTransform(m);
    osg::ref_ptr<osg::Geode> box = new osg::Geode;
    box->addDrawable(osgShaderFX::scenes::createBoxGeometry(1.0f).get());
    target->addChild(box.get());
    // Each face's normal, from the cross product of two of its edges carried through the matrix.
    std::vector<osg::Vec3> faces;
    for (int axis = 0; axis < 3; ++axis)
        for (float side : {-1.0f, 1.0f})
        {
            osg::Vec3 u, v, n;
            u[(axis + 1) % 3] = 1.0f;
            v[(axis + 2) % 3] = 1.0f;
            n[axis] = side;
            osg::Vec3 normal = osg::Matrix::transform3x3(u, m) ^ osg::Matrix::transform3x3(v, m);
            normal.normalize();
            if (normal * osg::Matrix::transform3x3(n, m) < 0.0f) normal = -normal; // outwards
            faces.push_back(normal);
        }
    osg::ref_ptr<osg::Geometry> sphere = osgShaderFX::scenes::createSphereGeometry(osg::Vec3(), 0.5f, 16, 8);
    osg::ref_ptr<osg::Vec3Array> positions = new osg::Vec3Array, normals = new osg::Vec3Array;
    REQUIRE(osgShaderFX::projectOntoTarget(*sphere, *target, osg::Vec3(), *positions, *normals));
    for (std::size_t i = 0; i < normals->size(); ++i)
    {
        float nearest = 10.0f;
        for (const osg::Vec3& f : faces) nearest = std::min(nearest, ((*normals)[i] - f).length());
        INFO("vertex " << i << ": normal " << (*normals)[i].x() << " " << (*normals)[i].y() << " "
                       << (*normals)[i].z());
        CHECK(nearest < 1e-4f);
    }
}

TEST_CASE("the builder reports misses and multiple hits, and refuses empty targets", "[MorphGeometry][builder]")
{
    osg::ref_ptr<osg::Geometry> sphere = osgShaderFX::scenes::createSphereGeometry(osg::Vec3(), 1.0f, 16, 8);
    osg::ref_ptr<osg::Vec3Array> positions = new osg::Vec3Array, normals = new osg::Vec3Array;
    MorphTargetReport report;

    SECTION("a small box off to the side: most rays miss and take the closest surface point")
    {
        osg::ref_ptr<osg::MatrixTransform> away = new osg::MatrixTransform(osg::Matrix::translate(5, 5, 5));
        osg::ref_ptr<osg::Geode> box = new osg::Geode;
        box->addDrawable(osgShaderFX::scenes::createBoxGeometry(0.5f).get());
        away->addChild(box.get());
        REQUIRE(osgShaderFX::projectOntoTarget(*sphere, *away, osg::Vec3(), *positions, *normals, &report));
        CHECK(report.misses > report.vertices / 2);
        for (const osg::Vec3& p : *positions)
        {
            CHECK(p.x() >= 4.5f - 1e-4f);
            CHECK(p.x() <= 5.5f + 1e-4f);
        }
    }
    SECTION("a centre outside the cube: rays cross it twice; the nearest hit is kept")
    {
        osg::ref_ptr<osg::Geode> cube = new osg::Geode;
        cube->addDrawable(osgShaderFX::scenes::createBoxGeometry(2.0f).get());
        REQUIRE(osgShaderFX::projectOntoTarget(*sphere, *cube, osg::Vec3(-5, 0, 0), *positions, *normals, &report));
        CHECK(report.multipleHits > 0);
        // Every ray from (-5,0,0) through the unit sphere enters by the face x = -2 first.
        for (const osg::Vec3& p : *positions) CHECK(std::fabs(p.x() + 2.0f) < 1e-4f);
    }
    SECTION("an empty or zero-area target")
    {
        NotifyCapture capture;
        osg::ref_ptr<osg::Geode> empty = new osg::Geode;
        CHECK_FALSE(osgShaderFX::projectOntoTarget(*sphere, *empty, osg::Vec3(), *positions, *normals, &report));
        osg::ref_ptr<osg::Geometry> flat = new osg::Geometry;
        osg::ref_ptr<osg::Vec3Array> line = new osg::Vec3Array;
        for (int i = 0; i < 3; ++i) line->push_back(osg::Vec3(float(i), 0, 0));
        flat->setVertexArray(line.get());
        flat->addPrimitiveSet(new osg::DrawArrays(GL_TRIANGLES, 0, 3));
        empty->addDrawable(flat.get());
        CHECK_FALSE(osgShaderFX::projectOntoTarget(*sphere, *empty, osg::Vec3(), *positions, *normals, &report));
        CHECK(capture.contains("no triangles of non-zero area"));
        CHECK(positions->empty());
    }
}

TEST_CASE("every MorphGeometry property and target survives .osgt and .osgb", "[MorphGeometry][serializer]")
{
    const std::string fileType = GENERATE(std::string("Ascii"), std::string("Binary"));
    INFO(fileType);
    osg::ref_ptr<MorphGeometry> m = osgShaderFX::test::morphGeometryWithEveryProperty();
    const osg::Vec3Array& base = vertices(*m);
    osg::ref_ptr<osg::Node> node = osgShaderFX::test::roundTrip(*m, fileType);
    auto* back = dynamic_cast<MorphGeometry*>(node.get());
    REQUIRE(back != nullptr);
    CHECK_FALSE(back->getEnabled());
    REQUIRE(back->getNumLights() == 1);
    CHECK(back->getLight(0)->getLightNum() == 3);
    CHECK(back->getLight(0)->getPosition() == osg::Vec4(1, -2, 3, 1));
    CHECK(back->getLight(0)->getDiffuse() == osg::Vec4(0.25f, 0.5f, 0.75f, 1));
    CHECK(back->isLightInEyeSpace(0));
    CHECK(back->getAllowWeightsOutsideUnitRange());
    CHECK(back->getWeightMode() == MorphGeometry::SEQUENCE);
    CHECK(back->getCurve() == MorphGeometry::LINEAR_ONE_WAY);
    CHECK(back->getPeriod() == 7.25);
    CHECK_FALSE(back->getMorphNormals());
    REQUIRE(back->getNumTargets() == 2);
    CHECK(back->getTargetName(0) == "big \"one\"");
    CHECK(back->getWeight(0) == 1.5f);
    CHECK(back->getWeight(1) == -0.5f);
    // Binary is exact; .osgt writes floats with OSG's 7 significant digits.
    const osg::Vec3Array &a = *back->getTargetDisplacements(0), &b = *m->getTargetDisplacements(0);
    REQUIRE(a.size() == b.size());
    float worst = 0.0f;
    for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, (a[i] - b[i]).length());
    CHECK(worst <= (fileType == "Binary" ? 0.0f : 1e-5f));
    REQUIRE(back->getTargetNormalDisplacements(0) != nullptr);
    CHECK(back->getTargetNormalDisplacements(1) == nullptr);
    const osg::Vec3Array &an = *back->getTargetNormalDisplacements(0), &bn = *m->getTargetNormalDisplacements(0);
    REQUIRE(an.size() == bn.size());
    float worstNormal = 0.0f;
    for (std::size_t i = 0; i < an.size(); ++i) worstNormal = std::max(worstNormal, (an[i] - bn[i]).length());
    CHECK(worstNormal <= (fileType == "Binary" ? 0.0f : 1e-5f));
    CHECK(vertices(*back).size() == base.size());
}

TEST_CASE("a target array of the wrong size in a file is dropped with a message", "[MorphGeometry][serializer]")
{
    osg::ref_ptr<MorphGeometry> m = sphereMorph(8);
    m->addTarget(scaled(vertices(*m), 2.0f).get(), nullptr, MorphGeometry::ABSOLUTE, 1.0f, "good");
    std::string text = osgShaderFX::test::writeNodeOrFail(*m, "Ascii");
    // Cut one vertex from the stored displacements: "vector N {" -> N-1 with a row removed.
    const std::size_t at = text.find("Displacements");
    REQUIRE(at != std::string::npos);
    const std::size_t open = text.find("vector ", at);
    REQUIRE(open != std::string::npos);
    const std::size_t countStart = open + 7, countEnd = text.find(' ', countStart);
    const int count = std::stoi(text.substr(countStart, countEnd - countStart));
    text.replace(countStart, countEnd - countStart, std::to_string(count - 1));
    const std::size_t firstRow = text.find('\n', countEnd) + 1;
    text.erase(firstRow, text.find('\n', firstRow) + 1 - firstRow);
    NotifyCapture capture;
    osg::ref_ptr<osg::Node> node = osgShaderFX::test::readNodeFromString(text, "Ascii");
    auto* back = dynamic_cast<MorphGeometry*>(node.get());
    REQUIRE(back != nullptr);
    CHECK(back->getNumTargets() == 0);
    CHECK(capture.contains("'good' ignored"));
}

namespace {

// Counts its own destruction: shows whether addTarget keeps, or frees, what it was given.
struct CountedArray : osg::Vec3Array
{
    explicit CountedArray(const osg::Vec3Array& a, int& destroyed) : osg::Vec3Array(a), _destroyed(destroyed) {}
    ~CountedArray() override { ++_destroyed; }
    int& _destroyed;
};

} // namespace

TEST_CASE("a base vertex array changed after addTarget drops the targets, never reads past them",
          "[MorphGeometry][reliability]")
{
    for (int change = 0; change < 3; ++change)
    {
        const char* what[] = {"shrunk in place", "grown in place", "replaced by a shorter array"};
        INFO(what[change]);
        osg::ref_ptr<MorphGeometry> m = sphereMorph();
        const std::size_t before = vertices(*m).size();
        REQUIRE(m->addTarget(scaled(vertices(*m), 2.0f).get(), scaled(vertices(*m), 1.0f).get(),
                             MorphGeometry::ABSOLUTE, 1.0f, "big") == 0);
        m->getMorphStateSet(); // built for the first size
        osg::Vec3Array* base = static_cast<osg::Vec3Array*>(m->getVertexArray());
        if (change == 0) base->resize(before / 4);
        if (change == 1) base->resize(before * 3, osg::Vec3(0.5f, 0.5f, 0.5f));
        if (change == 2)
        {
            osg::ref_ptr<osg::Vec3Array> shorter = new osg::Vec3Array;
            shorter->resize(before / 2, osg::Vec3(0.25f, 0, 0));
            m->setVertexArray(shorter.get());
        }
        NotifyCapture capture;
        // The const readers leave the stale target out: the bound is the base's own box.
        m->dirtyBound();
        const osg::BoundingBox box = m->getBoundingBox();
        CHECK(std::isfinite(box.radius()));
        CHECK(box.xMax() <= 1.0f + 1e-5f); // the x2 target would reach 2
        CHECK(m->blendedPosition(0, {1.0f}) == vertices(*m)[0]);
        // The next use drops it with one message naming it.
        const osg::StateSet* state = m->getMorphStateSet();
        REQUIRE(state != nullptr);
        CHECK(m->getNumTargets() == 0);
        CHECK(capture.contains("target 0 'big' was made for " + std::to_string(before) + " and is dropped"));
    }
    SECTION("an array of the same size keeps the targets (they are displacements)")
    {
        osg::ref_ptr<MorphGeometry> m = sphereMorph();
        const std::size_t count = vertices(*m).size();
        REQUIRE(m->addTarget(scaled(vertices(*m), 2.0f).get()) == 0);
        osg::ref_ptr<osg::Vec3Array> same = new osg::Vec3Array;
        same->resize(count, osg::Vec3(1, 0, 0));
        m->setVertexArray(same.get());
        m->getMorphStateSet();
        CHECK(m->getNumTargets() == 1);
    }
}

TEST_CASE("addTarget holds its arrays only for the call: a new array is freed, a held one kept",
          "[MorphGeometry][reliability]")
{
    osg::ref_ptr<MorphGeometry> m = sphereMorph();
    int destroyed = 0;
    CHECK(m->addTarget(new CountedArray(*scaled(vertices(*m), 2.0f), destroyed),
                       new CountedArray(vertices(*m), destroyed)) == 0);
    CHECK(destroyed == 2);
    // Refused ones too.
    osg::ref_ptr<osg::Vec3Array> three = new osg::Vec3Array(3);
    CHECK(m->addTarget(new CountedArray(*three, destroyed)) == -1);
    CHECK(destroyed == 3);
    osg::ref_ptr<CountedArray> held = new CountedArray(*scaled(vertices(*m), 3.0f), destroyed);
    CHECK(m->addTarget(held.get()) == 1);
    CHECK(destroyed == 3);
    CHECK(held->referenceCount() == 1);
}

TEST_CASE("weights that cannot stay finite are refused: NaN and infinity at addTarget, beyond the reach",
          "[MorphGeometry][reliability]")
{
    const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
    osg::ref_ptr<MorphGeometry> m = sphereMorph();
    NotifyCapture capture;
    REQUIRE(m->addTarget(scaled(vertices(*m), 2.0f).get(), nullptr, MorphGeometry::ABSOLUTE, nan, "n") == 0);
    CHECK(m->getWeight(0) == 0.0f);
    CHECK(capture.contains("target 0 'n': weight nan is not a number; using 0"));
    m->setAllowWeightsOutsideUnitRange(true);
    capture.clear();
    REQUIRE(m->addTarget(scaled(vertices(*m), 2.0f).get(), nullptr, MorphGeometry::ABSOLUTE, inf, "i") == 1);
    CHECK(m->getWeight(1) == 0.0f);
    CHECK(capture.contains("target 1 'i': weight inf is not a number; using 0"));
    // Displacements of at most 1 (the x2 sphere): a weight of 1e30 would move vertices by 1e30.
    capture.clear();
    m->setWeight(0, 1e30f);
    CHECK(m->getWeight(0) == 0.0f);
    CHECK(capture.contains("would move vertices beyond"));
    m->setWeight(0, -1e12f); // 1e12 x 1 is within 1e15 / 33
    CHECK(m->getWeight(0) == -1e12f);
    m->setWeight(1, inf);
    CHECK(m->getWeight(1) == 0.0f);
    CHECK(std::isfinite(m->getBoundingBox().radius()));
    capture.clear();
    REQUIRE(m->addTarget(scaled(vertices(*m), 2.0f).get(), nullptr, MorphGeometry::ABSOLUTE, 1e30f, "far") == 2);
    CHECK(m->getWeight(2) == 0.0f);
    CHECK(capture.contains("target 2 'far': weight 1e+30 would move vertices beyond"));
    m->dirtyBound();
    CHECK(m->getBoundingBox().radius() < 1e13f);
}

TEST_CASE("displacements and base coordinates whose float arithmetic overflows are refused",
          "[MorphGeometry][reliability]")
{
    osg::ref_ptr<MorphGeometry> m = sphereMorph();
    NotifyCapture capture;
    CHECK(m->addTarget(scaled(vertices(*m), 1e18f).get(), nullptr, MorphGeometry::RELATIVE, 1.0f, "huge") == -1);
    CHECK(capture.contains("'huge' ignored: coordinates beyond"));
    CHECK(m->addTarget(scaled(vertices(*m), 1e14f).get(), nullptr, MorphGeometry::RELATIVE, 1.0f, "large") == -1);
    CHECK(capture.contains("'large' ignored: base coordinates beyond 1e+15 or displacements beyond 3.0303e+13"));
    CHECK(m->addTarget(scaled(vertices(*m), 3e13f).get(), nullptr, MorphGeometry::RELATIVE, 1.0f, "ok") == 0);
    CHECK(std::isfinite(m->getBoundingBox().radius()));
}

TEST_CASE("a period too short for time / period is refused, non-finite times give the curve start",
          "[MorphGeometry][reliability]")
{
    osg::ref_ptr<MorphGeometry> m = sphereMorph();
    m->addTarget(scaled(vertices(*m), 2.0f).get(), nullptr, MorphGeometry::ABSOLUTE, 1.0f);
    m->setWeightMode(MorphGeometry::TIME_DRIVEN);
    NotifyCapture capture;
    for (double p : {1e-320, 1e-305, 1e-7, 0.0, -1.0})
    {
        INFO(p);
        m->setPeriod(p);
        CHECK(m->getPeriod() == 4.0);
    }
    CHECK(capture.contains("MorphGeometry: Period 1e-305 must be a number of seconds of at least 1e-06; keeping 4"));
    m->setPeriod(1e-6);
    CHECK(m->getPeriod() == 1e-6);
    for (double t :
         {0.0, 1.0, 1e7, 1e300, std::numeric_limits<double>::infinity(), std::numeric_limits<double>::quiet_NaN()})
    {
        INFO(t);
        const float w = m->effectiveWeights(t)[0];
        CHECK(std::isfinite(w));
        CHECK(w >= 0.0f);
        CHECK(w <= 1.0f);
    }
    CHECK(m->curveValue(std::numeric_limits<double>::infinity()) == 0.0);
}

TEST_CASE("a double property round-trips exactly: Period 1/3 in .osgt and .osgb", "[MorphGeometry][reliability]")
{
    osg::ref_ptr<MorphGeometry> m = sphereMorph(6);
    m->addTarget(scaled(vertices(*m), 2.0f).get(), nullptr, MorphGeometry::ABSOLUTE, 1.0f / 3.0f);
    m->setWeightMode(MorphGeometry::TIME_DRIVEN);
    m->setCurve(MorphGeometry::LINEAR_ONE_WAY);
    m->setPeriod(1.0 / 3.0);
    for (const char* type : {"Ascii", "Binary"})
    {
        INFO(type);
        osg::ref_ptr<osg::Node> back = osgShaderFX::test::roundTrip(*m, type);
        MorphGeometry* r = dynamic_cast<MorphGeometry*>(back.get());
        REQUIRE(r != nullptr);
        CHECK(r->getPeriod() == 1.0 / 3.0);
        CHECK(r->getWeight(0) == 1.0f / 3.0f);
        // t = 1e6 s is exactly 3e6 periods: the one-way curve is at its start, 0 (0.0845 with a float period).
        CHECK(r->curveValue(1e6) == m->curveValue(1e6));
        CHECK(r->curveValue(1e6) < 1e-6);
    }
}

TEST_CASE("setters after realize change no STATIC uniform in place: a draw thread may be reading it",
          "[MorphGeometry][reliability][threading]")
{
    osg::ref_ptr<MorphGeometry> m = sphereMorph();
    REQUIRE(m->addTarget(scaled(vertices(*m), 2.0f).get(), nullptr, MorphGeometry::ABSOLUTE, 0.25f) == 0);
    REQUIRE(m->addTarget(scaled(vertices(*m), 0.5f).get(), nullptr, MorphGeometry::ABSOLUTE, 0.0f) == 1);
    const std::vector<std::pair<const char*, std::function<void(MorphGeometry&)>>> setters = {
        {"setWeight", [](MorphGeometry& g) { g.setWeight(0, 0.75f); }},
        {"setWeight of another target", [](MorphGeometry& g) { g.setWeight(1, 0.5f); }},
        {"setAllowWeightsOutsideUnitRange", [](MorphGeometry& g) { g.setAllowWeightsOutsideUnitRange(true); }},
        {"setWeight outside", [](MorphGeometry& g) { g.setWeight(0, 1.5f); }},
        {"setMorphNormals", [](MorphGeometry& g) { g.setMorphNormals(false); }},
        {"setPeriod", [](MorphGeometry& g) { g.setPeriod(2.0); }},
        {"setEnabled", [](MorphGeometry& g) { g.setEnabled(false); }},
    };
    osgShaderFX::test::checkSettersChangeNoStaticUniform<MorphGeometry>(
        *m, [](MorphGeometry& x) { return x.getMorphStateSet(); }, setters);
    // The weights did reach the state the next cull pushes.
    const osg::Uniform* weights = m->getMorphStateSet()->getUniform("sfx_morphWeights");
    REQUIRE(weights != nullptr);
    float w = 0.0f;
    weights->getElement(0, w);
    CHECK(w == 1.5f);
}

TEST_CASE("relative storage keeps small displacements at a 1e6 offset, absolute loses them", "[MorphGeometry]")
{
    // The same 1e-3-scale displacements given both ways, measured against double.
    osg::ref_ptr<osg::Geometry> g = osgShaderFX::scenes::createSphereGeometry(osg::Vec3(1e6f, 0, 0), 1.0f, 16, 8);
    const osg::Vec3Array& base = *static_cast<const osg::Vec3Array*>(g->getVertexArray());
    osg::ref_ptr<osg::Vec3Array> relative = new osg::Vec3Array, absolute = new osg::Vec3Array;
    std::vector<double> exact;
    for (const osg::Vec3& p : base)
    {
        const double d = 0.001 * double(p.y());
        exact.push_back(d);
        // Along x, the axis of the offset, where absolute positions round to steps of 0.0625.
        relative->push_back(osg::Vec3(float(d), 0, 0));
        absolute->push_back(p + osg::Vec3(float(d), 0, 0));
    }
    osg::ref_ptr<MorphGeometry> m = new MorphGeometry(*g, osg::CopyOp::DEEP_COPY_ARRAYS);
    m->addTarget(relative.get(), nullptr, MorphGeometry::RELATIVE);
    m->addTarget(absolute.get(), nullptr, MorphGeometry::ABSOLUTE);
    double relativeError = 0.0, absoluteError = 0.0;
    for (std::size_t v = 0; v < base.size(); ++v)
    {
        relativeError = std::max(relativeError, std::fabs((*m->getTargetDisplacements(0))[v].x() - exact[v]));
        absoluteError = std::max(absoluteError, std::fabs((*m->getTargetDisplacements(1))[v].x() - exact[v]));
    }
    INFO("stored displacement error: relative " << relativeError << ", absolute " << absoluteError);
    CHECK(relativeError < 1e-9); // float rounding of a 1e-3 value
    CHECK(absoluteError > 1e-4); // 1e6 + 1e-3 rounds to the float grid of 1e6 (steps of 0.0625)
}
