/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 * GrassField, the node: its properties, the tiles and the render state built from them, traversal and
 * bounds. Placement, the wind, the record, the textures and the ground quad have files of their own. */
#include <osgShaderFX/GrassField.h>
#include <osgShaderFX/ShaderLoader.h>

#include "GrassFieldGround.h"
#include "GrassFieldPages.h"
#include "GrassFieldPick.h"
#include "GrassFieldRecord.h"
#include "GrassFieldTextures.h"
#include "GrassFieldTiles.h"
#include "kit/Cycles.h"
#include "kit/DrawState.h"
#include "kit/FileVersion.h"
#include "kit/FlattenGuard.h"
#include "kit/Fog.h"
#include "kit/GLObjects.h"
#include "kit/PopulatedArray.h"
#include "kit/PropertySetters.h"
#include "kit/Shadow.h"
#include "kit/StatePush.h"
#include "kit/Validation.h"

#include <osg/BlendFunc>
#include <osg/ComputeBoundsVisitor>
#include <osg/Depth>
#include <osg/Notify>
#include <osg/TextureBuffer>
#include <osg/Timer>
#include <osgUtil/CullVisitor>

#include <OpenThreads/ScopedLock>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>

namespace osgShaderFX {

namespace {

const char* const kOwner = "GrassField";
const unsigned int kMaxWaves = 8;
const unsigned int kObjectUnit = 1; // the objects' texture buffer's first choice; the blade texture is unit 0

using grass::kMaxDrawObjects;
using grass::kObjectBytes;

// The largest |coordinate| of the area and the ground height (m): beyond it a float cannot place a
// blade to better than 6 cm, and sums of coordinates and reaches start to lose the blades.
const float kMaxCoordinate = 1e6f;
// Waves: the shortest wavelength (m) and the largest frequency (Hz) and amplitude that stay meaningful
// in float (shorter or faster ones alias into noise; 2 pi / 1e-40 is infinite).
const float kMinWavelength = 1e-3f;
const float kMaxFrequency = 1e3f;
const float kMaxAmplitude = 1e3f;

void warn(const char* property, const std::string& what)
{
    detail::refuse(kOwner, property) << what << std::endl;
}

} // namespace

GrassField::GrassField()
    : _fog(new detail::FogStates), _shadow(new detail::ShadowStates), _flattenGuard(new detail::FlattenGuard(*this))
{
    Wave slow, quick;
    // Frequencies exact in float (dyadic), so whole numbers of cycles fit in round times.
    slow.amplitude = 0.35f, slow.frequency = 0.375f, slow.wavelength = 9.0f, slow.phase = 0.0f;
    quick.amplitude = 0.12f, quick.frequency = 1.25f, quick.wavelength = 2.5f, quick.phase = 1.0f;
    _waves = {slow, quick};
    updateTraversalNeed();
    detail::recordFileVersionOnWrite();
}

GrassField::GrassField(const GrassField& c, const osg::CopyOp& copyop)
    : osg::Node(c, copyop), _properties(c._properties), _groundNode(c._groundNode), _grassImage(c._grassImage),
      _waves(c._waves), _obstacles(c._obstacles), _trails(c._obstacles.size()), _fog(new detail::FogStates),
      _shadow(new detail::ShadowStates), _flattenGuard(new detail::FlattenGuard(*this))
{
    updateTraversalNeed();
}

GrassField::~GrassField() {}

// The value properties' setters, from GrassFieldProperties.h.
#define SFX_PROPERTY_CLASS GrassField
OSGSHADERFX_GRASSFIELD_PROPERTIES(SFX_DEFINE_PROPERTY_SETTER)
#undef SFX_PROPERTY_CLASS

void GrassField::propertyChanged(unsigned int rebuilds)
{
    if (rebuilds & detail::rebuilds::STATE) dirty();
    if (rebuilds & detail::rebuilds::TRAVERSAL) updateTraversalNeed();
}

void GrassField::dirty()
{
    _dirty = true;
    dirtyBound();
}

namespace {

bool withinCoordinates(const osg::Vec2& v)
{
    return detail::finite(v) && std::fabs(v.x()) <= kMaxCoordinate && std::fabs(v.y()) <= kMaxCoordinate;
}

std::string describe(const osg::Vec2& v)
{
    std::ostringstream text;
    text << "(" << v.x() << ", " << v.y() << ")";
    return text.str();
}

} // namespace

void GrassField::setAreaMin(const osg::Vec2& v)
{
    if (!withinCoordinates(v))
        return warn("AreaMin", describe(v) + " must be finite and within +-1e6 m; keeping the previous one");
    _properties.AreaMin = v;
    dirty();
}

void GrassField::setAreaMax(const osg::Vec2& v)
{
    if (!withinCoordinates(v))
        return warn("AreaMax", describe(v) + " must be finite and within +-1e6 m; keeping the previous one");
    _properties.AreaMax = v;
    dirty();
}

void GrassField::setGroundHeight(float z)
{
    if (!std::isfinite(z) || std::fabs(z) > kMaxCoordinate)
    {
        std::ostringstream text;
        text << z << " must be finite and within +-1e6 m; keeping the previous one";
        return warn("GroundHeight", text.str());
    }
    _properties.GroundHeight = z;
    dirty();
}

void GrassField::setGroundNode(osg::Node* node)
{
    // The ground's bound and rays would come back to the field: a cycle.
    if (node && detail::isAncestorOrSelf(node, this))
        return warn("GroundNode",
                    "'" + node->getName() + "' is the field itself or holds it; keeping the previous one");
    _groundNode = node;
    dirty();
}

void GrassField::setCount(unsigned int count)
{
    if (count > getMaxCount())
    {
        detail::refuse(kOwner, "Count") << count << " refused: the limit is " << getMaxCount() << " objects, and "
                                        << count << " would need " << (double(count) * kObjectBytes / (1024.0 * 1024.0))
                                        << " MiB for their data alone; keeping " << _properties.Count << std::endl;
        return;
    }
    _properties.Count = count;
    dirty();
}

namespace {

osg::Vec2 validRange(const char* property, const osg::Vec2& range, const osg::Vec2& previous, float maximum)
{
    if (!detail::finite(range) || range.x() < 0.0f || range.y() < range.x() || range.y() > maximum)
    {
        const float lo = std::isfinite(range.x()) ? std::clamp(range.x(), 0.0f, maximum) : previous.x();
        const float hi = std::isfinite(range.y()) ? std::clamp(range.y(), lo, maximum) : std::max(lo, previous.y());
        detail::refuse(kOwner, property) << "(" << range.x() << ", " << range.y()
                                         << ") must satisfy 0 <= min <= max <= " << maximum << "; using (" << lo << ", "
                                         << hi << ")" << std::endl;
        return osg::Vec2(lo, hi);
    }
    return range;
}

} // namespace

void GrassField::setWidthRange(const osg::Vec2& minMax)
{
    _properties.WidthRange = validRange("WidthRange", minMax, _properties.WidthRange, 100.0f);
    dirty();
}

void GrassField::setHeightRange(const osg::Vec2& minMax)
{
    _properties.HeightRange = validRange("HeightRange", minMax, _properties.HeightRange, 100.0f);
    dirty();
}

void GrassField::setGrassImage(osg::Image* image)
{
    const osg::ref_ptr<osg::Image> held(image); // a refused new image is freed
    if (image && !grass::usableImage(*image))
        return warn("GrassImage", "'" + image->getFileName() + "' has no pixels (" + std::to_string(image->s()) + "x" +
                                      std::to_string(image->t()) + ", data " + (image->data() ? "set" : "null") +
                                      "); keeping the previous one");
    _grassImage = image;
    dirty();
}

void GrassField::setWindDirection(const osg::Vec2& direction)
{
    if (!detail::finite(direction) || direction.length2() == 0.0f)
        return warn("WindDirection", "must be finite and non-zero; keeping the previous one");
    _properties.WindDirection = direction;
    dirty();
}

void GrassField::setWaves(const std::vector<Wave>& waves)
{
    std::vector<Wave> kept;
    for (std::size_t i = 0; i < waves.size(); ++i)
    {
        const Wave& w = waves[i];
        if (kept.size() == kMaxWaves)
        {
            warn("Waves", "holds at most 8 waves; the rest are ignored");
            break;
        }
        if (!std::isfinite(w.amplitude) || !std::isfinite(w.frequency) || !std::isfinite(w.wavelength) ||
            !std::isfinite(w.phase) || !(w.wavelength >= kMinWavelength) || !(w.frequency >= 0.0f) ||
            w.frequency > kMaxFrequency || std::fabs(w.amplitude) > kMaxAmplitude)
        {
            std::ostringstream text;
            text << "wave " << i << " (amplitude " << w.amplitude << ", frequency " << w.frequency << ", wavelength "
                 << w.wavelength << ", phase " << w.phase
                 << ") needs finite values, |amplitude| <= 1000, a wavelength of at least 0.001 m and a frequency "
                    "of 0..1000 Hz; ignored";
            warn("Waves", text.str());
            continue;
        }
        kept.push_back(w);
    }
    _waves = kept;
    dirty();
    updateTraversalNeed();
}

void GrassField::setTaylorOrder(int order)
{
    if (order < 1 || order > 15 || order % 2 == 0)
    {
        const int safe = std::clamp(order | 1, 1, 15);
        warn("TaylorOrder", std::to_string(order) + " must be odd, 1..15; using " + std::to_string(safe));
        order = safe;
    }
    _properties.TaylorOrder = order;
    dirty();
}

void GrassField::setFadeRange(const osg::Vec2& startEnd)
{
    if (!detail::finite(startEnd) || startEnd.x() < 0.0f || startEnd.y() < startEnd.x())
    {
        warn("FadeRange", "must satisfy 0 <= start <= end; fading switched off");
        _properties.FadeRange = osg::Vec2();
    }
    else
        _properties.FadeRange = startEnd;
    dirty();
}

void GrassField::updateTraversalNeed()
{
    // The wind's phases and the obstacles' paths change with every frame.
    const bool needs =
        _properties.Enabled && ((_properties.WindStrength > 0.0f && !_waves.empty()) || !_obstacles.empty());
    if (needs == _needsUpdate) return;
    _needsUpdate = needs;
    setNumChildrenRequiringUpdateTraversal(getNumChildrenRequiringUpdateTraversal() + (needs ? 1 : -1));
}

void GrassField::rebuild()
{
    const osg::Timer_t start = osg::Timer::instance()->tick();
    _dirty = false;
    _pages.reset();
    _pageState = _pageNear = nullptr;
    if (wantsPaging()) return rebuildPaged();
    // Placement is deterministic, so it runs twice instead of buffering: once
    // to count objects per tile, once to write each straight into its slot
    // (one 16-byte record per object is all that is ever allocated for it).
    // Rays cast onto a ground model are not repeated: those objects are kept.
    std::vector<osg::Vec4> grounded;
    auto forEachObject = [&](const std::function<void(const osg::Vec4&, const osg::Vec4&)>& f) {
        if (!_groundNode)
            place(f);
        else
            for (std::size_t i = 0; i + 1 < grounded.size(); i += 2) f(grounded[i], grounded[i + 1]);
    };
    if (_groundNode)
        place([&](const osg::Vec4& a, const osg::Vec4& b) {
            grounded.push_back(a);
            grounded.push_back(b);
        });

    float minX = std::numeric_limits<float>::max(), minY = minX, maxX = -minX, maxY = -minX;
    unsigned int n = 0;
    if (_groundNode)
    {
        forEachObject([&](const osg::Vec4& r, const osg::Vec4&) {
            minX = std::min(minX, r.x()), maxX = std::max(maxX, r.x());
            minY = std::min(minY, r.y()), maxY = std::max(maxY, r.y());
            ++n;
        });
    }
    else
    {
        minX = std::min(_properties.AreaMin.x(), _properties.AreaMax.x()),
        maxX = std::max(_properties.AreaMin.x(), _properties.AreaMax.x());
        minY = std::min(_properties.AreaMin.y(), _properties.AreaMax.y()),
        maxY = std::max(_properties.AreaMin.y(), _properties.AreaMax.y());
    }
    // The grid's cells are numbered in 64 bits (an area of 2e6 m in tiles of 0.5 m has 1.6e13); only the
    // cells that hold objects cost anything (grass::TileIndex), so memory and time follow the objects.
    // At most 2^30 cells a side (a ground model may be larger than any area), clamped in double before
    // any conversion: no empty extent or huge coordinate converts out of range.
    const double perTile = 1.0 / double(_properties.TileSize), maxCells = double(1 << 30);
    if (n == 0 && _groundNode) minX = maxX = minY = maxY = 0.0f; // nothing placed on the ground
    auto cellsAlong = [&](float lo, float hi) {
        return std::int64_t(std::clamp(std::ceil((double(hi) - lo) * perTile + 1e-6), 1.0, maxCells));
    };
    const std::int64_t tilesX = cellsAlong(minX, maxX), tilesY = cellsAlong(minY, maxY);
    auto cellOf = [&](const osg::Vec4& r) {
        const double cx = std::clamp((double(r.x()) - minX) * perTile, 0.0, double(tilesX - 1));
        const double cy = std::clamp((double(r.y()) - minY) * perTile, 0.0, double(tilesY - 1));
        return std::int64_t(cy) * tilesX + std::int64_t(cx);
    };
    n = 0;
    forEachObject([&](const osg::Vec4&, const osg::Vec4&) { ++n; });
    grass::TileIndex index(tilesX * tilesY, n);
    forEachObject([&](const osg::Vec4& r, const osg::Vec4&) { index.count(cellOf(r)); });
    const std::vector<unsigned int> tileStart = index.finishCounting();
    auto tileOf = [&](const osg::Vec4& r) { return index.tileOf(cellOf(r)); };
    _numObjects = n;
    // All objects in one array sorted by tile, one RGBA32UI texel each (the
    // root's three floats; the rotation's cosine, width and height quantised
    // in one word): 16 bytes per object, read by the vertex stage from a
    // texture buffer in one fetch. The rotation is in [0, pi), so its sine is
    // the cosine's complement; the tint is a hash of the index.
    const osg::Vec4 scale = grass::shapeScale(_properties.WidthRange, _properties.HeightRange);
    _objects = new osg::Vec4uiArray;
    detail::reservePopulated(*_objects, n);
    _objects->resize(n);
    unsigned int largestDraw = 0;
    for (std::size_t t = 0; t + 1 < tileStart.size(); ++t)
        largestDraw = std::max(largestDraw, std::min(kMaxDrawObjects, tileStart[t + 1] - tileStart[t]));
    {
        std::vector<unsigned int> cursor(tileStart.begin(), tileStart.end() - 1);
        osg::Vec4uiArray& objects = *_objects;
        const osg::Vec3 perStep(0.5f * float(grass::kCosineSteps), scale.y() > 0.0f ? 1.0f / scale.y() : 0.0f,
                                scale.w() > 0.0f ? 1.0f / scale.w() : 0.0f);
        forEachObject([&](const osg::Vec4& r, const osg::Vec4& size) {
            objects[cursor[tileOf(r)]++] =
                osg::Vec4ui(grass::floatBits(r.x()), grass::floatBits(r.y()), grass::floatBits(r.z()),
                            grass::encodeShape(std::cos(r.w()), size.x(), size.y(), scale, perStep));
        });
    }

    // The template, shared by the drawables: the largest one's objects.
    osg::ref_ptr<osg::Vec3Array> corners = grass::createTemplate(largestDraw);

    const float reach = bladeReach();

    osg::ref_ptr<osg::Group> content = new osg::Group;
    std::vector<std::int64_t> cells;
    for (unsigned int t = 0; t + 1 < tileStart.size(); ++t) cells.push_back(index.cellOfTile(t));
    grass::TileDrawables drawables =
        grass::buildTiles(_objects.get(), tileStart, cells, corners.get(), scale, reach, _properties.HeightRange.y(),
                          "GrassField tile ", _properties.LodDistance);
    osg::ref_ptr<osg::Group> tilesGeode = drawables.draw;
    osg::ref_ptr<osg::Geode> pickGeode = drawables.pick;
    _tiles = drawables.tiles;
    _tileLevels = drawables.levels;
    content->addChild(tilesGeode.get());

    osg::ref_ptr<osg::TextureBuffer> objectBuffer = new osg::TextureBuffer(_objects.get());
    objectBuffer->setInternalFormat(GL_RGBA32UI_EXT);
    // On a unit free above the field, chosen at each cull (objectStateFor()).
    _objectBuffer = objectBuffer;
    _objectStates.clear();
    // Shared state: program, texture, wind and look.
    addTileState(tilesGeode->getOrCreateStateSet());

    finishBuild(content.get(), pickGeode.get());
    OSG_INFO << "osgShaderFX::GrassField: built " << n << " objects in " << _tiles.size() << " tiles in "
             << osg::Timer::instance()->delta_m(start, osg::Timer::instance()->tick()) << " ms" << std::endl;
}

float GrassField::bladeReach() const
{
    const bool wind = _properties.WindStrength > 0.0f && !_waves.empty();
    float maxAmplitude = 0.0f;
    for (const Wave& w : _waves) maxAmplitude += std::fabs(w.amplitude);
    float maxSway = wind ? float(std::min(getMaxSway(), double(maxAmplitude * _properties.WindStrength))) : 0.0f;
    if (!_obstacles.empty()) maxSway = float(getMaxSway()); // a push bends a blade up to the clamp
    return _properties.HeightRange.y() * maxSway + 0.5f * _properties.WidthRange.y();
}

void GrassField::addTileState(osg::StateSet* ss)
{
    osg::ref_ptr<osg::Program> program = new osg::Program;
    program->setName("osgShaderFX::GrassField");
    program->addShader(loadShader(osg::Shader::VERTEX, "GrassField.vert").get());
    program->addShader(loadShaderFiles(osg::Shader::FRAGMENT, {"Fog.glsl", "Shadow.glsl", "GrassField.frag"}).get());
    ss->setAttributeAndModes(program.get());
    ss->addUniform(
        new osg::Uniform("sfx_grassShape", grass::shapeScale(_properties.WidthRange, _properties.HeightRange)));
    // Alpha tested, the blades keep their coverage in the far mipmap levels (plain box-filtered
    // levels average the alpha below the cut-off and distant grass vanishes).
    // The user's image, checked again here: its pixels may have gone since setGrassImage().
    const bool usable = _grassImage.valid() && grass::usableImage(*_grassImage);
    if (_grassImage.valid() && !usable)
        warn("GrassImage", "'" + _grassImage->getFileName() + "' has no pixels now; drawing the procedural blades");
    osg::ref_ptr<osg::Image> blades = usable ? _grassImage.get() : grass::createGrassImage().get();
    if (_properties.Transparency != SORTED_BLEND)
        if (osg::ref_ptr<osg::Image> covered = createCoverageMipmaps(*blades, _properties.AlphaCutoff))
            blades = covered;
    ss->setTextureAttribute(0, grass::createGrassTexture(blades.get(), false).get());
    ss->addUniform(new osg::Uniform("sfx_grassTexture", 0));
    // The uniforms of the table's rows (sfx_grassColorShift, sfx_grassAlphaCutoff).
    OSGSHADERFX_GRASSFIELD_PROPERTIES(SFX_ADD_PROPERTY_UNIFORM)
    ss->setMode(GL_CULL_FACE, osg::StateAttribute::OFF); // blades are seen from both sides
    ss->setDefine("SFX_GRASS_SINE", std::to_string(int(_properties.SineMethod)));
    if (_properties.SineMethod == TAYLOR)
        ss->setDefine("SFX_GRASS_TAYLOR_ORDER", std::to_string(_properties.TaylorOrder));
    if (_properties.ColorShift > 0.0f) ss->setDefine("SFX_GRASS_COLOR_SHIFT");
    if (_properties.LodDistance > 0.0f) ss->setDefine("SFX_GRASS_LOD");
    if (_properties.FadeRange.y() > 0.0f)
    {
        ss->setDefine("SFX_GRASS_FADE");
        if (_properties.Thinning) ss->setDefine("SFX_GRASS_THINNING");
        ss->addUniform(new osg::Uniform("sfx_grassFade", _properties.FadeRange));
    }
    if (_properties.Transparency == SORTED_BLEND)
    {
        // The thesis's look, but tiles (not objects) sorted, and depth tested against the scene.
        ss->setAttributeAndModes(new osg::BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA));
        ss->setAttributeAndModes(new osg::Depth(osg::Depth::LESS, 0.0, 1.0, false));
        ss->setRenderingHint(osg::StateSet::TRANSPARENT_BIN);
    }
    else
    {
        ss->setDefine("SFX_GRASS_ALPHA_TEST");
        if (_properties.Transparency == ALPHA_TO_COVERAGE)
            ss->setMode(GL_SAMPLE_ALPHA_TO_COVERAGE_ARB, osg::StateAttribute::ON);
    }
    _phases = nullptr;
    if (_properties.WindStrength > 0.0f && !_waves.empty())
    {
        ss->setDefine("SFX_GRASS_WIND");
        ss->setDefine("SFX_GRASS_WAVES", std::to_string(_waves.size()));
        osg::Vec2 direction = _properties.WindDirection;
        direction.normalize();
        ss->addUniform(new osg::Uniform("sfx_grassWind", osg::Vec3(direction, _properties.WindStrength)));
        _phases = new osg::Uniform(osg::Uniform::FLOAT_VEC4, "sfx_grassWaves", int(_waves.size()));
        _phases->setDataVariance(osg::Object::DYNAMIC);
        ss->setDataVariance(osg::Object::DYNAMIC);
        ss->addUniform(_phases.get());
        updateWind(_windTime);
    }

