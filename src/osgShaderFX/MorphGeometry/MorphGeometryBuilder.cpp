/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 * MorphGeometry's target builder: project a mesh onto another from a centre. */
#include <osgShaderFX/MorphGeometry.h>

#include <osg/KdTree>
#include <osg/Notify>
#include <osg/Timer>
#include <osg/Transform>
#include <osg/TriangleFunctor>
#include <osgUtil/IntersectionVisitor>
#include <osgUtil/LineSegmentIntersector>

#include <algorithm>
#include <cmath>
#include <limits>

namespace osgShaderFX {

namespace {

struct Triangle
{
    osg::Vec3 a, b, c;
};

// Every triangle of a node's geometry, in the node's coordinates.
class TriangleCollector : public osg::NodeVisitor
{
public:
    TriangleCollector() : osg::NodeVisitor(TRAVERSE_ALL_CHILDREN) { _matrices.push_back(osg::Matrix::identity()); }

    void apply(osg::Transform& transform) override
    {
        osg::Matrix m = _matrices.back();
        transform.computeLocalToWorldMatrix(m, this);
        _matrices.push_back(m);
        traverse(transform);
        _matrices.pop_back();
    }

    void apply(osg::Drawable& drawable) override
    {
        struct Collect
        {
            std::vector<Triangle>* out = nullptr;
            const osg::Matrix* m = nullptr;
            void operator()(const osg::Vec3& a, const osg::Vec3& b, const osg::Vec3& c)
            {
                if (((b - a) ^ (c - a)).length2() > 0.0f) out->push_back({a * *m, b * *m, c * *m});
            }
        };
        osg::TriangleFunctor<Collect> functor;
        functor.out = &triangles;
        functor.m = &_matrices.back();
        drawable.accept(functor);
    }

    std::vector<Triangle> triangles;

private:
    std::vector<osg::Matrix> _matrices;
};

// Closest point of triangle abc to p (Ericson, Real-Time Collision Detection, 5.1.5).
osg::Vec3 closestOnTriangle(const osg::Vec3& p, const Triangle& t)
{
    const osg::Vec3 ab = t.b - t.a, ac = t.c - t.a, ap = p - t.a;
    const float d1 = ab * ap, d2 = ac * ap;
    if (d1 <= 0 && d2 <= 0) return t.a;
    const osg::Vec3 bp = p - t.b;
    const float d3 = ab * bp, d4 = ac * bp;
    if (d3 >= 0 && d4 <= d3) return t.b;
    const float vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0) return t.a + ab * (d1 / (d1 - d3));
    const osg::Vec3 cp = p - t.c;
    const float d5 = ab * cp, d6 = ac * cp;
    if (d6 >= 0 && d5 <= d6) return t.c;
    const float vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0) return t.a + ac * (d2 / (d2 - d6));
    const float va = d3 * d6 - d5 * d4;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return t.b + (t.c - t.b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
    const float denom = 1.0f / (va + vb + vc);
    return t.a + ab * (vb * denom) + ac * (vc * denom);
}

// The target's normal at a hit: the drawable's per-vertex normals
// interpolated with the hit's barycentric weights, else the face normal.
osg::Vec3 hitNormal(const osgUtil::LineSegmentIntersector::Intersection& hit)
{
    osg::Vec3 n = hit.getWorldIntersectNormal();
    const osg::Geometry* geometry = hit.drawable.valid() ? hit.drawable->asGeometry() : nullptr;
    const osg::Vec3Array* normals =
        geometry ? dynamic_cast<const osg::Vec3Array*>(geometry->getNormalArray()) : nullptr;
    if (normals && normals->getBinding() == osg::Array::BIND_PER_VERTEX &&
        hit.indexList.size() == hit.ratioList.size() && !hit.indexList.empty())
    {
        osg::Vec3 local;
        for (std::size_t k = 0; k < hit.indexList.size(); ++k)
            if (hit.indexList[k] < normals->size()) local += (*normals)[hit.indexList[k]] * float(hit.ratioList[k]);
        if (hit.matrix.valid())
        {
            osg::Matrix inverse;
            inverse.invert(*hit.matrix);
            local = osg::Matrix::transform3x3(inverse, local); // normals transform by the inverse transpose
        }
        if (local.normalize() > 0.0f) n = local;
    }
    n.normalize();
    return n;
}

} // namespace

