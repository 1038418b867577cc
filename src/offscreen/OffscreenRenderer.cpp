/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE). */
#include "OffscreenRenderer.h"

#include <GL/osmesa.h>

#include <OpenThreads/Thread>
#include <osg/GLExtensions>
#include <osg/GraphicsContext>
#include <osg/Notify>
#include <osg/Timer>
#include <osgDB/DatabasePager>
#include <osgDB/WriteFile>
#include <osgViewer/CompositeViewer>
#include <osgViewer/Viewer>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <ctime>
#include <vector>

namespace osgShaderFX {
namespace offscreen {

namespace {

double processCpuSeconds()
{
    timespec t{};
    return clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t) == 0 ? double(t.tv_sec) + 1e-9 * double(t.tv_nsec) : 0.0;
}

// Compatibility profile, 3.x: llvmpipe then gives GL 4.5 compat, where both the gl_ built-ins and OSG's
// aliased attributes work. RGBA, 24-bit depth, 8-bit stencil. Null where Mesa refuses.
OSMesaContext createCompatibilityContext()
{
    const int attributes[] = {OSMESA_FORMAT,
                              OSMESA_RGBA,
                              OSMESA_DEPTH_BITS,
                              24,
                              OSMESA_STENCIL_BITS,
                              8,
                              OSMESA_PROFILE,
                              OSMESA_COMPAT_PROFILE,
                              OSMESA_CONTEXT_MAJOR_VERSION,
                              3,
                              OSMESA_CONTEXT_MINOR_VERSION,
                              0,
                              0};
    return OSMesaCreateContextAttribs(attributes, nullptr);
}

// One OSMesa context with its own colour buffer; current while it lives.
class MesaContext
{
public:
    MesaContext(unsigned int width, unsigned int height) : _buffer(static_cast<std::size_t>(width) * height * 4u)
    {
        _context = createCompatibilityContext();
        if (_context && !OSMesaMakeCurrent(_context, _buffer.data(), GL_UNSIGNED_BYTE, static_cast<GLsizei>(width),
                                           static_cast<GLsizei>(height)))
        {
            OSMesaDestroyContext(_context);
            _context = nullptr;
        }
    }
    ~MesaContext()
    {
        if (_context) OSMesaDestroyContext(_context);
    }
    MesaContext(const MesaContext&) = delete;
    MesaContext& operator=(const MesaContext&) = delete;

    bool valid() const { return _context != nullptr; }
    const unsigned char* pixels() const { return _buffer.data(); }

private:
    OSMesaContext _context = nullptr;
    std::vector<unsigned char> _buffer;
};

// The same OSMesa context as an osg::GraphicsContext: OSG makes it current in whichever thread it
// draws in (a draw thread per context, or the caller's) and releases it again, as a window's would.
class MesaGraphicsContext : public osg::GraphicsContext
{
public:
    MesaGraphicsContext(int width, int height)
        : _width(width), _height(height), _buffer(static_cast<std::size_t>(width) * height * 4u)
    {
        _context = createCompatibilityContext();
        osg::ref_ptr<Traits> traits = new Traits;
        traits->width = width;
        traits->height = height;
        traits->doubleBuffer = false;
        _traits = traits;
        if (_context)
        {
            setState(new osg::State);
            getState()->setGraphicsContext(this);
            getState()->setContextID(osg::GraphicsContext::createNewContextID());
        }
    }

    bool valid() const override { return _context != nullptr; }
    bool realizeImplementation() override { return _realized = valid(); }
    bool isRealizedImplementation() const override { return _realized; }
    void closeImplementation() override { _realized = false; }
    bool makeCurrentImplementation() override
    {
        return OSMesaMakeCurrent(_context, _buffer.data(), GL_UNSIGNED_BYTE, _width, _height);
    }
    bool makeContextCurrentImplementation(osg::GraphicsContext*) override { return makeCurrentImplementation(); }
    bool releaseContextImplementation() override { return OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0); }
    void bindPBufferToTextureImplementation(GLenum) override {}
    void swapBuffersImplementation() override { glFinish(); }