    // The obstacles and their paths, handed over at each update (GrassFieldYield.cpp).
    addObstacleState(*ss);
}

void GrassField::finishBuild(osg::Group* content, osg::Node* pickTiles)
{
    // The ground quad.
    const bool ground = _properties.GroundMode == GROUND_ON || (_properties.GroundMode == GROUND_AUTO && !_groundNode);
    osg::ref_ptr<osg::Group> pick = new osg::Group;
    if (ground)
    {
        osg::ref_ptr<osg::Geode> groundQuad =
            grass::createGround(_properties.AreaMin, _properties.AreaMax, _properties.GroundHeight);
        content->insertChild(0, groundQuad.get());
        pick->addChild(groundQuad.get());
    }
    if (pickTiles) pick->addChild(pickTiles);
    _content = content;
    _pick = pick;
}

void GrassField::build()
{
    // The rays onto a ground node that holds the field (a cycle made after setGroundNode) come back here.
    const detail::ReentryGuard guard(this);
    if (guard.reentered()) return;
    OpenThreads::ScopedLock<OpenThreads::Mutex> lock(_mutex);
    if (_dirty || !_content) rebuild();
}

unsigned int GrassField::getNumObjects()
{
    build();
    return _numObjects;
}

void GrassField::getObject(unsigned int i, osg::Vec4& rootRotation, osg::Vec4& size)
{
    build();
    if (i >= _numObjects || !_objects) return;
    float cosine, width, height;
    // Built from the current ranges: build() has just run.
    grass::decodeShape((*_objects)[i].w(), grass::shapeScale(_properties.WidthRange, _properties.HeightRange), cosine,
                       width, height);
    const osg::Vec3 root = objectRoot(i);
    rootRotation.set(root.x(), root.y(), root.z(), cosine);
    size.set(width, height, grass::objectTint(i), grass::rotationSine(cosine));
}

