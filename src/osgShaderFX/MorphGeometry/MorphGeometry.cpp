/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE). */
#include <osgShaderFX/MorphGeometry.h>
#include <osgShaderFX/ShaderLoader.h>

#include "MorphGeometryBuffers.h"
#include "MorphGeometryUnits.h"
#include "kit/DrawState.h"
#include "kit/FileVersion.h"
#include "kit/Fog.h"
#include "kit/GLObjects.h"
#include "kit/LightList.h"
#include "kit/PropertySetters.h"
#include "kit/Shadow.h"
#include "kit/StatePush.h"
#include "kit/TextureUnits.h"
#include "kit/Validation.h"

#include <osg/KdTree>
#include <osg/Notify>
#include <osg/io_utils>
#include <osgUtil/CullVisitor>
#include <osgUtil/MeshOptimizers>
#include <osgUtil/TriStripVisitor>

#include <OpenThreads/ScopedLock>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace osgShaderFX {

namespace {

const char* const kOwner = "MorphGeometry";
// The largest coordinate a target, or a shape the weights reach, may have: beyond it the bound's and the
// cull visitor's float arithmetic (squared distances, near/far) overflows and frames turn black.
const float kMaxCoordinate = 1e15f;
// The largest a displacement times its weight may move a vertex: 33 of them (the base and 32 targets)
// stay within kMaxCoordinate.
const float kMaxDisplacement = kMaxCoordinate / 33.0f;

double smoothstep(double e0, double e1, double x)
{
    const double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
    return t * t * (3.0 - 2.0 * t);
}

std::string describe(unsigned int index, const std::string& name)
{
    return "target " + std::to_string(index) + (name.empty() ? std::string() : " '" + name + "'");
}

// What a new morph (not a copy) starts with.
void initialise(MorphGeometry& m)
{
    m.setUseDisplayList(false);
    m.setUseVertexBufferObjects(true);
    // Its shape changes with its weights: osgUtil::Optimizer's MERGE_GEOMETRY leaves DYNAMIC geometry alone.
    m.setDataVariance(osg::Object::DYNAMIC);
    detail::recordFileVersionOnWrite();
}

// osgUtil::Optimizer's INDEX_MESH, TRISTRIP_GEOMETRY and VERTEX_PRETRANSFORM merge or reorder the vertices of
// the geometries they visit, and know nothing of targets, which would no longer fit vertex for vertex (or be
// dropped): a morph is not shown to them.
bool reordersVertices(osg::NodeVisitor& nv)
{
    return dynamic_cast<osgUtil::IndexMeshVisitor*>(&nv) || dynamic_cast<osgUtil::TriStripVisitor*>(&nv) ||
           dynamic_cast<osgUtil::VertexAccessOrderVisitor*>(&nv);
}

} // namespace

MorphGeometry::MorphGeometry() : EffectLights(kOwner), _fog(new detail::FogStates), _shadow(new detail::ShadowStates)
{
    initialise(*this);
}

MorphGeometry::MorphGeometry(const osg::Geometry& geometry, const osg::CopyOp& copyop)
    : osg::Geometry(geometry, copyop), EffectLights(kOwner), _fog(new detail::FogStates),
      _shadow(new detail::ShadowStates)
{
    initialise(*this);
}

MorphGeometry::MorphGeometry(const MorphGeometry& copy, const osg::CopyOp& copyop)
    : osg::Geometry(copy, copyop), EffectLights(copy), _targets(copy._targets), _properties(copy._properties),
      _period(copy._period), _fog(new detail::FogStates), _shadow(new detail::ShadowStates)
{
    updateTraversalNeed();
}

MorphGeometry::~MorphGeometry() {}

// The value properties' setters, from MorphGeometryProperties.h.
#define SFX_PROPERTY_CLASS MorphGeometry
OSGSHADERFX_MORPHGEOMETRY_PROPERTIES(SFX_DEFINE_PROPERTY_SETTER)
#undef SFX_PROPERTY_CLASS

void MorphGeometry::propertyChanged(unsigned int rebuilds)
{
    if (rebuilds & detail::rebuilds::STATE) _dirty = true;
    if (rebuilds & detail::rebuilds::BOUND) dirtyBound();
    if (rebuilds & detail::rebuilds::TRAVERSAL) updateTraversalNeed();
}

