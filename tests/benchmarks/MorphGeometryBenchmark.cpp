/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * MorphGeometry, in one run:
 *  1. ms per frame at 512x512, sphere meshes of ~100k and ~1M vertices, the
 *     weights animated, against the same mesh as a plain osg::Geometry drawn
 *     by fixed function: the morph at weight 0, 1, 8 and 32 animated targets,
 *     32 of which one is weighted, and osgAnimation::MorphGeometry's software
 *     and hardware transforms at 1, 8 and 32 targets, drawn in turn in one context.
 *  2. GPU memory per vertex per target.
 *  3. The target builder's rate: a 100k-vertex source onto a 100k-triangle target.
 *  4. Stored displacement error of relative against absolute targets at
 *     large offsets, against double (both cost the same per frame).
 *
 *   osgshaderfx_benchmark_morph [--quick] [--only TEXT[,TEXT...]]
 */
#include "DiffuseSphere.h"
#include "FramesInTurn.h"
#include "ImageCompare.h"
#include "MallocThresholds.h"
#include "MorphScene.h"
#include "ReportTable.h"
#include "TestShaders.h"

#include <offscreen/OffscreenRenderer.h>
#include <osgShaderFX/MorphGeometry.h>
#include <osgShaderFX/ShaderLoader.h>

#include <osg/Geode>
#include <osgAnimation/MorphGeometry>
#include <osgAnimation/MorphTransformHardware>
#include <osgAnimation/MorphTransformSoftware>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

using namespace osgShaderFX;
using benchmarks::median;

namespace {

osg::ref_ptr<osg::Vec3Array> bulged(const osg::Vec3Array& base, float amount)
{
    osg::ref_ptr<osg::Vec3Array> out = new osg::Vec3Array;
    for (const osg::Vec3& p : base) out->push_back(p * (1.0f + amount * p.z() * p.z()));
    return out;
}

osg::ref_ptr<osg::Node> inGeode(osg::Drawable* d)
{
    osg::ref_ptr<osg::Geode> g = new osg::Geode;
    g->addDrawable(d);
    return g;
}

// Animates every target weight of an osgAnimation::MorphGeometry from the simulation time (together 0..1) and
// runs its morph implementation: the software one rewrites the arrays on the CPU, the hardware one sets its
// weight uniform.
class AnimationMorphDriver : public osg::Drawable::UpdateCallback
{
public:
    void update(osg::NodeVisitor* nv, osg::Drawable* drawable) override
    {
        auto* geometry = static_cast<osgAnimation::MorphGeometry*>(drawable);
        const double t = nv->getFrameStamp() ? nv->getFrameStamp()->getSimulationTime() : 0.0;
        const unsigned int n = static_cast<unsigned int>(geometry->getMorphTargetList().size());
        for (unsigned int i = 0; i < n; ++i) geometry->setWeight(i, float((0.5 + 0.5 * std::sin(t)) / n));
        (*geometry->getMorphTransformImplementation())(*geometry);
    }
};

// osgAnimation::MorphTransformHardware's vertex shader, which neither OSG nor Debian ships: written here from
// the interface its init() sets up (one RGB32F buffer, target i's vertex v at 2 (i n + v) and its normal
// after it; the first MAX_MORPHWEIGHT replaced by the target count), lit by light 0 as fixed function lights.
const char* const kHardwareMorphShader = R"(#version 140
#extension GL_ARB_compatibility : enable
#define TARGETS MAX_MORPHWEIGHT
uniform samplerBuffer morphTargets;
uniform float morphWeights[TARGETS];
uniform uint nbMorphVertex;
void main()
{
    vec3 p = gl_Vertex.xyz, n = gl_Normal;
    for (int i = 0; i < TARGETS; ++i)
    {
        float w = morphWeights[i];
        if (w != 0.0)
        {
            int texel = 2 * (i * int(nbMorphVertex) + gl_VertexID);
            p += w * texelFetch(morphTargets, texel).xyz;
            n += w * texelFetch(morphTargets, texel + 1).xyz;
        }
    }
    vec3 eyeNormal = normalize(gl_NormalMatrix * n);
    float nl = max(dot(eyeNormal, normalize(gl_LightSource[0].position.xyz)), 0.0);
    gl_FrontColor = gl_FrontLightModelProduct.sceneColor + gl_FrontLightProduct[0].ambient +
                    nl * gl_FrontLightProduct[0].diffuse;
    gl_Position = gl_ModelViewProjectionMatrix * vec4(p, 1.0);
}
)";

