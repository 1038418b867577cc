/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE). */
#include <osgShaderFX/MorphGeometry.h>
#include <osgShaderFX/ShaderLoader.h>

#include "Validation.h"

#include <osg/Notify>
#include <osgUtil/CullVisitor>

#include <OpenThreads/ScopedLock>

#include <algorithm>
#include <cmath>

namespace osgShaderFX {

namespace {

const char* const kOwner = "MorphGeometry";
const int kPositionUnit = 6;
const int kNormalUnit = 7;
const float kMaxCoordinate = 1e18f;

double smoothstep(double e0, double e1, double x)
{
    const double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
    return t * t * (3.0 - 2.0 * t);
}

std::string describe(unsigned int index, const std::string& name)
{
    return "target " + std::to_string(index) + (name.empty() ? std::string() : " '" + name + "'");
}

} // namespace

MorphGeometry::MorphGeometry()
{
    setUseDisplayList(false);
    setUseVertexBufferObjects(true);
}

MorphGeometry::MorphGeometry(const osg::Geometry& geometry, const osg::CopyOp& copyop) : osg::Geometry(geometry, copyop)
{
    setUseDisplayList(false);
    setUseVertexBufferObjects(true);
}

MorphGeometry::MorphGeometry(const MorphGeometry& copy, const osg::CopyOp& copyop)
    : osg::Geometry(copy, copyop), _targets(copy._targets), _allowOutside(copy._allowOutside),
      _weightMode(copy._weightMode), _curve(copy._curve), _period(copy._period), _morphNormals(copy._morphNormals)
{
    updateTraversalNeed();
}

MorphGeometry::~MorphGeometry() {}

int MorphGeometry::addTarget(const osg::Vec3Array* positions, const osg::Vec3Array* normals, TargetType type,
                             float weight, const std::string& name)
{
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
    for (std::size_t v = 0; v < base->size(); ++v)
        (*target.displacements)[v] = type == ABSOLUTE ? (*positions)[v] - (*base)[v] : (*positions)[v];
    if (normals)
    {
        target.normalDisplacements = new osg::Vec3Array(base->size());
        for (std::size_t v = 0; v < base->size(); ++v)
            (*target.normalDisplacements)[v] = type == ABSOLUTE ? (*normals)[v] - (*baseNormals)[v] : (*normals)[v];
    }
    target.weight = acceptWeight(index, weight);
    _targets.push_back(target);
    _dirty = true;
    dirtyBound();
    return static_cast<int>(index);
}

void MorphGeometry::removeTargets()
{
    _targets.clear();
    _dirty = true;
    dirtyBound();
}

float MorphGeometry::acceptWeight(unsigned int i, float weight) const
{
    if (!_allowOutside && (weight < 0.0f || weight > 1.0f))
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
    _targets[i].weight = acceptWeight(i, weight);
    if (_allowOutside) dirtyBound(); // the reachable box follows the weights
    if (_weightMode == STATIC)
    {
        OpenThreads::ScopedLock<OpenThreads::Mutex> lock(_mutex);
        if (!_dirty) updateWeightUniform(effectiveWeights(0.0));
    }
}

void MorphGeometry::setAllowWeightsOutsideUnitRange(bool allow)
{
    _allowOutside = allow;
    for (unsigned int i = 0; i < _targets.size(); ++i) _targets[i].weight = acceptWeight(i, _targets[i].weight);
    _dirty = true;
    dirtyBound();
}

void MorphGeometry::setWeightMode(WeightMode mode)
{
    if (mode != STATIC && mode != TIME_DRIVEN && mode != SEQUENCE)
    {
        detail::refuse(kOwner, "WeightMode") << int(mode) << " is unknown; using STATIC" << std::endl;
        mode = STATIC;
    }
    _weightMode = mode;
    _dirty = true;
    dirtyBound();
    updateTraversalNeed();
}

void MorphGeometry::setCurve(Curve curve)
{
    if (curve < SMOOTH_THERE_AND_BACK || curve > LINEAR_ONE_WAY)
    {
        detail::refuse(kOwner, "Curve") << int(curve) << " is unknown; using SMOOTH_THERE_AND_BACK" << std::endl;
        curve = SMOOTH_THERE_AND_BACK;
    }
    _curve = curve;
}

void MorphGeometry::setPeriod(double seconds)
{
    if (!std::isfinite(seconds) || seconds <= 0.0)
    {
        detail::refuse(kOwner, "Period") << seconds << " must be a positive number of seconds; keeping " << _period
                                         << std::endl;
        return;
    }
    _period = seconds;
}

void MorphGeometry::setMorphNormals(bool morph)
{
    _morphNormals = morph;
    _dirty = true;
}

double MorphGeometry::curveValue(double simulationTime) const
{
    // Wrapped in double before anything becomes a float.
    double cycles = simulationTime / _period;
    const double t = cycles - std::floor(cycles);
    switch (_curve)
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
    if (_weightMode == STATIC)
    {
        for (std::size_t i = 0; i < _targets.size(); ++i) weights[i] = _targets[i].weight;
    }
    else if (_weightMode == TIME_DRIVEN)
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

osg::Vec3 MorphGeometry::blendedPosition(unsigned int v, const std::vector<float>& weights) const
{
    const osg::Vec3Array* base = dynamic_cast<const osg::Vec3Array*>(getVertexArray());
    if (!base || v >= base->size()) return osg::Vec3();
    osg::Vec3 p = (*base)[v];
    for (std::size_t i = 0; i < _targets.size() && i < weights.size(); ++i)
        p += (*_targets[i].displacements)[v] * weights[i];
    return p;
}

osg::BoundingBox MorphGeometry::computeBoundingBox() const
{
    osg::BoundingBox box = osg::Geometry::computeBoundingBox();
    const osg::Vec3Array* base = dynamic_cast<const osg::Vec3Array*>(getVertexArray());
    if (!base || _targets.empty()) return box;
    // Weight range each target can take: [0,1], or wider when weights may leave it.
    std::vector<std::pair<float, float>> range(_targets.size(), {0.0f, 1.0f});
    if (_allowOutside && _weightMode != SEQUENCE)
        for (std::size_t i = 0; i < _targets.size(); ++i)
            range[i] = {std::min(0.0f, _targets[i].weight), std::max(1.0f, _targets[i].weight)};
    // Per vertex the reachable set is a box sum: per axis, add each target's extreme.
    for (std::size_t v = 0; v < base->size(); ++v)
    {
        osg::Vec3 lo = (*base)[v], hi = (*base)[v];
        for (std::size_t i = 0; i < _targets.size(); ++i)
        {
            const osg::Vec3& d = (*_targets[i].displacements)[v];
            for (int c = 0; c < 3; ++c)
            {
                const float a = d[c] * range[i].first, b = d[c] * range[i].second;
                lo[c] += std::min(a, b);
                hi[c] += std::max(a, b);
            }
        }
        box.expandBy(lo);
        box.expandBy(hi);
    }
    return box;
}

void MorphGeometry::updateTraversalNeed()
{
    const bool needs = _weightMode != STATIC;
    if (needs == _needsUpdate) return;
    _needsUpdate = needs;
    // Update traversal reaches accept() without an update callback (which
    // would be written to files and replaced on reading).
    setNumChildrenRequiringUpdateTraversal(getNumChildrenRequiringUpdateTraversal() + (needs ? 1 : -1));
}

void MorphGeometry::updateWeightUniform(const std::vector<float>& weights)
{
    if (!_weights) return;
    for (unsigned int i = 0; i < _weights->getNumElements(); ++i)
        _weights->setElement(i, i < weights.size() ? weights[i] : 0.0f);
}

void MorphGeometry::rebuild()
{
    _dirty = false;
    const unsigned int count = getVertexArray() ? getVertexArray()->getNumElements() : 0;
    const unsigned int targets = getNumTargets();

    osg::ref_ptr<osg::StateSet> ss = new osg::StateSet;
    ss->setName("osgShaderFX::MorphGeometry");
    osg::ref_ptr<osg::Program> program = new osg::Program;
    program->setName("osgShaderFX::MorphGeometry");
    program->addShader(loadShader(osg::Shader::VERTEX, "MorphGeometry.vert").get());
    program->addShader(loadShader(osg::Shader::FRAGMENT, "MorphGeometry.frag").get());
    ss->setAttributeAndModes(program.get());
    ss->addUniform(new osg::Uniform("sfx_morphColor", osg::Vec4(0.85f, 0.75f, 0.55f, 1.0f)));
    if (getColorArray() && getColorArray()->getBinding() == osg::Array::BIND_PER_VERTEX)
        ss->setDefine("SFX_MORPH_VERTEX_COLORS");

    // All targets' displacements in one buffer: target i, vertex v at i * count + v.
    const unsigned int slots = std::max(1u, targets);
    osg::ref_ptr<osg::Vec3Array> positions = new osg::Vec3Array(slots * std::max(1u, count));
    bool anyNormals = false;
    for (unsigned int i = 0; i < targets; ++i)
    {
        std::copy(_targets[i].displacements->begin(), _targets[i].displacements->end(), positions->begin() + i * count);
        anyNormals = anyNormals || _targets[i].normalDisplacements.valid();
    }
    _positionBuffer = new osg::TextureBuffer(positions.get());
    _positionBuffer->setInternalFormat(GL_RGB32F_ARB);
    // Units 6 and 7: the geometry's own textures keep the low units.
    ss->setTextureAttribute(kPositionUnit, _positionBuffer.get());
    ss->addUniform(new osg::Uniform("sfx_morphPositions", kPositionUnit));
    ss->addUniform(new osg::Uniform("sfx_morphVertexCount", int(count)));
    ss->setDefine("SFX_MORPH_TARGETS", std::to_string(slots));

    _normalBuffer = nullptr;
    if (anyNormals && _morphNormals)
    {
        osg::ref_ptr<osg::Vec3Array> normals = new osg::Vec3Array(slots * count);
        for (unsigned int i = 0; i < targets; ++i)
            if (_targets[i].normalDisplacements.valid())
                std::copy(_targets[i].normalDisplacements->begin(), _targets[i].normalDisplacements->end(),
                          normals->begin() + i * count);
        _normalBuffer = new osg::TextureBuffer(normals.get());
        _normalBuffer->setInternalFormat(GL_RGB32F_ARB);
        ss->setTextureAttribute(kNormalUnit, _normalBuffer.get());
        ss->addUniform(new osg::Uniform("sfx_morphNormals", kNormalUnit));
        ss->setDefine("SFX_MORPH_NORMALS");
    }

    _weights = new osg::Uniform(osg::Uniform::FLOAT, "sfx_morphWeights", int(slots));
    updateWeightUniform(effectiveWeights(0.0));
    if (_weightMode != STATIC)
    {
        _weights->setDataVariance(osg::Object::DYNAMIC);
        ss->setDataVariance(osg::Object::DYNAMIC);
    }
    ss->addUniform(_weights.get());
    _state = ss;
}

const osg::StateSet* MorphGeometry::getMorphStateSet()
{
    OpenThreads::ScopedLock<OpenThreads::Mutex> lock(_mutex);
    if (_dirty || !_state) rebuild();
    return _state.get();
}

void MorphGeometry::accept(osg::NodeVisitor& nv)
{
    if (!nv.validNodeMask(*this)) return;
    nv.pushOntoNodePath(this);
    if (nv.getVisitorType() == osg::NodeVisitor::UPDATE_VISITOR && _weightMode != STATIC && nv.getFrameStamp())
    {
        OpenThreads::ScopedLock<OpenThreads::Mutex> lock(_mutex);
        if (_dirty || !_state) rebuild();
        // FrameStamp's simulation time is a double: the phase is wrapped before any float.
        updateWeightUniform(effectiveWeights(nv.getFrameStamp()->getSimulationTime()));
    }
    osgUtil::CullVisitor* cv = nv.asCullVisitor();
    if (cv)
    {
        osg::ref_ptr<osg::StateSet> state;
        {
            OpenThreads::ScopedLock<OpenThreads::Mutex> lock(_mutex);
            if (_dirty || !_state) rebuild();
            state = _state;
        }
        cv->pushStateSet(state.get());
        nv.apply(*this);
        cv->popStateSet();
    }
    else
    {
        nv.apply(*this);
    }
    nv.popFromNodePath();
}

void MorphGeometry::resizeGLObjectBuffers(unsigned int maxSize)
{
    osg::Geometry::resizeGLObjectBuffers(maxSize);
    OpenThreads::ScopedLock<OpenThreads::Mutex> lock(_mutex);
    if (_state.valid()) _state->resizeGLObjectBuffers(maxSize);
}

void MorphGeometry::releaseGLObjects(osg::State* state) const
{
    osg::Geometry::releaseGLObjects(state);
    OpenThreads::ScopedLock<OpenThreads::Mutex> lock(const_cast<OpenThreads::Mutex&>(_mutex));
    if (_state.valid()) _state->releaseGLObjects(state);
}

} // namespace osgShaderFX
