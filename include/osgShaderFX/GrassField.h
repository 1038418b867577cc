/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE). */
#ifndef OSGSHADERFX_GRASSFIELD_H
#define OSGSHADERFX_GRASSFIELD_H 1

#include <osgShaderFX/Export.h>
#include <osgShaderFX/GrassFieldProperties.h>

#include <osg/BoundingSphere>
#include <osg/Geode>
#include <osg/Geometry>
#include <osg/Image>
#include <osg/Node>
#include <osg/Uniform>
#include <osg/Vec2>
#include <osg/Vec3>
#include <osg/Vec4>

#include <OpenThreads/Mutex>

#include <atomic>
#include <functional>
#include <map>
#include <memory>
#include <utility>
#include <vector>

namespace osgShaderFX {

namespace detail {
class FogStates;
class ShadowStates;
class FlattenGuard;
struct TextureUnitUse;
using GLObjectList = std::vector<osg::ref_ptr<osg::Object>>;
} // namespace detail
namespace grass {
class PageSet;
} // namespace grass

/** A field of grass objects (two alpha-textured quads crossing at their centre, the thesis's) on a rectangle
 * or on the surface of a ground node, whose tops sway in a sum-of-sines wind and turn yellower
 * as they bend. One draw per tile from a template the tiles share, 16 bytes per object, placed from the seed
 * alike on every machine, alpha-tested by default; wind phases are wrapped in double. Intersection visitors
 * see the blades at rest and the ground quad, tile by tile. The field has its own program, so an effect
 * above it leaves its look alone. setEnabled(false) draws nothing and costs nothing. README.md
 * ("GrassField") says how it differs from the thesis's field. A field past its MemoryBudget is paged: pages near
 * the eye built by osgDB::DatabasePager's threads, far ones let go (README "Grass over a terrain"); far tiles
 * may draw fewer, wider blades (LodDistance, README "Distance LOD").
 */
class OSGSHADERFX_EXPORT GrassField : public osg::Node
{
public:
    /// How the shader evaluates the waves' sines.
    enum SineMethod
    {
        NATIVE_SINE = 0, ///< GLSL sin()
        TAYLOR = 1,      ///< the thesis's Taylor polynomial of getTaylorOrder() (7: error 0.075, jumps at the wrap)
        POLYNOMIAL = 2   ///< x (pi^2 - x^2)(c0 + c1 x^2 + c2 x^4): zero at +-pi, error 4.0e-4 (default)
    };

    /// How the blades' alpha is drawn.
    enum Transparency
    {
        ALPHA_TEST = 0,        ///< discard below getAlphaCutoff(), depth test and write on (default)
        ALPHA_TO_COVERAGE = 1, ///< alpha to coverage where the context has multisampling, else alpha test
        SORTED_BLEND = 2       ///< the thesis's blending in the transparent bin (tiles sorted, not objects)
    };

    /// Whether the field draws its own textured ground quad.
    enum GroundMode
    {
        GROUND_AUTO = 0, ///< the textured ground quad when no ground node is given (default)
        GROUND_ON = 1,
        GROUND_OFF = 2
    };

    /// Whether the field is built whole or in pages near the eye (README "Grass over a terrain").
    enum Paging
    {
        PAGING_AUTO = 0, ///< paged when the whole field's blades would not fit getMemoryBudget() (default)
        PAGING_OFF = 1,  ///< built whole, at most getMaxCount() objects
        PAGING_ON = 2
    };

    /// One wave of the wind: amplitude (the top's sideways sway as a fraction
    /// of the blade height, i.e. the bend's sine, per unit strength; the sum
    /// is clamped to 0.985, short of horizontal), temporal frequency (Hz),
    /// spatial wavelength (m) and phase (radians). An object rooted at p sways
    ///
    ///     s = clamp(strength * sum_k a_k sin(2 pi f_k t + phase_k - 2 pi / wavelength_k (d . p)), -0.985, 0.985)
    ///
    /// (d the normalised wind direction: the waves travel with the wind) and its
    /// top, of height h, sits at (d s, sqrt(1 - s^2)) h from its root.
    struct Wave
    {
        /// The top's sideways sway, as a fraction of the blade's height, per unit strength.
        float amplitude = 0.3f;
        float frequency = 0.5f; ///< dyadic values (0.375, 1.25) are exact in float
        /// Metres between crests along the wind.
        float wavelength = 8.0f;
        /// Radians at t = 0.
        float phase = 0.0f;
    };

