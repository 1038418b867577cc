/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE). */
#include "GrassFieldProbe.h"
#include "ImageCompare.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace osgShaderFX {
namespace test {

bool probeGrass(GrassField& field, double time, offscreen::GLMode mode, GrassProbe& probe, std::string& error)
{
    const int width = 64;
    field.setProbeWidth(width);
    const unsigned int n = field.getNumObjects();
    offscreen::RenderSettings settings;
    settings.width = width;
    settings.height = (2 * n + width - 1) / width;
    settings.pixelFormat = offscreen::PixelFormat::RGBA32F;
    settings.time = time;
    settings.glMode = mode;
    settings.clearColor = osg::Vec4(std::nanf(""), 0, 0, 0); // an object not drawn shows
    offscreen::OffscreenRenderer renderer;
    osg::ref_ptr<osg::Image> image = renderer.render(&field, settings);
    field.setProbeWidth(0);
    error = renderer.error();
    if (!image) return false;
    probe = GrassProbe();
    for (unsigned int i = 0; i < 2 * n; ++i)
    {
        const osg::Vec4 c = pixelAt(*image, int(i % width), int(i / width));
        (i % 2 == 0 ? probe.root : probe.top).push_back(osg::Vec3(c.r(), c.g(), c.b()));
    }
    return true;
}

double worstTopError(GrassField& field, const GrassProbe& probe, double time)
{
    double worst = 0.0;
    for (unsigned int i = 0; i < probe.top.size(); ++i)
    {
        osg::Vec4 root, size;
        field.getObject(i, root, size);
        const osg::Vec3d expected = field.topOffset(size.y(), field.bendAngle(root.x(), root.y(), time));
        const double d = (osg::Vec3d(probe.top[i]) - expected).length() / size.y();
        worst = std::max(worst, std::isfinite(d) ? d : std::numeric_limits<double>::infinity());
    }
    return worst;
}

} // namespace test
} // namespace osgShaderFX