void MorphGeometry::lightsChanged(bool)
{
    _dirty = true;
    updateTraversalNeed();
}

int MorphGeometry::addTarget(const osg::Vec3Array* positions, const osg::Vec3Array* normals, TargetType type,
                             float weight, const std::string& name)
{
    // Held for the call, as OSG holds what it is given: an array made for the call is freed after it.
    const osg::ref_ptr<const osg::Vec3Array> heldPositions(positions), heldNormals(normals);
    dropMismatchedTargets();
    const unsigned int index = getNumTargets();
    const std::string what = "osgShaderFX::MorphGeometry '" + getName() + "': " + describe(index, name);
    const osg::Vec3Array* base = dynamic_cast<const osg::Vec3Array*>(getVertexArray());
    if (!base || base->empty())
    {
        OSG_WARN << what << " ignored: the geometry has no Vec3Array vertices to morph" << std::endl;
        return -1;
    }
    if (index >= getMaxNumTargets())
    {
        OSG_WARN << what << " ignored: at most " << getMaxNumTargets() << " targets" << std::endl;
        return -1;
    }
    if (!positions || positions->size() != base->size())
    {
        OSG_WARN << what << " ignored: " << (positions ? positions->size() : 0) << " positions for " << base->size()
                 << " vertices" << std::endl;
        return -1;
    }
    if (type != RELATIVE && type != ABSOLUTE)
    {
        OSG_WARN << what << " ignored: unknown target type " << int(type) << std::endl;
        return -1;
    }
    for (const osg::Vec3& p : *positions)
    {
        if (!detail::finite(p))
        {
            OSG_WARN << what << " ignored: it has NaN or infinite coordinates" << std::endl;
            return -1;
        }
        // Beyond this, squared lengths overflow float and bounds (so culling) break.
        if (std::fabs(p.x()) > kMaxCoordinate || std::fabs(p.y()) > kMaxCoordinate || std::fabs(p.z()) > kMaxCoordinate)
        {
            OSG_WARN << what << " ignored: coordinates beyond " << kMaxCoordinate << std::endl;
            return -1;
        }
    }
    const osg::Vec3Array* baseNormals = dynamic_cast<const osg::Vec3Array*>(getNormalArray());
    const bool perVertexNormals = baseNormals && baseNormals->size() == base->size();
    if (normals && !perVertexNormals)
    {
        OSG_NOTICE << what << ": the geometry has no per-vertex normals; the target's normals are not used"
                   << std::endl;
        normals = nullptr;
    }
    if (normals && normals->size() != base->size())
    {
        OSG_WARN << what << ": " << normals->size() << " normals for " << base->size()
                 << " vertices; the target's normals are not used" << std::endl;
        normals = nullptr;
    }
    if (normals)
        for (const osg::Vec3& n : *normals)
            if (!detail::finite(n))
            {
                OSG_WARN << what << ": NaN or infinite normals; the target's normals are not used" << std::endl;
                normals = nullptr;
                break;
            }

    Target target;
    target.name = name;
    target.displacements = new osg::Vec3Array(base->size());
    float baseReach = 0.0f;
    for (std::size_t v = 0; v < base->size(); ++v)
    {
        const osg::Vec3 d = type == ABSOLUTE ? (*positions)[v] - (*base)[v] : (*positions)[v];
        (*target.displacements)[v] = d;
        target.reach = std::max({target.reach, std::fabs(d.x()), std::fabs(d.y()), std::fabs(d.z())});
        baseReach =
            std::max({baseReach, std::fabs((*base)[v].x()), std::fabs((*base)[v].y()), std::fabs((*base)[v].z())});
    }
    if (!(baseReach <= kMaxCoordinate) || !(target.reach <= kMaxDisplacement))
    {
        OSG_WARN << what << " ignored: base coordinates beyond " << kMaxCoordinate << " or displacements beyond "
                 << kMaxDisplacement << std::endl;
        return -1;
    }
    if (!std::isfinite(weight))
    {
        OSG_WARN << what << ": weight " << weight << " is not a number; using 0" << std::endl;
        weight = 0.0f;
    }
    if (normals)
    {
        target.normalDisplacements = new osg::Vec3Array(base->size());
        for (std::size_t v = 0; v < base->size(); ++v)
            (*target.normalDisplacements)[v] = type == ABSOLUTE ? (*normals)[v] - (*baseNormals)[v] : (*normals)[v];
    }
    target.weight = acceptWeight(index, weight);
    if (!reachable(target, target.weight))
    {
        OSG_WARN << what << ": weight " << target.weight << " would move vertices beyond " << kMaxCoordinate
                 << "; using 0" << std::endl;
        target.weight = 0.0f;
    }
    _targets.push_back(target);
    _dirty = true;
    dirtyBound();
    return static_cast<int>(index);
}

