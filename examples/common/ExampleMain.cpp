/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE). */
#include "ExampleMain.h"

#include <offscreen/OffscreenRenderer.h>

#include <osgGA/TrackballManipulator>
#include <osgViewer/Viewer>
#include <osgViewer/ViewerEventHandlers>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <iostream>

namespace osgShaderFX {
namespace examples {

int runExample(int argc, char** argv, const std::string& description, const SceneFactory& createScene)
{
    osg::ArgumentParser arguments(&argc, argv);
    const std::string name = arguments.getApplicationName();
    osg::ApplicationUsage* usage = arguments.getApplicationUsage();
    usage->setApplicationName(name);
    usage->setDescription(description);
    usage->addCommandLineOption("--offscreen <file>",
                                "Render offscreen (OSMesa) to <file> instead of opening a window");
    usage->addCommandLineOption("--size <W>x<H>", "Offscreen image size (default 512x512)");
    usage->addCommandLineOption("--time <seconds>", "Simulation time of the offscreen frame (default 0)");
    usage->addCommandLineOption("--eye <x,y,z> --center <x,y,z> --up <x,y,z>", "Offscreen camera (default: framed)");
    usage->addCommandLineOption("--aliasing", "Vertex attribute aliasing and osg_ matrix uniforms on (GL3 style)");
    if (arguments.read("-h") || arguments.read("--help"))
    {
        usage->write(std::cout, osg::ApplicationUsage::COMMAND_LINE_OPTION);
        return 0;
    }

    offscreen::RenderSettings settings;
    settings.width = settings.height = 512;
    std::string output;
    const bool toFile = arguments.read("--offscreen", output);
    std::string size;
    if (arguments.read("--size", size))
    {
        int w = 0, h = 0;
        char x = 0, rest = 0;
        if (std::sscanf(size.c_str(), "%d%c%d%c", &w, &x, &h, &rest) != 3 || x != 'x' || w < 1 || h < 1 || w > 8192 ||
            h > 8192)
        {
            std::cerr << name << ": --size expects WxH within 1..8192, not '" << size << "'" << std::endl;
            return 2;
        }
        settings.width = static_cast<unsigned int>(w);
        settings.height = static_cast<unsigned int>(h);
    }
    double time = 0.0;
    if (arguments.read("--time", time)) settings.time = std::max(0.0, time);
    std::string eye, center, up;
    const bool hasEye = arguments.read("--eye", eye), hasCenter = arguments.read("--center", center),
               hasUp = arguments.read("--up", up);
    if (hasEye || hasCenter || hasUp)
    {
        auto vec = [](const std::string& text, osg::Vec3d& v) {
            return std::sscanf(text.c_str(), "%lf,%lf,%lf", &v.x(), &v.y(), &v.z()) == 3;
        };
        if (!(hasEye && hasCenter && hasUp) || !vec(eye, settings.view.eye) || !vec(center, settings.view.center) ||
            !vec(up, settings.view.up))
        {
            std::cerr << name << ": --eye, --center and --up go together, each x,y,z" << std::endl;
            return 2;
        }
        settings.frameFromBound = false;
    }
    const bool aliasing = arguments.read("--aliasing");
    if (aliasing) settings.glMode = offscreen::GLMode::Aliasing;

    osg::ref_ptr<osg::Node> scene = createScene(arguments);
    if (!scene) return 1;
    arguments.reportRemainingOptionsAsUnrecognized();
    if (arguments.errors())
    {
        arguments.writeErrorMessages(std::cerr);
        return 2;
    }

    if (toFile)
    {
        offscreen::keepMesaBuffersInHeap();
        offscreen::OffscreenRenderer renderer;
        osg::ref_ptr<osg::Image> image = renderer.render(scene.get(), settings);
        if (!image)
        {
            std::cerr << name << ": " << renderer.error() << std::endl;
            return 1;
        }
        if (!offscreen::writeOpaqueImage(*image, output))
        {
            std::cerr << name << ": could not write " << output << std::endl;
            return 1;
        }
        std::cout << name << ": wrote " << output << std::endl;
        return 0;
    }

    if (!std::getenv("DISPLAY") && !std::getenv("WAYLAND_DISPLAY"))
    {
        std::cerr << name << ": no display; use --offscreen OUT.png to render to a file" << std::endl;
        return 1;
    }
    osgViewer::Viewer viewer;
    viewer.setSceneData(scene.get());
    viewer.setCameraManipulator(new osgGA::TrackballManipulator);
    viewer.addEventHandler(new osgViewer::StatsHandler);
    viewer.setUpViewInWindow(64, 64, static_cast<int>(settings.width), static_cast<int>(settings.height));
    viewer.realize();
    if (!viewer.isRealized())
    {
        std::cerr << name << ": could not open a window; use --offscreen OUT.png" << std::endl;
        return 1;
    }
    if (aliasing)
    {
        osgViewer::Viewer::Contexts contexts;
        viewer.getContexts(contexts);
        for (osg::GraphicsContext* gc : contexts)
        {
            gc->getState()->setUseVertexAttributeAliasing(true);
            gc->getState()->setUseModelViewAndProjectionUniforms(true);
        }
    }
    return viewer.run();
}

} // namespace examples
} // namespace osgShaderFX
