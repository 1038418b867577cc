/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 * GrassField's placement: the objects from the seed, on the rectangle or where rays cast down meet a ground
 * model no steeper than the slope limit; the whole field's, and each page's from (seed, page index) with its
 * density image and the pieces of a paged ground loaded under it. */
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

namespace grass {
namespace {

// A ray's first hit on the ground: where, and its normal's z (0 where it met nothing).
struct GroundHit
{
    bool met = false;
    osg::Vec3 point;
    float normalZ = 0.0f;
};

// Rays straight down at `xy` from `top` to `bottom`, 4096 at a time, against what `accept` shows the visitor (a
// ground model, or pieces of it).
std::vector<GroundHit> castDown(const std::vector<osg::Vec2>& xy, float top, float bottom,
                                const std::function<void(osgUtil::IntersectionVisitor&)>& accept)
{
    std::vector<GroundHit> hits(xy.size());
    for (std::size_t first = 0; first < xy.size(); first += 4096)
    {
        const std::size_t end = std::min(xy.size(), first + 4096);
        osg::ref_ptr<osgUtil::IntersectorGroup> group = new osgUtil::IntersectorGroup;
        std::vector<osg::ref_ptr<osgUtil::LineSegmentIntersector>> rays;
        for (std::size_t i = first; i < end; ++i)
        {
            rays.push_back(new osgUtil::LineSegmentIntersector(osg::Vec3(xy[i], top), osg::Vec3(xy[i], bottom)));
            group->addIntersector(rays.back().get());
        }
        osgUtil::IntersectionVisitor visitor(group.get());
        accept(visitor);
        for (std::size_t k = 0; k < rays.size(); ++k)
        {
            if (!rays[k]->containsIntersections()) continue;
            const auto& hit = rays[k]->getFirstIntersection();
            osg::Vec3 normal = hit.getWorldIntersectNormal();
            normal.normalize();
            hits[first + k] = {true, hit.getWorldIntersectPoint(), normal.z()};
        }
    }
    return hits;
}

} // namespace
} // namespace grass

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
        std::vector<osg::Vec2> xy;
        const unsigned int batch = std::min(4096u, attempts - tried);
        for (unsigned int i = 0; i < batch; ++i)
        {
            const float x = random.between(lo.x(), hi.x()), y = random.between(lo.y(), hi.y());
            if (kept(x, y)) xy.push_back(osg::Vec2(x, y));
        }
        tried += batch;
        for (const grass::GroundHit& hit :
             grass::castDown(xy, top, bottom, [&](osgUtil::IntersectionVisitor& v) { _groundNode->accept(v); }))
        {
            if (placed >= count) break;
            if (hit.met && hit.normalZ > minNormalZ) push(hit.point);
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

namespace grass {

namespace {

const int kMaxGridSide = 4096;
// Candidates per page at most: a page of 4096 m at 1e6 per m^2 would ask for 1.7e13.
const double kMaxPageObjects = 16.0 * 1024.0 * 1024.0;

std::uint64_t mix(std::uint64_t z)
{
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

// Page (ix, iy)'s stream: the seed and both indices mixed, so neighbours' streams share nothing.
std::uint64_t pageKey(unsigned int seed, int ix, int iy)
{
    std::uint64_t h = mix(std::uint64_t(seed) + 0x632BE59BD9B4E019ull);
    h = mix(h ^ std::uint64_t(std::uint32_t(ix)));
    return mix(h ^ (std::uint64_t(std::uint32_t(iy)) << 32 | 0x5bd1e995u));
}

int pageIndex(double coordinate, double size)
{
    return int(std::floor(coordinate / size));
}

float channel(const osg::Image& image, int s, int t)
{
    return image.getColor(unsigned(s), unsigned(t)).r();
}

} // namespace

// --- DensityGrid -----------------------------------------------------------

std::string DensityGrid::refusal(const osg::Image& image)
{
    if (!image.data() || image.s() < 1 || image.t() < 1) return "has no pixels";
    if (image.isCompressed()) return "is compressed (its texels cannot be read on the CPU)";
    if (image.r() > 1) return "is 3D (depth " + std::to_string(image.r()) + ")";
    if (image.s() > kMaxGridSide || image.t() > kMaxGridSide)
        return "is " + std::to_string(image.s()) + "x" + std::to_string(image.t()) + ", beyond 4096 texels a side";
    return "";
}

DensityGrid::DensityGrid(const osg::Image* image)
{
    if (!image || !refusal(*image).empty()) return;
    _s = image->s(), _t = image->t();
    _values.resize(std::size_t(_s) * std::size_t(_t));
    _maximum = 0.0f;
    for (int t = 0; t < _t; ++t)
        for (int s = 0; s < _s; ++s)
        {
            const float v = channel(*image, s, t);
            const float clamped = std::isfinite(v) ? std::clamp(v, 0.0f, 1.0f) : 0.0f;
            _values[std::size_t(t) * std::size_t(_s) + std::size_t(s)] = clamped;
            _maximum = std::max(_maximum, clamped);
        }
}

float DensityGrid::at(double u, double v) const
{
    if (_values.empty()) return 1.0f;
    // Texel centres at (i + 0.5) / size; clamped to the edge ones beyond them.
    const double x = std::clamp(u * _s - 0.5, 0.0, double(_s - 1)), y = std::clamp(v * _t - 0.5, 0.0, double(_t - 1));
    const int x0 = int(x), y0 = int(y), x1 = std::min(x0 + 1, _s - 1), y1 = std::min(y0 + 1, _t - 1);
    const double fx = x - x0, fy = y - y0;
    auto value = [&](int i, int j) { return double(_values[std::size_t(j) * std::size_t(_s) + std::size_t(i)]); };
    const double bottom = value(x0, y0) + (value(x1, y0) - value(x0, y0)) * fx;
    const double top = value(x0, y1) + (value(x1, y1) - value(x0, y1)) * fx;
    return float(bottom + (top - bottom) * fy);
}

// --- PageSpec --------------------------------------------------------------

int PageSpec::firstX() const
{
    return pageIndex(lo.x(), pageSize);
}
int PageSpec::lastX() const
{
    return pageIndex(hi.x(), pageSize); // a page whose square only touches hi is empty: pageRect() says so
}
int PageSpec::firstY() const
{
    return pageIndex(lo.y(), pageSize);
}
int PageSpec::lastY() const
{
    return pageIndex(hi.y(), pageSize);
}

bool PageSpec::pageRect(int ix, int iy, osg::Vec2d& a, osg::Vec2d& b) const
{
    a.set(std::max(lo.x(), ix * pageSize), std::max(lo.y(), iy * pageSize));
    b.set(std::min(hi.x(), (ix + 1.0) * pageSize), std::min(hi.y(), (iy + 1.0) * pageSize));
    return a.x() < b.x() && a.y() < b.y();
}

// --- the ground as loaded ---------------------------------------------------

namespace {

// Collects the Geodes and Drawables over a rectangle, with their matrices, taking each PagedLOD's finest child
// loaded and pruning by bounds.
class GroundCollector : public osg::NodeVisitor
{
public:
    GroundCollector(const osg::Vec2d& lo, const osg::Vec2d& hi)
        : osg::NodeVisitor(TRAVERSE_ALL_CHILDREN), _lo(lo), _hi(hi)
    {
        _matrices.push_back(osg::Matrixd::identity());
    }
    std::vector<GroundLeaf> pieces;

    void apply(osg::Node& node) override
    {
        if (over(node)) traverse(node);
    }
    void apply(osg::Transform& transform) override
    {
        if (!over(transform)) return;
        osg::Matrixd m = _matrices.back();
        transform.computeLocalToWorldMatrix(m, this);
        _matrices.push_back(m);
        traverse(transform);
        _matrices.pop_back();
    }
    void apply(osg::PagedLOD& lod) override
    {
        if (over(lod) && lod.getNumChildren() > 0) lod.getChild(lod.getNumChildren() - 1)->accept(*this);
    }
    void apply(osg::Geode& geode) override
    {
        if (over(geode)) pieces.push_back({&geode, _matrices.back()});
    }
    void apply(osg::Drawable& drawable) override
    {
        if (over(drawable)) pieces.push_back({&drawable, _matrices.back()});
    }

private:
    // Whether the node's bound, in the field's coordinates, reaches over the rectangle.
    bool over(const osg::Node& node) const
    {
        const osg::BoundingSphere& b = node.getBound();
        if (!b.valid()) return false;
        const osg::Matrixd& m = _matrices.back();
        const osg::Vec3d c = osg::Vec3d(b.center()) * m;
        const double r = b.radius() * std::max({m.getScale().x(), m.getScale().y(), m.getScale().z()});
        return c.x() + r >= _lo.x() && c.x() - r <= _hi.x() && c.y() + r >= _lo.y() && c.y() - r <= _hi.y();
    }
    osg::Vec2d _lo, _hi;
    std::vector<osg::Matrixd> _matrices;
};

// Whether a node holds a PagedLOD.
class FindPagedLOD : public osg::NodeVisitor
{
public:
    FindPagedLOD() : osg::NodeVisitor(TRAVERSE_ALL_CHILDREN) {}
    bool found = false;
    void apply(osg::PagedLOD&) override { found = true; }
    void apply(osg::Node& node) override
    {
        if (!found) traverse(node);
    }
};

} // namespace

bool holdsPagedLOD(osg::Node& node)
{
    FindPagedLOD find;
    node.accept(find);
    return find.found;
}

std::vector<GroundLeaf> groundUnder(osg::Node& ground, const osg::Vec2d& lo, const osg::Vec2d& hi)
{
    GroundCollector collect(lo, hi);
    ground.accept(collect);
    return collect.pieces;
}

// --- placement -------------------------------------------------------------

void placePage(const PageSpec& spec, int ix, int iy, std::vector<osg::Vec4>& objects,
               const std::vector<GroundLeaf>* pieces, unsigned int* missed)
{
    objects.clear();
    osg::Vec2d a, b;
    if (!spec.pageRect(ix, iy, a, b)) return;
    Random random(pageKey(spec.seed, ix, iy));
    // Candidates at the grid's largest density, each kept with the density where it falls over that.
    const double top = spec.grid.maximum();
    const double expected = std::min(kMaxPageObjects, spec.density * top * (b.x() - a.x()) * (b.y() - a.y()));
    const double whole = std::floor(expected);
    const unsigned int candidates = unsigned(whole) + (random.unit() < expected - whole ? 1u : 0u);
    std::vector<osg::Vec4> kept;
    const osg::Vec2d size = spec.hi - spec.lo;
    for (unsigned int i = 0; i < candidates; ++i)
    {
        const double x = a.x() + (b.x() - a.x()) * random.unit(), y = a.y() + (b.y() - a.y()) * random.unit();
        const float rotation = spec.randomRotation ? random.between(0.0f, float(osg::PI)) : 0.0f;
        const float width = random.between(spec.widthRange.x(), spec.widthRange.y());
        const float height = random.between(spec.heightRange.x(), spec.heightRange.y());
        if (!spec.grid.empty())
        {
            const float keep = random.unit() * float(top);
            if (!(keep < spec.grid.at((x - spec.lo.x()) / size.x(), (y - spec.lo.y()) / size.y()))) continue;
        }
        kept.push_back(osg::Vec4(float(x), float(y), spec.groundHeight, rotation));
        kept.push_back(osg::Vec4(width, height, 0.0f, 0.0f));
    }
    if (!spec.ground)
    {
        objects.swap(kept);
        return;
    }
    // On a ground model: rays straight down, kept where they meet a face not steeper than the limit.
    std::vector<osg::Vec2> xy;
    for (std::size_t i = 0; i < kept.size(); i += 2) xy.push_back(osg::Vec2(kept[i].x(), kept[i].y()));
    const std::vector<GroundHit> hits =
        castDown(xy, spec.zMax + 1.0f, spec.zMin - 1.0f, [&](osgUtil::IntersectionVisitor& visitor) {
            if (!pieces) return spec.ground->accept(visitor);
            for (const GroundLeaf& piece : *pieces)
            {
                visitor.pushModelMatrix(new osg::RefMatrix(piece.matrix));
                piece.node->accept(visitor);
                visitor.popModelMatrix();
            }
        });
    for (std::size_t k = 0; k < hits.size(); ++k)
    {
        if (!hits[k].met)
        {
            if (missed) ++*missed;
            continue;
        }
        if (!(hits[k].normalZ > spec.minNormalZ)) continue;
        osg::Vec4 root = kept[2 * k];
        root.z() = hits[k].point.z();
        objects.push_back(root);
        objects.push_back(kept[2 * k + 1]);
    }
}

} // namespace grass
} // namespace osgShaderFX
