/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE). */
#ifndef OSGSHADERFX_MORPHGEOMETRY_H
#define OSGSHADERFX_MORPHGEOMETRY_H 1

#include <osgShaderFX/EffectLights.h>
#include <osgShaderFX/Export.h>
#include <osgShaderFX/MorphGeometryProperties.h>

#include <osg/Geometry>
#include <osg/Light>
#include <osg/Program>
#include <osg/TextureBuffer>
#include <osg/Uniform>

#include <OpenThreads/Mutex>

#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace osgShaderFX {

namespace detail {
struct DrawState;
struct TextureUnitUse;
class FogStates;
class ShadowStates;
using GLObjectList = std::vector<osg::ref_ptr<osg::Object>>;
} // namespace detail

/** An osg::Geometry whose vertices move on the GPU from their own positions towards up to 32 target shapes:
 * p = p0 + sum_i w_i d_i, normals likewise (renormalised), every primitive type as it is. Weights are set
 * (no per-frame work), driven by the simulation time through a curve, t = fract(time / period) in double, or
 * set each frame by osgAnimation's channels (ANIMATED; osgShaderFX/MorphGeometryAnimation.h converts
 * osgAnimation's morphs). Only the targets of non-zero weight are fetched.
 * A program above it (an AnisotropicEffect, or the user's own composed with the morph module by
 * createShader()) draws and morphs it; otherwise its own program lights it as fixed function would. The
 * bound covers every shape the weights can reach; intersection visitors see the current shape.
 * setEnabled(false) draws the base shape as a plain osg::Geometry. README.md ("MorphGeometry") compares it
 * with osgAnimation::MorphGeometry.
 */
class OSGSHADERFX_EXPORT MorphGeometry : public osg::Geometry, public EffectLights
{
public:
    /// How a target's arrays are given to addTarget().
    enum TargetType
    {
        RELATIVE = 0, ///< the arrays are displacements from the base (precise at large offsets)
        ABSOLUTE = 1  ///< the arrays are positions (normals) of the target shape
    };

    /// What sets the weights the GPU uses.
    enum WeightMode
    {
        STATIC = 0,      ///< the weights as set (default): no per-frame work
        TIME_DRIVEN = 1, ///< every weight times curve(t)
        SEQUENCE = 2,    ///< curve(t) walks base -> target 0 -> target 1 -> ... in order
        ANIMATED = 3     ///< the weights as an animation sets them each frame (osgShaderFX::UpdateMorph)
    };

    /// How the GPU stores the targets' displacements.
    enum TargetPrecision
    {
        FULL_FLOAT = 0, ///< 32-bit floats (RGBA32F): exact
        HALF_FLOAT = 1  ///< 16-bit floats (RGBA16F): half the memory, each component within 2^-11 of itself
    };

    /// The weight over one period, t in [0, 1).
    enum Curve
    {
        SMOOTH_THERE_AND_BACK = 0, ///< smoothstep(0, .5, t) - smoothstep(.5, 1, t) (the thesis)
        LINEAR_THERE_AND_BACK = 1, ///< 1 - |2t - 1|
        SMOOTH_ONE_WAY = 2,        ///< smoothstep(0, 1, t), then back to the start
        LINEAR_ONE_WAY = 3         ///< t
    };

    MorphGeometry();
    /// A morph of a copy of `geometry`'s arrays and primitive sets.
    explicit MorphGeometry(const osg::Geometry& geometry, const osg::CopyOp& copyop = osg::CopyOp::SHALLOW_COPY);
    /// A copy (targets shared as copyop says); the state is rebuilt for it on its first cull.
    MorphGeometry(const MorphGeometry& copy, const osg::CopyOp& copyop = osg::CopyOp::SHALLOW_COPY);

