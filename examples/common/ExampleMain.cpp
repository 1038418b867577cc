/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE). */
#include "ExampleMain.h"

#ifdef OSGSHADERFX_HAVE_OFFSCREEN
#    include <offscreen/OffscreenRenderer.h>
#    include <offscreen/RenderOptions.h>
#endif

#include "ExampleControls.h"

#include <osg/Group>
#include <osg/ValueObject>
#include <osgGA/TrackballManipulator>
#include <osgViewer/Viewer>
#include <osgViewer/ViewerEventHandlers>

#include <cstdio>
#include <cstdlib>
#include <iostream>

namespace osgShaderFX {
namespace examples {

namespace {

#ifdef OSGSHADERFX_HAVE_OFFSCREEN
int renderOffscreen(const std::string& name, osg::Node& scene, const offscreen::RenderSettings& settings,
                    const std::string& output)
{
    offscreen::OffscreenRenderer renderer;
    osg::ref_ptr<osg::Image> image = renderer.render(&scene, settings);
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
#endif

} // namespace

int runExample(int argc, char** argv, const std::string& description, const SceneFactory& createScene)
{
    osg::ArgumentParser arguments(&argc, argv);
    const std::string name = arguments.getApplicationName();
    osg::ApplicationUsage* usage = arguments.getApplicationUsage();
    usage->setApplicationName(name);
    usage->setDescription(description);
#ifdef OSGSHADERFX_HAVE_OFFSCREEN
    usage->addCommandLineOption("--offscreen <file>",
                                "Render offscreen (OSMesa) to <file> instead of opening a window");
    offscreen::describeRenderOptions(*usage);
#else
    usage->addCommandLineOption("--size <W>x<H>", "Window size (default 512x512)");
    usage->addCommandLineOption("--aliasing", "Vertex attribute aliasing and osg_ matrix uniforms on (GL3 style)");
#endif
    if (arguments.read("-h") || arguments.read("--help"))
    {
        usage->write(std::cout, osg::ApplicationUsage::COMMAND_LINE_OPTION);
        return 0;
    }

    // The window takes the image's size and GL mode.
    int width = 512, height = 512;
    bool aliasing = false;
#ifdef OSGSHADERFX_HAVE_OFFSCREEN
    std::string output;
    const bool toFile = arguments.read("--offscreen", output);
    offscreen::RenderSettings settings;
    settings.width = settings.height = 512;
    std::string error;
    if (!offscreen::readRenderOptions(arguments, settings, error))
    {
        std::cerr << name << ": " << error << std::endl;
        return 2;
    }
    width = int(settings.width), height = int(settings.height);
    aliasing = settings.glMode == offscreen::GLMode::Aliasing;
#else
    if (arguments.find("--offscreen") >= 0)
    {
        std::cerr << name << ": built without the offscreen renderer (OSGSHADERFX_BUILD_OFFSCREEN=OFF)" << std::endl;
        return 2;
    }
    std::string size;
    if (arguments.read("--size", size))
    {
        char x = 0, rest = 0;
        if (std::sscanf(size.c_str(), "%d%c%d%c", &width, &x, &height, &rest) != 3 || x != 'x' || width < 1 ||
            height < 1 || width > 8192 || height > 8192)
        {
            std::cerr << name << ": --size expects WxH within 1..8192, not '" << size << "'" << std::endl;
            return 2;
        }
    }
    while (arguments.read("--aliasing")) aliasing = true;
#endif

    osg::ref_ptr<osg::Node> scene = createScene(arguments);
    if (!scene) return 1;
    arguments.reportRemainingOptionsAsUnrecognized();
    if (arguments.errors())
    {
        arguments.writeErrorMessages(std::cerr);
        return 2;
    }

    // A scene may name the view it starts from and the near/far ratio it needs (a field of kilometres).
    osg::Vec3d homeEye, homeCenter;
    const bool home = scene->getUserValue("osgShaderFX_homeEye", homeEye) &&
                      scene->getUserValue("osgShaderFX_homeCenter", homeCenter);
    double nearFarRatio = 0.0;
    scene->getUserValue("osgShaderFX_nearFarRatio", nearFarRatio);
#ifdef OSGSHADERFX_HAVE_OFFSCREEN
    if (home && settings.frameFromBound)
    {
        settings.view = {homeEye, homeCenter, osg::Vec3d(0.0, 0.0, 1.0)};
        settings.frameFromBound = false;
    }
    if (nearFarRatio > 0.0) settings.nearFarRatio = nearFarRatio;
    if (toFile) return renderOffscreen(name, *scene, settings, output);
#endif
    if (!std::getenv("DISPLAY") && !std::getenv("WAYLAND_DISPLAY"))
    {
        std::cerr << name << ": no display; use --offscreen OUT.png to render to a file" << std::endl;
        return 1;
    }
    // The window: the scene, the overlay of its settings, the keys that change them (h lists them).
    const Controls controls = controlsFor(*scene);
    osg::ref_ptr<osg::Group> root = new osg::Group;
    root->addChild(scene.get());
    root->addChild(createOverlay(controls, width, height).get());
    osgViewer::Viewer viewer;
    viewer.setSceneData(root.get());
    osg::ref_ptr<osgGA::TrackballManipulator> trackball = new osgGA::TrackballManipulator;
    viewer.setCameraManipulator(trackball.get());
    trackball->setNode(scene.get()); // the home position frames the scene, not the overlay
    if (home) trackball->setHomePosition(homeEye, homeCenter, osg::Vec3d(0.0, 0.0, 1.0));
    trackball->home(0.0);
    if (nearFarRatio > 0.0) viewer.getCamera()->setNearFarRatio(nearFarRatio);
    viewer.addEventHandler(createKeyHandler(controls).get());
    viewer.addEventHandler(new osgViewer::HelpHandler(usage));
    viewer.addEventHandler(new osgViewer::StatsHandler);
    viewer.setUpViewInWindow(64, 64, width, height);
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
