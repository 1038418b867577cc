/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE). */
#include "GrassYieldReference.h"

#include <algorithm>
#include <cmath>

namespace osgShaderFX {
namespace test {

namespace {

osg::Vec3d toDouble(const osg::Vec3& v)
{
    return osg::Vec3d(v.x(), v.y(), v.z());
}

// GLSL's smoothstep, in double.
double smoothstep(double edge0, double edge1, double x)
{
    const double u = std::clamp((x - edge0) / (edge1 - edge0), 0.0, 1.0);
    return u * u * (3.0 - 2.0 * u);
}

// The point of segment [a, b] nearest p.
osg::Vec3d nearestOnSegment(const osg::Vec3d& p, const osg::Vec3d& a, const osg::Vec3d& b, double& u)
{
    const osg::Vec3d ab = b - a;
    const double l2 = ab * ab;
    u = l2 > 0.0 ? std::clamp(((p - a) * ab) / l2, 0.0, 1.0) : 0.0;
    return a + ab * u;
}

} // namespace

GrassYieldReference::GrassYieldReference(const GrassField& field)
    : _recovery(field.getYieldRecovery()), _length(GrassField::getTrailLength())
{}

void GrassYieldReference::update(double t, const std::vector<GrassField::Obstacle>& obstacles)
{
    _now = t;
    _obstacles = obstacles;
    _paths.resize(obstacles.size());
    for (std::size_t k = 0; k < obstacles.size(); ++k)
    {
        std::vector<Sample>& path = _paths[k];
        if (!path.empty() && t < path.front().time) path.clear();
        if (_recovery <= 0.0)
        {
            path.clear();
            continue;
        }
        if (path.empty() || t - path.front().time >= _recovery / _length)
        {
            path.insert(path.begin(), {(toDouble(obstacles[k].start) + toDouble(obstacles[k].end)) * 0.5, t});
            if (path.size() > _length) path.resize(_length);
        }
    }
}

GrassYieldReference::Push GrassYieldReference::push(const osg::Vec3d& root, double height) const
{
    const osg::Vec3d middle = root + osg::Vec3d(0.0, 0.0, 0.5 * height);
    struct Candidate
    {
        double strength;
        osg::Vec2d away;
        double across;
    };
    std::vector<Candidate> candidates;
    auto consider = [&](const osg::Vec3d& q, double radius, double weight) {
        const osg::Vec3d d = middle - q;
        const double strength = weight * (1.0 - smoothstep(radius, radius + height, d.length()));
        osg::Vec2d away(d.x(), d.y());
        const double across = away.length();
        away = across > 0.0 ? away / across : osg::Vec2d(1.0, 0.0);
        candidates.push_back({strength, away, across});
    };
    for (std::size_t k = 0; k < _obstacles.size(); ++k)
    {
        const GrassField::Obstacle& o = _obstacles[k];
        const osg::Vec3d a = toDouble(o.start), b = toDouble(o.end);
        double u;
        consider(nearestOnSegment(middle, a, b, u), o.radius, 1.0);
        // The path from the centre now through the samples, newest first; past the last sample nothing.
        osg::Vec3d from = (a + b) * 0.5;
        double fromWeight = 1.0;
        for (const Sample& s : _paths[k])
        {
            const double weight = std::clamp(1.0 - (_now - s.time) / _recovery, 0.0, 1.0);
            const osg::Vec3d q = nearestOnSegment(middle, from, s.centre, u);
            consider(q, o.radius, fromWeight + (weight - fromWeight) * u);
            from = s.centre, fromWeight = weight;
        }
    }
    Push p;
    std::size_t best = candidates.size();
    for (std::size_t i = 0; i < candidates.size(); ++i)
        if (candidates[i].strength > (best < candidates.size() ? candidates[best].strength : 0.0)) best = i;
    if (best == candidates.size()) return p;
    p.strength = candidates[best].strength, p.away = candidates[best].away, p.across = candidates[best].across;
    for (const Candidate& c : candidates)
        if (c.away * p.away < std::cos(3.14159265358979323846 / 180.0)) p.rival = std::max(p.rival, c.strength);
    return p;
}

osg::Vec3d GrassYieldReference::topOffset(const osg::Vec3d& root, double height, const osg::Vec2d& wind) const
{
    const Push p = push(root, height);
    const double clamp = GrassField::getMaxSway();
    osg::Vec2d v = wind + p.away * (clamp * p.strength);
    const double length = v.length();
    if (length > clamp) v *= clamp / length;
    return osg::Vec3d(v.x(), v.y(), std::sqrt(std::max(0.0, 1.0 - v * v))) * height;
}

} // namespace test
} // namespace osgShaderFX
