/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 * A paged GrassField's pages: each made from (seed, page index) alone, requested through osgDB::DatabasePager
 * (a ReadFileCallback in the PagedLODs' options builds them in the pager's threads), kept nearest first within
 * the budget, let go when no cull wants them. */
#include "GrassFieldPages.h"
#include "GrassFieldRecord.h"
#include "GrassFieldTiles.h"

#include "kit/StatePush.h"
#include "kit/Validation.h"

#include <osgShaderFX/GrassField.h>

#include <osg/ComputeBoundsVisitor>
#include <osg/Notify>
#include <osg/TextureBuffer>
#include <osg/Timer>
#include <osg/Uniform>
#include <osgDB/Callbacks>
#include <osgUtil/CullVisitor>

#include <OpenThreads/ScopedLock>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <limits>

namespace osgShaderFX {
namespace grass {

namespace {

// The budget's count: a blade's record and the driver's copy of it, and what a page costs besides.
const double kBytesPerBlade = 32.0, kBytesPerPage = 16384.0;
const int kDefaultUnit = 1;
const unsigned int kMaxPages = 4096;

thread_local const PageCull* t_context = nullptr;

} // namespace

double pageBytes(double objects)
{
    return objects * kBytesPerBlade + kBytesPerPage;
}

// --- Page ------------------------------------------------------------------

Page::Page(const Page& copy, const osg::CopyOp& copyop)
    : osg::Node(copy, copyop), _objects(copy._objects), _draw(copy._draw), _pick(copy._pick), _buffer(copy._buffer),
      _box(copy._box)
{}

Page::Page(const PageSpec& spec, int ix, int iy, const std::vector<GroundLeaf>* pieces)
{
    setName("GrassField page " + std::to_string(ix) + " " + std::to_string(iy));
    std::vector<osg::Vec4> placed;
    placePage(spec, ix, iy, placed, pieces, &_missed);
    const unsigned int n = unsigned(placed.size() / 2);
    // Sorted by tile of the page's own grid (counting sort: placement order within each tile), at most 256
    // tiles a side (a page of 4096 m in tiles of 0.5 m would count 67 million cells).
    const double tile = std::clamp(spec.tileSize, spec.pageSize / 256.0, spec.pageSize);
    const int side = std::max(1, int(std::ceil(spec.pageSize / tile - 1e-9)));
    const double x0 = ix * spec.pageSize, y0 = iy * spec.pageSize;
    auto cellOf = [&](const osg::Vec4& r) {
        const int cx = std::clamp(int((r.x() - x0) / tile), 0, side - 1);
        const int cy = std::clamp(int((r.y() - y0) / tile), 0, side - 1);
        return cy * side + cx;
    };
    std::vector<unsigned int> counts(std::size_t(side) * std::size_t(side), 0);
    for (unsigned int i = 0; i < n; ++i) ++counts[std::size_t(cellOf(placed[2 * i]))];
    std::vector<unsigned int> start(1, 0), cursor;
    std::vector<std::int64_t> cells;
    std::vector<int> tileOfCell(counts.size(), -1);
    for (std::size_t c = 0; c < counts.size(); ++c)
    {
        if (counts[c] == 0) continue;
        tileOfCell[c] = int(cells.size());
        cells.push_back(std::int64_t(c));
        cursor.push_back(start.back());
        start.push_back(start.back() + counts[c]);
    }
    _objects = new osg::Vec4uiArray(n);
    const osg::Vec3 perStep(0.5f * float(kCosineSteps), spec.scale.y() > 0.0f ? 1.0f / spec.scale.y() : 0.0f,
                            spec.scale.w() > 0.0f ? 1.0f / spec.scale.w() : 0.0f);
    for (unsigned int i = 0; i < n; ++i)
    {
        const osg::Vec4& r = placed[2 * i];
        const osg::Vec4& size = placed[2 * i + 1];
        (*_objects)[cursor[std::size_t(tileOfCell[std::size_t(cellOf(r))])]++] =
            osg::Vec4ui(floatBits(r.x()), floatBits(r.y()), floatBits(r.z()),
                        encodeShape(std::cos(r.w()), size.x(), size.y(), spec.scale, perStep));
    }
    TileDrawables drawables = buildTiles(_objects.get(), start, cells, spec.corners.get(), spec.scale, spec.reach,
                                         spec.heightRange.y(), getName() + " tile ", spec.lodDistance);
    _draw = drawables.draw;
    _pick = drawables.pick;
    for (const auto& t : drawables.tiles) _box.expandBy(t->getBoundingBox());
    osg::ref_ptr<osg::TextureBuffer> buffer = new osg::TextureBuffer(_objects.get());
    buffer->setInternalFormat(GL_RGBA32UI_EXT);
    _buffer = buffer;
    // Its own state on the unit the field usually gets, so the pager's compile sees the buffer; another unit's
    // state is pushed over it at the cull.
    setStateSet(stateFor(kDefaultUnit));
}

double Page::bytes() const
{
    return pageBytes(numObjects());
}

osg::StateSet* Page::stateFor(int unit)
{
    OpenThreads::ScopedLock<OpenThreads::Mutex> lock(_mutex);
    osg::ref_ptr<osg::StateSet>& ss = _unitStates[unit];
    if (!ss) ss = objectState(unit, _buffer.get(), "osgShaderFX::GrassField page objects");
    return ss.get();
}

void Page::traverse(osg::NodeVisitor& nv)
{
    if (nv.getVisitorType() == osg::NodeVisitor::INTERSECTION_VISITOR)
    {
        if (_pick) _pick->accept(nv);
        return;
    }
    osgUtil::CullVisitor* cv = nv.asCullVisitor();
    if (!cv)
    {
        if (_draw) _draw->accept(nv); // the pager's compile and other visitors see the drawables
        return;
    }
    const PageCull* context = t_context;
    if (!context || !_draw) return; // culled only through the field
    detail::ScopedStatePush push(*cv);
    if (context->unit != kDefaultUnit) push.push(stateFor(context->unit));
    bool near = false;
    if (context->reaches)
        for (const osg::BoundingSphere& r : *context->reaches)
        {
            const osg::Vec3 c = r.center();
            const osg::Vec3 closest(std::clamp(c.x(), _box.xMin(), _box.xMax()),
                                    std::clamp(c.y(), _box.yMin(), _box.yMax()),
                                    std::clamp(c.z(), _box.zMin(), _box.zMax()));
            near = near || (closest - c).length2() <= r.radius() * r.radius();
        }
    if (near) push.push(context->near);
    _draw->accept(nv);
}

osg::BoundingSphere Page::computeBound() const
{
    return _box.valid() ? osg::BoundingSphere(_box) : osg::BoundingSphere();
}

void Page::resizeGLObjectBuffers(unsigned int maxSize)
{
    osg::Node::resizeGLObjectBuffers(maxSize);
    if (_draw) _draw->resizeGLObjectBuffers(maxSize);
    if (_pick) _pick->resizeGLObjectBuffers(maxSize);
    OpenThreads::ScopedLock<OpenThreads::Mutex> lock(_mutex);
    for (auto& s : _unitStates) s.second->resizeGLObjectBuffers(maxSize);
}

void Page::releaseGLObjects(osg::State* state) const
{
    osg::Node::releaseGLObjects(state);
    if (_draw) _draw->releaseGLObjects(state);
    if (_pick) _pick->releaseGLObjects(state);
    OpenThreads::ScopedLock<OpenThreads::Mutex> lock(const_cast<Page*>(this)->_mutex);
    for (const auto& s : _unitStates) s.second->releaseGLObjects(state);
}

// --- the pager's side ------------------------------------------------------

namespace {

// Builds the page a PagedLOD's file name names ("<spec name> ix iy request"), in the pager's thread.
class PageReader : public osgDB::ReadFileCallback
{
public:
    explicit PageReader(PageSpec* spec) : _spec(spec) {}