    const unsigned char* pixels() const { return _buffer.data(); }
    void destroy()
    {
        if (_context) OSMesaDestroyContext(_context);
        _context = nullptr;
    }

protected:
    ~MesaGraphicsContext() override { destroy(); }

private:
    int _width, _height;
    std::vector<unsigned char> _buffer;
    OSMesaContext _context = nullptr;
    bool _realized = false;
};

osgViewer::ViewerBase::ThreadingModel threadingModel(Threading t)
{
    switch (t)
    {
    case Threading::CullDrawThreadPerContext:
        return osgViewer::ViewerBase::CullDrawThreadPerContext;
    case Threading::DrawThreadPerContext:
        return osgViewer::ViewerBase::DrawThreadPerContext;
    case Threading::CullThreadPerCameraDrawThreadPerContext:
        return osgViewer::ViewerBase::CullThreadPerCameraDrawThreadPerContext;
    case Threading::SingleThreaded:
    default:
        return osgViewer::ViewerBase::SingleThreaded;
    }
}

// Near and far to start from (OSG narrows them to the scene's bounds each cull), and the camera.
void setUpCamera(osg::Camera& camera, const RenderSettings& settings, const CameraView& view,
                 const osg::BoundingSphere& bound, int x, int width, int height)
{
    const double aspect = static_cast<double>(width) / height;
    const double distance = (view.eye - osg::Vec3d(bound.center())).length();
    const double radius = bound.valid() ? bound.radius() : 1.0;
    const double zNear = std::max(1e-3 * (distance + radius), distance - radius);
    const double zFar = std::max(2.0 * zNear, distance + radius);
    camera.setClearColor(settings.clearColor);
    camera.setNearFarRatio(settings.nearFarRatio);
    camera.setViewport(x, 0, width, height);
    camera.setProjectionMatrixAsPerspective(settings.fovy, aspect, zNear, zFar);
    camera.setViewMatrixAsLookAt(view.eye, view.center, view.up);
}

// View v of the settings: the main one (framing the bound, or as given), or extra view v - 1.
CameraView viewOf(const RenderSettings& settings, const osg::BoundingSphere& bound, int v)
{
    if (v > 0) return settings.extraViews[v - 1];
    const double aspect = static_cast<double>(settings.width) / settings.height;
    return settings.frameFromBound ? frameBound(bound, settings.fovy, aspect) : settings.view;
}

std::string glString(GLenum name)
{
    const GLubyte* s = glGetString(name);
    return s ? reinterpret_cast<const char*>(s) : "?";
}

} // namespace

double eyeDepth(double depth, const osg::Matrixd& projection)
{
    // clip = eye * P (row vectors): z_c = z_e P(2,2) + P(3,2), w_c = -z_e; z_ndc = 2 depth - 1 = z_c / w_c.
    const double ndc = 2.0 * depth - 1.0;
    return std::fabs(projection(3, 2) / (-ndc - projection(2, 2)));
}

CameraView frameBound(const osg::BoundingSphere& bound, double fovyDegrees, double aspect)
{
    const osg::Vec3d center = bound.valid() ? osg::Vec3d(bound.center()) : osg::Vec3d();
    const double radius = bound.valid() && bound.radius() > 0.0 ? bound.radius() : 1.0;
    const double halfFovy = osg::DegreesToRadians(fovyDegrees) * 0.5;
    const double halfFovx = std::atan(std::tan(halfFovy) * aspect);
    const double distance = radius / std::sin(std::min(halfFovy, halfFovx));
    return CameraView{center + osg::Vec3d(0.0, -distance, 0.0), center, osg::Vec3d(0.0, 0.0, 1.0)};
}

