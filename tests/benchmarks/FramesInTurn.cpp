/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE). */
#include "FramesInTurn.h"

#include <osg/Switch>

#include <algorithm>
#include <cstdlib>

namespace osgShaderFX {
namespace benchmarks {

namespace {

// Shows child (frame number mod children) of a switch, and notes which each frame showed. The update
// traversal visits that child alone: osgUtil::UpdateVisitor traverses all children of a switch, and the
// hidden scenes' update work would fall on every frame (three of osgAnimation's software morphs at 1M
// vertices, hidden, took the plain mesh's frame beside them from 97 to 171 ms).
class ShowInTurn : public osg::NodeCallback
{
public:
    std::vector<unsigned int> shown;

    void operator()(osg::Node* node, osg::NodeVisitor* nv) override
    {
        osg::Switch* s = static_cast<osg::Switch*>(node);
        const unsigned int child = nv->getFrameStamp()->getFrameNumber() % s->getNumChildren();
        s->setSingleChildOn(child);
        shown.push_back(child);
        s->getChild(child)->accept(*nv);
    }
};

} // namespace

double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[v.size() / 2];
}

std::vector<std::vector<double>> framesInTurn(const std::vector<osg::Node*>& scenes, unsigned int cycles,
                                              const offscreen::CameraView& view)
{
    osg::ref_ptr<osg::Switch> inTurn = new osg::Switch;
    for (osg::Node* n : scenes) inTurn->addChild(n, false);
    osg::ref_ptr<ShowInTurn> turns = new ShowInTurn;
    inTurn->setUpdateCallback(turns.get());
    const unsigned int k = unsigned(scenes.size());
    offscreen::RenderSettings s;
    s.width = s.height = 512;
    s.warmupFrames = k * (cycles + 3);
    s.time = 3.0;
    s.frameFromBound = false;
    s.view = view;
    offscreen::OffscreenRenderer renderer;
    if (!renderer.render(inTurn.get(), s)) std::exit(1);
    const std::vector<double>& t = renderer.frameSeconds();
    std::vector<std::vector<double>> ms(k);
    for (std::size_t i = 0; i < t.size() && i < turns->shown.size(); ++i)
        if (i >= 2 * k && ms[turns->shown[i]].size() < cycles) ms[turns->shown[i]].push_back(t[i] * 1000.0);
    for (const std::vector<double>& m : ms)
        if (m.size() < cycles) std::exit(1);
    return ms;
}

std::vector<double> sortedRatios(const std::vector<double>& a, const std::vector<double>& b)
{
    std::vector<double> r;
    for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) r.push_back(a[i] / b[i]);
    std::sort(r.begin(), r.end());
    return r;
}

double medianRatio(const std::vector<double>& a, const std::vector<double>& b)
{
    return median(sortedRatios(a, b));
}

} // namespace benchmarks
} // namespace osgShaderFX
