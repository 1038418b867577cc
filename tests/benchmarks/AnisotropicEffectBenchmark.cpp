/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * AnisotropicEffect: approximation error against run time, in one run.
 *
 * Part 1: for each evaluation (analytic; tables of 16..512 texels, dot-product
 * and angle indexed, nearest and linear; per vertex), the max and RMS error
 * of a 512x512 RGBA32F render against the double-precision reference of the
 * strand model (per vertex: against its own Blinn-Phong model), with the
 * median frame time of the same scene; and the other models (HAIR, GGX, WARD) against their own double
 * references (tests/support/AnisotropicModelsReference.h).
 * Part 2: frame time at 512x512 on spheres of about 100k and 1M triangles,
 * as ratios to the same geometry drawn by a pass-through shader (the floor, rendered just before and
 * just after each row: the ratio is to their mean), of wall time and of the process's CPU time; a second
 * floor that reads the normal and hands it to the fragment stage in one vector (the least per-vertex
 * lighting does); two floors with the effect's own inputs and outputs and none of its maths (floor 3: the
 * per-pixel paths' two vectors; floor 4: the per-vertex path's one vector and one table fetch), so that
 * what the shading maths add is their difference; osgFX::AnisotropicLighting beside them; the unit-0
 * texture fetch (UseChildTexture) on and off; and the composed program: a MorphGeometry of the sphere at
 * weight 1 under the effect (the effect's vertex stage calling the morph module) beside the static target
 * mesh under the same effect.
 *
 *   osgshaderfx_benchmark_aniso [--quick] [--times] [--rounds N] [--size N] [--only TEXT] [--serial]
 *
 * --only TEXT keeps, in part 2, the floors and the rows whose name contains TEXT (more rounds of a few
 * rows in the same time).
 * --serial runs llvmpipe without its rasteriser threads (LP_NUM_THREADS=0, set before the first context):
 * all the work of a frame on one thread, so wall time is the whole cost and the ratios move less with
 * the scheduling of three threads on two cores; the table is then aniso-frame-time-serial. Each frame's
 * CPU time is checked to stay within its wall time, else the run fails (the threads were not off).
 */
#include "AnisotropicModelsReference.h"
#include "AnisotropicReference.h"
#include "AnisotropicTestScene.h"
#include "DiffuseSphere.h"
#include "ImageCompare.h"
#include "MallocThresholds.h"
#include "ReportTable.h"
#include "TestShaders.h"

#include <offscreen/OffscreenRenderer.h>
#include <osgShaderFX/MorphGeometry.h>

#include <osg/Geode>
#include <osg/Texture2D>
#include <osgFX/AnisotropicLighting>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <string>
#include <utility>
#include <vector>

using namespace osgShaderFX;
using Effect = AnisotropicEffect;

namespace {

int kSize = 512;        // --size N changes it (fragment cost against vertex cost)
bool serialRun = false; // --serial: llvmpipe without rasteriser threads
const glm::dvec3 kEye(3.2, -4.4, 1.8);

offscreen::RenderSettings settingsFor(offscreen::PixelFormat format, unsigned int frames)
{
    offscreen::RenderSettings s;
    s.width = s.height = kSize;
    s.pixelFormat = format;
    s.headlight = false;
    s.frameFromBound = false;
    s.view = {osg::Vec3d(kEye.x, kEye.y, kEye.z), osg::Vec3d(), osg::Vec3d(0, 0, 1)};
    s.fovy = 30.0;
    s.warmupFrames = frames - 1;
    return s;
}

double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[v.size() / 2];
}

struct FrameTime
{
    double wall = 0.0, cpu = 0.0; // ms
};

// Median ms per frame after three frames that compile and warm up: wall time, and the process's CPU
// time (all threads), which other processes on the cores disturb less.
FrameTime timePerFrame(osg::Node* scene, unsigned int frames)
{
    offscreen::OffscreenRenderer renderer;
    if (!renderer.render(scene, settingsFor(offscreen::PixelFormat::RGBA8, frames + 3)))
    {
        std::fprintf(stderr, "render failed: %s\n", renderer.error().c_str());
        std::exit(1);
    }
    const std::vector<double>& t = renderer.frameSeconds();
    const std::vector<double>& c = renderer.frameCpuSeconds();
    // One thread at work: no frame can take more CPU time than wall time (5 % and 2 ms for the clocks).
    for (std::size_t i = 3; serialRun && i < t.size() && i < c.size(); ++i)
        if (c[i] > 1.05 * t[i] + 0.002)
        {
            std::fprintf(stderr, "--serial: frame %zu took %.2f ms of CPU time in %.2f ms: llvmpipe ran threads\n", i,
                         c[i] * 1000.0, t[i] * 1000.0);
            std::exit(1);
        }
    return {median(std::vector<double>(t.begin() + 3, t.end())) * 1000.0,
            median(std::vector<double>(c.begin() + 3, c.end())) * 1000.0};
}

double msPerFrame(osg::Node* scene, unsigned int frames)
{
    return timePerFrame(scene, frames).wall;
}

struct Error
{
    double max = 0.0, rms = 0.0;
};

Error measureError(const test::ReferenceScene& scene)
{
    offscreen::OffscreenRenderer renderer;
    osg::ref_ptr<osg::Image> image = renderer.render(scene.root.get(), settingsFor(offscreen::PixelFormat::RGBA32F, 2));
    if (!image) std::exit(1);
    const test::PinholeView view{kEye, glm::dvec3(0.0), glm::dvec3(0, 0, 1), 30.0, kSize, kSize};
    const test::DirectionalLight light = test::referenceLight();
    Error e;
    double sum = 0.0;
    long count = 0;
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x)
        {
            const test::SphereHit h = test::castToUnitSphere(view, x, y);
            // Off the silhouette's last pixels and the poles, where pixel footprint and tangent turn fast.
            if (!h.hit || h.facing < 0.1 || h.aroundAxis < 0.05) continue;
            glm::dvec3 expected;
            if (scene.effect->getModel() == Effect::STRAND)
                expected = test::anisotropicReference(*scene.effect, h, light, false);
            else
            {
                test::SurfacePoint s;
                s.p = h.p, s.n = h.n, s.v = h.v, s.tangent = h.t;
                expected =
                    glm::dvec3(test::modelReference(*scene.effect, s, {test::ReferenceLight::from(light)}, nullptr));
            }
            const osg::Vec4 got = test::pixelAt(*image, x, y);
            for (int c = 0; c < 3; ++c)
            {
                const double d = std::fabs(double(got[c]) - expected[c]);
                e.max = std::max(e.max, d);
                sum += d * d;
                ++count;
            }
        }
    e.rms = count ? std::sqrt(sum / count) : 0.0;
    return e;
}

