/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * libFuzzer harness: one .osgt or .osgb document (the osg2 reader tells them apart by their first
 * bytes) read through OSG's own reader with our serializer plugin, and the objects read exercised as an
 * application would: the bound, a plain visitor, an update traversal at a frame, a ray through the
 * scene, and a write back to .osgt. Inputs that reach one of OSG's own known faults before any of our
 * code runs (tests/fuzz/KNOWN_OSG_ISSUES.md) are checked for first and left alone.
 *
 * Built by OSGSHADERFX_BUILD_FUZZERS (clang, -fsanitize=fuzzer); the same file, with
 * OSGSHADERFX_FUZZ_REPLAY and FuzzReplayMain.cpp, is a replay tool in every build: it runs the saved
 * corpus and every crash input as a regular test.
 */
#include <osg/Geode>
#include <osg/Geometry>
#include <osg/Group>
#include <osg/NodeVisitor>
#include <osg/Notify>
#include <osgDB/FileUtils>
#include <osgDB/ReaderWriter>
#include <osgDB/Registry>
#include <osgUtil/IntersectionVisitor>
#include <osgUtil/LineSegmentIntersector>
#include <osgUtil/UpdateVisitor>

#include <osgShaderFX/AnisotropicEffect.h>
#include <osgShaderFX/GrassField.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

osgDB::ReaderWriter* osg2()
{
    static osgDB::ReaderWriter* rw = [] {
        osg::setNotifyLevel(osg::FATAL);
        osgDB::Registry::instance()->getLibraryFilePathList().push_front(OSGSHADERFX_FUZZ_LIBRARY_DIR);
        // Found, not loaded: OSG loads it when it meets our first class, as for any file. (Loaded here
        // first, with Registry::loadLibrary, binary files were misread: see the closing note of issue 13.)
        if (osgDB::findLibraryFile(
                osgDB::Registry::instance()->createLibraryNameForExtension("serializers_osgshaderfx"))
                .empty())
        {
            std::fprintf(stderr, "fuzz: the serializer plugin is not under %s\n", OSGSHADERFX_FUZZ_LIBRARY_DIR);
            std::abort();
        }
        return osgDB::Registry::instance()->getReaderWriterForExtension("osgt");
    }();
    return rw;
}

// OSG's own faults, reached without our code (KNOWN_OSG_ISSUES.md): a node that is its own ancestor
// (OSG 1, 2), primitive indices past the vertex array, which osg::Geometry's bound reads (OSG 3), and a
// vertex array not of Vec3, which OSG's line intersector reads as if it were (OSG 7).
bool reachesKnownOsgFault(osg::Node* root)
{
    std::vector<std::pair<osg::Node*, std::vector<osg::Node*>>> open{{root, {}}};
    std::set<osg::Node*> seen;
    while (!open.empty())
    {
        osg::Node* node = open.back().first;
        std::vector<osg::Node*> path = open.back().second;
        open.pop_back();
        // A cycle: OSG's own unless it runs through an AnisotropicEffect, whose traversals and bound stop
        // there and whose next traversal removes the child that closes it.
        const auto start = std::find(path.begin(), path.end(), node);
        if (start != path.end())
        {
            if (std::none_of(start, path.end(),
                             [](osg::Node* n) { return dynamic_cast<osgShaderFX::AnisotropicEffect*>(n) != nullptr; }))
                return true;
            continue;
        }
        if (!seen.insert(node).second) continue;
        path.push_back(node);
        if (osg::Geometry* g = node->asGeometry())
        {
            const osg::Array* array = g->getVertexArray();
            if (array && array->getType() != osg::Array::Vec3ArrayType &&
                array->getType() != osg::Array::Vec3dArrayType)
                return true;
            const unsigned int vertices = array ? array->getNumElements() : 0;
            for (unsigned int i = 0; i < g->getNumPrimitiveSets(); ++i)
            {
                const osg::PrimitiveSet* p = g->getPrimitiveSet(i);
                if (!p) return true;
                for (unsigned int k = 0; k < p->getNumIndices(); ++k)
                    if (p->index(k) >= vertices) return true;
            }
        }
        if (osg::Group* group = node->asGroup())
            for (unsigned int i = 0; i < group->getNumChildren(); ++i)
            {
                if (!group->getChild(i)) return true;
                open.push_back({group->getChild(i), path});
            }
        if (auto* field = dynamic_cast<osgShaderFX::GrassField*>(node))
        {
            if (field->getGroundNode()) open.push_back({field->getGroundNode(), path});
        }
    }
    return false;
}

// A field that would place millions of blades is correct but slow: left out of the ray, as a test
// time limit would leave it.
bool cheapToBuild(osg::Node* root)
{
    struct Finder : osg::NodeVisitor
    {
        Finder() : osg::NodeVisitor(TRAVERSE_ALL_CHILDREN) {}
        void apply(osg::Node& node) override
        {
            if (auto* f = dynamic_cast<osgShaderFX::GrassField*>(&node))
                if (f->getCount() > 20000 || f->getDensity() > 0.0f) cheap = false;
            traverse(node);
        }
        bool cheap = true;
    } finder;
    root->accept(finder);
    return finder.cheap;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    osgDB::ReaderWriter* rw = osg2();
    if (!rw || size == 0 || size > 1 << 20) return 0;
    // As osgDB::readNodeFile does for a file: the type from its start (a stream has no extension).
    const std::string bytes(reinterpret_cast<const char*>(data), size);
    osg::ref_ptr<osgDB::Options> type = new osgDB::Options;
    type->setPluginStringData("fileType", bytes.compare(0, 6, "#Ascii") == 0 ? "Ascii" : "Binary");
    std::istringstream in(bytes);
    osgDB::ReaderWriter::ReadResult result = rw->readNode(in, type.get());
    osg::ref_ptr<osg::Node> node = result.getNode();
    if (!node || reachesKnownOsgFault(node.get())) return 0;

    const osg::BoundingSphere bound = node->getBound();
    osg::NodeVisitor all(osg::NodeVisitor::TRAVERSE_ALL_CHILDREN);
    node->accept(all);
    osgUtil::UpdateVisitor update;
    osg::ref_ptr<osg::FrameStamp> stamp = new osg::FrameStamp;
    stamp->setFrameNumber(1);
    stamp->setSimulationTime(1e6 + 0.25);
    update.setFrameStamp(stamp.get());
    node->accept(update);
    if (bound.valid() && cheapToBuild(node.get()))
    {
        const osg::Vec3 c = bound.center(), up(0.0f, 0.0f, bound.radius() + 1.0f);
        osg::ref_ptr<osgUtil::LineSegmentIntersector> ray = new osgUtil::LineSegmentIntersector(c + up, c - up);
        osgUtil::IntersectionVisitor visitor(ray.get());
        node->accept(visitor);
    }
    std::ostringstream out;
    osg::ref_ptr<osgDB::Options> ascii = new osgDB::Options("Ascii");
    rw->writeNode(*node, out, ascii.get());
    return 0;
}

#ifdef OSGSHADERFX_FUZZ_REPLAY
// FuzzReplayMain.cpp's main replays the inputs.
std::string fuzzReplaySummary()
{
    return std::string();
}
#endif