    /// Something the grass yields to: a capsule from `start` to `end` (the field's coordinates) of `radius`,
    /// a sphere where the two meet. A blade of height h rooted at r is pushed by the obstacle's point q
    /// nearest its middle m = r + (0, 0, h/2):
    ///
    ///     push = w (1 - smoothstep(radius, radius + h, |m - q|)),  away = normalize((m - q).xy)
    ///
    /// with w = 1 for the obstacle where it is. Where it was, its centre's path pushes too: the field's update
    /// traversal takes a sample of the centre (its simulation time t_j) whenever getYieldRecovery() /
    /// getTrailLength() seconds have passed since the last (the first at once), keeping the newest
    /// getTrailLength(); the path runs from the centre now (w = 1) through the samples, newest first, each
    /// at w_j = clamp(1 - (t - t_j) / recovery, 0, 1), and q is the point of each stretch nearest m, w
    /// interpolated along it. Time run backwards empties the path; a recovery of 0 keeps none. A blade takes the
    /// strongest push of all, and its bend vector is the wind's sway along the wind plus that push, 0.985 push along
    /// `away`, its length clamped to 0.985: v = d s + 0.985 push away, top = (v, sqrt(1 - |v|^2)) h (the wind's
    /// formula, below, when nothing pushes).
    struct Obstacle
    {
        osg::Vec3 start;     ///< one end of the capsule's axis
        osg::Vec3 end;       ///< the other end (the same point: a sphere)
        float radius = 0.5f; ///< m, 0 < radius <= 1e6
    };

    /// Obstacles at most: 16.
    static unsigned int getMaxObstacles() { return 16u; }
    /// The samples of each obstacle's path kept for the recovery: 8.
    static unsigned int getTrailLength() { return 8u; }

    /// The clamp of the sway (the bend's sine): short of horizontal, so a top stays above its root.
    static double getMaxSway() { return 0.985; }

    /// Objects at most (16 bytes each: 256 MiB; one texel each, so the context's
    /// GL_MAX_TEXTURE_BUFFER_SIZE must reach the count: 2^27 in llvmpipe and current desktop drivers).
    static unsigned int getMaxCount() { return 16u * 1024u * 1024u; }

    GrassField();
    /// A copy; the field is rebuilt from the parameters on its first cull.
    GrassField(const GrassField& copy, const osg::CopyOp& copyop = osg::CopyOp::SHALLOW_COPY);
    META_Node(osgShaderFX, GrassField);

    // setX() and getX() for every row of GrassFieldProperties.h whose kind is ENUM, BOOL, UINT, FLOAT or VEC2
    // (the row says its type, default, range, unit and what it does), among them Density (objects per
    // m^2: when > 0 it sets the count from the area), Seed (splitmix64 started at seed * 0x9E3779B97F4A7C15 +
    // 0x632BE59BD9B4E019, 24-bit floats drawn per object as x, y, [rotation], width, height, tint),
    // RandomRotation, GroundMode, ColorShift, WindStrength (0: still, no per-frame work), SineMethod,
    // Transparency, AlphaCutoff, Thinning, TileSize and Enabled (false draws, picks and builds nothing).
    OSGSHADERFX_GRASSFIELD_PROPERTIES(OSGSHADERFX_PROPERTY_ACCESSORS)

    /// The rectangle, in the xy plane at height getGroundHeight(); default (-10,-10)..(10,10). Corners
    /// must be finite and within +-1e6 m (a float places a blade to 6 cm there), else refused with a message.
    void setAreaMin(const osg::Vec2& v);
    /// One corner of the rectangle.
    const osg::Vec2& getAreaMin() const { return _properties.AreaMin; }
    /// The opposite corner; default (10, 10).
    void setAreaMax(const osg::Vec2& v);
    /// The opposite corner of the rectangle.
    const osg::Vec2& getAreaMax() const { return _properties.AreaMax; }

    /// z of the flat field and its ground quad, within +-1e6 m (else refused with a message); default 0.
    void setGroundHeight(float z);
    /// z of the flat field.
    float getGroundHeight() const { return _properties.GroundHeight; }

