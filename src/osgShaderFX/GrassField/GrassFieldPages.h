/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * Internal: a paged GrassField. The area is cut into square pages on a grid anchored at the field's origin;
 * page (ix, iy)'s blades come from the seed and the index alone. Near the eye each page is an osg::PagedLOD
 * whose file name names the page: osgDB::DatabasePager's threads make it (the PagedLOD's options carry a
 * ReadFileCallback that builds it from the PageSpec, fixed when the field was built) and merge it; the field
 * keeps the nearest pages its budget holds and lets the others go, their blades with them. Not installed.
 */
#ifndef OSGSHADERFX_GRASSFIELDPAGES_H
#define OSGSHADERFX_GRASSFIELDPAGES_H 1

#include <osg/Array>
#include <osg/BoundingBox>
#include <osg/BoundingSphere>
#include <osg/Geode>
#include <osg/Image>
#include <osg/Matrixd>
#include <osg/Node>
#include <osg/PagedLOD>
#include <osg/StateSet>
#include <osg/Vec2d>
#include <osg/Vec3d>

#include <osgDB/Options>

#include <OpenThreads/Mutex>

#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace osgUtil {
class CullVisitor;
}

namespace osgShaderFX {
namespace grass {

/// A density image's first channel copied at the build, read bilinearly between texel centres.
class DensityGrid
{
public:
    /// Why `image` cannot be a density image ("" when it can): no pixels, compressed, depth above 1, a side
    /// above 4096 texels.
    static std::string refusal(const osg::Image& image);
    /// The grid of `image` (empty for none).
    explicit DensityGrid(const osg::Image* image = nullptr);
    bool empty() const { return _values.empty(); }
    /// At (u, v) in [0, 1]^2 of the area, 0..1; 1 without an image.
    float at(double u, double v) const;
    /// The largest value (1 without an image).
    float maximum() const { return _maximum; }

private:
    std::vector<float> _values;
    int _s = 0, _t = 0;
    float _maximum = 1.0f;
};

/// A piece of the ground as loaded when a page was asked for: a Geode or Drawable and its matrix to the field.
struct GroundLeaf
{
    osg::ref_ptr<osg::Node> node;
    osg::Matrixd matrix;
};

/// Whether `node` holds a PagedLOD (a terrain whose tiles arrive later).
bool holdsPagedLOD(osg::Node& node);

/// The pieces of `ground` over [lo, hi] as loaded now: at each PagedLOD its finest child loaded (as an
/// intersection visitor takes it), so a ground whose tiles arrive later is read as far as it has arrived.
std::vector<GroundLeaf> groundUnder(osg::Node& ground, const osg::Vec2d& lo, const osg::Vec2d& hi);

/// Everything a page is made from, fixed when the field was built: the pager's threads read it, never the field.
struct PageSpec : public osg::Referenced
{
    unsigned int seed = 1;
    double pageSize = 32.0, tileSize = 8.0;
    osg::Vec2d lo, hi;         ///< the area
    float groundHeight = 0.0f; ///< without a ground node
    double density = 0.0;      ///< objects per m^2 where the grid is 1
    DensityGrid grid;
    bool randomRotation = true;
    osg::Vec2 widthRange, heightRange;
    osg::Vec4 scale;    ///< sfx_grassShape
    float reach = 0.0f; ///< what a blade reaches sideways
    float lodDistance = 0.0f;
    osg::ref_ptr<osg::Node> ground;
    float minNormalZ = 0.5f;              ///< cos(SlopeLimit)
    float zMin = 0.0f, zMax = 0.0f;       ///< where roots can be
    osg::ref_ptr<osg::Vec3Array> corners; ///< the template the pages' drawables share
    std::string name;                     ///< the file names' prefix, one per build
    /// The ground holds PagedLODs: a page is made from the pieces loaded when it was asked for (never from the
    /// live graph, which the pager changes between frames), and asked for again when pieces arrive under it.
    bool groundPaged = false;
    mutable OpenThreads::Mutex groundMutex;
    mutable std::map<std::string, std::vector<GroundLeaf>> groundPieces; ///< by file name

    /// Each page's build time (ms), the last 4096.
    mutable OpenThreads::Mutex statsMutex;
    mutable std::vector<double> buildMilliseconds;

