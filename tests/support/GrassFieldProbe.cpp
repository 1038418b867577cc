/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE). */
#include "GrassFieldProbe.h"
#include "GrassWindReference.h"
#include "ImageCompare.h"

#include <osg/Geode>
#include <osg/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>

namespace osgShaderFX {
namespace test {

namespace {

// Keeps a subgraph out of the cull traversal (so out of the frame) while update traversal reaches it.
class SkipCull : public osg::NodeCallback
{
public:
    void operator()(osg::Node*, osg::NodeVisitor*) override {}
};

} // namespace

std::vector<osg::Vec3> GrassProbe::rootTopAndCorners()
{
    return {osg::Vec3(0, 0, 0), osg::Vec3(0, 0, 1), osg::Vec3(-0.5f, 0, 0), osg::Vec3(0.5f, 1, 1)};
}

bool probeGrass(GrassField& field, double time, offscreen::GLMode mode, GrassProbe& probe, std::string& error,
                const std::vector<osg::Vec3>& points, unsigned int frames, double interval)
{
    probe = GrassProbe();
    probe.points = points;
    const unsigned int n = field.getNumObjects(), k = static_cast<unsigned int>(points.size());
    error.clear();
    if (n == 0) return true;
    const int width = 64, height = int((k * n + width - 1) / width);

    // The field's shared state (program, wind uniforms) on the tiles' parent, its objects' buffer on unit 1.
    osg::StateSet* shared = field.getTileGeometry(0)->getParent(0)->getStateSet();
    osg::ref_ptr<osg::Geometry> geometry = new osg::Geometry;
    geometry->setUseDisplayList(false);
    geometry->setUseVertexBufferObjects(true);
    osg::ref_ptr<osg::Vec3Array> vertices = new osg::Vec3Array;
    for (unsigned int i = 0; i < n; ++i) vertices->insert(vertices->end(), points.begin(), points.end());
    geometry->setVertexArray(vertices.get());
    geometry->addPrimitiveSet(new osg::DrawArrays(GL_POINTS, 0, int(k * n)));
    // The field's bound, so that neither frustum nor small-feature culling drops the points.
    osg::BoundingBox box;
    box.expandBy(field.getBound());
    geometry->setInitialBound(box);
    osg::StateSet* own = geometry->getOrCreateStateSet();
    own->setDefine("SFX_GRASS_DEBUG_PROBE", std::to_string(k));
    own->addUniform(new osg::Uniform("sfx_debugSize", width, height));
    own->addUniform(new osg::Uniform("sfx_grassFirstObject", 0));
    own->setTextureAttribute(1, field.getObjectBuffer());
    own->addUniform(new osg::Uniform("sfx_grassObjects", 1));
    own->setMode(GL_BLEND, osg::StateAttribute::OFF);
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    geode->setStateSet(shared);
    geode->addDrawable(geometry.get());

    osg::ref_ptr<osg::Group> updated = new osg::Group;
    updated->setCullCallback(new SkipCull);
    updated->addChild(&field);
    osg::ref_ptr<osg::Group> root = new osg::Group;
    root->addChild(updated.get());
    root->addChild(geode.get());

    offscreen::RenderSettings settings;
    settings.width = width;
    settings.height = unsigned(height);
    settings.pixelFormat = offscreen::PixelFormat::RGBA32F;
    settings.time = time;
    settings.warmupFrames = frames;
    settings.frameInterval = interval;
    settings.glMode = mode;
    settings.clearColor = osg::Vec4(std::nanf(""), 0, 0, 0); // a point not drawn shows
    offscreen::OffscreenRenderer renderer;
    osg::ref_ptr<osg::Image> image = renderer.render(root.get(), settings);
    updated->removeChild(&field);
    error = renderer.error();
    if (!image) return false;
    probe.offset.assign(n, std::vector<osg::Vec3>(k));
    probe.brightness.assign(n, 0.0f);
    for (unsigned int i = 0; i < n; ++i)
        for (unsigned int j = 0; j < k; ++j)
        {
            const unsigned int pixel = i * k + j;
            const osg::Vec4 c = pixelAt(*image, int(pixel % width), int(pixel / width));
            probe.offset[i][j] = osg::Vec3(c.r(), c.g(), c.b());
            if (j == 0) probe.brightness[i] = c.a();
        }
    return true;
}

double worstTopError(GrassField& field, const GrassProbe& probe, double time)
{
    const GrassWindReference wind(field);
    double worst = 0.0;
    for (unsigned int i = 0; i < probe.offset.size(); ++i)
    {
        osg::Vec4 root, size;
        field.getObject(i, root, size);
        const osg::Vec3d expected = wind.topOffset(size.y(), root.x(), root.y(), time);
        const double d = (osg::Vec3d(probe.top(i)) - expected).length() / size.y();
        worst = std::max(worst, std::isfinite(d) ? d : std::numeric_limits<double>::infinity());
    }
    return worst;
}

} // namespace test
} // namespace osgShaderFX