// osgAnimation's morph of `targets` bulges of the sphere, animated, with its software or hardware transform.
osg::ref_ptr<osg::Node> animationMorph(osg::Geometry& s, unsigned int targets, bool hardware)
{
    osg::ref_ptr<osgAnimation::MorphGeometry> m = new osgAnimation::MorphGeometry(s);
    const osg::Vec3Array& v = *static_cast<osg::Vec3Array*>(s.getVertexArray());
    for (unsigned int i = 0; i < targets; ++i)
    {
        osg::ref_ptr<osg::Geometry> target = new osg::Geometry;
        target->setVertexArray(bulged(v, 0.1f * (i % 8 + 1)).get());
        target->setNormalArray(s.getNormalArray(), osg::Array::BIND_PER_VERTEX);
        m->addMorphTarget(target.get(), 0.0f);
    }
    if (hardware)
    {
        // Its init() reads the sources without setting them (a crash otherwise).
        m->setVertexSource(new osg::Vec3Array(v.begin(), v.end()));
        const osg::Vec3Array& n = *static_cast<osg::Vec3Array*>(s.getNormalArray());
        m->setNormalSource(new osg::Vec3Array(n.begin(), n.end()));
        osg::ref_ptr<osgAnimation::MorphTransformHardware> implementation = new osgAnimation::MorphTransformHardware;
        implementation->setShader(new osg::Shader(osg::Shader::VERTEX, kHardwareMorphShader));
        m->setMorphTransformImplementation(implementation.get());
    }
    else
    {
        m->setMorphTransformImplementation(new osgAnimation::MorphTransformSoftware);
    }
    m->setUseDisplayList(false);
    m->setUseVertexBufferObjects(true);
    m->setUpdateCallback(new AnimationMorphDriver);
    return inGeode(m.get());
}

// Ours: `targets` bulges, the first `nonZero` of them weighted (together 1), driven by the time.
osg::ref_ptr<MorphGeometry> ourMorphGeometry(osg::Geometry& s, unsigned int targets, unsigned int nonZero,
                                             bool normals = false, bool half = false)
{
    osg::ref_ptr<MorphGeometry> m = new MorphGeometry(s, osg::CopyOp::DEEP_COPY_ARRAYS);
    if (half) m->setTargetPrecision(MorphGeometry::HALF_FLOAT);
    const osg::Vec3Array& v = *static_cast<osg::Vec3Array*>(s.getVertexArray());
    for (unsigned int i = 0; i < targets; ++i)
        m->addTarget(bulged(v, 0.1f * (i % 8 + 1)).get(),
                     normals ? static_cast<osg::Vec3Array*>(s.getNormalArray()) : nullptr, MorphGeometry::ABSOLUTE,
                     i < nonZero ? 1.0f / nonZero : 0.0f);
    m->setWeightMode(nonZero > 0 ? MorphGeometry::TIME_DRIVEN : MorphGeometry::STATIC);
    return m;
}

osg::ref_ptr<osg::Node> ourMorph(osg::Geometry& s, unsigned int targets, unsigned int nonZero, bool normals = false,
                                 bool half = false)
{
    return inGeode(ourMorphGeometry(s, targets, nonZero, normals, half).get());
}

// llvmpipe's own bound on the blend: ours under a program of the user's that does nothing but morph (the
// module composed, no lighting; the fragment colour the normal), so what is left is the fetches themselves.
osg::ref_ptr<osg::Node> bareMorph(osg::Geometry& s, unsigned int targets)
{
    osg::ref_ptr<osg::Node> node = ourMorph(s, targets, targets);
    osg::ref_ptr<osg::Program> program = new osg::Program;
    program->addShader(createShader(osg::Shader::VERTEX, "bare.vert",
                                    "out vec3 bareNormal;\n"
                                    "void main()\n"
                                    "{\n"
                                    "    vec4 vertex = sfx_Vertex;\n"
                                    "    vec3 normal = sfx_Normal;\n"
                                    "    sfx_morph(vertex, normal);\n"
                                    "    bareNormal = normal;\n"
                                    "    gl_Position = sfx_ModelViewProjectionMatrix * vertex;\n"
                                    "}\n",
                                    {"MorphGeometry.glsl"})
                           .get());
    program->addShader(createShader(osg::Shader::FRAGMENT, "bare.frag",
                                    "in vec3 bareNormal;\n"
                                    "void main() { gl_FragColor = vec4(normalize(bareNormal) * 0.5 + 0.5, 1.0); }\n",
                                    {})
                           .get());
    node->getOrCreateStateSet()->setAttributeAndModes(program.get());
    return node;
}