bool MorphGeometry::reachable(const Target& target, float weight) const
{
    // Each of up to 32 targets may add its reach times its weight: the sum stays below the limit.
    return std::fabs(weight) * target.reach <= kMaxDisplacement;
}

bool MorphGeometry::fitsBase(const Target& target) const
{
    const osg::Array* base = getVertexArray();
    return base && target.displacements.valid() && target.displacements->size() == base->getNumElements() &&
           (!target.normalDisplacements.valid() || target.normalDisplacements->size() == base->getNumElements());
}

void MorphGeometry::dropMismatchedTargets()
{
    if (std::all_of(_targets.begin(), _targets.end(), [this](const Target& t) { return fitsBase(t); })) return;
    const osg::Array* base = getVertexArray();
    const unsigned int now = base ? base->getNumElements() : 0;
    std::vector<Target> kept;
    for (unsigned int i = 0; i < _targets.size(); ++i)
    {
        if (fitsBase(_targets[i]))
            kept.push_back(_targets[i]);
        else
            OSG_WARN << "osgShaderFX::MorphGeometry '" << getName() << "': the base vertex array changed to " << now
                     << " vertices; " << describe(i, _targets[i].name) << " was made for "
                     << _targets[i].displacements->size() << " and is dropped" << std::endl;
    }
    if (kept.size() == _targets.size()) return;
    _targets.swap(kept);
    _dirty = true;
    dirtyBound();
}

void MorphGeometry::removeTargets()
{
    _targets.clear();
    _dirty = true;
    dirtyBound();
}

float MorphGeometry::acceptWeight(unsigned int i, float weight) const
{
    if (!_properties.AllowWeightsOutsideUnitRange && (weight < 0.0f || weight > 1.0f))
    {
        OSG_INFO << "osgShaderFX::MorphGeometry: weight " << weight << " of target " << i << " clamped to [0,1]"
                 << std::endl;
        weight = std::clamp(weight, 0.0f, 1.0f);
    }
    return weight;
}

void MorphGeometry::setWeight(unsigned int i, float weight)
{
    if (i >= _targets.size())
    {
        OSG_WARN << "osgShaderFX::MorphGeometry: no target " << i << " to weight" << std::endl;
        return;
    }
    if (!std::isfinite(weight))
    {
        OSG_WARN << "osgShaderFX::MorphGeometry: weight " << weight << " of " << describe(i, _targets[i].name)
                 << " rejected; keeping " << _targets[i].weight << std::endl;
        return;
    }
    weight = acceptWeight(i, weight);
    if (!reachable(_targets[i], weight))
    {
        OSG_WARN << "osgShaderFX::MorphGeometry: weight " << weight << " of " << describe(i, _targets[i].name)
                 << " would move vertices beyond " << kMaxCoordinate << "; keeping " << _targets[i].weight << std::endl;
        return;
    }
    _targets[i].weight = weight;
    // A weight for a target the buffer does not hold: the buffer and the lists are made again.
    if (weight != 0.0f && (i >= _storedSlot.size() || _storedSlot[i] < 0)) _dirty = true;
    dropBaseKdTree();
    if (_properties.AllowWeightsOutsideUnitRange) dirtyBound(); // the reachable box follows the weights
    // ANIMATED: the next update traversal gives the weights to the module's DYNAMIC uniform.
    if (_properties.WeightMode == STATIC)
    {
        OpenThreads::ScopedLock<OpenThreads::Mutex> lock(_mutex);
        if (!_dirty && _state.valid()) replaceWeightUniform();
    }
}

