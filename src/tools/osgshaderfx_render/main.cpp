/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * osgshaderfx_render: renders a scene file offscreen (OSMesa) to a PNG.
 *
 *   osgshaderfx_render SCENE -o OUT.png [--size WxH] [--time SECONDS] [--frames N]
 *                      [--aliasing] [--eye x,y,z --center x,y,z --up x,y,z]
 */
#include <offscreen/OffscreenRenderer.h>

#include <osg/ArgumentParser>
#include <osg/Notify>
#include <osgDB/FileNameUtils>
#include <osgDB/FileUtils>
#include <osgDB/ReadFile>
#include <osgDB/WriteFile>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <iostream>
#include <new>
#include <sstream>
#include <string>
#include <vector>

namespace {

using osgShaderFX::offscreen::RenderSettings;

const char* const kUsage =
    "usage: osgshaderfx_render SCENE -o OUT.png [--size WxH] [--time SECONDS] [--frames N] [--aliasing]\n"
    "                          [--eye x,y,z --center x,y,z --up x,y,z]";

struct UsageError
{
    std::string message;
};

double parseNumber(const std::string& option, const std::string& text)
{
    std::istringstream in(text);
    double value = 0.0;
    char rest = 0;
    if (!(in >> value) || (in >> rest) || !std::isfinite(value))
        throw UsageError{option + " expects a finite number, not '" + text + "'"};
    return value;
}

osg::Vec3d parseVec3(const std::string& option, const std::string& text)
{
    std::vector<double> values;
    std::string::size_type start = 0;
    while (true)
    {
        const std::string::size_type comma = text.find(',', start);
        values.push_back(parseNumber(option, text.substr(start, comma - start)));
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    if (values.size() != 3) throw UsageError{option + " expects x,y,z, not '" + text + "'"};
    return osg::Vec3d(values[0], values[1], values[2]);
}

unsigned int parseCount(const std::string& option, const std::string& text, unsigned int maximum)
{
    const double value = parseNumber(option, text);
    if (value < 0.0 || value > maximum || std::floor(value) != value)
        throw UsageError{option + " expects a whole number in 0.." + std::to_string(maximum) + ", not '" + text + "'"};
    return static_cast<unsigned int>(value);
}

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

struct Arguments
{
    std::string scene;
    std::string output;
    RenderSettings settings;
};

Arguments parseArguments(int argc, char** argv)
{
    Arguments args;
    bool eye = false, center = false, up = false;
    for (int i = 1; i < argc; ++i)
    {
        const std::string arg = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc) throw UsageError{arg + " needs a value"};
            return argv[++i];
        };
        if (arg == "-o" || arg == "--output")
            args.output = value();
        else if (arg == "--size")
        {
            const std::string size = value();
            const std::string::size_type x = size.find('x');
            if (x == std::string::npos) throw UsageError{"--size expects WxH, not '" + size + "'"};
            args.settings.width = parseCount("--size", size.substr(0, x), 8192);
            args.settings.height = parseCount("--size", size.substr(x + 1), 8192);
            if (args.settings.width == 0 || args.settings.height == 0)
                throw UsageError{"--size must be at least 1x1, not '" + size + "'"};
        }
        else if (arg == "--time")
        {
            args.settings.time = parseNumber(arg, value());
            if (args.settings.time < 0.0) throw UsageError{"--time must not be negative"};
        }
        else if (arg == "--frames")
        {
            const unsigned int frames = parseCount(arg, value(), 10000);
            if (frames == 0) throw UsageError{"--frames must be at least 1"};
            args.settings.warmupFrames = frames - 1;
        }
        else if (arg == "--aliasing")
            args.settings.glMode = osgShaderFX::offscreen::GLMode::Aliasing;
        else if (arg == "--eye")
            args.settings.view.eye = parseVec3(arg, value()), eye = true;
        else if (arg == "--center")
            args.settings.view.center = parseVec3(arg, value()), center = true;
        else if (arg == "--up")
            args.settings.view.up = parseVec3(arg, value()), up = true;
        else if (arg == "-h" || arg == "--help")
            throw UsageError{""};
        else if (!arg.empty() && arg[0] == '-')
            throw UsageError{"unknown option " + arg};
        else if (args.scene.empty())
            args.scene = arg;
        else
            throw UsageError{"more than one scene given ('" + args.scene + "', '" + arg + "')"};
    }
    if (args.scene.empty()) throw UsageError{"no scene given"};
    if (args.output.empty()) throw UsageError{"no output given (-o OUT.png)"};
    if (eye || center || up)
    {
        if (!(eye && center && up)) throw UsageError{"--eye, --center and --up go together"};
        if (args.settings.view.up.length2() == 0.0 ||
            (args.settings.view.eye - args.settings.view.center).length2() == 0.0)
            throw UsageError{"--eye must differ from --center and --up must not be zero"};
        args.settings.frameFromBound = false;
    }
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
        if (e.message.empty())
        {
            std::cout << kUsage << std::endl;
            return 0;
        }
        std::cerr << "osgshaderfx_render: " << e.message << " (see --help)" << std::endl;
        return 2;
    }

    if (osgDB::fileType(args.scene) != osgDB::REGULAR_FILE)
    {
        std::cerr << "osgshaderfx_render: no such file: " << args.scene << std::endl;
        return 1;
    }
    if (hasUnterminatedQuote(args.scene))
    {
        std::cerr << "osgshaderfx_render: could not read a scene from " << args.scene
                  << " (a quoted string runs to the end of the file)" << std::endl;
        return 1;
    }
    osg::ref_ptr<BufferedNotifyHandler> buffer = new BufferedNotifyHandler;
    osg::ref_ptr<osg::NotifyHandler> previous = osg::getNotifyHandler();
    osg::setNotifyHandler(buffer.get());
    osg::ref_ptr<osg::Node> scene;
    try
    {
        scene = osgDB::readRefNodeFile(args.scene);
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

    osgShaderFX::offscreen::keepMesaBuffersInHeap();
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