// The weight of the attribute-path variant, from the simulation time.
class WeightFromTime : public osg::UniformCallback
{
public:
    void operator()(osg::Uniform* uniform, osg::NodeVisitor* nv) override
    {
        const double t = nv->getFrameStamp() ? nv->getFrameStamp()->getSimulationTime() : 0.0;
        uniform->set(float(0.5 + 0.5 * std::sin(t)));
    }
};

// One target read from vertex attribute 6 instead of the texture buffer: the
// other GPU path, measured to choose between them.
osg::ref_ptr<osg::Node> attributePath(osg::Geometry& s)
{
    osg::ref_ptr<osg::Geometry> g = new osg::Geometry(s, osg::CopyOp::DEEP_COPY_ARRAYS);
    g->setUseDisplayList(false);
    g->setUseVertexBufferObjects(true);
    const osg::Vec3Array& v = *static_cast<osg::Vec3Array*>(s.getVertexArray());
    osg::ref_ptr<osg::Vec3Array> displacement = bulged(v, 0.5f);
    for (std::size_t i = 0; i < v.size(); ++i) (*displacement)[i] -= v[i];
    g->setVertexAttribArray(6, displacement.get(), osg::Array::BIND_PER_VERTEX);
    osg::ref_ptr<osg::Program> program = new osg::Program;
    program->addShader(
        loadShader(osg::Shader::VERTEX, "MorphAttribute.vert", test::findTestShader("MorphAttribute.vert")).get());
    program->addShader(loadShaderFiles(osg::Shader::FRAGMENT, {"Fog.glsl", "Shadow.glsl", "MorphGeometry.frag"}).get());
    program->addBindAttribLocation("sfx_morphTarget", 6);
    osg::StateSet* ss = g->getOrCreateStateSet();
    ss->setAttributeAndModes(program.get());
    ss->addUniform(new osg::Uniform("sfx_morphColor", osg::Vec4(0.85f, 0.75f, 0.55f, 1.0f)));
    osg::ref_ptr<osg::Uniform> weight = new osg::Uniform("sfx_morphWeight", 0.0f);
    weight->setUpdateCallback(new WeightFromTime);
    weight->setDataVariance(osg::Object::DYNAMIC);
    ss->setDataVariance(osg::Object::DYNAMIC);
    ss->addUniform(weight.get());
    return inGeode(g.get());
}

} // namespace