void MorphGeometry::replaceWeightUniform()
{
    // A static morph's weights are a STATIC uniform: a draw thread may still be reading it
    // (DrawThreadPerContext), so a new weight goes into a new uniform in a copy of the module's state,
    // which the next cull pushes; the one being drawn is left alone.
    osg::ref_ptr<osg::StateSet> next = new osg::StateSet(*_state, osg::CopyOp::SHALLOW_COPY);
    next->removeUniform(_weights.get());
    next->removeUniform(_starts.get());
    next->removeUniform(_activeCount.get());
    makeWeightUniforms(_weights->getNumElements());
    if (_packedWeights)
    {
        next->removeUniform(_packedWeights.get());
        _packedWeights =
            new osg::Uniform(osg::Uniform::FLOAT_VEC4, "sfx_morphPackedWeights", int(_packedWeights->getNumElements()));
        next->addUniform(_packedWeights.get());
    }
    updateWeightUniform(effectiveWeights(0.0));
    next->addUniform(_weights.get());
    next->addUniform(_starts.get());
    next->addUniform(_activeCount.get());
    _state = next;
    _unitStates.clear(); // made from the state before
}

void MorphGeometry::dropBaseKdTree()
{
    // A KdTree built over the geometry (osg::KdTreeBuilder, osgDB's buildKdTrees) holds the base shape:
    // intersectors would use it instead of accept(PrimitiveFunctor&), which gives the shape at the
    // current weights. IntersectionVisitor reaches a Geode's drawables without accept(NodeVisitor&),
    // so it goes at the next weight change or traversal of any kind.
    if (!_targets.empty() && dynamic_cast<osg::KdTree*>(getShape())) setShape(nullptr);
}

void MorphGeometry::setAllowWeightsOutsideUnitRange(bool allow)
{
    _properties.AllowWeightsOutsideUnitRange = allow;
    for (unsigned int i = 0; i < _targets.size(); ++i) _targets[i].weight = acceptWeight(i, _targets[i].weight);
    // Weights in [0, 1] always stay reachable (each reach is within the limit / 33).
    _dirty = true;
    dirtyBound();
}

void MorphGeometry::setPeriod(double seconds)
{
    // Shorter periods overflow time / period (a period of 1e-320 s gave NaN weights).
    if (!std::isfinite(seconds) || seconds < getMinPeriod())
    {
        detail::refuse(kOwner, "Period") << seconds << " must be a number of seconds of at least " << getMinPeriod()
                                         << "; keeping " << _period << std::endl;
        return;
    }
    _period = seconds;
}

double MorphGeometry::curveValue(double simulationTime) const
{
    // Wrapped in double before anything becomes a float.
    double cycles = simulationTime / _period;
    if (!std::isfinite(cycles)) cycles = 0.0; // a non-finite time: the start of the curve, never NaN
    const double t = cycles - std::floor(cycles);
    switch (_properties.Curve)
    {
    case LINEAR_THERE_AND_BACK:
        return 1.0 - std::fabs(2.0 * t - 1.0);
    case SMOOTH_ONE_WAY:
        return smoothstep(0.0, 1.0, t);
    case LINEAR_ONE_WAY:
        return t;
    case SMOOTH_THERE_AND_BACK:
    default:
        return smoothstep(0.0, 0.5, t) - smoothstep(0.5, 1.0, t);
    }
}

std::vector<float> MorphGeometry::effectiveWeights(double simulationTime) const
{
    std::vector<float> weights(_targets.size(), 0.0f);
    if (_properties.WeightMode == STATIC || _properties.WeightMode == ANIMATED)
    {
        for (std::size_t i = 0; i < _targets.size(); ++i) weights[i] = _targets[i].weight;
    }
    else if (_properties.WeightMode == TIME_DRIVEN)
    {
        const double f = curveValue(simulationTime);
        for (std::size_t i = 0; i < _targets.size(); ++i) weights[i] = float(f * _targets[i].weight);
    }
    else if (!_targets.empty())
    {
        // Key shapes base, target 0, ..., target n-1: u in [0, n] walks them in order.
        const double u = curveValue(simulationTime) * _targets.size();
        const std::size_t k = std::min(static_cast<std::size_t>(u), _targets.size() - 1);
        const double frac = u - k;
        weights[k] = float(frac);
        if (k > 0) weights[k - 1] = float(1.0 - frac);
    }
    return weights;
}

void MorphGeometry::updateTraversalNeed()
{
    // A driven morph's weights and the given lights' uniforms change each frame.
    const bool needs = _properties.WeightMode != STATIC || getNumLights() > 0;
    if (needs == _needsUpdate) return;
    _needsUpdate = needs;
    // Update traversal reaches accept() without an update callback (which
    // would be written to files and replaced on reading).
    setNumChildrenRequiringUpdateTraversal(getNumChildrenRequiringUpdateTraversal() + (needs ? 1 : -1));
}