osg::Vec3 GrassField::objectRoot(unsigned int i) const
{
    const osg::Vec4ui& o = (*_objects)[i];
    return osg::Vec3(grass::bitsFloat(o.x()), grass::bitsFloat(o.y()), grass::bitsFloat(o.z()));
}

unsigned int GrassField::getNumTiles()
{
    build();
    return static_cast<unsigned int>(_tiles.size());
}

osg::Geometry* GrassField::getTileGeometry(unsigned int i)
{
    build();
    return i < _tiles.size() ? _tiles[i].get() : nullptr;
}

osg::StateAttribute* GrassField::getObjectBuffer()
{
    build();
    return _objectBuffer.get();
}

osg::BoundingSphere GrassField::computeBound() const
{
    // From the parameters alone, so no build is needed to cull the field.
    osg::BoundingBox box;
    const detail::ReentryGuard guard(this);
    if (guard.reentered())
    {
        detail::warnCycleOnce(_cycleReported, kOwner, getName(), "its bound is its rectangle there");
        const osg::Vec2 centre = (_properties.AreaMin + _properties.AreaMax) * 0.5f;
        return osg::BoundingSphere(osg::Vec3(centre, _properties.GroundHeight),
                                   (_properties.AreaMax - _properties.AreaMin).length() * 0.5f);
    }
    const float reach = _properties.HeightRange.y() * float(getMaxSway()) + _properties.WidthRange.y();
    if (_groundNode.valid())
    {
        // Objects stand where the ground is, within the area: the ground's box (its drawables', not its
        // bounding sphere, which is as tall as the ground is wide) clipped to the rectangle.
        osg::ComputeBoundsVisitor bounds;
        _groundNode->accept(bounds);
        osg::BoundingBox g = bounds.getBoundingBox();
        // A paged terrain whose tiles are not loaded yet: its bounding sphere (its PagedLODs' centres and radii).
        const osg::BoundingSphere sphere = _groundNode->getBound();
        if (!g.valid() && sphere.valid())
            g.set(sphere.center() - osg::Vec3(sphere.radius(), sphere.radius(), sphere.radius()),
                  sphere.center() + osg::Vec3(sphere.radius(), sphere.radius(), sphere.radius()));
        if (!g.valid()) return osg::BoundingSphere();
        const osg::Vec2 lo(std::min(_properties.AreaMin.x(), _properties.AreaMax.x()),
                           std::min(_properties.AreaMin.y(), _properties.AreaMax.y()));
        const osg::Vec2 hi(std::max(_properties.AreaMin.x(), _properties.AreaMax.x()),
                           std::max(_properties.AreaMin.y(), _properties.AreaMax.y()));
        box.expandBy(osg::Vec3(std::max(lo.x(), g.xMin()), std::max(lo.y(), g.yMin()), g.zMin()));
        box.expandBy(osg::Vec3(std::min(hi.x(), g.xMax()), std::min(hi.y(), g.yMax()), g.zMax()));
        box.expandBy(box.corner(7) + osg::Vec3(reach, reach, _properties.HeightRange.y()));
        box.expandBy(box.corner(0) - osg::Vec3(reach, reach, 0.0f));
    }
    else
    {
        box.expandBy(osg::Vec3(_properties.AreaMin, _properties.GroundHeight));
        box.expandBy(osg::Vec3(_properties.AreaMax, _properties.GroundHeight));
        box.expandBy(box.corner(7) + osg::Vec3(reach, reach, _properties.HeightRange.y()));
        box.expandBy(box.corner(0) - osg::Vec3(reach, reach, 0.0f));
    }
    return osg::BoundingSphere(box);
}