bool projectOntoTarget(const osg::Geometry& source, osg::Node& target, const osg::Vec3& center,
                       osg::Vec3Array& positions, osg::Vec3Array& normals, MorphTargetReport* report,
                       const std::function<bool(unsigned int, unsigned int)>& progress)
{
    const osg::Timer_t start = osg::Timer::instance()->tick();
    positions.clear();
    normals.clear();
    const osg::Vec3Array* vertices = dynamic_cast<const osg::Vec3Array*>(source.getVertexArray());
    if (!vertices || vertices->empty())
    {
        OSG_WARN << "osgShaderFX::projectOntoTarget: the source geometry has no Vec3Array vertices" << std::endl;
        return false;
    }
    TriangleCollector collector;
    target.accept(collector);
    if (collector.triangles.empty())
    {
        OSG_WARN << "osgShaderFX::projectOntoTarget: the target '" << target.getName()
                 << "' has no triangles of non-zero area" << std::endl;
        return false;
    }

    // KdTrees make each ray logarithmic in the target's triangle count.
    osg::ref_ptr<osg::KdTreeBuilder> kdTrees = new osg::KdTreeBuilder;
    target.accept(*kdTrees);

    const osg::BoundingSphere bound = target.getBound();
    const float reach = (osg::Vec3(bound.center()) - center).length() + 2.0f * bound.radius() + 1.0f;
    const unsigned int total = static_cast<unsigned int>(vertices->size());
    MorphTargetReport result;
    result.vertices = total;
    positions.resize(total);
    normals.resize(total);

    // Rays go in batches through one IntersectionVisitor pass each.
    const unsigned int batch = 2048;
    for (unsigned int first = 0; first < total; first += batch)
    {
        const unsigned int end = std::min(total, first + batch);
        osg::ref_ptr<osgUtil::IntersectorGroup> group = new osgUtil::IntersectorGroup;
        std::vector<osg::ref_ptr<osgUtil::LineSegmentIntersector>> rays;
        for (unsigned int v = first; v < end; ++v)
        {
            osg::Vec3 direction = (*vertices)[v] - center;
            if (direction.normalize() == 0.0f) direction = osg::Vec3(0, 0, 1); // a vertex at the centre
            osg::ref_ptr<osgUtil::LineSegmentIntersector> ray =
                new osgUtil::LineSegmentIntersector(center, center + direction * reach);
            rays.push_back(ray);
            group->addIntersector(ray.get());
        }
        osgUtil::IntersectionVisitor visitor(group.get());
        target.accept(visitor);

        for (unsigned int v = first; v < end; ++v)
        {
            osgUtil::LineSegmentIntersector& ray = *rays[v - first];
            const osgUtil::LineSegmentIntersector::Intersections& hits = ray.getIntersections();
            if (!hits.empty())
            {
                const auto& nearest = *hits.begin();
                unsigned int distinct = 0;
                double last = -1.0;
                for (const auto& h : hits)
                    if (h.ratio - last > 1e-6) ++distinct, last = h.ratio;
                if (distinct > 1) ++result.multipleHits;
                positions[v] = nearest.getWorldIntersectPoint();
                normals[v] = hitNormal(nearest);
                continue;
            }
            // No hit: the closest point of the surface to the vertex itself.
            ++result.misses;
            float best = std::numeric_limits<float>::max();
            for (const Triangle& t : collector.triangles)
            {
                const osg::Vec3 q = closestOnTriangle((*vertices)[v], t);
                const float d = (q - (*vertices)[v]).length2();
                if (d < best)
                {
                    best = d;
                    positions[v] = q;
                    osg::Vec3 n = (t.b - t.a) ^ (t.c - t.a);
                    n.normalize();
                    normals[v] = n;
                }
            }
        }
        if (progress && !progress(end, total))
        {
            positions.clear();
            normals.clear();
            OSG_NOTICE << "osgShaderFX::projectOntoTarget: stopped by the progress callback at " << end << " of "
                       << total << " vertices" << std::endl;
            return false;
        }
    }
    result.seconds = osg::Timer::instance()->delta_s(start, osg::Timer::instance()->tick());
    if (result.misses)
        OSG_NOTICE << "osgShaderFX::projectOntoTarget: " << result.misses << " of " << total
                   << " rays missed the target; they took the closest surface point" << std::endl;
    if (report) *report = result;
    return true;
}

} // namespace osgShaderFX
