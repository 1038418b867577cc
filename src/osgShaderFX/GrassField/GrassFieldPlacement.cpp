/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 * GrassField's placement: the objects from the seed, on the rectangle or where rays cast down meet a
 * ground model's upward-facing surface. */
#include <osgShaderFX/GrassField.h>

#include "GrassFieldPages.h"
#include "GrassFieldRandom.h"
#include "GrassFieldRecord.h"

#include <osg/Math>
#include <osg/Notify>
#include <osgUtil/IntersectionVisitor>
#include <osgUtil/LineSegmentIntersector>

#include <algorithm>
#include <cmath>
#include <vector>

namespace osgShaderFX {

using grass::kObjectBytes;
using grass::Random;

void GrassField::place(const std::function<void(const osg::Vec4&, const osg::Vec4&)>& emit)
{
    const osg::Vec2 lo(std::min(_properties.AreaMin.x(), _properties.AreaMax.x()),
                       std::min(_properties.AreaMin.y(), _properties.AreaMax.y()));
    const osg::Vec2 hi(std::max(_properties.AreaMin.x(), _properties.AreaMax.x()),
                       std::max(_properties.AreaMin.y(), _properties.AreaMax.y()));
    double wanted = _properties.Count;
    if (_properties.Density > 0.0f) wanted = double(_properties.Density) * (hi.x() - lo.x()) * (hi.y() - lo.y());
    if (wanted > getMaxCount())
    {
        OSG_WARN << "osgShaderFX::GrassField: Density " << _properties.Density << " over the area asks for " << wanted
                 << " objects, beyond the limit of " << getMaxCount() << " ("
                 << wanted * kObjectBytes / (1024.0 * 1024.0) << " MiB); using " << getMaxCount() << std::endl;
        wanted = getMaxCount();
    }
    const unsigned int count = static_cast<unsigned int>(wanted);
    Random random(_properties.Seed);
    unsigned int placed = 0;
    auto push = [&](const osg::Vec3& root) {
        const float rotation = _properties.RandomRotation ? random.between(0.0f, float(osg::PI)) : 0.0f;
        const float width = random.between(_properties.WidthRange.x(), _properties.WidthRange.y());
        const float height = random.between(_properties.HeightRange.x(), _properties.HeightRange.y());
        random.next(); // once the tint; still drawn, so that placement stays as it was
        // The angle, not its cosine: the pass that only bins the roots needs no trigonometry.
        emit(osg::Vec4(root, rotation), osg::Vec4(width, height, 0.0f, 0.0f));
        ++placed;
    };

    // A density image keeps each object with the density where it falls (one more draw per object, only then).
    const grass::DensityGrid grid(
        _densityImage.valid() && grass::DensityGrid::refusal(*_densityImage).empty() ? _densityImage.get() : nullptr);
    const osg::Vec2 extent = hi - lo;
    auto kept = [&](float x, float y) {
        return grid.empty() || random.unit() < grid.at((x - lo.x()) / extent.x(), (y - lo.y()) / extent.y());
    };
    if (!_groundNode)
    {
        for (unsigned int i = 0; i < count; ++i)
        {
            const float x = random.between(lo.x(), hi.x()), y = random.between(lo.y(), hi.y());
            if (kept(x, y)) push(osg::Vec3(x, y, _properties.GroundHeight));
        }
        return;
    }

    // On a ground model: rays straight down, kept where they meet a face turned up.
    const osg::BoundingSphere bound = _groundNode->getBound();
    if (!bound.valid())
    {
        OSG_WARN << "osgShaderFX::GrassField: the ground node has no geometry; no blades" << std::endl;
        return;
    }
    const float top = bound.center().z() + bound.radius() + 1.0f, bottom = bound.center().z() - bound.radius() - 1.0f;
    const unsigned int attempts = count * 4 + 64;
    const float minNormalZ = float(std::cos(osg::DegreesToRadians(double(_properties.SlopeLimit))));
    unsigned int tried = 0;
    while (placed < count && tried < attempts)
    {
        osg::ref_ptr<osgUtil::IntersectorGroup> group = new osgUtil::IntersectorGroup;
        std::vector<osg::ref_ptr<osgUtil::LineSegmentIntersector>> rays;
        const unsigned int batch = std::min(4096u, attempts - tried);
        for (unsigned int i = 0; i < batch; ++i)
        {
            const float x = random.between(lo.x(), hi.x()), y = random.between(lo.y(), hi.y());
            if (!kept(x, y)) continue;
            rays.push_back(new osgUtil::LineSegmentIntersector(osg::Vec3(x, y, top), osg::Vec3(x, y, bottom)));
            group->addIntersector(rays.back().get());
        }
        tried += batch;
        osgUtil::IntersectionVisitor visitor(group.get());
        _groundNode->accept(visitor);
        for (auto& ray : rays)
        {
            if (placed >= count) break;
            if (!ray->containsIntersections()) continue;
            const auto& hit = ray->getFirstIntersection();
            osg::Vec3 normal = hit.getWorldIntersectNormal();
            normal.normalize();
            if (normal.z() > minNormalZ) push(hit.getWorldIntersectPoint());
        }
    }
    if (placed == 0)
    {
        OSG_WARN << "osgShaderFX::GrassField: the ground node has no upward-facing surface under the area; no blades"
                 << std::endl;
    }
    else if (placed < count)
    {
        OSG_NOTICE << "osgShaderFX::GrassField: " << placed << " of " << count << " objects found upward-facing ground"
                   << std::endl;
    }
}

} // namespace osgShaderFX