    // META_Node without accept(), which this class provides itself.
    /// A new MorphGeometry.
    osg::Object* cloneType() const override { return new MorphGeometry(); }
    /// A copy.
    osg::Object* clone(const osg::CopyOp& copyop) const override { return new MorphGeometry(*this, copyop); }
    /// Whether `obj` is a MorphGeometry.
    bool isSameKindAs(const osg::Object* obj) const override { return dynamic_cast<const MorphGeometry*>(obj) != 0; }
    /// "osgShaderFX": the serializer plugin's namespace.
    const char* libraryName() const override { return "osgShaderFX"; }
    /// "MorphGeometry".
    const char* className() const override { return "MorphGeometry"; }
    /// Update: the driven weights for this frame; cull: pushes the morph's state (rebuilt first if needed).
    void accept(osg::NodeVisitor& nv) override;
    /// Draws as osg::Geometry, after checking that the lights OSG applied are those its look was chosen for.
    void drawImplementation(osg::RenderInfo& renderInfo) const override;

    // setX() and getX() for every row of MorphGeometryProperties.h whose kind is ENUM or BOOL (the row says
    // its type, default, unit and what it does): WeightMode (default STATIC), Curve (default
    // SMOOTH_THERE_AND_BACK), MorphNormals (blend normals where targets have them), TargetPrecision (default
    // FULL_FLOAT) and Enabled (false draws the base shape as a plain osg::Geometry would).
    OSGSHADERFX_MORPHGEOMETRY_PROPERTIES(OSGSHADERFX_PROPERTY_ACCESSORS)

    // The lights (EffectLights) are those the geometry's own look reads in aliasing mode; in compatibility
    // mode it reads every light OSG applies.

    /// The most targets at once.
    static unsigned int getMaxNumTargets() { return 32; }

    /// Adds a target; returns its index, or -1 (with a message naming it) when
    /// it is rejected: wrong vertex count, non-finite values, base coordinates
    /// beyond 1e15 or displacements beyond 1e15 / 33 (so that 32 targets stay
    /// within 1e15, where the bound's and the cull's float arithmetic would
    /// overflow), no base vertices, too many targets. `normals` may
    /// be null; weight starts at `weight` (a NaN or infinite weight, or one that
    /// would move a vertex beyond 1e15 / 33, is replaced by 0 with a message).
    /// The arrays are copied and held only for the call, as OSG holds what it is
    /// given: addTarget(new osg::Vec3Array(...)) frees the array on return. The
    /// targets are made for the base's vertex count: a base vertex array later
    /// resized or replaced by one of another size drops them (with a message)
    /// at the next traversal, and until then they are left out.
    int addTarget(const osg::Vec3Array* positions, const osg::Vec3Array* normals = nullptr, TargetType type = ABSOLUTE,
                  float weight = 0.0f, const std::string& name = std::string());
    /// Removes every target.
    void removeTargets();
    /// The targets added.
    unsigned int getNumTargets() const { return static_cast<unsigned int>(_targets.size()); }
    /// Target i's name.
    const std::string& getTargetName(unsigned int i) const { return _targets.at(i).name; }
    /// Displacements d_i (and normal displacements, or null) as stored.
    const osg::Vec3Array* getTargetDisplacements(unsigned int i) const { return _targets.at(i).displacements.get(); }
    /// Target i's normal displacements as stored, or null.
    const osg::Vec3Array* getTargetNormalDisplacements(unsigned int i) const
    {
        return _targets.at(i).normalDisplacements.get();
    }

    /// Weight of target i; NaN, infinity and a weight that would move a vertex
    /// beyond 1e15 / 33 are rejected with a message, values outside [0,1] are
    /// clamped unless setAllowWeightsOutsideUnitRange(true).
    void setWeight(unsigned int i, float weight);
    /// Target i's weight (0 for no such target).
    float getWeight(unsigned int i) const { return i < _targets.size() ? _targets[i].weight : 0.0f; }

    /// Let weights leave [0,1] (extrapolation); default false.
    void setAllowWeightsOutsideUnitRange(bool allow);
    /// Whether weights may leave [0, 1].
    bool getAllowWeightsOutsideUnitRange() const { return _properties.AllowWeightsOutsideUnitRange; }