    /// A model to grow on: objects sit where rays cast down over the area
    /// meet its surface where it is no steeper than SlopeLimit (normal z > cos SlopeLimit). Default none. The field
    /// itself, or a node that holds it, is refused with a message (a cycle);
    /// one made later is survived: the bound falls back to the rectangle.
    void setGroundNode(osg::Node* node);
    /// The ground model, or null.
    osg::Node* getGroundNode() const { return _groundNode.get(); }

    /// Number of objects; default 2000. Beyond getMaxCount() refused with a message.
    void setCount(unsigned int count);
    /// The number of objects asked for.
    unsigned int getCount() const { return _properties.Count; }

    /// Object width and height ranges (m); defaults 0.3..0.5 and 0.4..0.7.
    void setWidthRange(const osg::Vec2& minMax);
    /// The objects' width range (m).
    const osg::Vec2& getWidthRange() const { return _properties.WidthRange; }
    /// The objects' height range (m); default 0.4..0.7.
    void setHeightRange(const osg::Vec2& minMax);
    /// The objects' height range (m).
    const osg::Vec2& getHeightRange() const { return _properties.HeightRange; }

    /// Grass texture (alpha = coverage); default null: a procedural one. Alpha tested, an RGBA8
    /// power-of-two image is drawn with createCoverageMipmaps(); others with GL's own mipmaps. An image
    /// without pixels (no data, or a size of 0) is refused with a message.
    void setGrassImage(osg::Image* image);
    /// The user's grass texture, or null (the procedural one).
    osg::Image* getGrassImage() const { return _grassImage.get(); }

    /// Wind direction in the xy plane (normalised when used); default (1, 0.3).
    void setWindDirection(const osg::Vec2& direction);
    /// The wind direction as given.
    const osg::Vec2& getWindDirection() const { return _properties.WindDirection; }
    /// The waves summed (at most 8); defaults: two, a slow long one and a quick short one. A wave
    /// with a non-finite value, |amplitude| > 1000, a wavelength under 0.001 m or a frequency outside
    /// 0..1000 Hz is dropped with a message naming it.
    void setWaves(const std::vector<Wave>& waves);
    /// The waves summed.
    const std::vector<Wave>& getWaves() const { return _waves; }

    /// Density over the area (AreaMin at its first texel's corner, AreaMax at the last's): the first channel,
    /// 0..1, bilinear between texel centres, scales Density (0: bare ground). Default none. Copied when the
    /// field is built (a later change to the image needs setDensityImage again). An image without pixels,
    /// compressed, of depth above 1 or wider or taller than 4096 texels is refused with a message.
    void setDensityImage(osg::Image* image);
    /// The density image, or null.
    osg::Image* getDensityImage() const { return _densityImage.get(); }

    /// The obstacles the blades bend away from (at most getMaxObstacles(); default none). One with a
    /// non-finite coordinate or a radius outside (0, 1e6] is dropped with a message naming it, and those
    /// past 16. Changing how many there are compiles another program variant (SFX_GRASS_OBSTACLES); moving
    /// them is setObstacle(). Their paths start afresh.
    void setObstacles(const std::vector<Obstacle>& obstacles);
    /// The obstacles.
    const std::vector<Obstacle>& getObstacles() const { return _obstacles; }
    /// Moves obstacle `index` (an existing one; else refused with a message): for every frame, from the
    /// user's update callback or between frames. No rebuild: the field's update traversal hands the
    /// obstacles and their paths to the shader (work per obstacle, none per blade). A bad value is refused
    /// with a message and the obstacle stays.
    void setObstacle(unsigned int index, const Obstacle& obstacle);

    /// Order of the TAYLOR polynomial, odd, 1..15; default 7.
    void setTaylorOrder(int order);
    /// The order of the TAYLOR polynomial.
    int getTaylorOrder() const { return _properties.TaylorOrder; }

    /// Distance (m) where objects start to fade and where they are gone; 0, 0 (default): no fade.
    void setFadeRange(const osg::Vec2& startEnd);
    /// Where far objects start to fade and where they are gone.
    const osg::Vec2& getFadeRange() const { return _properties.FadeRange; }