unsigned int MorphGeometry::weightedTargets() const
{
    const unsigned int targets = getNumTargets();
    switch (_properties.WeightMode)
    {
    case SEQUENCE:
        return std::min(2u, targets); // two neighbours at a time
    case ANIMATED:
        return targets; // whatever the channels set next
    default:
        // STATIC and TIME_DRIVEN (curve(t) times each weight): the targets whose weight is not 0.
        return static_cast<unsigned int>(
            std::count_if(_targets.begin(), _targets.end(), [](const Target& t) { return t.weight != 0.0f; }));
    }
}

void MorphGeometry::makeWeightUniforms(unsigned int slots)
{
    _weights = new osg::Uniform(osg::Uniform::FLOAT, "sfx_morphWeights", int(slots));
    _starts = new osg::Uniform(osg::Uniform::INT, "sfx_morphStarts", int(slots));
    _activeCount = new osg::Uniform(osg::Uniform::INT, "sfx_morphActiveCount");
}

void MorphGeometry::updateWeightUniform(const std::vector<float>& weights)
{
    if (!_weights) return;
    if (_packedWeights)
    {
        // Packed: the weight of each target stored at its slot in the buffer (0 while the curve is), times
        // the inverse of its halves' scale.
        auto scaleOf = [&](int slot) { return unsigned(slot) < _packedScales.size() ? _packedScales[slot] : 1.0f; };
        std::vector<osg::Vec4> packed(_packedWeights->getNumElements());
        for (unsigned int i = 0; i < weights.size() && i < _storedSlot.size(); ++i)
            if (_storedSlot[i] >= 0 && unsigned(_storedSlot[i]) / 4 < packed.size())
                packed[unsigned(_storedSlot[i]) / 4][_storedSlot[i] % 4] = weights[i] * scaleOf(_storedSlot[i]);
        for (unsigned int e = 0; e < packed.size(); ++e) _packedWeights->setElement(e, packed[e]);
    }
    // The targets of non-zero weight, in order: the shader fetches only these.
    unsigned int k = 0;
    for (unsigned int i = 0; i < weights.size() && k < _weights->getNumElements(); ++i)
    {
        // One not in the buffer (weighted since it was made, which is then made again) waits for it.
        if (weights[i] == 0.0f || i >= _storedSlot.size() || _storedSlot[i] < 0) continue;
        _weights->setElement(k, weights[i]);
        _starts->setElement(k, _storedSlot[i] * int(_vertexCount));
        ++k;
    }
    _activeCount->set(int(k));
    for (; k < _weights->getNumElements(); ++k)
    {
        _weights->setElement(k, 0.0f);
        _starts->setElement(k, 0);
    }
}

