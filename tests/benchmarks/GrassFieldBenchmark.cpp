/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * GrassField at 1k, 10k, 100k and 1M objects (about 15 per square metre, the
 * whole field in view, seen from 30 degrees above and edge-on) at 512x512,
 * in one run: ms per frame, build time (warm, and in a fresh process), bytes
 * per object and resident memory growth, interleaved frame by frame with the
 * same quads and blade texture drawn static in one geometry (the floor:
 * upright, and bent as the field draws them at the last frame's time, the
 * same triangles) and, up to 100k, the thesis's design (one Geode per
 * object, sorted transparent bin, depth test off); then the sine methods'
 * error against their frame time, interleaved the same way, with each
 * method's top error measured on the GPU (the probe mode against the CPU
 * wind in double).
 *
 *   osgshaderfx_benchmark_grass [--quick] [--count N [--variant DIR]] [--images DIR] [--yield] [--lod] [--pages]
 *     --count N: only the row of N objects (1000, 10000, 100000 or 1000000), no sine methods
 *     --variant DIR: also a field whose shaders are DIR/shaders/osgShaderFX/GrassField.{vert,frag}
 *       (an edited copy of the library's), drawn in turn with the upright floor and the library's
 *       field: a shader change measured side by side. With LP_NUM_THREADS=0 llvmpipe rasterizes on the
 *       drawing thread, and the ratios are of all the work, steadier than with threads competing
 *       for the two cores.
 *     --images DIR: each scene's last frame, from above
 *     --yield: only the table of what obstacles cost (the field with 0, 1, 4 and 16 spheres)
 *     --lod: only the table of distance LOD (LodDistance): frame time and image difference from the full field
 *     --pages: only the paged fields' tables: resident memory against area, frame time against blades built,
 *       flying at 50 m/s against a still eye
 *
 * "covered": the fraction of the image the floors and the field draw from
 * above; they must agree, or the frame times compare different work.
 */
#include "FramesInTurn.h"
#include "GrassFieldProbe.h"
#include "GrassScene.h"
#include "GrassWindReference.h"
#include "MallocThresholds.h"
#include "ReportTable.h"

#include <offscreen/OffscreenRenderer.h>
#include <osgShaderFX/GrassField.h>

#include <osg/AlphaFunc>
#include <osg/BlendFunc>
#include <osg/Depth>
#include <osg/Geode>
#include <osg/MatrixTransform>
#include <osg/Switch>
#include <osg/Texture2D>
#include <osg/TextureBuffer>
#include <osg/Timer>
#include <osgDB/FileUtils>
#include <osgDB/Registry>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include <unistd.h>

using namespace osgShaderFX;
using benchmarks::framesInTurn;
using benchmarks::median;
using benchmarks::medianRatio;
using benchmarks::sortedRatios;

namespace {

double residentMiB()
{
    std::ifstream statm("/proc/self/statm");
    long pages = 0, resident = 0;
    statm >> pages >> resident;
    return resident * double(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

// The field's bound framed as the render tool frames it (the whole field in
// view, so tile culling gains nothing), seen from `elevation` degrees above.
offscreen::CameraView fieldView(const osg::BoundingSphere& bound, double elevation)
{
    offscreen::CameraView v = offscreen::frameBound(bound, 30.0, 1.0);
    const double distance = (v.eye - v.center).length(), e = osg::DegreesToRadians(elevation);
    v.eye = v.center + osg::Vec3d(0.0, -std::cos(e), std::sin(e)) * distance;
    return v;
}

// "lowest  q1  median  q3  highest" of the cycles' ratios a / b (quartiles by nearest rank).
std::string ratioSpread(const std::vector<double>& a, const std::vector<double>& b)
{
    const std::vector<double> r = sortedRatios(a, b);
    if (r.empty()) return "-";
    const std::size_t n = r.size();
    char text[80];
    std::snprintf(text, sizeof(text), "%6.3f %6.3f %6.3f %6.3f %6.3f", r.front(), r[n / 4], r[n / 2], r[(3 * n) / 4],
                  r.back());
    return text;
}

// Where --images writes each scene's last frame, for checking that floor and field draw alike.
std::string imageDirectory;

// The last of three frames of `scene` at 512x512 from `view`, at t = 3 s.
osg::ref_ptr<osg::Image> frameOf(osg::Node* scene, const offscreen::CameraView& view)
{
    offscreen::RenderSettings s;
    s.width = s.height = 512;
    s.warmupFrames = 2;
    s.time = 3.0;
    s.frameFromBound = false;
    s.view = view;
    offscreen::OffscreenRenderer renderer;
    osg::ref_ptr<osg::Image> image = renderer.render(scene, s);
    if (!image) std::exit(1);
    return image;
}

// The fraction of pixels a scene draws over the black background (written to --images DIR as
// `name`.png): floor and field must cover the same, or their frame times compare different work.
double coverage(osg::Node* scene, const offscreen::CameraView& view, const std::string& name)
{
    osg::ref_ptr<osg::Image> image = frameOf(scene, view);
    if (!imageDirectory.empty()) offscreen::writeOpaqueImage(*image, imageDirectory + "/" + name + ".png");
    std::size_t drawn = 0;
    for (int y = 0; y < image->t(); ++y)
        for (int x = 0; x < image->s(); ++x)
        {
            const unsigned char* p = image->data(x, y);
            drawn += (p[0] | p[1] | p[2]) != 0;
        }
    return double(drawn) / (image->s() * image->t());
}

// The blade texture both the field and the floor use, so they shade the same
// fragments: vertical strips of coverage, gaps between (alpha tested at 0.5).
osg::Image* bladeImage()
{
    static osg::Image* image = nullptr; // never freed: no static ref_ptr
    if (!image)
    {
        image = new osg::Image;
        image->ref();
        image->allocateImage(64, 128, 1, GL_RGBA, GL_UNSIGNED_BYTE);
        for (int y = 0; y < 128; ++y)
            for (int x = 0; x < 64; ++x)
            {
                unsigned char* p = image->data(x, y);
                const bool blade = (x * 7 + y / 16) % 9 < 3 + (y < 64 ? 2 : 0);
                p[0] = 60, p[1] = static_cast<unsigned char>(120 + y / 2), p[2] = 30;
                p[3] = blade ? 255 : 0;
            }
    }
    return image;
}

osg::ref_ptr<GrassField> makeField(unsigned int count)
{
    osg::ref_ptr<GrassField> f = new GrassField;
    f->setGrassImage(bladeImage());
    const float half = 0.5f * std::sqrt(count / 15.0f);
    f->setAreaMin(osg::Vec2(-half, -half));
    f->setAreaMax(osg::Vec2(half, half));
    f->setCount(count);
    f->setGroundMode(GrassField::GROUND_OFF); // the comparisons draw grass only
    f->setTileSize(std::max(8.0f, half / 8.0f));
    return f;
}

// The quads of every object, static, in one geometry (vertices placed on the CPU): upright, or with
// each top where the field's wind puts it at simulation time `bentAt` (the tests' reference wind, in double).
osg::ref_ptr<osg::Node> staticFloor(GrassField& field, bool oneGeodePerObject, double bentAt = -1.0)
{
    // Sampled as the field samples it: its coverage-preserving mipmaps (plain ones let distant
    // blades fall under the cut-off) and clamped to the edge (OSG's default GL_CLAMP would blend the
    // transparent border in).
    osg::ref_ptr<osg::Image> blades = GrassField::createCoverageMipmaps(*bladeImage(), 0.5f);
    osg::ref_ptr<osg::Texture2D> texture = new osg::Texture2D(blades.valid() ? blades.get() : bladeImage());
    texture->setWrap(osg::Texture::WRAP_S, osg::Texture::CLAMP_TO_EDGE);
    texture->setWrap(osg::Texture::WRAP_T, osg::Texture::CLAMP_TO_EDGE);
    texture->setFilter(osg::Texture::MIN_FILTER, osg::Texture::LINEAR_MIPMAP_LINEAR);
    texture->setFilter(osg::Texture::MAG_FILTER, osg::Texture::LINEAR);
    osg::ref_ptr<osg::Group> root = new osg::Group;
    osg::ref_ptr<osg::Geometry> one;
    osg::ref_ptr<osg::Vec3Array> vertices;
    osg::ref_ptr<osg::Vec2Array> uvs;
    auto flush = [&]() {
        if (!one) return;
        one->setVertexArray(vertices.get());
        one->setTexCoordArray(0, uvs.get());
        one->addPrimitiveSet(new osg::DrawArrays(GL_QUADS, 0, int(vertices->size())));
        osg::ref_ptr<osg::Geode> geode = new osg::Geode;
        geode->addDrawable(one.get());
        root->addChild(geode.get());
        one = nullptr;
    };
    const test::GrassWindReference wind(field);
    const unsigned int n = field.getNumObjects();
    for (unsigned int i = 0; i < n; ++i)
    {
        if (!one)
        {
            one = new osg::Geometry;
            one->setUseDisplayList(false);
            one->setUseVertexBufferObjects(true);
            vertices = new osg::Vec3Array;
            uvs = new osg::Vec2Array;
        }
        osg::Vec4 r, s;
        field.getObject(i, r, s);
        // Both quads share the root and the top's offset: the wind is evaluated once per object.
        const osg::Vec3 root3(r.x(), r.y(), r.z());
        const osg::Vec3 up =
            bentAt < 0.0 ? osg::Vec3(0, 0, s.y()) : osg::Vec3(wind.topOffset(s.y(), r.x(), r.y(), bentAt));
        for (int q = 0; q < 2; ++q)
        {
            const osg::Vec2 axis = q == 0 ? osg::Vec2(r.w(), s.w()) : osg::Vec2(-s.w(), r.w());
            const osg::Vec3 across(axis.x() * 0.5f * s.x(), axis.y() * 0.5f * s.x(), 0.0f);
            vertices->push_back(root3 - across), uvs->push_back(osg::Vec2(0, 0));
            vertices->push_back(root3 + across), uvs->push_back(osg::Vec2(1, 0));
            vertices->push_back(root3 + across + up), uvs->push_back(osg::Vec2(1, 1));
            vertices->push_back(root3 - across + up), uvs->push_back(osg::Vec2(0, 1));
        }
        if (oneGeodePerObject) flush();
    }
    flush();
    osg::StateSet* ss = root->getOrCreateStateSet();
    ss->setTextureAttributeAndModes(0, texture.get());
    ss->setMode(GL_LIGHTING, osg::StateAttribute::OFF);
    if (oneGeodePerObject)
    {
        // The thesis: blending, sorted back to front, depth test off.
        ss->setAttributeAndModes(new osg::BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA));
        ss->setMode(GL_DEPTH_TEST, osg::StateAttribute::OFF);
        ss->setRenderingHint(osg::StateSet::TRANSPARENT_BIN);
    }
    else
        // Kept where alpha >= the cut-off, as the field keeps it. GREATER would not do: llvmpipe
        // compares with the reference at 8 bits (128/255), and the coverage mipmaps hold many blade
        // texels at 128/255: from 50k objects on, the floor drew nothing (fragments shaded, none kept).
        ss->setAttributeAndModes(new osg::AlphaFunc(osg::AlphaFunc::GEQUAL, 0.5f));
    return root;
}

struct FreshBuild
{
    double residentMiB = -1.0;
    double buildMs = -1.0;
};

// Resident memory a build of `count` objects adds and the build's time,
// measured by a fresh run of this program (`--fresh-build N`): in this
// process freed memory of earlier runs would be reused and hide the growth
// and the cost of first touching new pages.
FreshBuild freshBuild(const char* self, unsigned int count)
{
    const std::string command = std::string("'") + self + "' --fresh-build " + std::to_string(count);
    FreshBuild b;
    FILE* pipe = popen(command.c_str(), "r");
    if (!pipe) return b;
    if (std::fscanf(pipe, "%lf %lf", &b.residentMiB, &b.buildMs) != 2) b = FreshBuild();
    pclose(pipe);
    return b;
}

// The field's stored bytes per object: its object buffer and the template the
// tiles share (the largest tile's vertices), over the objects.
double bytesPerObject(GrassField& field)
{
    if (field.getNumTiles() == 0) return 0.0;
    const osg::TextureBuffer* buffer = dynamic_cast<const osg::TextureBuffer*>(field.getObjectBuffer());
    if (!buffer || !buffer->getBufferData()) return 0.0;
    const double shared = field.getTileGeometry(0)->getVertexArray()->getTotalDataSize();
    return (double(buffer->getBufferData()->getTotalDataSize()) + shared) / field.getNumObjects();
}

template <typename T> double msSince(T start)
{
    return osg::Timer::instance()->delta_m(start, osg::Timer::instance()->tick());
}

// What yielding costs: the same field with 0, 1, 4 and 16 spheres among the blades (the shader's cost does not
// depend on whether they move), drawn in turn with its static floor.
int yieldCosts(bool quick, unsigned int cycles)
{
    const unsigned int yieldCount = quick ? 100000u : 1000000u;
    std::printf("\nObstacles at %u objects, from above: the field with n spheres among the blades, drawn in turn "
                "with the same quads as static geometry:\n",
                yieldCount);
    std::printf("%-12s %12s %15s %15s\n", "obstacles", "ms/frame", "ratio to floor", "ratio to none");
    std::vector<osg::ref_ptr<GrassField>> yielding;
    std::vector<osg::Node*> yieldScenes;
    const unsigned int obstacleCounts[] = {0u, 1u, 4u, 16u};
    for (unsigned int n : obstacleCounts)
    {
        yielding.push_back(makeField(yieldCount));
        std::vector<GrassField::Obstacle> spheres;
        const float half = yielding.back()->getAreaMax().x();
        for (unsigned int k = 0; k < n; ++k)
        {
            GrassField::Obstacle o;
            o.start = o.end = osg::Vec3(half * (0.8f * std::cos(0.39f * k)), half * (0.8f * std::sin(0.39f * k)), 0.5f);
            o.radius = 0.5f;
            spheres.push_back(o);
        }
        yielding.back()->setObstacles(spheres);
        yieldScenes.push_back(yielding.back().get());
    }
    yielding[0]->build();
    osg::ref_ptr<osg::Node> yieldFloor = staticFloor(*yielding[0], false);
    yieldScenes.push_back(yieldFloor.get());
    const std::vector<std::vector<double>> yieldMs =
        framesInTurn(yieldScenes, cycles, fieldView(yielding[0]->getBound(), 30.0));
    test::ReportTable yieldTable("grass-yield", {"obstacles", "ms/frame", "ratio to floor", "ratio to none"});
    for (std::size_t i = 0; i < yielding.size(); ++i)
    {
        const double toFloor = medianRatio(yieldMs[i], yieldMs.back()), toNone = medianRatio(yieldMs[i], yieldMs[0]);
        std::printf("%-12u %12.2f %14.3fx %14.3fx\n", obstacleCounts[i], median(yieldMs[i]), toFloor, toNone);
        yieldTable.row({std::to_string(obstacleCounts[i]), test::ReportTable::number(median(yieldMs[i])),
                        test::ReportTable::number(toFloor, 3), test::ReportTable::number(toNone, 3)});
    }
    return 0;
}

// The image difference of `a` from `b` (RGBA8, the same size): per pixel the largest channel's |a - b|, 0..255;
// its mean and 99th percentile.
// With `block` > 1, of the means of block x block pixels.
std::pair<double, double> imageDifference(const osg::Image& a, const osg::Image& b, int block = 1)
{
    std::vector<double> d;
    for (int y = 0; y + block <= a.t(); y += block)
        for (int x = 0; x + block <= a.s(); x += block)
        {
            double p[3] = {0, 0, 0}, q[3] = {0, 0, 0};
            for (int j = 0; j < block; ++j)
                for (int i = 0; i < block; ++i)
                    for (int c = 0; c < 3; ++c) p[c] += a.data(x + i, y + j)[c], q[c] += b.data(x + i, y + j)[c];
            double worst = 0.0;
            for (int c = 0; c < 3; ++c) worst = std::max(worst, std::fabs(p[c] - q[c]) / (block * block));
            d.push_back(worst);
        }
    double sum = 0.0;
    for (double v : d) sum += v;
    std::sort(d.begin(), d.end());
    return {sum / d.size(), d[std::min(d.size() - 1, d.size() * 99 / 100)]};
}

// Distance LOD: the example's view of the field with LodDistance L, drawn in turn with the full field and its
// static floor, and each frame's difference from the full field's.
int lodCosts(bool quick, unsigned int cycles)
{
    const unsigned int count = quick ? 100000u : 1000000u;
    std::printf("\nDistance LOD at %u objects, the example's view (30 degrees above): the field with LodDistance L "
                "drawn in turn with\nthe full field and its static floor; the difference of its frame from the full "
                "field's, /255, per pixel and\nof 8x8-pixel block means (what is seen of grass farther than its "
                "blades resolve):\n",
                count);
    const float distances[] = {0.0f, 800.0f, 400.0f, 200.0f, 100.0f};
    std::vector<osg::ref_ptr<GrassField>> fields;
    std::vector<osg::Node*> scenes;
    for (float d : distances)
    {
        fields.push_back(makeField(count));
        fields.back()->setLodDistance(d);
        fields.back()->build();
        scenes.push_back(fields.back().get());
    }
    osg::ref_ptr<osg::Node> floor = staticFloor(*fields[0], false);
    scenes.push_back(floor.get());
    const offscreen::CameraView view = fieldView(fields[0]->getBound(), 30.0);
    std::printf("(the eye is %.0f m from the field's centre)\n", (view.eye - view.center).length());
    const std::vector<std::vector<double>> ms = framesInTurn(scenes, cycles, view);
    osg::ref_ptr<osg::Image> full = frameOf(fields[0].get(), view);
    std::printf("%-14s %10s %15s %15s %10s %10s %12s %12s\n", "LodDistance m", "ms/frame", "ratio to floor",
                "ratio to full", "mean", "p99", "8x8 mean", "8x8 p99");
    test::ReportTable table("grass-lod",
                            {"LodDistance m", "ms/frame", "ratio to floor", "ratio to full", "mean difference /255",
                             "99th percentile /255", "8x8 blocks: mean /255", "8x8 blocks: 99th percentile /255"});
    for (std::size_t i = 0; i < fields.size(); ++i)
    {
        osg::ref_ptr<osg::Image> frame = frameOf(fields[i].get(), view);
        const std::pair<double, double> diff = imageDifference(*frame, *full),
                                        blocks = imageDifference(*frame, *full, 8);
        const double toFloor = medianRatio(ms[i], ms.back()), toFull = medianRatio(ms[i], ms[0]);
        const std::string name = distances[i] > 0.0f ? std::to_string(int(distances[i])) : std::string("0 (off)");
        std::printf("%-14s %10.2f %14.3fx %14.3fx %10.2f %10.0f %12.2f %12.2f\n", name.c_str(), median(ms[i]), toFloor,
                    toFull, diff.first, diff.second, blocks.first, blocks.second);
        table.row({name, test::ReportTable::number(median(ms[i])), test::ReportTable::number(toFloor, 3),
                   test::ReportTable::number(toFull, 3), test::ReportTable::number(diff.first),
                   test::ReportTable::number(diff.second, 0), test::ReportTable::number(blocks.first),
                   test::ReportTable::number(blocks.second)});
    }
    std::printf("floor: %.2f ms/frame\n", median(ms.back()));
    return 0;
}

// A paged terrain of side x side m at 50 blades per m^2, blades only (no ground quad), no wind.
osg::ref_ptr<GrassField> pagedTerrain(double side, float pageRange, float lodDistance)
{
    osg::ref_ptr<GrassField> f = new GrassField;
    f->setGrassImage(bladeImage());
    const float half = float(side / 2.0);
    f->setAreaMin(osg::Vec2(-half, -half));
    f->setAreaMax(osg::Vec2(half, half));
    f->setDensity(50.0f);
    f->setPaging(GrassField::PAGING_ON);
    f->setPageRange(pageRange);
    f->setLodDistance(lodDistance);
    f->setWindStrength(0.0f);
    f->setGroundMode(GrassField::GROUND_OFF);
    return f;
}

// 1.5 m above the ground looking along +x, `flown` metres from the origin.
offscreen::RenderSettings groundLevel(double flown)
{
    offscreen::RenderSettings s;
    s.width = s.height = 256;
    s.frameFromBound = false;
    s.view = {osg::Vec3d(flown, 0.0, 1.5), osg::Vec3d(flown + 20.0, 0.0, 0.0), osg::Vec3d(0.0, 0.0, 1.0)};
    s.nearFarRatio = 1e-5;
    return s;
}

// In a fresh process (`--page-memory SIDE`): the resident memory a paged terrain of SIDE m adds, its pages
// built for the eye at the origin, a frame drawn.
int pageMemory(double side)
{
    benchmarks::keepMesaBuffersInHeap();
    const double before = residentMiB();
    osg::ref_ptr<GrassField> field = pagedTerrain(std::max(side, 1.0), 0.0f, 0.0f);
    offscreen::RenderSettings s = groundLevel(0.0);
    s.warmupFrames = 1;
    offscreen::OffscreenRenderer renderer;
    // Side 0: the context and a frame of nothing, what every row holds besides the field.
    osg::ref_ptr<osg::Node> scene = side > 0.0 ? static_cast<osg::Node*>(field.get()) : new osg::Group;
    if (!renderer.render(scene.get(), s)) return 1;
    if (side <= 0.0)
    {
        std::printf("%f 0 0 0 0 1\n", residentMiB() - before);
        return 0;
    }
    std::printf("%f %u %u %f %f %d\n", residentMiB() - before, field->getNumPages(), field->getNumPagesBuilt(),
                field->getPagedBytes() / 1048576.0, renderer.pagerWaitSeconds(), renderer.pagerFinished() ? 1 : 0);
    return 0;
}

// A paged terrain: resident memory against its area (fresh processes), frame time against the blades the
// pages hold, and the pages' build time and the largest frame while flying at 50 m/s against a still eye.
int pageCosts(const char* self, bool quick)
{
    std::printf("\nPaged fields at 50 blades per m^2, 256x256, 1.5 m above the ground looking along it, blades only, "
                "MemoryBudget 256 MiB:\n");
    std::printf("%-14s %14s %8s %8s %16s %12s\n", "area", "resident MiB", "pages", "built", "pages' MiB", "pager s");
    test::ReportTable memory("grass-page-memory",
                             {"area m2", "resident MiB", "pages held", "pages built", "pages MiB (budget)", "pager s"});
    for (double side : {0.0, 10.0, 1000.0, 10000.0, 100000.0})
    {
        const std::string command = std::string("'") + self + "' --page-memory " + std::to_string(side);
        FILE* pipe = popen(command.c_str(), "r");
        double mib = 0.0, pagedMiB = 0.0, wait = 0.0;
        unsigned int held = 0, built = 0;
        int finished = 0;
        const bool read =
            pipe && std::fscanf(pipe, "%lf %u %u %lf %lf %d", &mib, &held, &built, &pagedMiB, &wait, &finished) == 6;
        if (pipe) pclose(pipe);
        if (!read) return 1;
        char area[32];
        std::snprintf(area, sizeof(area), side > 0.0 ? "%.0e m2" : "none", side * side);
        std::printf("%-14s %14.1f %8u %8u %16.1f %12.2f%s\n", area, mib, held, built, pagedMiB, wait,
                    finished ? "" : " (limit)");
        if (side <= 0.0) continue; // the plot's axis is logarithmic: the baseline is printed, not plotted
        memory.row({test::ReportTable::number(side * side, 0), test::ReportTable::number(mib), std::to_string(held),
                    std::to_string(built), test::ReportTable::number(pagedMiB), test::ReportTable::number(wait)});
    }

    // Frame time against the blades held: PageRange from 15 to 120 m (pages built to the pager's end).
    std::printf("\nFrame time against the blades in the pages built (10 km field, the eye still):\n");
    std::printf("%-14s %10s %14s %10s\n", "PageRange m", "pages", "blades", "ms/frame");
    test::ReportTable frames("grass-page-frame-time", {"blades built", "ms/frame", "PageRange m", "pages built"});
    for (float range : quick ? std::vector<float>{15.0f, 60.0f} : std::vector<float>{15.0f, 30.0f, 60.0f, 120.0f})
    {
        osg::ref_ptr<GrassField> field = pagedTerrain(10000.0, range, 0.0f);
        offscreen::RenderSettings s = groundLevel(0.0);
        s.warmupFrames = 1;
        offscreen::OffscreenRenderer renderer;
        if (!renderer.render(field.get(), s)) return 1;
        const double blades = (field->getPagedBytes() - field->getNumPagesBuilt() * 16384.0) / 32.0;
        std::vector<osg::Node*> scenes = {field.get()};
        const std::vector<std::vector<double>> ms = framesInTurn(scenes, quick ? 5 : 15, s.view);
        std::printf("%-14.0f %10u %14.0f %10.2f\n", range, field->getNumPagesBuilt(), blades, median(ms[0]));
        frames.row({test::ReportTable::number(blades, 0), test::ReportTable::number(median(ms[0])),
                    test::ReportTable::number(range, 0), std::to_string(field->getNumPagesBuilt())});
    }

    // Flying at 50 m/s against a still eye: frames at 30 per second of simulation, the pager's threads
    // beside them; the largest frame and the pages' build times.
    const unsigned int frames30 = quick ? 90u : 300u;
    std::printf("\nFlying at 50 m/s against a still eye (10 km field, PageRange 60 m, fading 40-60 m, LodDistance 20 "
                "m), %u frames at 1/30 s:\n",
                frames30);
    std::printf("%-8s %12s %12s %12s %10s %14s %14s\n", "camera", "median ms", "p99 ms", "largest ms", "pages",
                "page build ms", "largest build");
    test::ReportTable fly("grass-page-fly", {"camera", "median ms/frame", "99th percentile ms", "largest ms/frame",
                                             "pages built", "page build ms (median)", "largest page build ms"});
    for (bool moving : {false, true})
    {
        osg::ref_ptr<GrassField> field = pagedTerrain(10000.0, 60.0f, 20.0f);
        field->setFadeRange(osg::Vec2(40.0f, 60.0f));
        osg::ref_ptr<osg::MatrixTransform> world = scenes::carryBack(field.get(), moving ? 50.0 : 0.0);
        offscreen::RenderSettings s = groundLevel(0.0);
        s.warmupFrames = frames30;
        s.frameInterval = 1.0 / 30.0;
        s.time = frames30 / 30.0;
        s.pagerTimeLimit = 0.0; // interactive: no frame waits
        offscreen::OffscreenRenderer renderer;
        if (!renderer.render(world.get(), s)) return 1;
        std::vector<double> ms(renderer.frameSeconds().begin() + 2, renderer.frameSeconds().end());
        for (double& m : ms) m *= 1000.0;
        std::vector<double> builds;
        field->getPageBuildTimes(builds);
        std::vector<double> sorted = ms;
        std::sort(sorted.begin(), sorted.end());
        const double p99 = sorted[std::min(sorted.size() - 1, sorted.size() * 99 / 100)];
        const double buildMedian = builds.empty() ? 0.0 : median(builds);
        const double buildMax = builds.empty() ? 0.0 : *std::max_element(builds.begin(), builds.end());
        std::printf("%-8s %12.2f %12.2f %12.2f %10zu %14.2f %14.2f\n", moving ? "flying" : "still", median(ms), p99,
                    sorted.back(), builds.size(), buildMedian, buildMax);
        fly.row({moving ? "flying 50 m/s" : "still", test::ReportTable::number(median(ms)),
                 test::ReportTable::number(p99), test::ReportTable::number(sorted.back()),
                 std::to_string(builds.size()), test::ReportTable::number(buildMedian),
                 test::ReportTable::number(buildMax)});
    }
    return 0;
}

} // namespace

int main(int argc, char** argv)
{
    std::setvbuf(stdout, nullptr, _IOLBF, 0);
    if (argc > 2 && std::strcmp(argv[1], "--page-memory") == 0) return pageMemory(std::atof(argv[2]));
    if (argc > 2 && std::strcmp(argv[1], "--fresh-build") == 0)
    {
        const double before = residentMiB();
        osg::ref_ptr<GrassField> field = makeField(static_cast<unsigned int>(std::atoi(argv[2])));
        const osg::Timer_t start = osg::Timer::instance()->tick();
        field->build();
        const double ms = osg::Timer::instance()->delta_m(start, osg::Timer::instance()->tick());
        std::printf("%f %f\n", residentMiB() - before, ms);
        return 0;
    }
    bool quick = false, yieldOnly = false, lodOnly = false, pagesOnly = false;
    unsigned int only = 0;
    std::string variant;
    for (int i = 1; i < argc; ++i)
    {
        if (std::strcmp(argv[i], "--quick") == 0)
            quick = true;
        else if (std::strcmp(argv[i], "--yield") == 0)
            yieldOnly = true;
        else if (std::strcmp(argv[i], "--lod") == 0)
            lodOnly = true;
        else if (std::strcmp(argv[i], "--pages") == 0)
            pagesOnly = true;
        else if (std::strcmp(argv[i], "--count") == 0 && i + 1 < argc)
            only = static_cast<unsigned int>(std::strtoul(argv[++i], nullptr, 10));
        else if (std::strcmp(argv[i], "--variant") == 0 && i + 1 < argc)
            variant = argv[++i];
        else if (std::strcmp(argv[i], "--images") == 0 && i + 1 < argc)
            imageDirectory = argv[++i];
        else
        {
            std::fprintf(stderr,
                         "usage: %s [--quick] [--count N [--variant DIR]] [--images DIR] [--yield] [--lod] [--pages]\n",
                         argv[0]);
            return 2;
        }
    }
    const std::vector<unsigned int> counts = {1000u, 10000u, 100000u, 1000000u};
    if (only != 0 && std::find(counts.begin(), counts.end(), only) == counts.end())
    {
        std::fprintf(stderr, "--count: N is one of 1000, 10000, 100000 and 1000000\n");
        return 2;
    }
    if (!variant.empty() && only == 0)
    {
        std::fprintf(stderr, "--variant needs --count N\n");
        return 2;
    }
    const std::string variantShaders = variant + "/shaders/osgShaderFX/GrassField.";
    if (!variant.empty() && !osgDB::fileExists(variantShaders + "vert") && !osgDB::fileExists(variantShaders + "frag"))
    {
        std::fprintf(stderr, "--variant: neither %svert nor %sfrag exists\n", variantShaders.c_str(),
                     variantShaders.c_str());
        return 2;
    }
    benchmarks::keepMesaBuffersInHeap();
    const unsigned int cycles = quick ? 5 : 25;
    if (yieldOnly) return yieldCosts(quick, cycles);
    if (lodOnly) return lodCosts(quick, cycles);
    if (pagesOnly) return pageCosts(argv[0], quick);

    std::printf("GrassField at 512x512, ~15 objects per square metre, the whole field in view. The scenes of a row are "
                "drawn in turn,\none frame each, %u times; ms/frame: the median, ratio: the median of the turns' "
                "ratios. Build: in this process\n(warm) and in a fresh one.\n",
                cycles);
    std::printf("\nSeen from 30 degrees above (the example's view; fragment work as in use):\n");
    std::printf("%9s | %29s | %26s | %15s %8s %6s | %22s | %20s\n", "objects", "floor: static geometry",
                "GrassField  ratio to floor", "build ms", "B/object", "RSS", "thesis: Geode/object", "covered");
    std::printf("%9s | %8s %8s %11s | %10s %7s %7s | %7s %7s %8s %6s | %10s %11s | %6s %6s %6s\n", "", "upright",
                "bent", "build ms", "ms/frame", "upright", "bent", "warm", "fresh", "", "MiB", "ms/frame", "build ms",
                "floor", "bent", "field");
    std::vector<std::string> edgeOnRows, spreadRows, variantRows;
    test::ReportTable times("grass-frame-time",
                            {"objects", "floor: static geometry ms/frame", "GrassField ms/frame", "ratio to floor",
                             "thesis design (Geode per object) ms/frame", "GrassField build ms", "thesis build ms"});
    for (unsigned int count : counts)
    {
        if (only != 0 && count != only) continue;
        const FreshBuild fresh = freshBuild(argv[0], count);
        osg::ref_ptr<GrassField> field = makeField(count);
        osg::Timer_t start = osg::Timer::instance()->tick();
        field->build();
        const double buildMs = msSince(start);
        start = osg::Timer::instance()->tick();
        osg::ref_ptr<osg::Node> floor = staticFloor(*field, false);
        const double floorBuild = msSince(start);
        // The same quads bent as the field draws them at the last frame's time: what drawing the
        // field's triangles costs without animating them.
        osg::ref_ptr<osg::Node> bent = staticFloor(*field, false, 3.0);
        osg::ref_ptr<osg::Node> perObject;
        double thesisBuild = 0.0;
        if (count <= (quick ? 10000u : 100000u))
        {
            start = osg::Timer::instance()->tick();
            perObject = staticFloor(*field, true);
            thesisBuild = msSince(start);
        }

        const offscreen::CameraView above = fieldView(field->getBound(), 30.0),
                                    edgeOn = fieldView(field->getBound(), 0.0);
        std::vector<osg::Node*> scenes = {floor.get(), bent.get(), field.get()};
        if (perObject.valid()) scenes.push_back(perObject.get());
        const std::vector<std::vector<double>> seen = framesInTurn(scenes, cycles, above);
        const std::vector<std::vector<double>> seenEdgeOn =
            framesInTurn({floor.get(), bent.get(), field.get()}, cycles, edgeOn);
        const std::string n = std::to_string(count);
        const double floorCovers = coverage(floor.get(), above, "floor_" + n),
                     bentCovers = coverage(bent.get(), above, "bent_" + n),
                     fieldCovers = coverage(field.get(), above, "field_" + n);
        const std::vector<double>&floors = seen[0], &bents = seen[1], &ours = seen[2];
        char thesisColumns[64] = "         -           -";
        if (perObject.valid())
            std::snprintf(thesisColumns, sizeof(thesisColumns), "%10.2f %11.1f", median(seen[3]), thesisBuild);
        times.row({std::to_string(count), test::ReportTable::number(median(floors)),
                   test::ReportTable::number(median(ours)), test::ReportTable::number(medianRatio(ours, floors), 3),
                   perObject.valid() ? test::ReportTable::number(median(seen[3])) : "-",
                   test::ReportTable::number(buildMs),
                   perObject.valid() ? test::ReportTable::number(thesisBuild) : "-"});
        std::printf("%9u | %8.2f %8.2f %11.1f | %10.2f %6.3fx %6.3fx | %7.1f %7.1f %8.2f %+6.1f | %s | %6.3f %6.3f "
                    "%6.3f\n",
                    count, median(floors), median(bents), floorBuild, median(ours), medianRatio(ours, floors),
                    medianRatio(ours, bents), buildMs, fresh.buildMs, bytesPerObject(*field), fresh.residentMiB,
                    thesisColumns, floorCovers, bentCovers, fieldCovers);
        char row[160];
        std::snprintf(row, sizeof(row), "%9u | %8.2f %8.2f | %10.2f %6.3fx %6.3fx", count, median(seenEdgeOn[0]),
                      median(seenEdgeOn[1]), median(seenEdgeOn[2]), medianRatio(seenEdgeOn[2], seenEdgeOn[0]),
                      medianRatio(seenEdgeOn[2], seenEdgeOn[1]));
        edgeOnRows.push_back(row);
        std::snprintf(row, sizeof(row), "%9u | %s | %s | %s", count, ratioSpread(ours, floors).c_str(),
                      ratioSpread(ours, bents).c_str(), ratioSpread(seenEdgeOn[2], seenEdgeOn[0]).c_str());
        spreadRows.push_back(row);
        if (!variant.empty())
        {
            // Built with DIR first on the data path, so the library's loader finds its shaders there.
            osgDB::FilePathList& paths = osgDB::Registry::instance()->getDataFilePathList();
            paths.push_front(variant);
            osg::ref_ptr<GrassField> other = makeField(count);
            other->build();
            paths.pop_front();
            const std::vector<std::vector<double>> three =
                framesInTurn({floor.get(), field.get(), other.get()}, cycles, above);
            char line[240];
            std::snprintf(line, sizeof(line), "%9u | %10.2f %10.2f %10.2f | %6.3fx %6.3fx | %s | %6.3f", count,
                          median(three[0]), median(three[1]), median(three[2]), medianRatio(three[2], three[0]),
                          medianRatio(three[2], three[1]), ratioSpread(three[2], three[1]).c_str(),
                          coverage(other.get(), above, "variant_" + n));
            variantRows.push_back(line);
        }
    }
    std::printf("\nSeen edge-on (the field a strip a few pixels high: almost all vertex work):\n");
    std::printf("%9s | %17s | %10s %15s\n", "objects", "floor", "GrassField", "ratio to floor");
    std::printf("%9s | %8s %8s | %10s %7s %7s\n", "", "upright", "bent", "ms/frame", "upright", "bent");
    for (const std::string& row : edgeOnRows) std::printf("%s\n", row.c_str());

    std::printf("\nSpread of the %u turns' ratios, GrassField / floor: lowest, quartiles, highest:\n", cycles);
    std::printf("%9s | %-34s | %-34s | %-34s\n", "objects", "from above, upright floor", "from above, bent floor",
                "edge-on, upright floor");
    for (const std::string& row : spreadRows) std::printf("%s\n", row.c_str());
    if (!variant.empty())
    {
        std::printf(
            "\nThe variant (shaders from %s), drawn in turn with the upright floor and GrassField, from above:\n",
            variant.c_str());
        std::printf("%9s | %10s %10s %10s | %7s %7s | %-34s | %6s\n", "objects", "floor", "GrassField", "variant",
                    "/floor", "/field", "variant / GrassField: spread", "covers");
        for (const std::string& row : variantRows) std::printf("%s\n", row.c_str());
    }
    if (only != 0) return 0;

    std::printf(
        "\nSine methods at 100k objects: error against frame time. Sine: the largest error on [-pi, pi] of\n"
        "the method's CPU mirror (GLSL sin: the stated bound). Top: measured on the GPU, the largest distance of\n"
        "a top from the exact wind in double, of the blade's height, at t = 0.5 and 3 s.\n");
    std::printf("%-24s %12s %12s %12s\n", "method", "sine error", "top error", "ms/frame");
    const struct
    {
        const char* name;
        GrassField::SineMethod method;
        int order;
    } methods[] = {{"GLSL sin", GrassField::NATIVE_SINE, 7},
                   {"Taylor, order 5", GrassField::TAYLOR, 5},
                   {"Taylor, order 7 (thesis)", GrassField::TAYLOR, 7},
                   {"Taylor, order 9", GrassField::TAYLOR, 9},
                   {"polynomial, zero at +-pi", GrassField::POLYNOMIAL, 7}};
    std::vector<osg::ref_ptr<GrassField>> fields;
    std::vector<osg::Node*> scenes;
    for (const auto& m : methods)
    {
        fields.push_back(makeField(100000));
        fields.back()->setSineMethod(m.method);
        fields.back()->setTaylorOrder(m.order);
        scenes.push_back(fields.back().get());
    }
    // The floor, in the same turns: the first field's quads as static geometry.
    fields[0]->build();
    osg::ref_ptr<osg::Node> sineFloor = staticFloor(*fields[0], false);
    scenes.push_back(sineFloor.get());
    const std::vector<std::vector<double>> ms = framesInTurn(scenes, cycles, fieldView(fields[0]->getBound(), 30.0));
    const double floorMs = median(ms.back());
    test::ReportTable sineTable("grass-error",
                                {"variant", "max top error", "sine max error", "ms/frame", "ratio to floor"});
    for (std::size_t i = 0; i < fields.size(); ++i)
    {
        double topError = 0.0;
        for (double t : {0.5, 3.0})
        {
            test::GrassProbe probe;
            std::string error;
            if (!test::probeGrass(*fields[i], t, offscreen::GLMode::Compatibility, probe, error))
            {
                std::fprintf(stderr, "probe render failed: %s\n", error.c_str());
                return 1;
            }
            topError = std::max(topError, test::worstTopError(*fields[i], probe, t));
        }
        const double sineError = test::GrassWindReference::sineError(methods[i].method, methods[i].order);
        std::printf("%-24s %12.2e %12.2e %12.2f\n", methods[i].name, sineError, topError, median(ms[i]));
        sineTable.row({methods[i].name, test::ReportTable::number(topError), test::ReportTable::number(sineError),
                       test::ReportTable::number(median(ms[i])),
                       test::ReportTable::number(median(ms[i]) / floorMs, 3)});
    }
    std::printf("floor (the first field's quads as static geometry): %.2f ms\n", floorMs);

    if (yieldCosts(quick, cycles) != 0 || lodCosts(quick, cycles) != 0) return 1;
    return pageCosts(argv[0], quick);
}