osg::ref_ptr<osg::Image> OffscreenRenderer::render(osg::Node* scene, const RenderSettings& settings)
{
    _error.clear();
    if (!scene)
    {
        _error = "no scene to render";
        return nullptr;
    }
    const unsigned int maxSize = 8192;
    if (settings.width == 0 || settings.height == 0 || settings.width > maxSize || settings.height > maxSize)
    {
        _error = "image size " + std::to_string(settings.width) + "x" + std::to_string(settings.height) +
                 " is outside 1.." + std::to_string(maxSize);
        return nullptr;
    }
    const int width = static_cast<int>(settings.width);
    const int height = static_cast<int>(settings.height);
    const bool floatTarget = settings.pixelFormat == PixelFormat::RGBA32F;
    const int views = 1 + static_cast<int>(settings.extraViews.size());
    if (views > 1 && (floatTarget || settings.width * views > maxSize))
    {
        _error = "extra views need RGBA8 and a total width of at most " + std::to_string(maxSize);
        return nullptr;
    }
    const int totalWidth = width * views;
    _depth = nullptr;
    if (settings.readDepth && (views > 1 || floatTarget || settings.threading != Threading::SingleThreaded ||
                               settings.compositeViewer || settings.contexts != 1))
    {
        _error = "readDepth needs one context, one view, RGBA8 and SingleThreaded";
        return nullptr;
    }
    if (settings.threading != Threading::SingleThreaded || settings.compositeViewer || settings.contexts != 1)
    {
        if (floatTarget || settings.contexts < 1 || settings.contexts > 2 || (settings.contexts == 2 && views < 2))
        {
            _error = "threads, composite viewers and two contexts need RGBA8, and two contexts an extra view";
            return nullptr;
        }
        return renderThroughContexts(scene, settings);
    }

    MesaContext context(static_cast<unsigned int>(totalWidth), settings.height);
    if (!context.valid())
    {
        _error = "could not create an OSMesa compatibility-profile context";
        return nullptr;
    }
    _glDescription = glString(GL_RENDERER) + ", " + glString(GL_VERSION);

    osg::ref_ptr<osg::Image> image = new osg::Image;
    image->allocateImage(totalWidth, height, 1, GL_RGBA, floatTarget ? GL_FLOAT : GL_UNSIGNED_BYTE);

    {
        osgViewer::Viewer viewer;
        viewer.setThreadingModel(osgViewer::ViewerBase::SingleThreaded);
        viewer.setUpViewerAsEmbeddedInWindow(0, 0, totalWidth, height);
        viewer.setLightingMode(settings.headlight ? osg::View::HEADLIGHT : osg::View::NO_LIGHT);
        viewer.setSceneData(scene);
        // The OSMesa context stays current for the whole render and the readback.
        viewer.setReleaseContextAtEndOfFrameHint(false);

        osg::Camera* camera = viewer.getCamera();
        osg::GraphicsContext* gc = camera->getGraphicsContext();
        osg::State* state = gc->getState();
        const bool aliasing = settings.glMode == GLMode::Aliasing;
        state->setUseVertexAttributeAliasing(aliasing);
        state->setUseModelViewAndProjectionUniforms(aliasing);

        const osg::BoundingSphere bound = scene->getBound();
        setUpCamera(*camera, settings, viewOf(settings, bound, 0), bound, 0, width, height);
        if (settings.readDepth) camera->setComputeNearFarMode(osg::CullSettings::DO_NOT_COMPUTE_NEAR_FAR);
        for (int v = 1; v < views; ++v)
        {
            // ABSOLUTE_RF: the slave keeps its own view and projection.
            osg::ref_ptr<osg::Camera> slave = new osg::Camera;
            slave->setGraphicsContext(gc);
            slave->setReferenceFrame(osg::Transform::ABSOLUTE_RF);
            setUpCamera(*slave, settings, viewOf(settings, bound, v), bound, v * width, width, height);
            viewer.addSlave(slave.get(), true);
        }
        if (floatTarget)
        {
            camera->setRenderTargetImplementation(osg::Camera::FRAME_BUFFER_OBJECT);
            image->setInternalTextureFormat(GL_RGBA32F_ARB);
            camera->attach(osg::Camera::COLOR_BUFFER, image.get());
            camera->attach(osg::Camera::PACKED_DEPTH_STENCIL_BUFFER, GL_DEPTH24_STENCIL8_EXT);
        }

        viewer.realize();
        if (!viewer.isRealized())
        {
            _error = "osgViewer could not realize the embedded window";
            return nullptr;
        }
        runFrames(viewer, settings, {state}, true);

        _viewMatrix = camera->getViewMatrix();
        _projectionMatrix = camera->getProjectionMatrix();
        if (!floatTarget)
        {
            // OSMesa keeps rows bottom-up (OSMESA_Y_UP defaults to true), as osg::Image does.
            std::memcpy(image->data(), context.pixels(), image->getTotalSizeInBytes());
        }
        if (settings.readDepth)
        {
            _depth = new osg::Image;
            _depth->allocateImage(width, height, 1, GL_DEPTH_COMPONENT, GL_FLOAT);
            glPixelStorei(GL_PACK_ALIGNMENT, 1);
            glReadPixels(0, 0, width, height, GL_DEPTH_COMPONENT, GL_FLOAT, _depth->data());
        }

        // Leave no GL object of this context behind in the scene: the next
        // render gets a new context that may reuse this context ID.
        scene->releaseGLObjects(state);
        osg::flushAllDeletedGLObjects(state->getContextID());
        viewer.setSceneData(nullptr);
    }
    return image;
}