void MorphGeometry::rebuild()
{
    dropMismatchedTargets();
    _dirty = false;
    _looks.clear();
    _unitStates.clear();
    const unsigned int count = getVertexArray() ? getVertexArray()->getNumElements() : 0;
    const unsigned int targets = getNumTargets();

    // The module's state: what any program composed with MorphGeometry.glsl reads.
    osg::ref_ptr<osg::StateSet> ss = new osg::StateSet;
    ss->setName("osgShaderFX::MorphGeometry");
    ss->setDefine("SFX_MORPH");
    if (getColorArray()) ss->setDefine("SFX_MORPH_VERTEX_COLORS");

    // The targets the GPU may have to fetch, in one buffer, slot s of vertex v at s * count + v: every target
    // where the weights change by themselves (SEQUENCE, ANIMATED), else only those of non-zero weight (a
    // setWeight of another makes the buffer again). llvmpipe pays per frame for the size of a buffer bound,
    // read or not (the benchmark's 32 targets of which one is weighted: 1.45 against 1.07 times the plain
    // geometry for one target), so a morph at weight 0 binds none. Four components a texel, not three:
    // llvmpipe fetches RGBA32F faster than RGB32F (32 targets: 2.08 against 2.90), for a third more memory;
    // TargetPrecision HALF_FLOAT halves it (RGBA16F).
    const bool everyTarget = _properties.WeightMode == SEQUENCE || _properties.WeightMode == ANIMATED;
    _storedSlot.assign(targets, -1);
    std::vector<unsigned int> stored;
    bool anyNormals = false;
    for (unsigned int i = 0; i < targets; ++i)
    {
        if (!everyTarget && _targets[i].weight == 0.0f) continue;
        _storedSlot[i] = int(stored.size());
        stored.push_back(i);
        anyNormals = anyNormals || _targets[i].normalDisplacements.valid();
    }
    _vertexCount = count;
    // Packed where it saves fetches: 3 a group of 8 (halves) or 4 (floats) against one a target.
    const bool packed = !everyTarget && stored.size() >= 4;
    // The lists' length: the most targets of non-zero weight at once, from the weights and the mode.
    _slots = weightedTargets();
    ss->setDefine("SFX_MORPH_TARGETS", std::to_string(_slots));
    _positionBuffer = _normalBuffer = nullptr;
    // Half floats end at 65504: a morph with a displacement beyond stays in full floats.
    bool half = _properties.TargetPrecision == HALF_FLOAT;
    for (unsigned int i : stored)
        if (half && !(_targets[i].reach <= 65504.0f))
        {
            OSG_WARN << "osgShaderFX::MorphGeometry '" << getName() << "': " << describe(i, _targets[i].name)
                     << " moves a vertex by " << _targets[i].reach
                     << ", beyond what a half float holds (65504); TargetPrecision HALF_FLOAT not used" << std::endl;
            half = false;
        }
    _packedScales.clear();
    if (_slots > 0 && count > 0)
    {
        std::vector<const osg::Vec3Array*> displacements, normals;
        for (unsigned int i : stored)
        {
            displacements.push_back(_targets[i].displacements.get());
            normals.push_back(_targets[i].normalDisplacements.get());
        }
        // Where every stored target is weighted whenever any is (STATIC, TIME_DRIVEN), from 4 on, packed: 3
        // fetches a vertex for each group of 8 targets in halves or of 4 in floats, not one a target. Packed
        // halves are scaled by a power of two a target, its positions and normals alike (one weight), to the
        // top of the half's range, so the shader's cheap unpacking can drop subnormal halves: what is left
        // of them is below 2^-29 of the target's largest component. The weights carry the scale back.
        const bool morphNormals = anyNormals && _properties.MorphNormals;
        const std::vector<const osg::Vec3Array*> none;
        std::vector<int> exponents(stored.size(), 0);
        if (packed && half)
            exponents = detail::packedHalfExponents(displacements, morphNormals ? normals : none, count);
        for (int k : exponents) _packedScales.push_back(std::ldexp(1.0f, -k));
        auto buffer = [&](const std::vector<const osg::Vec3Array*>& arrays) {
            return packed ? detail::packedTargetBuffer(arrays, count, half, exponents)
                          : detail::targetBuffer(arrays, count, half);
        };
        if (packed) ss->setDefine("SFX_MORPH_PACKED", half ? "8" : "4");
        _positionBuffer = buffer(displacements);
        // Units 6 and 7: the geometry's own textures keep the low units.
        ss->setTextureAttribute(detail::kMorphPositionUnit, _positionBuffer.get());
        ss->addUniform(new osg::Uniform("sfx_morphPositions", detail::kMorphPositionUnit));
        if (morphNormals)
        {
            _normalBuffer = buffer(normals);
            ss->setTextureAttribute(detail::kMorphNormalUnit, _normalBuffer.get());
            ss->addUniform(new osg::Uniform("sfx_morphNormals", detail::kMorphNormalUnit));
            ss->setDefine("SFX_MORPH_NORMALS");
        }
    }

    makeWeightUniforms(std::max(1u, _slots));
    _packedWeights = nullptr;
    if (packed && _positionBuffer.valid())
    {
        const unsigned int lanes = half ? 8 : 4, groups = (unsigned(stored.size()) + lanes - 1) / lanes;
        _packedWeights = new osg::Uniform(osg::Uniform::FLOAT_VEC4, "sfx_morphPackedWeights", int(groups * lanes / 4));
        ss->addUniform(_packedWeights.get());
    }
    updateWeightUniform(effectiveWeights(_lastTime));
    if (_properties.WeightMode != STATIC)
    {
        for (osg::Uniform* u : {_weights.get(), _starts.get(), _activeCount.get(), _packedWeights.get()})
            if (u) u->setDataVariance(osg::Object::DYNAMIC);
        ss->setDataVariance(osg::Object::DYNAMIC);
    }
    ss->addUniform(_weights.get());
    ss->addUniform(_starts.get());
    ss->addUniform(_activeCount.get());
    _state = ss;

    // The geometry's own look, where no program above takes it over.
    if (!_program)
    {
        _program = new osg::Program;
        _program->setName("osgShaderFX::MorphGeometry");
        _program->addShader(loadShaderFiles(osg::Shader::VERTEX, {"MorphGeometry.glsl", "MorphGeometry.vert"}).get());
        _program->addShader(
            loadShaderFiles(osg::Shader::FRAGMENT, {"Fog.glsl", "Shadow.glsl", "MorphGeometry.frag"}).get());
    }
    osg::ref_ptr<osg::StateSet> aliasing = new osg::StateSet;
    aliasing->setDefine("SFX_ALIASING");
    lightList().addUniforms(*aliasing);
    _aliasingState = aliasing;
}