    osgDB::ReaderWriter::ReadResult readNode(const std::string& fileName, const osgDB::Options* options) override
    {
        int ix = 0, iy = 0;
        const std::string& prefix = _spec->name;
        if (fileName.compare(0, prefix.size(), prefix) != 0 ||
            std::sscanf(fileName.c_str() + prefix.size(), " %d %d", &ix, &iy) != 2)
            return osgDB::ReadFileCallback::readNode(fileName, options);
        const osg::Timer_t start = osg::Timer::instance()->tick();
        std::vector<GroundLeaf> pieces;
        bool onPieces = false;
        if (_spec->groundPaged)
        {
            OpenThreads::ScopedLock<OpenThreads::Mutex> lock(_spec->groundMutex);
            auto found = _spec->groundPieces.find(fileName);
            onPieces = found != _spec->groundPieces.end();
            if (onPieces) pieces = found->second;
        }
        osg::ref_ptr<Page> page = new Page(*_spec, ix, iy, onPieces ? &pieces : nullptr);
        const double ms = osg::Timer::instance()->delta_m(start, osg::Timer::instance()->tick());
        {
            OpenThreads::ScopedLock<OpenThreads::Mutex> lock(_spec->statsMutex);
            std::vector<double>& times = _spec->buildMilliseconds;
            if (times.size() >= 4096) times.erase(times.begin(), times.begin() + 2048);
            times.push_back(ms);
        }
        return osgDB::ReaderWriter::ReadResult(page.get());
    }

protected:
    ~PageReader() override = default;

private:
    osg::ref_ptr<PageSpec> _spec;
};

} // namespace

PageSet::PageSet(PageSpec* spec, unsigned int budgetPages, double reach)
    : _spec(spec), _options(new osgDB::Options), _budget(budgetPages), _reach(reach)
{
    _options->setReadFileCallback(new PageReader(spec));
    _options->setObjectCacheHint(osgDB::Options::CACHE_NONE);
}

std::vector<osg::ref_ptr<osg::PagedLOD>> PageSet::select(const osg::Vec3d& eye, unsigned int frame, bool paging)
{
    std::vector<osg::ref_ptr<osg::PagedLOD>> wanted;
    const PageSpec& spec = *_spec;
    const double s = spec.pageSize, keep = _reach * 1.1; // a page held stays a little further: no flicker
    const double top = spec.zMax + spec.heightRange.y();
    std::vector<std::pair<double, std::pair<int, int>>> near;
    if (_budget > 0 && std::isfinite(eye.x()) && std::isfinite(eye.y()) && std::isfinite(eye.z()))
    {
        const double clampX0 = std::max(double(spec.firstX()), std::floor((eye.x() - keep) / s));
        const double clampX1 = std::min(double(spec.lastX()), std::floor((eye.x() + keep) / s));
        const double clampY0 = std::max(double(spec.firstY()), std::floor((eye.y() - keep) / s));
        const double clampY1 = std::min(double(spec.lastY()), std::floor((eye.y() + keep) / s));
        const double dz = std::max({spec.zMin - eye.z(), 0.0, eye.z() - top});
        for (double iy = clampY0; iy <= clampY1; ++iy)
            for (double ix = clampX0; ix <= clampX1; ++ix)
            {
                osg::Vec2d a, b;
                if (!spec.pageRect(int(ix), int(iy), a, b)) continue;
                const double dx = std::max({a.x() - eye.x(), 0.0, eye.x() - b.x()});
                const double dy = std::max({a.y() - eye.y(), 0.0, eye.y() - b.y()});
                const double d = std::sqrt(dx * dx + dy * dy + dz * dz);
                const std::pair<int, int> key{int(ix), int(iy)};
                if (d <= _reach || (d <= keep && _pages.count(key))) near.push_back({d, key});
            }
    }
    if (near.size() > _budget)
    {
        std::nth_element(near.begin(), near.begin() + _budget, near.end());
        near.resize(_budget);
    }
    std::sort(near.begin(), near.end()); // nearest first: the pager's priority follows too
    const double halfDiagonal = s * 0.7072, height = top - spec.zMin;
    const float range = float(4.0 * (keep + halfDiagonal + height) + 1.0);
    for (const auto& n : near)
    {
        Held& held = _pages[n.second];
        held.frame = frame;
        const int ix = n.second.first, iy = n.second.second;
        osg::Vec2d a, b;
        spec.pageRect(ix, iy, a, b);
        // On a paged ground a page built where rays met no ground is asked for again once other pieces of the
        // ground are loaded under it: blades appear when their ground does.
        if (held.lod && spec.groundPaged && held.lod->getNumChildren() > 0)
        {
            const Page* page = dynamic_cast<const Page*>(held.lod->getChild(0));
            if (page && page->missed() > 0)
            {
                std::vector<const osg::Node*> now;
                for (const GroundLeaf& piece : groundUnder(*spec.ground, a, b)) now.push_back(piece.node.get());
                if (now != held.pieces) release(held);
            }
        }
        if (!held.lod)
        {
            osg::ref_ptr<osg::PagedLOD> lod = new osg::PagedLOD;
            lod->setName("GrassField page " + std::to_string(ix) + " " + std::to_string(iy));
            lod->setCenterMode(osg::LOD::USER_DEFINED_CENTER);
            lod->setCenter(osg::Vec3((a.x() + b.x()) * 0.5, (a.y() + b.y()) * 0.5, (spec.zMin + top) * 0.5));
            lod->setRadius(float(halfDiagonal + spec.reach + height));
            held.fileName =
                spec.name + " " + std::to_string(ix) + " " + std::to_string(iy) + " " + std::to_string(++_requests);
            lod->setFileName(0, held.fileName);
            if (spec.groundPaged)
            {
                // The ground as loaded now, for the pager's thread: the live graph changes between frames.
                std::vector<GroundLeaf> pieces = groundUnder(*spec.ground, a, b);
                held.pieces.clear();
                for (const GroundLeaf& piece : pieces) held.pieces.push_back(piece.node.get());
                OpenThreads::ScopedLock<OpenThreads::Mutex> lock(spec.groundMutex);
                spec.groundPieces[held.fileName] = pieces;
            }
            lod->setRange(0, 0.0f, range);
            lod->setDatabaseOptions(_options.get());
            held.lod = lod;
        }
        // No pager to ask (a SceneView of one's own): built here, in the cull.
        if (!paging && held.lod->getNumChildren() == 0)
        {
            std::vector<GroundLeaf> pieces;
            if (spec.groundPaged) pieces = groundUnder(*spec.ground, a, b);
            held.lod->addChild(new Page(spec, ix, iy, spec.groundPaged ? &pieces : nullptr));
        }
        wanted.push_back(held.lod);
    }
    // Pages no cull of this frame or the last wanted go, with their blades (a request in flight is dropped
    // by the pager when it finds its PagedLOD gone); last frame's too while more are held than the budget
    // (the pages another view wanted this frame stay: the budget holds per view).
    const bool over = _pages.size() > _budget;
    for (auto it = _pages.begin(); it != _pages.end();)
    {
        const unsigned int age = frame - it->second.frame; // a frame number run back: all go
        if (age >= 2 || (over && age != 0))
        {
            release(it->second);
            it = _pages.erase(it);
        }
        else
            ++it;
    }
    return wanted;
}

void PageSet::release(Held& held)
{
    if (!held.fileName.empty())
    {
        OpenThreads::ScopedLock<OpenThreads::Mutex> lock(_spec->groundMutex);
        _spec->groundPieces.erase(held.fileName);
    }
    held.lod = nullptr;
    held.fileName.clear();
    held.pieces.clear();
}

std::vector<osg::ref_ptr<Page>> PageSet::built() const
{
    std::vector<osg::ref_ptr<Page>> pages;
    for (const auto& p : _pages)
        if (p.second.lod && p.second.lod->getNumChildren() > 0)
            if (Page* page = dynamic_cast<Page*>(p.second.lod->getChild(0))) pages.push_back(page);
    return pages;
}

std::vector<std::pair<int, int>> PageSet::builtIndices() const
{
    std::vector<std::pair<int, int>> indices;
    for (const auto& p : _pages)
        if (p.second.lod && p.second.lod->getNumChildren() > 0) indices.push_back(p.first);
    return indices;
}

std::vector<osg::ref_ptr<osg::PagedLOD>> PageSet::all() const
{
    std::vector<osg::ref_ptr<osg::PagedLOD>> lods;
    for (const auto& p : _pages) lods.push_back(p.second.lod);
    return lods;
}

void cullPages(osgUtil::CullVisitor& cv, const std::vector<osg::ref_ptr<osg::PagedLOD>>& pages, const PageCull& context)
{
    const PageCull* previous = t_context;
    t_context = &context;
    for (const auto& lod : pages) lod->accept(cv);
    t_context = previous;
}

// --- GrassField's paged build ------------------------------------------------

namespace {

const char* const kOwner = "GrassField";
std::atomic<unsigned int> s_builds{0}; // each build's pages have their own file names

} // namespace

} // namespace grass

bool GrassField::wantsPaging() const
{
    if (_properties.Paging != PAGING_AUTO) return _properties.Paging == PAGING_ON;
    if (_properties.Density <= 0.0f) return false; // a count is a whole field
    const osg::Vec2 extent = _properties.AreaMax - _properties.AreaMin;
    const double objects = double(_properties.Density) * std::fabs(double(extent.x()) * extent.y());
    return objects > getMaxCount() || grass::pageBytes(objects) > _properties.MemoryBudget * 1048576.0;
}

void GrassField::rebuildPaged()
{
    _tiles.clear();
    _objects = nullptr;
    _numObjects = 0;
    _objectBuffer = nullptr;
    _objectStates.clear();
    osg::ref_ptr<grass::PageSpec> spec = new grass::PageSpec;
    const osg::Vec2 a = _properties.AreaMin, b = _properties.AreaMax;
    spec->lo.set(std::min(a.x(), b.x()), std::min(a.y(), b.y()));
    spec->hi.set(std::max(a.x(), b.x()), std::max(a.y(), b.y()));
    const osg::Vec2d size = spec->hi - spec->lo;
    const double area = size.x() * size.y();
    spec->seed = _properties.Seed;
    spec->pageSize = _properties.PageSize;
    spec->tileSize = _properties.TileSize;
    spec->groundHeight = _properties.GroundHeight;
    spec->density =
        _properties.Density > 0.0f ? double(_properties.Density) : (area > 0.0 ? _properties.Count / area : 0.0);
    if (_densityImage.valid())
    {
        const std::string why = grass::DensityGrid::refusal(*_densityImage);
        if (!why.empty())
            detail::refuse(grass::kOwner, "DensityImage") << "'" << _densityImage->getFileName() << "' " << why
                                                          << " now; the density is the same everywhere" << std::endl;
        else
            spec->grid = grass::DensityGrid(_densityImage.get());
    }
    spec->randomRotation = _properties.RandomRotation;
    spec->widthRange = _properties.WidthRange;
    spec->heightRange = _properties.HeightRange;
    spec->scale = grass::shapeScale(_properties.WidthRange, _properties.HeightRange);
    spec->reach = bladeReach();
    spec->lodDistance = _properties.LodDistance;
    spec->zMin = spec->zMax = _properties.GroundHeight;
    if (_groundNode.valid())
    {
        osg::ComputeBoundsVisitor bounds;
        _groundNode->accept(bounds);
        const osg::BoundingBox& g = bounds.getBoundingBox();
        spec->ground = _groundNode;
        spec->minNormalZ = float(std::cos(osg::DegreesToRadians(double(_properties.SlopeLimit))));
        if (g.valid()) spec->zMin = g.zMin(), spec->zMax = g.zMax();
        spec->groundPaged = grass::holdsPagedLOD(*_groundNode);
        // Tiles not loaded yet may stand higher or lower than those loaded: the rays span the ground's sphere
        // (a paged terrain's PagedLODs give theirs) too.
        const osg::BoundingSphere sphere = _groundNode->getBound();
        if (spec->groundPaged && sphere.valid())
        {
            const float low = sphere.center().z() - sphere.radius(), high = sphere.center().z() + sphere.radius();
            spec->zMin = g.valid() ? std::min(spec->zMin, low) : low;
            spec->zMax = g.valid() ? std::max(spec->zMax, high) : high;
        }
    }
    spec->corners = grass::createTemplate(grass::kMaxDrawObjects);
    spec->corners->setVertexBufferObject(new osg::VertexBufferObject); // set here, not by the pager's threads
    spec->name = "osgShaderFX-grass-page-" + std::to_string(++grass::s_builds);

    // The budget: pages of the densest kind (a whole page at the grid's largest density).
    const double s = _properties.PageSize;
    const double fullPage = spec->density * spec->grid.maximum() * std::min(s, size.x()) * std::min(s, size.y());
    const double budget = double(_properties.MemoryBudget) * 1048576.0;
    // At most 4096 pages whatever the budget (each is a PagedLOD culled every frame); none for a field of no blades.
    const unsigned int pages =
        fullPage > 0.0 ? unsigned(std::min(double(grass::kMaxPages), std::floor(budget / grass::pageBytes(fullPage))))
                       : 0u;
    if (pages == 0 && fullPage > 0.0)
        detail::refuse(grass::kOwner, "MemoryBudget")
            << _properties.MemoryBudget << " MiB holds no page of " << fullPage << " blades ("
            << grass::pageBytes(fullPage) / 1048576.0
            << " MiB); no blades are drawn: raise it, or lower PageSize or Density" << std::endl;
    const double budgetReach = s * std::sqrt(pages / osg::PI);
    double reach = _properties.PageRange > 0.0f ? double(_properties.PageRange) : budgetReach;
    if (_properties.PageRange > 0.0f && _properties.PageRange > budgetReach + s)
    {
        detail::refuse(grass::kOwner, "PageRange")
            << _properties.PageRange << " m needs about " << unsigned(osg::PI * reach * reach / (s * s))
            << " pages; MemoryBudget " << _properties.MemoryBudget << " MiB holds " << pages << ": the nearest "
            << pages << " are built (about " << budgetReach << " m)" << std::endl;
        reach = budgetReach + s;
    }
    if (_properties.FadeRange.y() > 0.0f) reach = std::min(reach, double(_properties.FadeRange.y()));
    _pages.reset(new grass::PageSet(spec.get(), pages, reach));

    _pageState = new osg::StateSet;
    _pageState->setName("osgShaderFX::GrassField pages");
    addTileState(_pageState.get());
    if (!_obstacles.empty())
    {
        _pageNear = new osg::StateSet;
        _pageNear->setDefine("SFX_GRASS_NEAR");
    }
    osg::ref_ptr<osg::Group> content = new osg::Group;
    finishBuild(content.get(), nullptr);
    OSG_INFO << "osgShaderFX::GrassField: paged, " << pages << " pages of up to " << fullPage << " blades within "
             << reach << " m" << std::endl;
}

bool GrassField::isPaged()
{
    build();
    return _pages != nullptr;
}

unsigned int GrassField::getNumPages()
{
    build();
    OpenThreads::ScopedLock<OpenThreads::Mutex> lock(_mutex);
    return _pages ? _pages->numPages() : 0u;
}

unsigned int GrassField::getNumPagesBuilt()
{
    build();
    OpenThreads::ScopedLock<OpenThreads::Mutex> lock(_mutex);
    return _pages ? unsigned(_pages->built().size()) : 0u;
}

unsigned int GrassField::getPageBudget()
{
    build();
    return _pages ? _pages->budget() : 0u;
}

double GrassField::getPagedBytes()
{
    build();
    OpenThreads::ScopedLock<OpenThreads::Mutex> lock(_mutex);
    double bytes = 0.0;
    if (_pages)
        for (const auto& page : _pages->built()) bytes += page->bytes();
    return bytes;
}

double GrassField::getPageReach()
{
    build();
    return _pages ? _pages->reach() : 0.0;
}

void GrassField::getPagesBuilt(std::vector<std::pair<int, int>>& pages)
{
    build();
    pages.clear();
    OpenThreads::ScopedLock<OpenThreads::Mutex> lock(_mutex);
    if (_pages) pages = _pages->builtIndices();
}

void GrassField::getPageBuildTimes(std::vector<double>& milliseconds)
{
    build();
    milliseconds.clear();
    if (!_pages) return;
    OpenThreads::ScopedLock<OpenThreads::Mutex> lock(_pages->spec().statsMutex);
    milliseconds = _pages->spec().buildMilliseconds;
}

void GrassField::getPageObjects(int ix, int iy, std::vector<osg::Vec4>& rootRotation, std::vector<osg::Vec4>& size)
{
    build();
    rootRotation.clear();
    size.clear();
    if (!_pages) return;
    const grass::PageSpec& spec = _pages->spec();
    osg::ref_ptr<grass::Page> page = new grass::Page(spec, ix, iy);
    const osg::Vec4uiArray* objects = page->objects();
    for (unsigned int i = 0; i < page->numObjects(); ++i)
    {
        const osg::Vec4ui& o = (*objects)[i];
        float cosine, width, height;
        grass::decodeShape(o.w(), spec.scale, cosine, width, height);
        rootRotation.push_back(
            osg::Vec4(grass::bitsFloat(o.x()), grass::bitsFloat(o.y()), grass::bitsFloat(o.z()), cosine));
        size.push_back(osg::Vec4(width, height, grass::objectTint(i), grass::rotationSine(cosine)));
    }
}

void GrassField::setDensityImage(osg::Image* image)
{
    const osg::ref_ptr<osg::Image> held(image); // a refused new image is freed
    if (image)
    {
        const std::string why = grass::DensityGrid::refusal(*image);
        if (!why.empty())
        {
            detail::refuse(grass::kOwner, "DensityImage")
                << "'" << image->getFileName() << "' " << why << "; keeping the previous one" << std::endl;
            return;
        }
    }
    _densityImage = image;
    dirty();
}

} // namespace osgShaderFX