osg::ref_ptr<osg::Image> OffscreenRenderer::renderThroughContexts(osg::Node* scene, const RenderSettings& settings)
{
    const int width = static_cast<int>(settings.width), height = static_cast<int>(settings.height);
    const int views = 1 + static_cast<int>(settings.extraViews.size());
    const int contexts = static_cast<int>(settings.contexts);
    // Context c holds the views v with v % contexts == c, side by side.
    std::vector<osg::ref_ptr<MesaGraphicsContext>> gcs;
    std::vector<osg::State*> states;
    for (int c = 0; c < contexts; ++c)
    {
        const int viewsHere = (views - c + contexts - 1) / contexts;
        gcs.push_back(new MesaGraphicsContext(width * viewsHere, height));
        if (!gcs.back()->valid())
        {
            _error = "could not create an OSMesa compatibility-profile context";
            return nullptr;
        }
        const bool aliasing = settings.glMode == GLMode::Aliasing;
        gcs.back()->getState()->setUseVertexAttributeAliasing(aliasing);
        gcs.back()->getState()->setUseModelViewAndProjectionUniforms(aliasing);
        states.push_back(gcs.back()->getState());
    }
    const osg::BoundingSphere bound = scene->getBound();
    auto slot = [&](int v) { return (v / contexts) * width; };

    osg::ref_ptr<osgViewer::ViewerBase> base;
    osg::ref_ptr<osgViewer::Viewer> viewer;
    osg::ref_ptr<osgViewer::CompositeViewer> composite;
    if (settings.compositeViewer)
    {
        composite = new osgViewer::CompositeViewer;
        for (int v = 0; v < views; ++v)
        {
            osg::ref_ptr<osgViewer::View> view = new osgViewer::View;
            view->setLightingMode(settings.headlight ? osg::View::HEADLIGHT : osg::View::NO_LIGHT);
            view->getCamera()->setGraphicsContext(gcs[v % contexts].get());
            setUpCamera(*view->getCamera(), settings, viewOf(settings, bound, v), bound, slot(v), width, height);
            view->setSceneData(scene);
            composite->addView(view.get());
        }
        base = composite;
    }
    else
    {
        viewer = new osgViewer::Viewer;
        viewer->setLightingMode(settings.headlight ? osg::View::HEADLIGHT : osg::View::NO_LIGHT);
        viewer->getCamera()->setGraphicsContext(gcs[0].get());
        setUpCamera(*viewer->getCamera(), settings, viewOf(settings, bound, 0), bound, 0, width, height);
        for (int v = 1; v < views; ++v)
        {
            osg::ref_ptr<osg::Camera> slave = new osg::Camera;
            slave->setGraphicsContext(gcs[v % contexts].get());
            slave->setReferenceFrame(osg::Transform::ABSOLUTE_RF);
            setUpCamera(*slave, settings, viewOf(settings, bound, v), bound, slot(v), width, height);
            viewer->addSlave(slave.get(), true);
        }
        viewer->setSceneData(scene);
        base = viewer;
    }
    base->setThreadingModel(threadingModel(settings.threading));
    base->setReleaseContextAtEndOfFrameHint(true);
    base->realize();
    if (!base->isRealized())
    {
        _error = "osgViewer could not realize the OSMesa contexts";
        return nullptr;
    }
    runFrames(*base, settings, states, false);
    // The draw threads finish the last frame and end; then the caller's thread reads and cleans up.
    base->stopThreading();

    osg::ref_ptr<osg::Image> image = new osg::Image;
    image->allocateImage(width * views, height, 1, GL_RGBA, GL_UNSIGNED_BYTE);
    for (int c = 0; c < contexts; ++c)
    {
        MesaGraphicsContext& gc = *gcs[c];
        gc.makeCurrent();
        glFinish();
        if (c == 0) _glDescription = glString(GL_RENDERER) + ", " + glString(GL_VERSION);
        const int rowBytes = gc.getTraits()->width * 4;
        for (int v = c; v < views; v += contexts)
            for (int y = 0; y < height; ++y)
                std::memcpy(image->data(v * width, y), gc.pixels() + std::size_t(y) * rowBytes + slot(v) * 4,
                            std::size_t(width) * 4);
        scene->releaseGLObjects(gc.getState());
        osg::flushAllDeletedGLObjects(gc.getState()->getContextID());
        gc.releaseContext();
    }
    osg::Camera* camera = viewer ? viewer->getCamera() : composite->getView(0)->getCamera();
    _viewMatrix = camera->getViewMatrix();
    _projectionMatrix = camera->getProjectionMatrix();
    if (viewer) viewer->setSceneData(nullptr);
    for (unsigned int v = 0; composite && v < composite->getNumViews(); ++v)
        composite->getView(v)->setSceneData(nullptr);
    base = nullptr, viewer = nullptr, composite = nullptr;
    return image;
}

