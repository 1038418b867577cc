/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE). */
#include "RenderOptions.h"

#include <cmath>
#include <sstream>
#include <vector>

namespace osgShaderFX {
namespace offscreen {

namespace {

const unsigned int kMaxSize = 8192;

struct BadValue
{
    std::string message;
};

double parseNumber(const std::string& option, const std::string& text)
{
    std::istringstream in(text);
    double value = 0.0;
    char rest = 0;
    if (!(in >> value) || (in >> rest) || !std::isfinite(value))
        throw BadValue{option + " expects a finite number, not '" + text + "'"};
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
    if (values.size() != 3) throw BadValue{option + " expects x,y,z, not '" + text + "'"};
    return osg::Vec3d(values[0], values[1], values[2]);
}

unsigned int parseCount(const std::string& option, const std::string& text, unsigned int maximum)
{
    const double value = parseNumber(option, text);
    if (value < 0.0 || value > maximum || std::floor(value) != value)
        throw BadValue{option + " expects a whole number in 0.." + std::to_string(maximum) + ", not '" + text + "'"};
    return static_cast<unsigned int>(value);
}

} // namespace

void describeRenderOptions(osg::ApplicationUsage& usage)
{
    usage.addCommandLineOption("--size <W>x<H>", "Image size, 1..8192 each");
    usage.addCommandLineOption("--time <seconds>", "Simulation time of the frame written (default 0)");
    usage.addCommandLineOption("--frames <N>", "Frames rendered up to it, the last one written (default 2)");
    usage.addCommandLineOption(
        "--pager-limit <seconds>",
        "Longest wait for the database pager's pages before the frame written (default 60; 0: none)");
    usage.addCommandLineOption("--aliasing", "Vertex attribute aliasing and osg_ matrix uniforms on (GL3 style)");
    usage.addCommandLineOption("--eye <x,y,z> --center <x,y,z> --up <x,y,z>",
                               "The camera (default: osgviewer's home position framing the scene)");
}

int readOptionValue(osg::ArgumentParser& arguments, const std::string& name, std::string& value, std::string& error)
{
    int found = 0;
    for (int i = arguments.find(name); i >= 0; i = arguments.find(name))
    {
        if (i + 1 >= arguments.argc())
        {
            error = name + " needs a value";
            arguments.remove(i, 1);
            return -1;
        }
        value = arguments[i + 1];
        arguments.remove(i, 2);
        found = 1;
    }
    return found;
}

bool readRenderOptions(osg::ArgumentParser& arguments, RenderSettings& settings, std::string& error)
{
    try
    {
        std::string value;
        auto read = [&](const char* name) {
            const int found = readOptionValue(arguments, name, value, error);
            if (found < 0) throw BadValue{error};
            return found > 0;
        };
        if (read("--size"))
        {
            const std::string::size_type x = value.find('x');
            if (x == std::string::npos) throw BadValue{"--size expects WxH, not '" + value + "'"};
            settings.width = parseCount("--size", value.substr(0, x), kMaxSize);
            settings.height = parseCount("--size", value.substr(x + 1), kMaxSize);
            if (settings.width == 0 || settings.height == 0)
                throw BadValue{"--size must be at least 1x1, not '" + value + "'"};
        }
        if (read("--time"))
        {
            settings.time = parseNumber("--time", value);
            if (settings.time < 0.0) throw BadValue{"--time must not be negative"};
        }
        if (read("--frames"))
        {
            const unsigned int frames = parseCount("--frames", value, 10000);
            if (frames == 0) throw BadValue{"--frames must be at least 1"};
            settings.warmupFrames = frames - 1;
        }
        if (read("--pager-limit"))
        {
            settings.pagerTimeLimit = parseNumber("--pager-limit", value);
            if (!(settings.pagerTimeLimit >= 0.0) || settings.pagerTimeLimit > 3600.0)
                throw BadValue{"--pager-limit must be 0..3600 seconds"};
        }
        while (arguments.read("--aliasing")) settings.glMode = GLMode::Aliasing;
        CameraView view = settings.view;
        const bool eye = read("--eye");
        if (eye) view.eye = parseVec3("--eye", value);
        const bool center = read("--center");
        if (center) view.center = parseVec3("--center", value);
        const bool up = read("--up");
        if (up) view.up = parseVec3("--up", value);
        if (eye || center || up)
        {
            if (!(eye && center && up)) throw BadValue{"--eye, --center and --up go together"};
            if (view.up.length2() == 0.0 || (view.eye - view.center).length2() == 0.0)
                throw BadValue{"--eye must differ from --center and --up must not be zero"};
            settings.view = view;
            settings.frameFromBound = false;
        }
    }
    catch (const BadValue& bad)
    {
        error = bad.message;
        return false;
    }
    return true;
}

std::string firstUnknownOption(osg::ArgumentParser& arguments)
{
    for (int i = 1; i < arguments.argc(); ++i)
        if (arguments.isOption(i)) return arguments[i];
    return std::string();
}

} // namespace offscreen
} // namespace osgShaderFX