void GrassField::traverse(osg::NodeVisitor& nv)
{
    _flattenGuard->apply(nv);
    if (!_properties.Enabled) return;
    const detail::ReentryGuard guard(this);
    if (guard.reentered()) return detail::warnCycleOnce(_cycleReported, kOwner, getName(), "not traversed again there");
    if (nv.getVisitorType() == osg::NodeVisitor::INTERSECTION_VISITOR)
    {
        // The blades where they stand, built now if no frame was drawn yet; never the template.
        // A paged field's: the pages built now.
        osg::ref_ptr<osg::Group> pick;
        std::vector<osg::ref_ptr<grass::Page>> pages;
        {
            OpenThreads::ScopedLock<OpenThreads::Mutex> lock(_mutex);
            if (_dirty || !_content) rebuild();
            pick = _pick;
            if (_pages) pages = _pages->built();
        }
        if (pick.valid()) pick->accept(nv);
        for (const auto& page : pages) page->accept(nv);
        return;
    }
    if (nv.getVisitorType() == osg::NodeVisitor::UPDATE_VISITOR && _needsUpdate && nv.getFrameStamp())
    {
        // Not a reason to build: the cull does that, with the phases of this time.
        OpenThreads::ScopedLock<OpenThreads::Mutex> lock(_mutex);
        _windTime = nv.getFrameStamp()->getSimulationTime();
        updateWind(_windTime);
        updateObstacles(_windTime);
    }
    osg::ref_ptr<osg::Group> content;
    osg::ref_ptr<osg::StateSet> objects, fog, shadow, pageState;
    std::vector<osg::ref_ptr<osg::PagedLOD>> pages;
    std::vector<osg::BoundingSphere> reaches;
    grass::PageCull paged;
    // Built for the cull only (or build(), or an intersection above): a converter's or optimiser's visitor,
    // or a bound asked for, never pays for a million blades.
    osgUtil::CullVisitor* cv = nv.asCullVisitor();
    osg::StateSet* clip = nullptr;
    if (cv)
    {
        const detail::DrawState above = detail::currentDrawState(*cv, nullptr);
        clip = detail::clipStateFor(above);
        OpenThreads::ScopedLock<OpenThreads::Mutex> lock(_mutex);
        if (_dirty || !_content) rebuild();
        content = _content;
        if (_pages)
        {
            // The pages near this eye; the pager builds those missing (none without a pager: built here).
            paged.unit = objectUnitFor(above.textureUnits);
            if (paged.unit < 0) return;
            const osg::FrameStamp* stamp = cv->getFrameStamp();
            pages = _pages->select(cv->getEyeLocal(), stamp ? stamp->getFrameNumber() : 0u,
                                   cv->getDatabaseRequestHandler() != nullptr);
            pageState = _pageState;
            reaches = _reaches;
            paged.reaches = &reaches;
            paged.near = _pageNear.get();
        }
        else
            objects = objectStateFor(above.textureUnits);
        if (!objects && !_pages) return;
        fog = _fog->stateFor(above, detail::usesAliasing(*cv));
        shadow = _shadow->stateFor(above, detail::usesAliasing(*cv));
    }
    else
    {
        OpenThreads::ScopedLock<OpenThreads::Mutex> lock(_mutex);
        content = _content;
    }
    if (!content.valid()) return;
    if (!cv) return content->accept(nv);
    detail::ScopedStatePush push(*cv);
    push.push(objects.get());
    push.push(fog.get());
    push.push(shadow.get());
    push.push(clip);
    content->accept(nv);
    if (pages.empty()) return;
    push.push(pageState.get());
    grass::cullPages(*cv, pages, paged);
}