// The table alone: its specular term sampled as the GPU samples it (texel
// centres, nearest or bilinear) against the exact term, over a dense grid of
// directions uniform in (thetaL, thetaV). Independent of any render.
Error tableError(const Effect& e)
{
    osg::ref_ptr<osg::Image> table =
        Effect::createTable(e.getEvaluation(), e.getTableIndexing(), e.getTableResolution(), e.getExponent());
    const int n = table->s();
    const bool angle = e.getTableIndexing() == Effect::ANGLE, linear = e.getTableFilter() == Effect::LINEAR;
    auto texel = [&](int i, int j) { return double(reinterpret_cast<const float*>(table->data(i, j))[3]); };
    auto sample = [&](double x, double y) {
        if (n < 2) return texel(0, 0);
        const double gx = x * (n - 1), gy = y * (n - 1);
        if (!linear) return texel(int(std::lround(gx)), int(std::lround(gy)));
        const int i = std::min(int(gx), n - 2), j = std::min(int(gy), n - 2);
        const double fx = gx - i, fy = gy - j;
        return (1 - fx) * (1 - fy) * texel(i, j) + fx * (1 - fy) * texel(i + 1, j) + (1 - fx) * fy * texel(i, j + 1) +
               fx * fy * texel(i + 1, j + 1);
    };
    const double pi = 3.14159265358979323846;
    Error err;
    double sum = 0.0;
    const int steps = 701;
    for (int a = 0; a < steps; ++a)
        for (int b = 0; b < steps; ++b)
        {
            const double thetaL = pi * a / (steps - 1), thetaV = pi * b / (steps - 1);
            const double lt = std::cos(thetaL), vt = std::cos(thetaV);
            const double exact = std::pow(std::max(-std::cos(thetaL + thetaV), 0.0), double(e.getExponent()));
            const double x = angle ? thetaL / pi : (lt + 1) / 2, y = angle ? thetaV / pi : (vt + 1) / 2;
            const double d = std::fabs(sample(x, y) - exact);
            err.max = std::max(err.max, d);
            sum += d * d;
        }
    err.rms = std::sqrt(sum / (double(steps) * steps));
    return err;
}