const osg::StateSet* MorphGeometry::getMorphStateSet()
{
    OpenThreads::ScopedLock<OpenThreads::Mutex> lock(_mutex);
    dropMismatchedTargets();
    if (_dirty || !_state) rebuild();
    return _state.get();
}

void MorphGeometry::accept(osg::NodeVisitor& nv)
{
    if (!nv.validNodeMask(*this) || reordersVertices(nv)) return;
    nv.pushOntoNodePath(this);
    {
        // The base arrays may have been changed since addTarget: checked at every use, O(targets).
        OpenThreads::ScopedLock<OpenThreads::Mutex> lock(_mutex);
        dropMismatchedTargets();
    }
    if (nv.getVisitorType() == osg::NodeVisitor::UPDATE_VISITOR && nv.getFrameStamp())
    {
        OpenThreads::ScopedLock<OpenThreads::Mutex> lock(_mutex);
        if (_dirty || !_state) rebuild();
        // FrameStamp's simulation time is a double: the phase is wrapped before any float.
        _lastTime = nv.getFrameStamp()->getSimulationTime();
        if (_properties.WeightMode != STATIC) updateWeightUniform(effectiveWeights(_lastTime));
        lightList().update();
    }
    dropBaseKdTree();
    osgUtil::CullVisitor* cv = nv.asCullVisitor();
    if (cv && _properties.Enabled)
    {
        osg::ref_ptr<osg::StateSet> module, aliasing, look, fog, shadow;
        osg::StateSet* clip = nullptr;
        // What the geometry is drawn with: a program above it (an effect's, the user's) takes it over.
        const detail::DrawState drawn = detail::currentDrawState(*cv, getStateSet());
        const bool useAliasing = detail::usesAliasing(*cv);
        {
            OpenThreads::ScopedLock<OpenThreads::Mutex> lock(_mutex);
            if (_dirty || !_state) rebuild();
            module = moduleFor(drawn.textureUnits);
            // The look's lights and material: not pushed under a program above, whose own light
            // uniforms (an AnisotropicEffect's, of the same names) they would hide.
            if (drawn.program) _assumedLightParts.store(kNoLightParts);
            if (!drawn.program)
            {
                if (useAliasing) aliasing = _aliasingState;
                look = lookState(drawn, useAliasing);
                fog = _fog->stateFor(drawn, useAliasing);
                shadow = _shadow->stateFor(drawn, useAliasing);
                clip = detail::clipStateFor(drawn);
            }
        }
        detail::ScopedStatePush push(*cv);
        push.push(module.get());
        push.push(aliasing.get());
        push.push(look.get());
        push.push(fog.get());
        push.push(shadow.get());
        push.push(clip);
        nv.apply(*this);
    }
    else
    {
        nv.apply(*this);
    }
    nv.popFromNodePath();
}

detail::GLObjectList MorphGeometry::glObjects() const
{
    OpenThreads::ScopedLock<OpenThreads::Mutex> lock(_mutex);
    detail::GLObjectList list = detail::glObjectList(_state.get(), _aliasingState.get(), _program.get());
    for (const auto& look : _looks) detail::addGLObject(list, look.second.get());
    for (const auto& moved : _unitStates) detail::addGLObject(list, moved.second.get());
    return list;
}

SFX_FORWARD_GL_OBJECTS(MorphGeometry, osg::Geometry)

} // namespace osgShaderFX