int GrassField::objectUnitFor(const detail::TextureUnitUse& used)
{
    std::vector<int> units;
    if (!detail::allocateTextureUnits(used, kObjectUnit, 1, units))
    {
        if (!_unitsRefused)
            warn("its objects' texture buffer",
                 "every texture unit from 1 up is taken: " + used.describe(1) + "; the field is not drawn");
        _unitsRefused = true;
        return -1;
    }
    return units[0];
}

osg::StateSet* GrassField::objectStateFor(const detail::TextureUnitUse& used)
{
    const int unit = objectUnitFor(used);
    if (unit < 0) return nullptr;
    osg::ref_ptr<osg::StateSet>& ss = _objectStates[unit];
    if (!ss) ss = grass::objectState(unit, _objectBuffer.get(), "osgShaderFX::GrassField objects");
    return ss.get();
}

detail::GLObjectList GrassField::glObjects() const
{
    OpenThreads::ScopedLock<OpenThreads::Mutex> lock(_mutex);
    detail::GLObjectList list = detail::glObjectList(_content.get(), _pick.get(), _pageState.get());
    for (const auto& s : _objectStates) detail::addGLObject(list, s.second.get());
    if (_pages)
        for (const auto& lod : _pages->all()) detail::addGLObject(list, lod.get());
    return list;
}

SFX_FORWARD_GL_OBJECTS(GrassField, osg::Node)

} // namespace osgShaderFX
