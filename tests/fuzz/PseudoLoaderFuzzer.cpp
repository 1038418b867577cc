/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * libFuzzer harness for the pseudo-loaders' option strings: the first byte picks MODEL.aniso,
 * MODEL.grass or MODEL.morph (Target=box.osgt beside the model), the rest is the -O string. The model
 * is a small sphere written by osgDB at start. What loads is used as an application would: the bound,
 * a plain visitor, an update traversal, a write back to .osgt. A bad option must give a message and
 * nothing, never a crash, a hang or undefined behaviour.
 *
 * Built by OSGSHADERFX_BUILD_FUZZERS (clang, -fsanitize=fuzzer); with OSGSHADERFX_FUZZ_REPLAY it is
 * the replay tool (with FuzzReplayMain.cpp) of tests/fuzz/corpus/pseudoloader and crashes/pseudoloader in
 * every build.
 */
#include <osg/Geode>
#include <osg/NodeVisitor>
#include <osg/Notify>
#include <osg/ShapeDrawable>
#include <osgDB/FileUtils>
#include <osgDB/ReadFile>
#include <osgDB/ReaderWriter>
#include <osgDB/Registry>
#include <osgDB/WriteFile>
#include <osgUtil/UpdateVisitor>

#include <osgShaderFX/GrassField.h>

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>

namespace {

std::string& modelDir()
{
    static std::string dir;
    return dir;
}

void removeModels()
{
    for (const char* name : {"/model.osgt", "/box.osgt"}) std::remove((modelDir() + name).c_str());
    ::rmdir(modelDir().c_str());
}

/// The folder of the models, written once per process and removed at its exit.
const std::string& models()
{
    static const std::string dir = [] {
        osg::setNotifyLevel(osg::FATAL);
        osgDB::Registry::instance()->getLibraryFilePathList().push_front(OSGSHADERFX_FUZZ_LIBRARY_DIR);
        const std::string d = "/tmp/osgshaderfx-fuzz-pseudoloader-" + std::to_string(::getpid());
        osgDB::makeDirectory(d);
        osg::ref_ptr<osg::TessellationHints> hints = new osg::TessellationHints;
        hints->setDetailRatio(0.3f);
        osg::ref_ptr<osg::Geode> sphere = new osg::Geode, box = new osg::Geode;
        sphere->addDrawable(new osg::ShapeDrawable(new osg::Sphere(osg::Vec3(), 1.0f), hints.get()));
        box->addDrawable(new osg::ShapeDrawable(new osg::Box(osg::Vec3(), 1.5f), hints.get()));
        if (!osgDB::writeNodeFile(*sphere, d + "/model.osgt") || !osgDB::writeNodeFile(*box, d + "/box.osgt"))
        {
            std::fprintf(stderr, "fuzz: cannot write the models under %s\n", d.c_str());
            std::abort();
        }
        modelDir() = d;
        std::atexit(removeModels);
        return d;
    }();
    return dir;
}

/// Inputs that loaded a scene (the replay reports it: a corpus that loads nothing tests little).
int loaded = 0;

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const std::string& dir = models();
    if (size == 0 || size > 4096) return 0;
    static const char* const kExtensions[] = {".aniso", ".grass", ".morph"};
    const std::string file = dir + "/model.osgt" + kExtensions[data[0] % 3];
    osg::ref_ptr<osgDB::Options> options =
        new osgDB::Options(std::string(reinterpret_cast<const char*>(data) + 1, size - 1));
    osg::ref_ptr<osg::Node> node = osgDB::readRefNodeFile(file, options.get());
    if (!node) return 0;
    ++loaded;

    node->getBound();
    osg::NodeVisitor all(osg::NodeVisitor::TRAVERSE_ALL_CHILDREN);
    node->accept(all);
    osgUtil::UpdateVisitor update;
    osg::ref_ptr<osg::FrameStamp> stamp = new osg::FrameStamp;
    stamp->setFrameNumber(1);
    stamp->setSimulationTime(12.5);
    update.setFrameStamp(stamp.get());
    node->accept(update);
    std::ostringstream out;
    osg::ref_ptr<osgDB::Options> ascii = new osgDB::Options("Ascii");
    if (osgDB::ReaderWriter* rw = osgDB::Registry::instance()->getReaderWriterForExtension("osgt"))
        rw->writeNode(*node, out, ascii.get());
    return 0;
}

#ifdef OSGSHADERFX_FUZZ_REPLAY
// FuzzReplayMain.cpp's main replays the inputs; a corpus that loads nothing would test little.
std::string fuzzReplaySummary()
{
    return std::to_string(loaded) + " loaded a scene";
}
#endif