    /// Seconds of one cycle of the curve, at least getMinPeriod() (shorter ones are refused with a message);
    /// default 4.
    void setPeriod(double seconds);
    /// Seconds of one cycle of the curve.
    double getPeriod() const { return _period; }
    /// The shortest period setPeriod() takes: 1e-6 s.
    static double getMinPeriod() { return 1e-6; }

    /// curve(fract(time / period)) in double, wrapped before anything is
    /// rounded to float: the same at t = 1e7 s as at t = 1 s.
    double curveValue(double simulationTime) const;
    /// The weights the GPU uses at `simulationTime` (what the mode and curve give).
    std::vector<float> effectiveWeights(double simulationTime) const;

    /// CPU blend of vertex `v` at the given weights (the reference of what the shader does).
    osg::Vec3 blendedPosition(unsigned int v, const std::vector<float>& weights) const;

    /// The box every reachable shape stays inside (see the class doc).
    osg::BoundingBox computeBoundingBox() const override;

    /// The primitives over the shape at the current weights (the last update's, for a driven morph),
    /// blended on the CPU when first asked after the weights changed: intersection visitors pick what is
    /// drawn. The base shape when disabled or at zero weights. A KdTree built over the base shape would
    /// be used instead, so a morph with targets drops one at its next weight change or traversal (cull,
    /// update, intersection of its parent group); intersect a Geode just after building KdTrees only
    /// once a frame or a weight change has passed.
    void accept(osg::PrimitiveFunctor& functor) const override;
    /// Gives the functor the base arrays (osg::Geometry's) and then each target's shape as vertices and
    /// normals, stored again as displacements: what osgUtil::Optimizer's FLATTEN_STATIC_TRANSFORMS does to
    /// the base it does to the targets.
    void accept(osg::Drawable::AttributeFunctor& functor) override;
    using osg::Geometry::accept;

    /// Forwarded to the geometry and the morph's own state.
    void resizeGLObjectBuffers(unsigned int maxSize) override;
    /// Forwarded to the geometry and the morph's own state.
    void releaseGLObjects(osg::State* state = nullptr) const override;

    /// The morph module's state the geometry pushes wherever it is drawn (SFX_MORPH* defines, the
    /// displacement buffers, the weights); rebuilt from the properties first if they changed. For
    /// inspection.
    const osg::StateSet* getMorphStateSet();

protected:
    /// @cond INTERNAL
    ~MorphGeometry() override;

    struct Target
    {
        std::string name;
        osg::ref_ptr<osg::Vec3Array> displacements;
        osg::ref_ptr<osg::Vec3Array> normalDisplacements;
        float weight = 0.0f;
        float reach = 0.0f; ///< the largest |component| of a displacement
    };

    float acceptWeight(unsigned int i, float weight) const;
    bool reachable(const Target& target, float weight) const;
    bool fitsBase(const Target& target) const;
    void dropMismatchedTargets();
    void rebuild();
    unsigned int weightedTargets() const;
    void makeWeightUniforms(unsigned int slots);
    void updateWeightUniform(const std::vector<float>& weights);
    void replaceWeightUniform();
    void updateTraversalNeed();
    void dropBaseKdTree();
    osg::StateSet* lookState(const detail::DrawState& state, bool aliasing);
    osg::StateSet* moduleFor(const detail::TextureUnitUse& used);
    void lightsChanged(bool hadLights) override;
    void propertyChanged(unsigned int rebuilds);
    detail::GLObjectList glObjects() const;

    std::vector<Target> _targets;
    struct Properties
    {
        OSGSHADERFX_MORPHGEOMETRY_PROPERTIES(OSGSHADERFX_PROPERTY_MEMBER)
    } _properties; ///< the values of the table's rows
    double _period = 4.0;