int main(int argc, char** argv)
{
    std::setvbuf(stdout, nullptr, _IOLBF, 0);
    bool quick = false;
    const char* only = nullptr; // --only TEXT,...: the rows whose name holds one TEXT, beside row 0 (for developers)
    for (int i = 1; i < argc; ++i)
    {
        if (std::strcmp(argv[i], "--quick") == 0) quick = true;
        if (std::strcmp(argv[i], "--only") == 0 && i + 1 < argc) only = argv[++i];
    }
    benchmarks::keepMesaBuffersInHeap();
    const unsigned int cycles = quick ? 5 : 15;

    struct Variant
    {
        const char* name;
        std::function<osg::ref_ptr<osg::Node>(osg::Geometry& sphere)> build;
    };
    // Row 0 is what a user compares with: the same mesh as a plain osg::Geometry drawn by fixed function.
    std::vector<Variant> variants = {
        {"plain osg::Geometry, fixed function",
         [](osg::Geometry& s) -> osg::ref_ptr<osg::Node> {
             return inGeode(new osg::Geometry(s, osg::CopyOp::DEEP_COPY_ARRAYS));
         }},
        {"MorphGeometry static, weight 0", [](osg::Geometry& s) { return ourMorph(s, 1, 0); }},
        {"MorphGeometry, 1 target animated", [](osg::Geometry& s) { return ourMorph(s, 1, 1); }},
        {"MorphGeometry, 1 target + normals", [](osg::Geometry& s) { return ourMorph(s, 1, 1, true); }},
        {"MorphGeometry, 8 targets animated", [](osg::Geometry& s) { return ourMorph(s, 8, 8); }},
        {"MorphGeometry, 32 targets animated", [](osg::Geometry& s) { return ourMorph(s, 32, 32); }},
        {"MorphGeometry, 8 targets, half floats", [](osg::Geometry& s) { return ourMorph(s, 8, 8, false, true); }},
        {"MorphGeometry, 32 targets, half floats", [](osg::Geometry& s) { return ourMorph(s, 32, 32, false, true); }},
        {"MorphGeometry, 32 targets, 1 weighted", [](osg::Geometry& s) { return ourMorph(s, 32, 1); }},
        {"MorphGeometry, 32 targets static at 0", [](osg::Geometry& s) { return ourMorph(s, 32, 0); }},
        {"llvmpipe's bound: bare morph, 0 targets", [](osg::Geometry& s) { return bareMorph(s, 0); }},
        {"llvmpipe's bound: bare morph, 1 target", [](osg::Geometry& s) { return bareMorph(s, 1); }},
        {"llvmpipe's bound: bare morph, 3 targets", [](osg::Geometry& s) { return bareMorph(s, 3); }},
        {"llvmpipe's bound: bare morph, 8 targets", [](osg::Geometry& s) { return bareMorph(s, 8); }},
        {"llvmpipe's bound: bare morph, 12 targets", [](osg::Geometry& s) { return bareMorph(s, 12); }},
        {"llvmpipe's bound: bare morph, 32 targets", [](osg::Geometry& s) { return bareMorph(s, 32); }},
        {"1 target from a vertex attribute", [](osg::Geometry& s) { return attributePath(s); }},
        {"osgAnimation software, 1 target", [](osg::Geometry& s) { return animationMorph(s, 1, false); }},
        {"osgAnimation software, 8 targets", [](osg::Geometry& s) { return animationMorph(s, 8, false); }},
        {"osgAnimation software, 32 targets", [](osg::Geometry& s) { return animationMorph(s, 32, false); }},
        {"osgAnimation hardware, 1 target", [](osg::Geometry& s) { return animationMorph(s, 1, true); }},
        {"osgAnimation hardware, 8 targets", [](osg::Geometry& s) { return animationMorph(s, 8, true); }},
        {"osgAnimation hardware, 32 targets", [](osg::Geometry& s) { return animationMorph(s, 32, true); }},
    };

    if (only)
        variants.erase(std::remove_if(variants.begin() + 1, variants.end(),
                                      [&](const Variant& v) {
                                          const std::string texts = std::string(only) + ",";
                                          for (std::size_t at = 0, comma;
                                               (comma = texts.find(',', at)) != std::string::npos; at = comma + 1)
                                              if (std::strstr(v.name, texts.substr(at, comma - at).c_str()))
                                                  return false;
                                          return true;
                                      }),
                       variants.end());
    const unsigned int segments[2] = {446, 1414}; // 447 x 224 = 100128 and 1415 x 708 = 1001820 vertices
    osg::ref_ptr<osg::Geometry> spheres[2];
    unsigned int vertexCounts[2];
    for (int i = 0; i < 2; ++i)
    {
        spheres[i] = scenes::createSphereGeometry(osg::Vec3(), 1.0f, segments[i], segments[i] / 2);
        vertexCounts[i] = spheres[i]->getVertexArray()->getNumElements();
    }
    // Drawn in turn, one frame each in one context (FramesInTurn.h), in groups of at most 7 rows beside the
    // plain geometry (all 21 at 1M vertices would hold some 6 GB): each row's ratio is the median over the
    // cycles of its frame over the plain one's drawn beside it. Every row is seen from the camera that frames
    // the plain sphere: a morph's bound holds every shape its weights can reach (5.4 for 8 of these bulges,
    // 17.7 for 32, against 1.73), and framing each row's own bound drew its sphere that much smaller.
    const std::size_t perGroup = 7;
    std::vector<double> ratio(variants.size() * 2, 1.0), ms(variants.size() * 2, 0.0);
    for (int i = 0; i < 2; ++i)
    {
        const offscreen::CameraView view = offscreen::frameBound(spheres[i]->getBound(), 30.0, 1.0);
        for (std::size_t first = 1; first < variants.size(); first += perGroup)
        {
            std::vector<osg::ref_ptr<osg::Node>> built = {variants[0].build(*spheres[i])};
            for (std::size_t v = first; v < variants.size() && v < first + perGroup; ++v)
                built.push_back(variants[v].build(*spheres[i]));
            std::vector<osg::Node*> scenes;
            for (const osg::ref_ptr<osg::Node>& n : built) scenes.push_back(n.get());
            const std::vector<std::vector<double>> t = benchmarks::framesInTurn(scenes, cycles, view);
            if (first == 1) ms[i] = median(t[0]);
            for (std::size_t j = 1; j < t.size(); ++j)
            {
                ms[2 * (first + j - 1) + i] = median(t[j]);
                ratio[2 * (first + j - 1) + i] = benchmarks::medianRatio(t[j], t[0]);
            }
        }
    }

    std::printf("1. ms per frame at 512x512 (median of %u frames drawn in turn), ratio to the plain geometry drawn "
                "beside it by fixed function (median of the %u frames' ratios)\n",
                cycles, cycles);
    std::printf("%-40s %8u vertices %7s %8u vertices %7s\n", "", vertexCounts[0], "ratio", vertexCounts[1], "ratio");
    test::ReportTable times("morph-frame-time",
                            {"variant", "ms/frame " + std::to_string(vertexCounts[0]) + " vertices", "ratio",
                             "ms/frame " + std::to_string(vertexCounts[1]) + " vertices", "ratio"});
    for (std::size_t v = 0; v < variants.size(); ++v)
    {
        const double a = ms[2 * v], b = ms[2 * v + 1], ra = ratio[2 * v], rb = ratio[2 * v + 1];
        std::printf("%-40s %14.2f ms %6.2fx %14.2f ms %6.2fx\n", variants[v].name, a, ra, b, rb);
        times.row({variants[v].name, test::ReportTable::number(a), test::ReportTable::number(ra, 3),
                   test::ReportTable::number(b), test::ReportTable::number(rb, 3)});
    }
    std::printf(
        "osgAnimation::MorphTransformHardware: with a morphing.vert written here (neither OSG nor Debian ships\n"
        "one) and its sources set by hand (its init() crashes otherwise); it fetches normals too\n");

    // 2. Memory.
    std::printf("\n2. GPU memory per vertex per target that can be weighted, positions (twice with normals): %zu "
                "bytes one a texel (RGBA32F), %zu packed in groups of 4 (3 texels a group), in half floats %zu "
                "(RGBA16F) and %zu packed in groups of 8 (osgAnimation::MorphTransformHardware: 24 for every target, "
                "normals included)\n",
                sizeof(osg::Vec4), 3 * sizeof(osg::Vec4) / 4, sizeof(osg::Vec4us), 3 * sizeof(osg::Vec4) / 8);

    // 3. Builder rate.
    osg::ref_ptr<osg::Geode> target = new osg::Geode;
    target->addDrawable(scenes::createSphereGeometry(osg::Vec3(), 1.3f, 316, 158).get()); // 99856 triangles
    osg::ref_ptr<osg::Vec3Array> positions = new osg::Vec3Array, normals = new osg::Vec3Array;
    MorphTargetReport report;
    projectOntoTarget(*spheres[0], *target, osg::Vec3(0.05f, 0.02f, 0.01f), *positions, *normals, &report);
    std::printf("\n3. target builder: %u vertices onto 99856 triangles in %.3f s: %.0f vertices/s (%u misses, %u "
                "multiple hits)\n",
                report.vertices, report.seconds, report.vertices / report.seconds, report.misses, report.multipleHits);
    osg::ref_ptr<osg::Geode> box = new osg::Geode;
    box->addDrawable(scenes::createBoxGeometry(1.0f).get());
    projectOntoTarget(*spheres[0], *box, osg::Vec3(), *positions, *normals, &report);
    std::printf("   onto a 12-triangle box: %.0f vertices/s\n", report.vertices / report.seconds);

    // 5 (printed after 4). Half floats against full floats, as the GPU blends them.
    struct Positions
    {
        static std::vector<osg::Vec4> of(osg::Geometry& sphere, bool half, double time)
        {
            osg::ref_ptr<MorphGeometry> m = ourMorphGeometry(sphere, 8, 8, false, half);
            m->removePrimitiveSet(0, m->getNumPrimitiveSets());
            const unsigned int n = m->getVertexArray()->getNumElements(), width = 512, height = (n + width - 1) / width;
            m->addPrimitiveSet(new osg::DrawArrays(GL_POINTS, 0, int(n)));
            osg::ref_ptr<osg::Geode> geode = new osg::Geode;
            geode->addDrawable(m.get());
            geode->getOrCreateStateSet()->setDefine("SFX_MORPH_DEBUG_POSITIONS");
            geode->getOrCreateStateSet()->addUniform(new osg::Uniform("sfx_debugSize", int(width), int(height)));
            offscreen::RenderSettings settings;
            settings.width = width;
            settings.height = height;
            settings.pixelFormat = offscreen::PixelFormat::RGBA32F;
            settings.time = time;
            offscreen::OffscreenRenderer renderer;
            osg::ref_ptr<osg::Image> image = renderer.render(geode.get(), settings);
            std::vector<osg::Vec4> out;
            for (unsigned int v = 0; image && v < n; ++v)
                out.push_back(test::pixelAt(*image, int(v % width), int(v / width)));
            return out;
        }
    };
    const double halfTime = 2.0; // the curve at its top, half its period: 8 targets at weight 1/8 each
    const std::vector<osg::Vec4> full = Positions::of(*spheres[0], false, halfTime),
                                 half = Positions::of(*spheres[0], true, halfTime);
    double halfMax = 0.0, halfSquares = 0.0, reach = 0.0;
    for (std::size_t v = 0; v < full.size() && v < half.size(); ++v)
        for (int c = 0; c < 3; ++c)
        {
            const double e = std::fabs(double(half[v][c]) - double(full[v][c]));
            halfMax = std::max(halfMax, e);
            halfSquares += e * e;
            reach = std::max(reach, std::fabs(double(full[v][c])));
        }
    const double halfRms = full.empty() ? 0.0 : std::sqrt(halfSquares / (3.0 * full.size()));

    // 4. Relative against absolute storage.
    std::printf("\n4. stored displacement error against double, displacement 1e-3 along the offset\n");
    std::printf("%12s %16s %16s\n", "offset", "relative", "absolute");
    test::ReportTable storage("morph-error", {"offset", "RELATIVE max error", "ABSOLUTE max error"});
    for (double offset : {1e2, 1e3, 1e4, 1e5, 1e6, 1e7})
    {
        osg::ref_ptr<osg::Geometry> g = scenes::createSphereGeometry(osg::Vec3(float(offset), 0, 0), 1.0f, 32, 16);
        const osg::Vec3Array& base = *static_cast<osg::Vec3Array*>(g->getVertexArray());
        osg::ref_ptr<osg::Vec3Array> rel = new osg::Vec3Array, abs = new osg::Vec3Array;
        std::vector<double> exact;
        for (const osg::Vec3& p : base)
        {
            exact.push_back(1e-3 * (0.5 + 0.5 * double(p.y())));
            rel->push_back(osg::Vec3(float(exact.back()), 0, 0));
            abs->push_back(osg::Vec3(float(double(p.x()) + exact.back()), p.y(), p.z()));
        }
        osg::ref_ptr<MorphGeometry> m = new MorphGeometry(*g, osg::CopyOp::DEEP_COPY_ARRAYS);
        m->addTarget(rel.get(), nullptr, MorphGeometry::RELATIVE);
        m->addTarget(abs.get(), nullptr, MorphGeometry::ABSOLUTE);
        double e[2] = {0.0, 0.0};
        for (std::size_t v = 0; v < base.size(); ++v)
            for (int t = 0; t < 2; ++t)
                e[t] = std::max(e[t], std::fabs(double((*m->getTargetDisplacements(t))[v].x()) - exact[v]));
        std::printf("%12.0e %16.3e %16.3e\n", offset, e[0], e[1]);
        storage.row(
            {test::ReportTable::number(offset), test::ReportTable::number(e[0]), test::ReportTable::number(e[1])});
    }
    std::printf(
        "\n5. TargetPrecision HALF_FLOAT against FULL_FLOAT, the GPU's blended positions of %u vertices, 8 targets "
        "at weight 1/8 (coordinates up to %.2f): max %.3e, RMS %.3e; memory 6 against 12 bytes a vertex a target "
        "(packed)\n",
        vertexCounts[0], reach, halfMax, halfRms);
    test::ReportTable precision(
        "morph-half", {"precision", "bytes per vertex per target (one a texel / packed)", "max error", "RMS error"});
    precision.row({"FULL_FLOAT", "16 / 12", "0", "0"});
    precision.row({"HALF_FLOAT", "8 / 6", test::ReportTable::number(halfMax), test::ReportTable::number(halfRms)});
    return 0;
}
