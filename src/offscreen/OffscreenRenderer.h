/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * Internal: renders any osg::Node to an osg::Image in an OSMesa context, with
 * no display. Used by the render tool, the examples' --offscreen mode and the
 * render tests; never by libosgShaderFX, which must not link OSMesa.
 */
#ifndef OSGSHADERFX_OFFSCREEN_OFFSCREENRENDERER_H
#define OSGSHADERFX_OFFSCREEN_OFFSCREENRENDERER_H 1

#include <osg/BoundingSphere>
#include <osg/Image>
#include <osg/Matrixd>
#include <osg/Node>
#include <osg/State>
#include <osg/Vec3d>
#include <osg/Vec4>
#include <osg/ref_ptr>

#include <functional>
#include <string>
#include <vector>

namespace osgViewer {
class ViewerBase;
}

namespace osgShaderFX {
namespace offscreen {

/// How osg::State feeds shaders. Compatibility: the gl_ built-ins, as stock
/// osgviewer does. Aliasing: vertex attribute aliasing and the
/// osg_ModelViewProjectionMatrix & co. uniforms on (what a GL3-core build does).
enum class GLMode
{
    Compatibility,
    Aliasing
};

/// osgViewer's threading models (osgViewer::ViewerBase::ThreadingModel).
enum class Threading
{
    SingleThreaded,
    CullDrawThreadPerContext,
    DrawThreadPerContext,
    CullThreadPerCameraDrawThreadPerContext
};

/// RGBA8 reads the window's 8-bit colour buffer; RGBA32F renders into a float
/// framebuffer object, unclamped, for scanning shader output for NaN and Inf.
enum class PixelFormat
{
    RGBA8,
    RGBA32F
};

struct CameraView
{
    osg::Vec3d eye;
    osg::Vec3d center;
    osg::Vec3d up;
};

struct RenderSettings
{
    unsigned int width = 256;
    unsigned int height = 256;
    GLMode glMode = GLMode::Compatibility;
    PixelFormat pixelFormat = PixelFormat::RGBA8;

    /// When true the camera frames the scene's bound (see frameBound());
    /// otherwise `view` is used as given.
    bool frameFromBound = true;
    CameraView view;
    /// Vertical field of view, degrees.
    double fovy = 30.0;
    /// The cameras' near/far ratio (osg::CullSettings; OSG's default 0.0005 puts the near plane 3.5 m out
    /// when the far one is 7 km away).
    double nearFarRatio = 0.0005;

    /// Simulation time of the frame that is read back, seconds.
    double time = 0.0;
    /// Frames rendered before the one read back (programs compile, callbacks
    /// settle); frame k of them runs at time - (warmupFrames - k) * frameInterval,
    /// never below zero.
    unsigned int warmupFrames = 1;
    double frameInterval = 1.0 / 60.0;

    /// More views of the same scene in the same frame and context, each drawn
    /// by a slave camera in its own width x height viewport to the right of
    /// the main one (RGBA8 only): the image is width * (1 + extraViews.size())
    /// wide. For checking that nothing view-dependent is shared between views.
    std::vector<CameraView> extraViews;

    /// How osgViewer threads the frames. Anything but SingleThreaded, a CompositeViewer or two contexts
    /// draws through a GraphicsContext that makes the OSMesa context current in whichever thread OSG
    /// draws in (RGBA8 only); otherwise the context stays current in the caller's thread.
    Threading threading = Threading::SingleThreaded;
    /// The extra views as Views of one osgViewer::CompositeViewer instead of slave cameras of a Viewer.
    bool compositeViewer = false;
    /// 1, or 2: view v is drawn in OSMesa context v % 2 (two contexts need an extra view). Each
    /// context has its own osg::State and context ID, so per-context GL objects are exercised.
    unsigned int contexts = 1;
    /// Called after every frame but the last (SingleThreaded only), with the contexts' states and the
    /// frame's context current: for releasing or resizing GL objects between frames, or reading pixels.
    std::function<void(unsigned int frame, const std::vector<osg::State*>& states)> betweenFrames;

    /// An offline render lets osgDB::DatabasePager finish what the frame read back needs (a paged GrassField's
    /// pages, any PagedLOD's tiles): before it, frames are drawn at `time` until the pager has nothing in
    /// progress, at most this long (seconds; 0: no wait, as an interactive frame has none).
    double pagerTimeLimit = 60.0;