    /// The pages' index range over the area.
    int firstX() const;
    int lastX() const;
    int firstY() const;
    int lastY() const;
    /// Page (ix, iy)'s square clipped to the area (empty when off it).
    bool pageRect(int ix, int iy, osg::Vec2d& lo, osg::Vec2d& hi) const;
};

/// Page (ix, iy)'s objects as (root, rotation angle), (width, height, 0, 0) pairs, in the page's order: on
/// `pieces` of the ground where given, else on the spec's ground. `missed`: the rays that met no ground at all.
void placePage(const PageSpec& spec, int ix, int iy, std::vector<osg::Vec4>& objects,
               const std::vector<GroundLeaf>* pieces = nullptr, unsigned int* missed = nullptr);

/// What the field hands its pages while culling them.
struct PageCull
{
    int unit = 1;                                              ///< the objects' texture unit
    const std::vector<osg::BoundingSphere>* reaches = nullptr; ///< the obstacles' reach spheres
    osg::StateSet* near = nullptr;                             ///< SFX_GRASS_NEAR, for a page one reaches
};

/// One page: its drawn tiles, its pick tiles and its objects' texture buffer.
class Page : public osg::Node
{
public:
    Page() = default;
    Page(const Page& copy, const osg::CopyOp& copyop = osg::CopyOp::SHALLOW_COPY);
    META_Node(osgShaderFX, Page);

    /// Built from `spec` (in whichever thread asks), on `pieces` of the ground where given.
    Page(const PageSpec& spec, int ix, int iy, const std::vector<GroundLeaf>* pieces = nullptr);
    /// The rays cast for it that met no ground (ground not yet loaded, or none there).
    unsigned int missed() const { return _missed; }

    unsigned int numObjects() const { return _objects.valid() ? unsigned(_objects->size()) : 0u; }
    const osg::Vec4uiArray* objects() const { return _objects.get(); }
    double bytes() const;

    void traverse(osg::NodeVisitor& nv) override;
    osg::BoundingSphere computeBound() const override;
    void resizeGLObjectBuffers(unsigned int maxSize) override;
    void releaseGLObjects(osg::State* state = nullptr) const override;

protected:
    ~Page() override = default;
    osg::StateSet* stateFor(int unit);

    osg::ref_ptr<osg::Vec4uiArray> _objects;
    osg::ref_ptr<osg::Group> _draw;
    osg::ref_ptr<osg::Geode> _pick;
    osg::ref_ptr<osg::StateAttribute> _buffer;
    osg::BoundingBox _box;
    unsigned int _missed = 0;
    OpenThreads::Mutex _mutex;
    std::map<int, osg::ref_ptr<osg::StateSet>> _unitStates;
};

/// The pages a paged field holds.
class PageSet
{
public:
    /// At most `budgetPages` pages, within `reach` m of the eye.
    PageSet(PageSpec* spec, unsigned int budgetPages, double reach);

    /// The pages to cull for an eye at `eye` (the field's coordinates) in frame `frame`: the nearest within the
    /// reach, at most the budget; new ones made (requested, or built now when `paging` is false: no pager),
    /// those no cull of this frame or the last wanted dropped.
    std::vector<osg::ref_ptr<osg::PagedLOD>> select(const osg::Vec3d& eye, unsigned int frame, bool paging);
    /// The pages built and held.
    std::vector<osg::ref_ptr<Page>> built() const;
    /// Their indices.
    std::vector<std::pair<int, int>> builtIndices() const;
    unsigned int numPages() const { return unsigned(_pages.size()); }
    unsigned int budget() const { return _budget; }
    double reach() const { return _reach; }
    const PageSpec& spec() const { return *_spec; }
    /// Every page held (for forwarding GL object calls).
    std::vector<osg::ref_ptr<osg::PagedLOD>> all() const;

private:
    struct Held
    {
        osg::ref_ptr<osg::PagedLOD> lod;
        unsigned int frame = 0;
        std::string fileName;
        std::vector<const osg::Node*> pieces; ///< the ground's pieces it was asked for on (a paged ground)
    };
    void release(Held& held);
    unsigned int _requests = 0;
    osg::ref_ptr<PageSpec> _spec;
    osg::ref_ptr<osgDB::Options> _options;
    unsigned int _budget;
    double _reach;
    std::map<std::pair<int, int>, Held> _pages;
};

/// Culls `pages` with `context` handed to each Page.
void cullPages(osgUtil::CullVisitor& cv, const std::vector<osg::ref_ptr<osg::PagedLOD>>& pages,
               const PageCull& context);

/// The bytes the budget counts for a page of `objects` objects.
double pageBytes(double objects);

} // namespace grass
} // namespace osgShaderFX

#endif