    // --- derived, for inspection and tests ------------------------------
    /// Builds the field now if a setter changed something (otherwise on the first cull).
    void build();
    /// The objects placed (builds first); 0 for a paged field, whose pages hold them (getPageObjects()).
    unsigned int getNumObjects();
    /// Object i: root (x, y, z) and cos(rotation); width, height, tint, sin(rotation), as the shader
    /// reads them. Stored are the root (three floats) and one word (16 bytes): the cosine in 1022 steps
    /// of [-1, 1], width and height in 2047 steps of their ranges; tint and sine are derived.
    void getObject(unsigned int i, osg::Vec4& rootRotation, osg::Vec4& size);
    /// The drawables: tiles, or parts of denser tiles (builds first); 0 for a paged field.
    unsigned int getNumTiles();
    /// Drawable i, a tile or (where a tile holds more than 4096 objects) part of one: the shared template
    /// (8 vertices per object of the largest) and one DrawArrays(GL_QUADS) of 8 x its objects, which are a
    /// run of the field's texture buffer starting at its uniform sfx_grassFirstObject.
    osg::Geometry* getTileGeometry(unsigned int i);
    /// The objects' texture buffer, one RGBA32UI texel per object, which the tiles' shader reads as
    /// sfx_grassObjects from a unit free above the field, chosen at each cull (builds first).
    osg::StateAttribute* getObjectBuffer();

    // --- paged fields (README "Grass over a terrain") --------------------
    /// Whether the field is paged (builds first): Paging, or PAGING_AUTO and a field beyond the budget.
    bool isPaged();
    /// A paged field's pages held now, requested or built (builds first); 0 for a whole field.
    unsigned int getNumPages();
    /// The pages built and held now.
    unsigned int getNumPagesBuilt();
    /// The pages the budget holds at most (per view; at most 4096, each a PagedLOD culled every frame; 0 for
    /// a field of no blades).
    unsigned int getPageBudget();
    /// The bytes the pages built hold, as the budget counts them.
    double getPagedBytes();
    /// The distance (m) from the eye within which pages are built (PageRange, or what the budget holds).
    double getPageReach();
    /// The indices (ix, iy) of the pages built and held now.
    void getPagesBuilt(std::vector<std::pair<int, int>>& pages);
    /// How long the pages built since the field was built took, each (ms; the last 4096).
    void getPageBuildTimes(std::vector<double>& milliseconds);
    /// Page (ix, iy) covers [ix, ix + 1) x [iy, iy + 1) PageSize of the field's coordinates, clipped to the
    /// area. Its objects, as getObject() gives them, made now from the seed and the index alone, the pager's
    /// way: the same on every machine whatever pages were made before. Empty for a page off the area.
    void getPageObjects(int ix, int iy, std::vector<osg::Vec4>& rootRotation, std::vector<osg::Vec4>& size);

    /// The wave phases at `time`: 2 pi f t + phase, wrapped to [-pi, pi) in double.
    std::vector<double> wavePhases(double simulationTime) const;
    /// `source` (RGBA8, power-of-two sides, no mipmaps of its own) with mipmap levels whose alpha is
    /// scaled so that each keeps as near level 0's fraction of texels at or above `cutoff` as it can
    /// hold, never none: alpha-tested blades keep their coverage far away. Null for any other image.
    /// The field uses it unless blending.
    static osg::ref_ptr<osg::Image> createCoverageMipmaps(const osg::Image& source, float cutoff);

    /// Update: the wind's phases and the obstacles' paths for this frame; cull: builds if needed and draws
    /// the tiles it sees.
    void traverse(osg::NodeVisitor& nv) override;
    /// From the parameters alone (no build): the area, or the ground model's bound, grown by what a blade reaches.
    osg::BoundingSphere computeBound() const override;
    /// Forwarded to the built tiles and ground.
    void resizeGLObjectBuffers(unsigned int maxSize) override;
    /// Forwarded to the built tiles and ground.
    void releaseGLObjects(osg::State* state = nullptr) const override;

protected:
    /// @cond INTERNAL
    ~GrassField() override;

