/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 * GrassField's obstacles: their checks, their paths recorded at each update, handed to the shader each frame
 * (work per obstacle, none per blade). The bend itself is GrassField.vert's (documented in GrassField.h). */
#include <osgShaderFX/GrassField.h>

#include "kit/Validation.h"

#include <osg/BoundingSphere>
#include <osg/Geometry>
#include <osg/StateSet>
#include <osg/Uniform>

#include <OpenThreads/ScopedLock>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

namespace osgShaderFX {

namespace {

const char* const kOwner = "GrassField";
const float kMaxObstacleRadius = 1e6f;
const float kMaxObstacleCoordinate = 1e7f;

bool finiteWithin(const osg::Vec3& v)
{
    return detail::finite(v) && std::fabs(v.x()) <= kMaxObstacleCoordinate &&
           std::fabs(v.y()) <= kMaxObstacleCoordinate && std::fabs(v.z()) <= kMaxObstacleCoordinate;
}

std::string describe(unsigned int i, const GrassField::Obstacle& o)
{
    std::ostringstream text;
    text << "obstacle " << i << " (start " << o.start.x() << " " << o.start.y() << " " << o.start.z() << ", end "
         << o.end.x() << " " << o.end.y() << " " << o.end.z() << ", radius " << o.radius << ")";
    return text.str();
}

const char* const kRule = "needs finite coordinates within 1e7 m and a radius in (0, 1e6]";

} // namespace

bool GrassField::usableObstacle(const Obstacle& o)
{
    return finiteWithin(o.start) && finiteWithin(o.end) && o.radius > 0.0f && o.radius <= kMaxObstacleRadius;
}

void GrassField::setObstacles(const std::vector<Obstacle>& obstacles)
{
    std::vector<Obstacle> kept;
    for (std::size_t i = 0; i < obstacles.size(); ++i)
    {
        if (kept.size() == getMaxObstacles())
        {
            detail::refuse(kOwner, "Obstacles") << "holds at most 16 obstacles; the rest are ignored" << std::endl;
            break;
        }
        if (!usableObstacle(obstacles[i]))
        {
            detail::refuse(kOwner, "Obstacles")
                << describe(unsigned(i), obstacles[i]) << " " << kRule << "; ignored" << std::endl;
            continue;
        }
        kept.push_back(obstacles[i]);
    }
    {
        OpenThreads::ScopedLock<OpenThreads::Mutex> lock(_mutex);
        _obstacles = kept;
        _trails.assign(kept.size(), {});
    }
    dirty();
    updateTraversalNeed();
}

void GrassField::setObstacle(unsigned int index, const Obstacle& obstacle)
{
    if (index >= _obstacles.size())
    {
        detail::refuse(kOwner, "Obstacles") << "setObstacle(" << index << "): the field has " << _obstacles.size()
                                            << " obstacles; ignored" << std::endl;
        return;
    }
    if (!usableObstacle(obstacle))
    {
        detail::refuse(kOwner, "Obstacles")
            << describe(index, obstacle) << " " << kRule << "; the obstacle stays where it was" << std::endl;
        return;
    }
    OpenThreads::ScopedLock<OpenThreads::Mutex> lock(_mutex);
    _obstacles[index] = obstacle;
}

void GrassField::addObstacleState(osg::StateSet& ss)
{
    _obstacleUniform = _trailUniform = _reachUniform = nullptr;
    _tileStates.clear();
    _reaches.clear();
    if (_obstacles.empty()) return;
    const int n = int(_obstacles.size()), length = int(getTrailLength());
    ss.setDefine("SFX_GRASS_OBSTACLES", std::to_string(n));
    ss.setDefine("SFX_GRASS_TRAIL", std::to_string(length));
    _obstacleUniform = new osg::Uniform(osg::Uniform::FLOAT_VEC4, "sfx_grassObstacles", 2 * n);
    _trailUniform = new osg::Uniform(osg::Uniform::FLOAT_VEC4, "sfx_grassTrails", n * length);
    _reachUniform = new osg::Uniform(osg::Uniform::FLOAT_VEC4, "sfx_grassObstacleReach", n);
    for (osg::Uniform* u : {_obstacleUniform.get(), _trailUniform.get(), _reachUniform.get()})
    {
        u->setDataVariance(osg::Object::DYNAMIC);
        ss.addUniform(u);
    }
    ss.setDataVariance(osg::Object::DYNAMIC);
    // Each tile drawn without the obstacles' work while none reaches it (updateObstacles swaps them): on a
    // CPU rasteriser both sides of a branch run, so the work is left out by a define, a tile at a time.
    for (const osg::ref_ptr<osg::Geometry>& tile : _tiles)
    {
        osg::ref_ptr<osg::StateSet> near = new osg::StateSet(*tile->getStateSet(), osg::CopyOp::SHALLOW_COPY);
        near->setDefine("SFX_GRASS_NEAR");
        _tileStates.push_back({tile->getStateSet(), near});
    }
    updateObstacles(_windTime);
}

void GrassField::updateObstacles(double t)
{
    const unsigned int length = getTrailLength();
    const double recovery = _properties.YieldRecovery;
    std::vector<osg::BoundingSphere> reaches;
    _trails.resize(_obstacles.size());
    for (std::size_t k = 0; k < _obstacles.size(); ++k)
    {
        const Obstacle& o = _obstacles[k];
        const osg::Vec3 centre = (o.start + o.end) * 0.5f;
        std::vector<std::pair<osg::Vec3, double>>& trail = _trails[k];
        // A sample every recovery / length seconds: the oldest kept is as old as the recovery (weight 0) when
        // it goes. Time run backwards (a new viewer, a replay) starts the path afresh.
        if (!trail.empty() && t < trail.front().second) trail.clear();
        if (recovery > 0.0 && (trail.empty() || t - trail.front().second >= recovery / length))
        {
            trail.insert(trail.begin(), {centre, t});
            if (trail.size() > length) trail.resize(length);
        }
        if (recovery <= 0.0) trail.clear();
        // A sphere around the capsule and the path's samples, grown by what pushes: beyond radius + h of them
        // (h the tallest blade) from a blade's middle, nothing does. Grown by a millimetre and a part in 1e5 for
        // the shader's rounding.
        osg::BoundingSphere around;
        around.expandBy(o.start);
        around.expandBy(o.end);
        for (const auto& sample : trail) around.expandBy(sample.first);
        const float reach = around.radius() + o.radius + _properties.HeightRange.y();
        reaches.push_back(osg::BoundingSphere(around.center(), reach * 1.00001f + 1e-3f));
        if (!_obstacleUniform || !_trailUniform || !_reachUniform) continue;
        _obstacleUniform->setElement(unsigned(2 * k), osg::Vec4(o.start, o.radius));
        _obstacleUniform->setElement(unsigned(2 * k + 1), osg::Vec4(o.end, 0.0f));
        for (unsigned int j = 0; j < length; ++j)
        {
            // Past the samples kept, the last one again at weight 0: a segment of no length that pushes nothing.
            osg::Vec3 at = trail.empty() ? centre : trail[std::min<std::size_t>(j, trail.size() - 1)].first;
            double weight = 0.0;
            if (j < trail.size()) weight = std::clamp(1.0 - (t - trail[j].second) / recovery, 0.0, 1.0);
            _trailUniform->setElement(unsigned(k * length + j), osg::Vec4(at, float(weight)));
        }
        _reachUniform->setElement(unsigned(k), osg::Vec4(reaches.back().center(), reaches.back().radius()));
    }
    _reaches = reaches; // a paged field's pages test theirs at the cull
    // The tiles some obstacle reaches draw with its work, the others without (their bounds hold every blade's
    // middle): per tile and obstacle one test, none per blade.
    for (std::size_t i = 0; i < _tileStates.size() && i < _tiles.size(); ++i)
    {
        const osg::BoundingBox& box = _tiles[i]->getBoundingBox();
        bool near = false;
        for (const osg::BoundingSphere& r : reaches)
        {
            const osg::Vec3 c = r.center();
            const osg::Vec3 closest(std::clamp(c.x(), box.xMin(), box.xMax()),
                                    std::clamp(c.y(), box.yMin(), box.yMax()),
                                    std::clamp(c.z(), box.zMin(), box.zMax()));
            near = near || (closest - c).length2() <= r.radius() * r.radius();
        }
        osg::StateSet* wanted = near ? _tileStates[i].second.get() : _tileStates[i].first.get();
        if (_tiles[i]->getStateSet() == wanted) continue;
        _tiles[i]->setStateSet(wanted);
        if (i < _tileLevels.size())
            for (const osg::ref_ptr<osg::Geometry>& level : _tileLevels[i]) level->setStateSet(wanted);
    }
}

} // namespace osgShaderFX