    osg::Vec4 clearColor = osg::Vec4(0.0f, 0.0f, 0.0f, 1.0f);
    /// osgViewer's headlight (light 0 at the eye), as osgviewer has it.
    bool headlight = true;
    /// Reads the depth buffer of the frame read back into depth() (one context, one view, RGBA8, single
    /// threaded), the camera's near and far planes kept as set (no near/far computed from the scene), so
    /// that projectionMatrix() turns a depth into an eye-space distance (eyeDepth()).
    bool readDepth = false;
};

/// The eye-space distance |z_e| of window depth `depth` (0..1) under the perspective `projection` (OSG's
/// row-vector convention, as OffscreenRenderer::projectionMatrix() gives it).
double eyeDepth(double depth, const osg::Matrixd& projection);

/// The camera osgviewer's home position would take, fitted to a field of
/// view: looking along +y at the bound's centre, z up, far enough that the
/// whole sphere is inside the vertical and horizontal field of view.
CameraView frameBound(const osg::BoundingSphere& bound, double fovyDegrees, double aspect);

/// Owns nothing between renders: each render() creates its OSMesa context and
/// viewer and releases the scene's GL objects for that context afterwards, so
/// renders are independent of each other and of the GL mode used before.
class OffscreenRenderer
{
public:
    /// Renders `scene`; returns an image with its origin at the bottom left
    /// (OpenGL's convention: pixel (x, y) counts y upwards), GL_RGBA with
    /// GL_UNSIGNED_BYTE or GL_FLOAT, or null with error() set.
    osg::ref_ptr<osg::Image> render(osg::Node* scene, const RenderSettings& settings);

    const std::string& error() const { return _error; }
    /// GL_RENDERER and GL_VERSION of the last context ("llvmpipe (...), 4.5 (Compatibility Profile) Mesa 22.3.6").
    const std::string& glDescription() const { return _glDescription; }
    /// View and projection matrices of the last frame rendered (OSG's row-vector convention).
    const osg::Matrixd& viewMatrix() const { return _viewMatrix; }
    const osg::Matrixd& projectionMatrix() const { return _projectionMatrix; }
    /// With RenderSettings::readDepth, the last render's window depths (GL_DEPTH_COMPONENT, GL_FLOAT,
    /// bottom row first; 1 where nothing was drawn), else null.
    const osg::Image* depth() const { return _depth.get(); }
    /// Wall time of each frame of the last render (of its last 2048 to 4096 frames in a longer
    /// one), seconds, up to a glFinish() after the frame (the first frames include program compilation).
    const std::vector<double>& frameSeconds() const { return _frameSeconds; }
    /// The process's CPU time over each of those frames (all threads, llvmpipe's included), seconds:
    /// the work a frame costs, steadier than its wall time where other processes share the cores.
    const std::vector<double>& frameCpuSeconds() const { return _frameCpuSeconds; }
    /// How long the last render waited for the database pager (seconds), the frames it drew meanwhile, and
    /// whether the pager finished within RenderSettings::pagerTimeLimit.
    double pagerWaitSeconds() const { return _pagerWaitSeconds; }
    unsigned int pagerWaitFrames() const { return _pagerWaitFrames; }
    bool pagerFinished() const { return _pagerFinished; }

private:
    osg::ref_ptr<osg::Image> renderThroughContexts(osg::Node* scene, const RenderSettings& settings);
    void runFrames(osgViewer::ViewerBase& viewer, const RenderSettings& settings,
                   const std::vector<osg::State*>& states, bool finishEachFrame);
    void recordFrameTime(double seconds, double cpuSeconds);
    static const std::size_t kMaxFrameTimes = 4096;

    std::string _error;
    std::string _glDescription;
    osg::Matrixd _viewMatrix;
    osg::Matrixd _projectionMatrix;
    osg::ref_ptr<osg::Image> _depth;
    std::vector<double> _frameSeconds;
    std::vector<double> _frameCpuSeconds;
    double _pagerWaitSeconds = 0.0;
    unsigned int _pagerWaitFrames = 0;
    bool _pagerFinished = true;
};

/// The RGB of an 8-bit RGBA render, alpha dropped, so a PNG shows what the
/// window showed whatever alpha the shaders wrote.
osg::ref_ptr<osg::Image> toOpaqueRGB(const osg::Image& rgba8);

/// Writes toOpaqueRGB(image) through osgDB (the format follows the extension).
bool writeOpaqueImage(const osg::Image& rgba8, const std::string& fileName);

} // namespace offscreen
} // namespace osgShaderFX

#endif
