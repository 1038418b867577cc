/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * osgshaderfx_render: renders a scene file offscreen (OSMesa) to a PNG.
 *
 *   osgshaderfx_render SCENE -o OUT.png [--size WxH] [--time SECONDS] [--frames N] [--pager-limit SECONDS]
 *                      [--aliasing] [--eye x,y,z --center x,y,z --up x,y,z]
 */
#include <offscreen/OffscreenRenderer.h>
#include <offscreen/RenderOptions.h>

#include <osg/ApplicationUsage>
#include <osg/ArgumentParser>
#include <osg/Notify>
#include <osgDB/FileNameUtils>
#include <osgDB/FileUtils>
#include <osgDB/Options>
#include <osgDB/ReadFile>

#include <exception>
#include <fstream>
#include <iostream>
#include <new>
#include <string>
#include <utility>
#include <vector>

namespace {

using osgShaderFX::offscreen::RenderSettings;

struct UsageError
{
    std::string message;
};

// Holds back what OSG's readers say while a scene loads: on failure the tool
// prints one line carrying the first of it; on success it is passed on.
class BufferedNotifyHandler : public osg::NotifyHandler
{
public:
    void notify(osg::NotifySeverity severity, const char* message) override
    {
        std::string text = message ? message : "";
        while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
        // A reader stuck in a loop repeats itself: keep the first few only.
        if (!text.empty() && _messages.size() < 64) _messages.push_back({severity, text});
    }
    std::string first() const { return _messages.empty() ? std::string() : _messages.front().second; }
    void replay() const
    {
        for (const auto& m : _messages) (m.first <= osg::WARN ? std::cerr : std::cout) << m.second << std::endl;
    }

private:
    std::vector<std::pair<osg::NotifySeverity, std::string>> _messages;
};

// OSG 3.6.5's ASCII reader loops forever on a file cut off inside a quoted
// string; refuse such a file before it gets there.
bool hasUnterminatedQuote(const std::string& fileName)
{
    std::ifstream in(fileName, std::ios::binary);
    char header[6] = {0};
    in.read(header, 6);
    if (std::string(header, 6) != "#Ascii") return false;
    in.seekg(0);
    bool inside = false, escaped = false;
    char c = 0;
    while (in.get(c))
    {
        if (escaped)
            escaped = false;
        else if (c == '\\' && inside)
            escaped = true;
        else if (c == '"')
            inside = !inside;
    }
    return inside;
}

// The first count in an .osgt file ("vector 4000000000 {", "Children 9999999999 {") that its bytes
// cannot hold: each element takes at least two bytes (a value and a separator). OSG's reader would
// reserve the memory first (bad_alloc, or an abort under AddressSanitizer) or loop reading; 0 if none.
unsigned long long absurdCount(const std::string& fileName, unsigned long long& size)
{
    std::ifstream in(fileName, std::ios::binary);
    char header[6] = {0};
    in.read(header, 6);
    if (std::string(header, 6) != "#Ascii") return 0;
    in.seekg(0, std::ios::end);
    size = static_cast<unsigned long long>(in.tellg());
    in.seekg(0);
    std::string previous, token;
    while (in >> token)
    {
        if (token == "{" && !previous.empty() && previous.find_first_not_of("0123456789") == std::string::npos &&
            previous.size() < 20)
        {
            const unsigned long long count = std::stoull(previous);
            if (count > size / 2) return count;
        }
        previous = token;
    }
    return 0;
}

struct Arguments
{
    std::string scene;
    std::string output;
    std::string readerOptions; ///< -O, for the scene's reader (a pseudo-loader's options among them)
    RenderSettings settings;
    bool help = false;
};

osg::ApplicationUsage* describe(osg::ArgumentParser& arguments)
{
    osg::ApplicationUsage* usage = arguments.getApplicationUsage();
    usage->setApplicationName("osgshaderfx_render");
    usage->setDescription("Renders a scene file offscreen (OSMesa) to an image, no display needed.");
    usage->setCommandLineUsage("osgshaderfx_render SCENE -o OUT.png [options]");
    usage->addCommandLineOption("-o <file>, --output <file>", "The image to write (the format follows the extension)");
    usage->addCommandLineOption("-O <options>", "Options for the scene's reader, as osgviewer's -O (for MODEL.aniso, "
                                                "MODEL.grass, MODEL.morph: the effect's properties, Name=Value)");
    osgShaderFX::offscreen::describeRenderOptions(*usage);
    usage->addCommandLineOption("-h, --help", "This text");
    return usage;
}

Arguments parseArguments(int argc, char** argv)
{
    Arguments args;
    osg::ArgumentParser arguments(&argc, argv);
    describe(arguments);
    if (arguments.read("-h") || arguments.read("--help"))
    {
        args.help = true;
        return args;
    }
    std::string error;
    for (const char* name : {"-o", "--output"})
        if (osgShaderFX::offscreen::readOptionValue(arguments, name, args.output, error) < 0) throw UsageError{error};
    if (osgShaderFX::offscreen::readOptionValue(arguments, "-O", args.readerOptions, error) < 0)
        throw UsageError{error};
    if (!osgShaderFX::offscreen::readRenderOptions(arguments, args.settings, error)) throw UsageError{error};
    const std::string unknown = osgShaderFX::offscreen::firstUnknownOption(arguments);
    if (!unknown.empty()) throw UsageError{"unknown option " + unknown};
    for (int i = 1; i < arguments.argc(); ++i)
    {
        if (args.scene.empty())
            args.scene = arguments[i];
        else
            throw UsageError{"more than one scene given ('" + args.scene + "', '" + arguments[i] + "')"};
    }
    if (args.scene.empty()) throw UsageError{"no scene given"};
    if (args.output.empty()) throw UsageError{"no output given (-o OUT.png)"};
    return args;
}

int run(int argc, char** argv)
{
    Arguments args;
    try
    {
        args = parseArguments(argc, argv);
    }
    catch (const UsageError& e)
    {
        std::cerr << "osgshaderfx_render: " << e.message << " (see --help)" << std::endl;
        return 2;
    }
    if (args.help)
    {
        osg::ArgumentParser arguments(&argc, argv);
        describe(arguments)->write(std::cout, osg::ApplicationUsage::COMMAND_LINE_OPTION);
        return 0;
    }

    // A pseudo-loader's name (MODEL.osgt.aniso) is no file; the model inside it is.
    std::string file = args.scene;
    if (osgDB::fileType(file) != osgDB::REGULAR_FILE &&
        osgDB::fileType(osgDB::getNameLessExtension(file)) == osgDB::REGULAR_FILE &&
        !osgDB::getFileExtension(osgDB::getNameLessExtension(file)).empty())
        file = osgDB::getNameLessExtension(file);
    if (osgDB::fileType(file) != osgDB::REGULAR_FILE)
    {
        std::cerr << "osgshaderfx_render: no such file: " << args.scene << std::endl;
        return 1;
    }
    if (hasUnterminatedQuote(file))
    {
        std::cerr << "osgshaderfx_render: could not read a scene from " << file
                  << " (a quoted string runs to the end of the file)" << std::endl;
        return 1;
    }
    unsigned long long fileSize = 0;
    if (const unsigned long long count = absurdCount(file, fileSize))
    {
        std::cerr << "osgshaderfx_render: could not read a scene from " << file
                  << " (an array size in it is absurd: " << count << " elements in a file of " << fileSize << " bytes)"
                  << std::endl;
        return 1;
    }
    osg::ref_ptr<BufferedNotifyHandler> buffer = new BufferedNotifyHandler;
    osg::ref_ptr<osg::NotifyHandler> previous = osg::getNotifyHandler();
    osg::setNotifyHandler(buffer.get());
    osg::ref_ptr<osg::Node> scene;
    try
    {
        // Without -O, the registry's own options (OSG_OPTIONS), as osgviewer reads files.
        osg::ref_ptr<osgDB::Options> options =
            args.readerOptions.empty() ? nullptr : new osgDB::Options(args.readerOptions);
        scene = osgDB::readRefNodeFile(args.scene, options.get());
    }
    catch (const std::bad_alloc&)
    {
        osg::setNotifyHandler(previous.get());
        std::cerr << "osgshaderfx_render: could not read a scene from " << args.scene
                  << " (out of memory: an array size in it is absurd)" << std::endl;
        return 1;
    }
    catch (...)
    {
        osg::setNotifyHandler(previous.get());
        throw;
    }
    osg::setNotifyHandler(previous.get());
    if (!scene)
    {
        const std::string why = buffer->first();
        std::cerr << "osgshaderfx_render: could not read a scene from " << args.scene
                  << (why.empty() ? "" : " (" + why + ")") << std::endl;
        return 1;
    }
    buffer->replay();

    osgShaderFX::offscreen::OffscreenRenderer renderer;
    osg::ref_ptr<osg::Image> image = renderer.render(scene.get(), args.settings);
    if (!image)
    {
        std::cerr << "osgshaderfx_render: " << renderer.error() << std::endl;
        return 1;
    }
    if (!osgShaderFX::offscreen::writeOpaqueImage(*image, args.output))
    {
        std::cerr << "osgshaderfx_render: could not write " << args.output << std::endl;
        return 1;
    }
    if (renderer.pagerWaitFrames() > 0 || !renderer.pagerFinished())
        std::cout << "waited " << renderer.pagerWaitSeconds() << " s (" << renderer.pagerWaitFrames()
                  << " frames) for the database pager"
                  << (renderer.pagerFinished() ? "" : ": the limit passed with pages still loading; written as it was")
                  << std::endl;
    std::cout << "wrote " << args.output << " (" << image->s() << "x" << image->t() << ", " << renderer.glDescription()
              << ")" << std::endl;
    return 0;
}

} // namespace

int main(int argc, char** argv)
{
    // OSG's readers throw std exceptions on some hostile files (bad_alloc on
    // absurd array sizes): report, never abort.
    try
    {
        return run(argc, argv);
    }
    catch (const std::exception& e)
    {
        std::cerr << "osgshaderfx_render: " << e.what() << std::endl;
        return 1;
    }
}