void OffscreenRenderer::runFrames(osgViewer::ViewerBase& viewer, const RenderSettings& settings,
                                  const std::vector<osg::State*>& states, bool finishEachFrame)
{
    _frameSeconds.clear();
    _frameCpuSeconds.clear();
    _pagerWaitSeconds = 0.0;
    _pagerWaitFrames = 0;
    _pagerFinished = true;
    auto drawFrame = [&](double time) {
        const osg::Timer_t start = osg::Timer::instance()->tick();
        const double cpuStart = processCpuSeconds();
        viewer.frame(time);
        if (finishEachFrame) glFinish(); // the context is current here: the frame's time includes its drawing
        recordFrameTime(osg::Timer::instance()->delta_s(start, osg::Timer::instance()->tick()),
                        processCpuSeconds() - cpuStart);
    };
    for (unsigned int frame = 0; frame < settings.warmupFrames; ++frame)
    {
        drawFrame(std::max(0.0, settings.time - (settings.warmupFrames - frame) * settings.frameInterval));
        if (settings.betweenFrames && settings.threading == Threading::SingleThreaded)
            settings.betweenFrames(frame, states);
    }
    drawFrame(settings.time);
    // The pager's requests are made by the cull: a frame at the final time, then more while any is in progress.
    osgViewer::ViewerBase::Views views;
    viewer.getViews(views);
    auto paging = [&] {
        for (osgViewer::View* view : views)
            if (view->getDatabasePager() && view->getDatabasePager()->getRequestsInProgress()) return true;
        return false;
    };
    const osg::Timer_t waitStart = osg::Timer::instance()->tick();
    while (settings.pagerTimeLimit > 0.0 && paging())
    {
        if (osg::Timer::instance()->delta_s(waitStart, osg::Timer::instance()->tick()) >= settings.pagerTimeLimit)
        {
            _pagerFinished = false;
            break;
        }
        OpenThreads::Thread::microSleep(2000);
        drawFrame(settings.time);
        ++_pagerWaitFrames;
    }
    _pagerWaitSeconds = osg::Timer::instance()->delta_s(waitStart, osg::Timer::instance()->tick());
}

void OffscreenRenderer::recordFrameTime(double seconds, double cpuSeconds)
{
    // The last kMaxFrameTimes at most: a long run (the soak's 100 000 frames) must not grow with its length.
    if (_frameSeconds.size() >= kMaxFrameTimes)
    {
        _frameSeconds.erase(_frameSeconds.begin(), _frameSeconds.begin() + kMaxFrameTimes / 2);
        _frameCpuSeconds.erase(_frameCpuSeconds.begin(), _frameCpuSeconds.begin() + kMaxFrameTimes / 2);
    }
    _frameSeconds.push_back(seconds);
    _frameCpuSeconds.push_back(cpuSeconds);
}

osg::ref_ptr<osg::Image> toOpaqueRGB(const osg::Image& rgba8)
{
    osg::ref_ptr<osg::Image> rgb = new osg::Image;
    if (rgba8.getPixelFormat() != GL_RGBA || rgba8.getDataType() != GL_UNSIGNED_BYTE) return nullptr;
    rgb->allocateImage(rgba8.s(), rgba8.t(), 1, GL_RGB, GL_UNSIGNED_BYTE);
    for (int y = 0; y < rgba8.t(); ++y)
        for (int x = 0; x < rgba8.s(); ++x) std::memcpy(rgb->data(x, y), rgba8.data(x, y), 3);
    return rgb;
}

bool writeOpaqueImage(const osg::Image& rgba8, const std::string& fileName)
{
    osg::ref_ptr<osg::Image> rgb = toOpaqueRGB(rgba8);
    return rgb && osgDB::writeImageFile(*rgb, fileName);
}

} // namespace offscreen
} // namespace osgShaderFX