osg::ref_ptr<osg::Geode> sphere(unsigned int segments)
{
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    geode->addDrawable(scenes::createSphereGeometry(osg::Vec3(), 1.0f, segments, segments / 2).get());
    return geode;
}

// The sphere under one of the test programs: the floors.
osg::ref_ptr<osg::Node> sphereUnder(unsigned int segments, const char* vertex, const char* fragment)
{
    osg::ref_ptr<osg::Geode> g = sphere(segments);
    g->getOrCreateStateSet()->setAttributeAndModes(test::createTestProgram(vertex, fragment).get());
    return g;
}

// Floor 4: the per-vertex path's interface, with a generated per-vertex table on unit 0 to fetch from.
osg::ref_ptr<osg::Node> sphereUnderLookup(unsigned int segments)
{
    osg::ref_ptr<osg::Node> g = sphereUnder(segments, "PassthroughLookup.vert", "Lookup.frag");
    osg::ref_ptr<osg::Texture2D> table =
        new osg::Texture2D(Effect::createTable(Effect::PER_VERTEX, Effect::DOT_PRODUCT, 256, 32.0f).get());
    table->setFilter(osg::Texture::MIN_FILTER, osg::Texture::LINEAR);
    table->setFilter(osg::Texture::MAG_FILTER, osg::Texture::LINEAR);
    table->setWrap(osg::Texture::WRAP_S, osg::Texture::CLAMP_TO_EDGE);
    table->setWrap(osg::Texture::WRAP_T, osg::Texture::CLAMP_TO_EDGE);
    g->getOrCreateStateSet()->setTextureAttribute(0, table.get());
    g->getOrCreateStateSet()->addUniform(new osg::Uniform("sfx_table", 0));
    return g;
}

// The sphere stretched to (1.2, 1, 0.9), normals by the inverse: the morph's target.
void stretched(const osg::Geometry& sphere, osg::Vec3Array& positions, osg::Vec3Array& normals)
{
    for (const osg::Vec3& p : *static_cast<const osg::Vec3Array*>(sphere.getVertexArray()))
    {
        positions.push_back(osg::Vec3(1.2f * p.x(), p.y(), 0.9f * p.z()));
        osg::Vec3 n(p.x() / 1.2f, p.y(), p.z() / 0.9f);
        n.normalize();
        normals.push_back(n);
    }
}

// The stretched sphere as a plain mesh, or as a morph of the sphere at weight 1.
osg::ref_ptr<osg::Geometry> target(unsigned int segments, bool morph)
{
    osg::ref_ptr<osg::Geometry> base = scenes::createSphereGeometry(osg::Vec3(), 1.0f, segments, segments / 2);
    osg::ref_ptr<osg::Vec3Array> positions = new osg::Vec3Array, normals = new osg::Vec3Array;
    stretched(*base, *positions, *normals);
    if (morph)
    {
        osg::ref_ptr<MorphGeometry> m = new MorphGeometry(*base, osg::CopyOp::DEEP_COPY_ARRAYS);
        m->addTarget(positions.get(), normals.get(), MorphGeometry::ABSOLUTE, 1.0f);
        return m;
    }
    base->setVertexArray(positions.get());
    base->setNormalArray(normals.get(), osg::Array::BIND_PER_VERTEX);
    return base;
}

} // namespace