    // Derived, rebuilt from the above; never serialized.
    mutable OpenThreads::Mutex _mutex;
    bool _dirty = true;
    bool _needsUpdate = false;
    double _lastTime = 0.0;                                    ///< the simulation time of the last update
    osg::ref_ptr<osg::StateSet> _state;                        ///< the module's: defines, buffers, weights
    osg::ref_ptr<osg::StateSet> _aliasingState;                ///< SFX_ALIASING and the lights' uniforms
    osg::ref_ptr<osg::Program> _program;                       ///< the geometry's own look
    std::map<std::string, osg::ref_ptr<osg::StateSet>> _looks; ///< the look per state it is drawn in
    std::map<int, osg::ref_ptr<osg::StateSet>> _unitStates;    ///< the module's state on other texture units
    std::atomic<bool> _unitsRefused{false};
    /// The lights' parts the look's shader was last chosen for, 3 bits per light number (7: every part);
    /// kNoLightParts where nothing is left out (aliasing mode, a program above). Checked at the draw.
    static const std::uint32_t kNoLightParts = 0xffffffu;
    mutable std::atomic<std::uint32_t> _assumedLightParts{kNoLightParts};
    mutable std::atomic<bool> _lightPartsRefused{false}; ///< a light drawn had a part its cull did not see
    std::unique_ptr<detail::FogStates> _fog;             ///< the scene's fog for the look
    std::unique_ptr<detail::ShadowStates> _shadow;       ///< the shadows received by the look
    osg::ref_ptr<osg::Uniform> _weights;                 ///< the weights of the targets in _starts, in order
    osg::ref_ptr<osg::Uniform> _starts;                  ///< the first texel of each target of non-zero weight
    osg::ref_ptr<osg::Uniform> _activeCount;             ///< how many targets have a non-zero weight
    osg::ref_ptr<osg::Uniform> _packedWeights;           ///< packed: each stored target's weight at its slot
    std::vector<float> _packedScales;                    ///< packed halves: per slot 2^-k of its scaling (else 1)
    unsigned int _vertexCount = 0;                       ///< of the buffers (the base's vertices at the last rebuild)
    unsigned int _slots = 0;                             ///< the lists' length (SFX_MORPH_TARGETS) at the last rebuild
    std::vector<int> _storedSlot;                        ///< per target its slot in the buffers, or -1 (not stored)
    osg::ref_ptr<osg::TextureBuffer> _positionBuffer, _normalBuffer;
    mutable OpenThreads::Mutex _pickMutex;
    mutable osg::ref_ptr<osg::Vec3Array> _picked; ///< the shape at _pickedWeights, for intersection
    mutable std::vector<float> _pickedWeights;
    /// @endcond
};

/// What MorphGeometry's target builder did.
struct MorphTargetReport
{
    /// The source's vertices, one ray each.
    unsigned int vertices = 0;
    unsigned int misses = 0;       ///< rays that hit nothing: the closest surface point was taken
    unsigned int multipleHits = 0; ///< rays that crossed the surface more than once: the nearest was taken
    /// The build's wall time.
    double seconds = 0.0;
};

/// The thesis's target builder: from `center`, casts a ray through every
/// vertex of `source` and takes the nearest hit on `target`'s surface
/// (osgUtil::IntersectionVisitor, KdTrees built as needed); a ray that misses
/// takes the closest point of the surface instead. Writes the target's
/// positions and its interpolated normals at those points (in source
/// coordinates: `target` is taken as is, without the source's transforms).
/// `progress(done, total)` is called now and then; returning false stops the
/// build (the result is then empty). Returns false, with a message, when the
/// target has no triangles or the source no vertices.
OSGSHADERFX_EXPORT bool projectOntoTarget(const osg::Geometry& source, osg::Node& target, const osg::Vec3& center,
                                          osg::Vec3Array& positions, osg::Vec3Array& normals,
                                          MorphTargetReport* report = nullptr,
                                          const std::function<bool(unsigned int, unsigned int)>& progress = nullptr);

} // namespace osgShaderFX

#endif