    void dirty();
    void rebuild();
    /// The paged field's build: its pages' common state, the ground quad; the pages follow the eye.
    void rebuildPaged();
    /// Whether the field is built in pages (Paging, or PAGING_AUTO and beyond the budget).
    bool wantsPaging() const;
    /// What a blade reaches sideways from its root: its sway and half its width (m).
    float bladeReach() const;
    /// The tiles' common state: program, texture, wind, look and the obstacles' (everything but the objects).
    void addTileState(osg::StateSet* ss);
    /// The ground quad (where drawn) into `content`, and the pick group: it and `pickTiles`.
    void finishBuild(osg::Group* content, osg::Node* pickTiles);
    /// Calls `emit((root, rotation angle), (width, height, 0, 0))` for every object, in the seed's order.
    void place(const std::function<void(const osg::Vec4&, const osg::Vec4&)>& emit);
    osg::Vec3 objectRoot(unsigned int i) const;
    void updateWind(double simulationTime);
    void updateObstacles(double simulationTime);
    /// The obstacles' defines and uniforms on the tiles' shared state, each tile's near state; none without them.
    void addObstacleState(osg::StateSet& ss);
    static bool usableObstacle(const Obstacle& o);
    void updateTraversalNeed();
    void propertyChanged(unsigned int rebuilds);
    detail::GLObjectList glObjects() const;
    /// The objects' texture buffer on the first unit from 1 up free in `used`, or null (with one message).
    osg::StateSet* objectStateFor(const detail::TextureUnitUse& used);
    /// That unit, or -1 (with the message).
    int objectUnitFor(const detail::TextureUnitUse& used);

    struct Properties
    {
        OSGSHADERFX_GRASSFIELD_PROPERTIES(OSGSHADERFX_PROPERTY_MEMBER)
    } _properties; ///< the values of the table's rows
    osg::ref_ptr<osg::Node> _groundNode;
    osg::ref_ptr<osg::Image> _grassImage;
    osg::ref_ptr<osg::Image> _densityImage;
    std::vector<Wave> _waves;
    std::vector<Obstacle> _obstacles;

    // Derived, rebuilt from the above; never serialized.
    mutable OpenThreads::Mutex _mutex;
    mutable std::atomic<bool> _cycleReported{false};
    bool _dirty = true;
    bool _needsUpdate = false;
    double _windTime = 0.0; ///< the simulation time of the last update, for the phases of a build
    unsigned int _numObjects = 0;
    osg::ref_ptr<osg::Group> _content; ///< tiles and the ground quad, traversed but not a child
    osg::ref_ptr<osg::Group> _pick;    ///< pick tiles and the ground quad, for intersection visitors
    std::vector<osg::ref_ptr<osg::Geometry>> _tiles;
    std::vector<std::vector<osg::ref_ptr<osg::Geometry>>> _tileLevels; ///< each tile's far levels (LodDistance)
    osg::ref_ptr<osg::Vec4uiArray> _objects; ///< one RGBA32UI texel per object, sorted by tile
    osg::ref_ptr<osg::Uniform> _phases;
    osg::ref_ptr<osg::Uniform> _obstacleUniform; ///< (start, radius), (end, 0) per obstacle
    osg::ref_ptr<osg::Uniform> _trailUniform;    ///< (centre, weight) per path sample, newest first
    osg::ref_ptr<osg::Uniform> _reachUniform;    ///< per obstacle a sphere beyond which it pushes nothing
    /// Each tile's StateSet far from every obstacle and near one (SFX_GRASS_NEAR), swapped at each update.
    std::vector<std::pair<osg::ref_ptr<osg::StateSet>, osg::ref_ptr<osg::StateSet>>> _tileStates;
    /// Each obstacle's path: (centre, simulation time) samples, newest first, at most getTrailLength().
    std::vector<std::vector<std::pair<osg::Vec3, double>>> _trails;
    osg::ref_ptr<osg::StateAttribute> _objectBuffer;          ///< the objects' texture buffer
    std::map<int, osg::ref_ptr<osg::StateSet>> _objectStates; ///< it on each unit it was drawn from
    bool _unitsRefused = false;                               ///< said once
    std::unique_ptr<detail::FogStates> _fog;                  ///< the scene's fog above the field
    std::unique_ptr<detail::ShadowStates> _shadow;            ///< the shadows received above the field
    std::unique_ptr<detail::FlattenGuard> _flattenGuard;      ///< keeps the static transforms above
    std::unique_ptr<grass::PageSet> _pages;                   ///< a paged field's pages, else null
    osg::ref_ptr<osg::StateSet> _pageState;    ///< a paged field's shared state (the tiles' geode's otherwise)
    osg::ref_ptr<osg::StateSet> _pageNear;     ///< SFX_GRASS_NEAR, pushed for a page an obstacle reaches
    std::vector<osg::BoundingSphere> _reaches; ///< each obstacle's reach, from the last update
    /// @endcond
};

} // namespace osgShaderFX

#endif