int main(int argc, char** argv)
{
    std::setvbuf(stdout, nullptr, _IOLBF, 0);
    bool quick = false, timesOnly = false;
    int rounds = 0; // 0: 1 with --quick, else 3
    std::string only;
    for (int i = 1; i < argc; ++i)
    {
        if (std::strcmp(argv[i], "--quick") == 0) quick = true;
        if (std::strcmp(argv[i], "--times") == 0) timesOnly = true;
        if (std::strcmp(argv[i], "--size") == 0 && i + 1 < argc) kSize = std::max(16, std::atoi(argv[++i]));
        if (std::strcmp(argv[i], "--rounds") == 0 && i + 1 < argc) rounds = std::max(1, std::atoi(argv[++i]));
        if (std::strcmp(argv[i], "--only") == 0 && i + 1 < argc) only = argv[++i];
        if (std::strcmp(argv[i], "--serial") == 0) serialRun = true;
    }
    // Read by llvmpipe when the first context creates its screen, which none has yet.
    if (serialRun) setenv("LP_NUM_THREADS", "0", 1);
    if (rounds == 0) rounds = quick ? 1 : 3;
    benchmarks::keepMesaBuffersInHeap();
    const unsigned int frames = quick ? 5 : 15;

    // Part 1 on a ~100k-triangle sphere (316 x 158 quads, 99856 triangles).
    const unsigned int segments = 316;
    if (!timesOnly)
        std::printf("Part 1: error against the double reference, %dx%d, sphere of %u triangles, exponent 32\n", kSize,
                    kSize, segments * (segments / 2) * 2);
    if (!timesOnly)
        std::printf("%-34s %10s %10s %10s %12s %12s\n", "evaluation", "max err", "RMS err", "ms/frame", "table max",
                    "table RMS");
    // The floor of this table's frame times: the same sphere under a pass-through shader, measured
    // before the rows and after them (the ratio column divides by their mean).
    auto floorMs = [&] { return msPerFrame(sphereUnder(segments, "Passthrough.vert", "Constant.frag").get(), frames); };
    const double floorBefore = timesOnly ? 0.0 : floorMs();
    struct ErrorRow
    {
        std::string name;
        Error error;
        double ms;
    };
    std::vector<ErrorRow> errorRows;
    auto row = [&](const char* name, Effect::Evaluation evaluation, const std::function<void(Effect&)>& setup) {
        if (timesOnly) return;
        osg::ref_ptr<osg::Geometry> geometry = scenes::createSphereGeometry(osg::Vec3(), 1.0f, segments, segments / 2);
        test::ReferenceScene scene = test::createReferenceScene(evaluation, geometry.get());
        setup(*scene.effect);
        const Error e = measureError(scene);
        const double ms = msPerFrame(scene.root.get(), frames);
        errorRows.push_back({name, e, ms});
        if (evaluation == Effect::LOOKUP_TEXTURE)
        {
            const Error t = tableError(*scene.effect);
            std::printf("%-34s %10.5f %10.5f %10.2f %12.5f %12.5f\n", name, e.max, e.rms, ms, t.max, t.rms);
        }
        else
            std::printf("%-34s %10.5f %10.5f %10.2f\n", name, e.max, e.rms, ms);
    };
    row("analytic", Effect::ANALYTIC, [](Effect&) {});
    const int sizes[] = {16, 32, 64, 128, 256, 512};
    for (Effect::TableIndexing indexing : {Effect::DOT_PRODUCT, Effect::ANGLE})
        for (Effect::TableFilter filter : {Effect::NEAREST, Effect::LINEAR})
            for (int size : sizes)
            {
                if (quick && size != 16 && size != 256) continue;
                char name[64];
                std::snprintf(name, sizeof(name), "table %4d %-5s %-7s", size,
                              indexing == Effect::ANGLE ? "angle" : "dot",
                              filter == Effect::LINEAR ? "linear" : "nearest");
                row(name, Effect::LOOKUP_TEXTURE, [=](Effect& e) {
                    e.setTableResolution(size);
                    e.setTableIndexing(indexing);
                    e.setTableFilter(filter);
                });
            }
    row("per vertex, table 256 (Blinn-Phong)", Effect::PER_VERTEX, [](Effect&) {});
    // The other models, per fragment, against their references written from the papers.
    row("HAIR (defaults)", Effect::ANALYTIC, [](Effect& e) { e.setModel(Effect::HAIR); });
    row("GGX (defaults: metal, roughness 0.4)", Effect::ANALYTIC, [](Effect& e) { e.setModel(Effect::GGX); });
    row("GGX roughness 0.1, strength 1", Effect::ANALYTIC, [](Effect& e) {
        e.setModel(Effect::GGX);
        e.setRoughness(0.1f);
        e.setAnisotropyStrength(1.0f);
    });
    row("WARD (defaults)", Effect::ANALYTIC, [](Effect& e) { e.setModel(Effect::WARD); });
    if (!timesOnly)
    {
        const double floorAfter = floorMs(), floor = 0.5 * (floorBefore + floorAfter);
        std::printf("pass-through floor: %.2f ms before the rows, %.2f ms after\n", floorBefore, floorAfter);
        test::ReportTable table("aniso-error", {"variant", "max error", "RMS error", "ms/frame", "ratio to floor"});
        for (const ErrorRow& r : errorRows)
            table.row({r.name, test::ReportTable::number(r.error.max), test::ReportTable::number(r.error.rms),
                       test::ReportTable::number(r.ms), test::ReportTable::number(r.ms / floor, 3)});
    }

    // Part 2: frame time ratios to the pass-through floor.
    std::printf("\nPart 2: ms per frame at %dx%d (median of %u frames, median of %d rounds), ratio to the "
                "pass-through floor, of wall time and of the process's CPU time%s\n",
                kSize, kSize, frames, rounds, serialRun ? "; llvmpipe serial (LP_NUM_THREADS=0)" : "");
    std::printf("%-34s %14s %8s %8s %14s %8s %8s\n", "", "~100k tris", "ratio", "CPU", "~1M tris", "ratio", "CPU");
    struct Variant
    {
        const char* name;
        std::function<osg::ref_ptr<osg::Node>(unsigned int segments)> build;
    };
    // The reference sphere lit by another model, per fragment.
    auto withModel = [](Effect::Model model) {
        return [model](unsigned int s) -> osg::ref_ptr<osg::Node> {
            test::ReferenceScene r =
                test::createReferenceScene(Effect::ANALYTIC, sphere(s)->getDrawable(0)->asGeometry());
            r.effect->setModel(model);
            return r.root;
        };
    };
    std::vector<Variant> variants = {
        {"pass-through (floor)", [](unsigned int s) { return sphereUnder(s, "Passthrough.vert", "Constant.frag"); }},
        {"normal in, vec4 out (floor 2)",
         [](unsigned int s) { return sphereUnder(s, "PassthroughNormal.vert", "Interpolated.frag"); }},
        {"analytic's interface (floor 3)",
         [](unsigned int s) { return sphereUnder(s, "PassthroughTwo.vert", "InterpolatedTwo.frag"); }},
        {"per vertex's interface (floor 4)", sphereUnderLookup},
        {"AnisotropicEffect analytic",
         [](unsigned int s) -> osg::ref_ptr<osg::Node> {
             return test::createReferenceScene(Effect::ANALYTIC, sphere(s)->getDrawable(0)->asGeometry()).root;
         }},
        {"AnisotropicEffect table 256 angle",
         [](unsigned int s) -> osg::ref_ptr<osg::Node> {
             return test::createReferenceScene(Effect::LOOKUP_TEXTURE, sphere(s)->getDrawable(0)->asGeometry()).root;
         }},
        {"AnisotropicEffect per vertex",
         [](unsigned int s) -> osg::ref_ptr<osg::Node> {
             return test::createReferenceScene(Effect::PER_VERTEX, sphere(s)->getDrawable(0)->asGeometry()).root;
         }},
        {"AnisotropicEffect HAIR", withModel(Effect::HAIR)},
        {"AnisotropicEffect GGX", withModel(Effect::GGX)},
        {"AnisotropicEffect WARD", withModel(Effect::WARD)},
        {"analytic, UseChildTexture off",
         [](unsigned int s) -> osg::ref_ptr<osg::Node> {
             test::ReferenceScene r =
                 test::createReferenceScene(Effect::ANALYTIC, sphere(s)->getDrawable(0)->asGeometry());
             r.effect->setUseChildTexture(false);
             return r.root;
         }},
        {"per vertex, UseChildTexture off",
         [](unsigned int s) -> osg::ref_ptr<osg::Node> {
             test::ReferenceScene r =
                 test::createReferenceScene(Effect::PER_VERTEX, sphere(s)->getDrawable(0)->asGeometry());
             r.effect->setUseChildTexture(false);
             return r.root;
         }},
        {"analytic, static stretched mesh",
         [](unsigned int s) -> osg::ref_ptr<osg::Node> {
             return test::createReferenceScene(Effect::ANALYTIC, target(s, false).get()).root;
         }},
        {"analytic, morph to it at weight 1",
         [](unsigned int s) -> osg::ref_ptr<osg::Node> {
             return test::createReferenceScene(Effect::ANALYTIC, target(s, true).get()).root;
         }},
        {"osgFX::AnisotropicLighting",
         [](unsigned int s) -> osg::ref_ptr<osg::Node> {
             osg::ref_ptr<osgFX::AnisotropicLighting> fx = new osgFX::AnisotropicLighting;
             fx->addChild(sphere(s).get());
             return fx;
         }},
    };
    if (!only.empty())
        variants.erase(std::remove_if(variants.begin() + 1, variants.end(),
                                      [&](const Variant& v) {
                                          const std::string name = v.name;
                                          return name.find(only) == std::string::npos &&
                                                 name.find("floor") == std::string::npos;
                                      }),
                       variants.end());
    const unsigned int sphereSegments[2] = {316, 1000}; // 99856 and 1000000 triangles
    // Rounds interleave the variants so that all see the same machine load, and every variant is
    // measured between two renders of the floor: its ratios are to the mean of those two, so a slower
    // or faster spell of the machine longer than three renders moves a row and its floor together.
    // The ms figures are medians over rounds of per-render medians (the floor's over all its renders),
    // the ratios medians over rounds of those paired ratios.
    struct Samples
    {
        std::vector<double> wall, cpu, wallRatio, cpuRatio;
    };
    std::vector<Samples> samples(variants.size() * 2);
    for (int round = 0; round < rounds; ++round)
        for (int i = 0; i < 2; ++i)
        {
            auto measure = [&](std::size_t v) {
                osg::ref_ptr<osg::Node> scene = variants[v].build(sphereSegments[i]);
                const FrameTime t = timePerFrame(scene.get(), frames);
                samples[2 * v + i].wall.push_back(t.wall);
                samples[2 * v + i].cpu.push_back(t.cpu);
                return t;
            };
            FrameTime before = measure(0);
            for (std::size_t v = 1; v < variants.size(); ++v)
            {
                const FrameTime t = measure(v), after = measure(0);
                samples[2 * v + i].wallRatio.push_back(2.0 * t.wall / (before.wall + after.wall));
                samples[2 * v + i].cpuRatio.push_back(2.0 * t.cpu / (before.cpu + after.cpu));
                before = after;
            }
        }
    auto ratio = [&](std::size_t v, int i) { return v == 0 ? 1.0 : median(samples[2 * v + i].wallRatio); };
    auto cpuRatio = [&](std::size_t v, int i) { return v == 0 ? 1.0 : median(samples[2 * v + i].cpuRatio); };
    test::ReportTable times(
        serialRun ? "aniso-frame-time-serial" : "aniso-frame-time",
        {"variant", "ms/frame ~100k tris", "ratio", "CPU ratio", "ms/frame ~1M tris", "ratio", "CPU ratio"});
    for (std::size_t v = 0; v < variants.size(); ++v)
    {
        const double a = median(samples[2 * v].wall), b = median(samples[2 * v + 1].wall);
        std::printf("%-34s %11.2f ms %7.2fx %7.2fx %11.2f ms %7.2fx %7.2fx\n", variants[v].name, a, ratio(v, 0),
                    cpuRatio(v, 0), b, ratio(v, 1), cpuRatio(v, 1));
        times.row({variants[v].name, test::ReportTable::number(a), test::ReportTable::number(ratio(v, 0), 3),
                   test::ReportTable::number(cpuRatio(v, 0), 3), test::ReportTable::number(b),
                   test::ReportTable::number(ratio(v, 1), 3), test::ReportTable::number(cpuRatio(v, 1), 3)});
    }
    // A row by name; 0 (the floor's) where --only left it out.
    auto rowOf = [&](const char* name) {
        for (std::size_t v = 1; v < variants.size(); ++v)
            if (std::strcmp(variants[v].name, name) == 0) return v;
        return std::size_t(0);
    };
    // What the shading maths add to the interface they need: each path against its interface floor.
    const std::pair<const char*, const char*> above[2] = {
        {"AnisotropicEffect analytic", "analytic's interface (floor 3)"},
        {"AnisotropicEffect per vertex", "per vertex's interface (floor 4)"}};
    for (const auto& [path, floorName] : above)
    {
        const std::size_t p = rowOf(path), f = rowOf(floorName);
        if (p == 0 || f == 0) continue;
        std::printf("%s above %s at ~1M triangles: %+.3f (wall), %+.3f (CPU) of the pass-through floor\n", path,
                    floorName, ratio(p, 1) - ratio(f, 1), cpuRatio(p, 1) - cpuRatio(f, 1));
    }
    // The composed program: the morph under the effect against the static mesh under it.
    const std::size_t staticRow = rowOf("analytic, static stretched mesh");
    const std::size_t morphRow = rowOf("analytic, morph to it at weight 1");
    if (staticRow != 0 && morphRow != 0)
        std::printf("\nmorph under the effect / static mesh under it: %.2fx at ~100k, %.2fx at ~1M triangles "
                    "(CPU time: %.2fx, %.2fx)\n",
                    ratio(morphRow, 0) / ratio(staticRow, 0), ratio(morphRow, 1) / ratio(staticRow, 1),
                    cpuRatio(morphRow, 0) / cpuRatio(staticRow, 0), cpuRatio(morphRow, 1) / cpuRatio(staticRow, 1));
    return 0;
}
