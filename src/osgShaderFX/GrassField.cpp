/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE). */
#include <osgShaderFX/GrassField.h>
#include <osgShaderFX/ShaderLoader.h>

#include <osg/AlphaFunc>
#include <osg/BlendFunc>
#include <osg/Depth>
#include <osg/Notify>
#include <osg/Texture2D>
#include <osg/TextureBuffer>
#include <osg/Timer>
#include <osgUtil/CullVisitor>
#include <osgUtil/IntersectionVisitor>
#include <osgUtil/LineSegmentIntersector>

#include <OpenThreads/ScopedLock>

#if defined(__linux__)
#    include <sys/mman.h>
#    include <unistd.h>
#endif

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace osgShaderFX {

namespace {

const double kPi = 3.14159265358979323846;
const double kMaxSway = 0.985; // the shader's clamp of the sway (the bend's sine), short of horizontal
const unsigned int kMaxWaves = 8;
const unsigned int kObjectUnit = 1; // the objects' texture buffer; the blade texture is unit 0
const double kObjectBytes = 16.0;   // one RGBA32UI texel per object
// Objects per drawable at most: a denser tile is drawn in several, so the
// shared template (8 vertices per object of the largest) stays under 400 KiB.
const unsigned int kMaxDrawObjects = 4096;

// An object's tint from its index, as the shader computes it: Fibonacci
// hashing (the top 24 bits of index * 2^32 / golden ratio; uint arithmetic
// wraps the same in both), uniform over [0, 1). Not stored, so an object is
// 16 bytes. Objects within a tile are in placement order, so neighbours in
// index are not neighbours on the ground.
float objectTint(unsigned int index)
{
    return float((std::uint32_t(index) * 0x9E3779B1u) >> 8) * (1.0f / 16777216.0f);
}

// The sine of a rotation in [0, pi) from its cosine, as the shader computes it.
float rotationSine(float cosine)
{
    return std::sqrt(std::max(0.0f, 1.0f - cosine * cosine));
}

// An object's shape in one 32-bit word, beside its root's three floats (one
// RGBA32UI texel, 16 bytes): the rotation's cosine in 1022 steps of [-1, 1]
// (bits 0-9, so -1, 0 and 1 are exact), width and height each in 2047 steps
// of their range (bits 10-20 and 21-31; the ends exact). `scale` is the
// shader's sfx_grassShape: (width min, width step, height min, height step).
const std::uint32_t kCosineSteps = 1022, kSizeSteps = 2047;

osg::Vec4 shapeScale(const osg::Vec2& widthRange, const osg::Vec2& heightRange)
{
    return osg::Vec4(widthRange.x(), (widthRange.y() - widthRange.x()) / float(kSizeSteps), heightRange.x(),
                     (heightRange.y() - heightRange.x()) / float(kSizeSteps));
}

// The nearest of steps + 1 values lo + k / perStep, k = 0..steps (0 for NaN).
std::uint32_t quantize(float value, float lo, float perStep, std::uint32_t steps)
{
    const float k = (value - lo) * perStep + 0.5f;
    return k > 0.0f ? std::min(std::uint32_t(k), steps) : 0u;
}

// `perStep`: steps per unit of cosine, width and height (0 for an empty range).
std::uint32_t encodeShape(float cosine, float width, float height, const osg::Vec4& scale, const osg::Vec3& perStep)
{
    return quantize(cosine, -1.0f, perStep.x(), kCosineSteps) |
           quantize(width, scale.x(), perStep.y(), kSizeSteps) << 10 |
           quantize(height, scale.z(), perStep.z(), kSizeSteps) << 21;
}

// As GrassField.vert decodes it.
void decodeShape(std::uint32_t word, const osg::Vec4& scale, float& cosine, float& width, float& height)
{
    cosine = float(word & 1023u) * (2.0f / float(kCosineSteps)) - 1.0f;
    width = scale.x() + float((word >> 10) & 2047u) * scale.y();
    height = scale.z() + float(word >> 21) * scale.w();
}

std::uint32_t floatBits(float f)
{
    std::uint32_t u;
    std::memcpy(&u, &f, sizeof(u));
    return u;
}

float bitsFloat(std::uint32_t u)
{
    float f;
    std::memcpy(&f, &u, sizeof(f));
    return f;
}

// splitmix64: the same sequence on every machine and compiler, unlike the
// standard distributions.
class Random
{
public:
    explicit Random(std::uint64_t seed) : _state(seed * 0x9E3779B97F4A7C15ull + 0x632BE59BD9B4E019ull) {}
    std::uint64_t next()
    {
        std::uint64_t z = (_state += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }
    /// Uniform in [0, 1) from the top 24 bits: exact in float.
    float unit() { return float(next() >> 40) * (1.0f / 16777216.0f); }
    float between(float a, float b) { return a + (b - a) * unit(); }

private:
    std::uint64_t _state;
};

bool finite(const osg::Vec2& v)
{
    return std::isfinite(v.x()) && std::isfinite(v.y());
}

void warn(const char* property, const std::string& what)
{
    OSG_WARN << "osgShaderFX::GrassField: " << property << " " << what << std::endl;
}

// A few dozen blades on a 64x128 texture: alpha is coverage, green darker at the root.
osg::ref_ptr<osg::Image> createGrassImage()
{
    const int w = 64, h = 128;
    osg::ref_ptr<osg::Image> image = new osg::Image;
    image->allocateImage(w, h, 1, GL_RGBA, GL_UNSIGNED_BYTE);
    std::fill(image->data(), image->data() + image->getTotalSizeInBytes(), 0);
    Random random(20090601);
    for (int blade = 0; blade < 14; ++blade)
    {
        const float base = random.between(6.0f, w - 6.0f), lean = random.between(-14.0f, 14.0f);
        const float top = random.between(0.55f, 1.0f) * (h - 1), halfWidth = random.between(1.5f, 3.0f);
        for (int y = 0; y <= int(top); ++y)
        {
            const float t = y / top;
            const float centre = base + lean * t * t, half = halfWidth * (1.0f - t);
            for (int x = int(centre - half - 1); x <= int(centre + half + 1); ++x)
            {
                if (x < 0 || x >= w) continue;
                const float cover = std::clamp(half + 0.5f - std::fabs(x + 0.5f - centre), 0.0f, 1.0f);
                unsigned char* p = image->data(x, y);
                const unsigned char a = static_cast<unsigned char>(cover * 255.0f);
                if (a <= p[3]) continue;
                p[0] = static_cast<unsigned char>(40 + 50 * t);
                p[1] = static_cast<unsigned char>(110 + 90 * t);
                p[2] = static_cast<unsigned char>(25 + 20 * t);
                p[3] = a;
            }
        }
    }
    image->setFileName("GrassField procedural grass");
    return image;
}

// Mottled earth and moss, 64x64, tiling.
osg::ref_ptr<osg::Image> createGroundImage()
{
    const int n = 64;
    osg::ref_ptr<osg::Image> image = new osg::Image;
    image->allocateImage(n, n, 1, GL_RGB, GL_UNSIGNED_BYTE);
    Random random(1998);
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x)
        {
            const float noise = random.unit();
            const float wave = 0.5f + 0.25f * float(std::sin(x * 2 * kPi / n * 3) * std::cos(y * 2 * kPi / n * 2));
            unsigned char* p = image->data(x, y);
            p[0] = static_cast<unsigned char>(70 + 40 * wave + 20 * noise);
            p[1] = static_cast<unsigned char>(75 + 50 * wave + 20 * noise);
            p[2] = static_cast<unsigned char>(35 + 15 * noise);
        }
    image->setFileName("GrassField procedural ground");
    return image;
}

// Room for `size` elements, its pages made resident in one call where Linux
// can (MADV_POPULATE_WRITE, 5.14+): first touching them one by one costs a
// fault per 4 KiB page, measured here at 14 ms for 4 MiB against 1.4 ms
// populated, more than placing 100k objects takes.
template <typename A> void reservePopulated(A& array, std::size_t size)
{
    array.reserve(size);
#if defined(__linux__) && defined(MADV_POPULATE_WRITE)
    const std::uintptr_t page = std::uintptr_t(sysconf(_SC_PAGESIZE));
    const std::uintptr_t data = reinterpret_cast<std::uintptr_t>(array.asVector().data());
    const std::uintptr_t begin = (data + page - 1) & ~(page - 1);
    const std::uintptr_t end = (data + size * sizeof(typename A::ElementDataType)) & ~(page - 1);
    if (end > begin)
        madvise(reinterpret_cast<void*>(begin), end - begin, MADV_POPULATE_WRITE); // a hint: failure is fine
#endif
}

osg::ref_ptr<osg::Texture2D> texture(osg::Image* image, bool repeat)
{
    osg::ref_ptr<osg::Texture2D> t = new osg::Texture2D(image);
    const osg::Texture::WrapMode wrap = repeat ? osg::Texture::REPEAT : osg::Texture::CLAMP_TO_EDGE;
    t->setWrap(osg::Texture::WRAP_S, wrap);
    t->setWrap(osg::Texture::WRAP_T, wrap);
    t->setFilter(osg::Texture::MIN_FILTER, osg::Texture::LINEAR_MIPMAP_LINEAR);
    t->setFilter(osg::Texture::MAG_FILTER, osg::Texture::LINEAR);
    return t;
}

// The tile's bound, not the template's: a ComputeBoundingBoxCallback.
class TileBound : public osg::Drawable::ComputeBoundingBoxCallback
{
public:
    explicit TileBound(const osg::BoundingBox& box) : _box(box) {}
    osg::BoundingBox computeBound(const osg::Drawable&) const override { return _box; }

private:
    osg::BoundingBox _box;
};

} // namespace

GrassField::GrassField()
    : _areaMin(-10.0f, -10.0f), _areaMax(10.0f, 10.0f), _groundHeight(0.0f), _count(2000), _density(0.0f), _seed(1),
      _widthRange(0.3f, 0.5f), _heightRange(0.4f, 0.7f), _randomRotation(true), _groundMode(GROUND_AUTO),
      _colorShift(0.6f), _windDirection(1.0f, 0.3f), _windStrength(1.0f), _sineMethod(POLYNOMIAL), _taylorOrder(7),
      _transparency(ALPHA_TEST), _alphaCutoff(0.5f), _fadeRange(0.0f, 0.0f), _tileSize(8.0f)
{
    Wave slow, quick;
    // Frequencies exact in float (dyadic), so whole numbers of cycles fit in round times.
    slow.amplitude = 0.35f, slow.frequency = 0.375f, slow.wavelength = 9.0f, slow.phase = 0.0f;
    quick.amplitude = 0.12f, quick.frequency = 1.25f, quick.wavelength = 2.5f, quick.phase = 1.0f;
    _waves = {slow, quick};
    updateTraversalNeed();
}

GrassField::GrassField(const GrassField& c, const osg::CopyOp& copyop)
    : osg::Node(c, copyop), _areaMin(c._areaMin), _areaMax(c._areaMax), _groundHeight(c._groundHeight),
      _groundNode(c._groundNode), _count(c._count), _density(c._density), _seed(c._seed), _widthRange(c._widthRange),
      _heightRange(c._heightRange), _randomRotation(c._randomRotation), _groundMode(c._groundMode),
      _grassImage(c._grassImage), _colorShift(c._colorShift), _windDirection(c._windDirection),
      _windStrength(c._windStrength), _waves(c._waves), _sineMethod(c._sineMethod), _taylorOrder(c._taylorOrder),
      _transparency(c._transparency), _alphaCutoff(c._alphaCutoff), _fadeRange(c._fadeRange), _thinning(c._thinning),
      _tileSize(c._tileSize)
{
    updateTraversalNeed();
}

GrassField::~GrassField() {}

void GrassField::dirty()
{
    _dirty = true;
    dirtyBound();
}

void GrassField::setAreaMin(const osg::Vec2& v)
{
    if (!finite(v)) return warn("AreaMin", "must be finite; keeping the previous one");
    _areaMin = v;
    dirty();
}

void GrassField::setAreaMax(const osg::Vec2& v)
{
    if (!finite(v)) return warn("AreaMax", "must be finite; keeping the previous one");
    _areaMax = v;
    dirty();
}

void GrassField::setGroundHeight(float z)
{
    if (!std::isfinite(z)) return warn("GroundHeight", "must be finite; keeping the previous one");
    _groundHeight = z;
    dirty();
}

void GrassField::setGroundNode(osg::Node* node)
{
    _groundNode = node;
    dirty();
}

void GrassField::setCount(unsigned int count)
{
    if (count > getMaxCount())
    {
        OSG_WARN << "osgShaderFX::GrassField: Count " << count << " refused: the limit is " << getMaxCount()
                 << " objects, and " << count << " would need " << (double(count) * kObjectBytes / (1024.0 * 1024.0))
                 << " MiB for their data alone; keeping " << _count << std::endl;
        return;
    }
    _count = count;
    dirty();
}

void GrassField::setDensity(float density)
{
    if (!std::isfinite(density) || density < 0.0f)
    {
        warn("Density", std::to_string(density) + " must be a non-negative number; using 0 (the count decides)");
        density = 0.0f;
    }
    _density = density;
    dirty();
}

void GrassField::setSeed(unsigned int seed)
{
    _seed = seed;
    dirty();
}

namespace {

osg::Vec2 validRange(const char* property, const osg::Vec2& range, const osg::Vec2& previous, float maximum)
{
    if (!finite(range) || range.x() < 0.0f || range.y() < range.x() || range.y() > maximum)
    {
        const float lo = std::isfinite(range.x()) ? std::clamp(range.x(), 0.0f, maximum) : previous.x();
        const float hi = std::isfinite(range.y()) ? std::clamp(range.y(), lo, maximum) : std::max(lo, previous.y());
        OSG_WARN << "osgShaderFX::GrassField: " << property << " (" << range.x() << ", " << range.y()
                 << ") must satisfy 0 <= min <= max <= " << maximum << "; using (" << lo << ", " << hi << ")"
                 << std::endl;
        return osg::Vec2(lo, hi);
    }
    return range;
}

} // namespace

void GrassField::setWidthRange(const osg::Vec2& minMax)
{
    _widthRange = validRange("WidthRange", minMax, _widthRange, 100.0f);
    dirty();
}

void GrassField::setHeightRange(const osg::Vec2& minMax)
{
    _heightRange = validRange("HeightRange", minMax, _heightRange, 100.0f);
    dirty();
}

void GrassField::setRandomRotation(bool on)
{
    _randomRotation = on;
    dirty();
}

void GrassField::setGroundMode(GroundMode mode)
{
    if (mode != GROUND_AUTO && mode != GROUND_ON && mode != GROUND_OFF) mode = GROUND_AUTO;
    _groundMode = mode;
    dirty();
}

void GrassField::setGrassImage(osg::Image* image)
{
    _grassImage = image;
    dirty();
}

void GrassField::setColorShift(float strength)
{
    if (!std::isfinite(strength) || strength < 0.0f || strength > 1.0f)
    {
        const float safe = std::isfinite(strength) ? std::clamp(strength, 0.0f, 1.0f) : 0.0f;
        warn("ColorShift", std::to_string(strength) + " is outside 0..1; using " + std::to_string(safe));
        strength = safe;
    }
    _colorShift = strength;
    dirty();
}

void GrassField::setWindDirection(const osg::Vec2& direction)
{
    if (!finite(direction) || direction.length2() == 0.0f)
        return warn("WindDirection", "must be finite and non-zero; keeping the previous one");
    _windDirection = direction;
    dirty();
}

void GrassField::setWindStrength(float strength)
{
    if (!std::isfinite(strength) || strength < 0.0f || strength > 4.0f)
    {
        const float safe = std::isfinite(strength) ? std::clamp(strength, 0.0f, 4.0f) : 0.0f;
        warn("WindStrength", std::to_string(strength) + " is outside 0..4; using " + std::to_string(safe));
        strength = safe;
    }
    _windStrength = strength;
    dirty();
    updateTraversalNeed();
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
            !std::isfinite(w.phase) || w.wavelength <= 0.0f || w.frequency < 0.0f)
        {
            warn("Waves", "wave " + std::to_string(i) +
                              " needs finite values, a positive wavelength and a non-negative frequency; ignored");
            continue;
        }
        kept.push_back(w);
    }
    _waves = kept;
    dirty();
    updateTraversalNeed();
}

void GrassField::setSineMethod(SineMethod method)
{
    if (method != NATIVE_SINE && method != TAYLOR && method != POLYNOMIAL) method = POLYNOMIAL;
    _sineMethod = method;
    dirty();
}

void GrassField::setTaylorOrder(int order)
{
    if (order < 1 || order > 15 || order % 2 == 0)
    {
        const int safe = std::clamp(order | 1, 1, 15);
        warn("TaylorOrder", std::to_string(order) + " must be odd, 1..15; using " + std::to_string(safe));
        order = safe;
    }
    _taylorOrder = order;
    dirty();
}

void GrassField::setTransparency(Transparency t)
{
    if (t != ALPHA_TEST && t != ALPHA_TO_COVERAGE && t != SORTED_BLEND) t = ALPHA_TEST;
    _transparency = t;
    dirty();
}

void GrassField::setAlphaCutoff(float cutoff)
{
    if (!std::isfinite(cutoff) || cutoff < 0.0f || cutoff > 1.0f)
    {
        const float safe = std::isfinite(cutoff) ? std::clamp(cutoff, 0.0f, 1.0f) : 0.5f;
        warn("AlphaCutoff", std::to_string(cutoff) + " is outside 0..1; using " + std::to_string(safe));
        cutoff = safe;
    }
    _alphaCutoff = cutoff;
    dirty();
}

void GrassField::setFadeRange(const osg::Vec2& startEnd)
{
    if (!finite(startEnd) || startEnd.x() < 0.0f || startEnd.y() < startEnd.x())
    {
        warn("FadeRange", "must satisfy 0 <= start <= end; fading switched off");
        _fadeRange = osg::Vec2();
    }
    else
        _fadeRange = startEnd;
    dirty();
}

void GrassField::setThinning(bool on)
{
    _thinning = on;
    dirty();
}

void GrassField::setTileSize(float size)
{
    if (!std::isfinite(size) || size < 0.5f || size > 1000.0f)
    {
        const float safe = std::isfinite(size) ? std::clamp(size, 0.5f, 1000.0f) : 8.0f;
        warn("TileSize", std::to_string(size) + " is outside 0.5..1000; using " + std::to_string(safe));
        size = safe;
    }
    _tileSize = size;
    dirty();
}

void GrassField::updateTraversalNeed()
{
    const bool needs = _windStrength > 0.0f && !_waves.empty();
    if (needs == _needsUpdate) return;
    _needsUpdate = needs;
    setNumChildrenRequiringUpdateTraversal(getNumChildrenRequiringUpdateTraversal() + (needs ? 1 : -1));
}

std::vector<double> GrassField::wavePhases(double t) const
{
    std::vector<double> phases;
    for (const Wave& w : _waves)
    {
        // 2 pi f t + phase, wrapped in double: the cycles' integer part goes first.
        const double cycles = double(w.frequency) * t;
        const double fraction = cycles - std::floor(cycles);
        double phase = 2.0 * kPi * fraction + double(w.phase);
        phase -= 2.0 * kPi * std::floor((phase + kPi) / (2.0 * kPi));
        phases.push_back(phase);
    }
    return phases;
}

double GrassField::methodSine(SineMethod method, int order, double x)
{
    if (method == NATIVE_SINE) return std::sin(x);
    if (method == TAYLOR)
    {
        double term = x, sum = x;
        for (int n = 3; n <= order; n += 2)
        {
            term *= -x * x / double((n - 1) * n);
            sum += term;
        }
        return sum;
    }
    const double x2 = x * x;
    return x * (kPi * kPi - x2) * (0.101253748130879 + x2 * (-0.00653072690477553 + x2 * 0.000145281186131652));
}

double GrassField::sineMethodError(SineMethod method, int order)
{
    if (method == NATIVE_SINE) return 1e-6; // float sin on the wrapped argument
    double worst = 0.0;
    for (int i = 0; i <= 4000; ++i)
    {
        const double x = -kPi + 2.0 * kPi * i / 4000.0;
        worst = std::max(worst, std::fabs(methodSine(method, order, x) - std::sin(x)));
    }
    return worst;
}

double GrassField::bendAngle(double x, double y, double t) const
{
    if (_windStrength <= 0.0f || _waves.empty()) return 0.0;
    osg::Vec2d direction(_windDirection.x(), _windDirection.y());
    direction.normalize();
    const double along = direction.x() * x + direction.y() * y;
    const std::vector<double> phases = wavePhases(t);
    double sway = 0.0;
    for (std::size_t k = 0; k < _waves.size(); ++k)
        sway += _waves[k].amplitude * std::sin(phases[k] - 2.0 * kPi / _waves[k].wavelength * along);
    return std::asin(std::clamp(sway * _windStrength, -kMaxSway, kMaxSway));
}

osg::Vec3d GrassField::topOffset(double height, double angle) const
{
    osg::Vec2d direction(_windDirection.x(), _windDirection.y());
    direction.normalize();
    return osg::Vec3d(direction.x() * std::sin(angle), direction.y() * std::sin(angle), std::cos(angle)) * height;
}

void GrassField::place(const std::function<void(const osg::Vec4&, const osg::Vec4&)>& emit)
{
    const osg::Vec2 lo(std::min(_areaMin.x(), _areaMax.x()), std::min(_areaMin.y(), _areaMax.y()));
    const osg::Vec2 hi(std::max(_areaMin.x(), _areaMax.x()), std::max(_areaMin.y(), _areaMax.y()));
    double wanted = _count;
    if (_density > 0.0f) wanted = double(_density) * (hi.x() - lo.x()) * (hi.y() - lo.y());
    if (wanted > getMaxCount())
    {
        OSG_WARN << "osgShaderFX::GrassField: Density " << _density << " over the area asks for " << wanted
                 << " objects, beyond the limit of " << getMaxCount() << " ("
                 << wanted * kObjectBytes / (1024.0 * 1024.0) << " MiB); using " << getMaxCount() << std::endl;
        wanted = getMaxCount();
    }
    const unsigned int count = static_cast<unsigned int>(wanted);
    Random random(_seed);
    unsigned int placed = 0;
    auto push = [&](const osg::Vec3& root) {
        const float rotation = _randomRotation ? random.between(0.0f, float(kPi)) : 0.0f;
        const float width = random.between(_widthRange.x(), _widthRange.y());
        const float height = random.between(_heightRange.x(), _heightRange.y());
        random.next(); // once the tint; still drawn, so that placement stays as it was
        // The angle, not its cosine: the pass that only bins the roots needs no trigonometry.
        emit(osg::Vec4(root, rotation), osg::Vec4(width, height, 0.0f, 0.0f));
        ++placed;
    };

    if (!_groundNode)
    {
        for (unsigned int i = 0; i < count; ++i)
        {
            const float x = random.between(lo.x(), hi.x()), y = random.between(lo.y(), hi.y());
            push(osg::Vec3(x, y, _groundHeight));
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
    unsigned int tried = 0;
    while (placed < count && tried < attempts)
    {
        osg::ref_ptr<osgUtil::IntersectorGroup> group = new osgUtil::IntersectorGroup;
        std::vector<osg::ref_ptr<osgUtil::LineSegmentIntersector>> rays;
        const unsigned int batch = std::min(4096u, attempts - tried);
        for (unsigned int i = 0; i < batch; ++i)
        {
            const float x = random.between(lo.x(), hi.x()), y = random.between(lo.y(), hi.y());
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
            if (normal.z() > 0.5f) push(hit.getWorldIntersectPoint());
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

void GrassField::rebuild()
{
    const osg::Timer_t start = osg::Timer::instance()->tick();
    _dirty = false;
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
        minX = std::min(_areaMin.x(), _areaMax.x()), maxX = std::max(_areaMin.x(), _areaMax.x());
        minY = std::min(_areaMin.y(), _areaMax.y()), maxY = std::max(_areaMin.y(), _areaMax.y());
    }
    const int tilesX = std::max(1, int(std::ceil((maxX - minX) / _tileSize + 1e-6f)));
    const int tilesY = std::max(1, int(std::ceil((maxY - minY) / _tileSize + 1e-6f)));
    const float perTile = 1.0f / _tileSize;
    auto tileOf = [&](const osg::Vec4& r) {
        const int tx = std::clamp(int((r.x() - minX) * perTile), 0, tilesX - 1);
        const int ty = std::clamp(int((r.y() - minY) * perTile), 0, tilesY - 1);
        return ty * tilesX + tx;
    };
    std::vector<unsigned int> tileStart(std::size_t(tilesX) * tilesY + 1, 0);
    n = 0;
    forEachObject([&](const osg::Vec4& r, const osg::Vec4&) {
        ++tileStart[tileOf(r) + 1];
        ++n;
    });
    _numObjects = n;
    for (std::size_t t = 1; t < tileStart.size(); ++t) tileStart[t] += tileStart[t - 1];
    // All objects in one array sorted by tile, one RGBA32UI texel each (the
    // root's three floats; the rotation's cosine, width and height quantised
    // in one word): 16 bytes per object, read by the vertex stage from a
    // texture buffer in one fetch. The rotation is in [0, pi), so its sine is
    // the cosine's complement; the tint is a hash of the index.
    const osg::Vec4 scale = shapeScale(_widthRange, _heightRange);
    _objects = new osg::Vec4uiArray;
    reservePopulated(*_objects, n);
    _objects->resize(n);
    unsigned int largestDraw = 0;
    for (std::size_t t = 0; t + 1 < tileStart.size(); ++t)
        largestDraw = std::max(largestDraw, std::min(kMaxDrawObjects, tileStart[t + 1] - tileStart[t]));
    {
        std::vector<unsigned int> cursor(tileStart.begin(), tileStart.end() - 1);
        osg::Vec4uiArray& objects = *_objects;
        const osg::Vec3 perStep(0.5f * float(kCosineSteps), scale.y() > 0.0f ? 1.0f / scale.y() : 0.0f,
                                scale.w() > 0.0f ? 1.0f / scale.w() : 0.0f);
        forEachObject([&](const osg::Vec4& r, const osg::Vec4& size) {
            objects[cursor[tileOf(r)]++] =
                osg::Vec4ui(floatBits(r.x()), floatBits(r.y()), floatBits(r.z()),
                            encodeShape(std::cos(r.w()), size.x(), size.y(), scale, perStep));
        });
    }

    // The template, shared by the drawables: the largest one's objects, two
    // quads crossing at each object's centre, drawn as GL_QUADS without
    // indices or instances (in llvmpipe indices, triangles and instancing all
    // cost more per vertex; the shaders need a compatibility context anyway).
    // Vertex 8 k + j is corner j of the drawable's object k.
    osg::ref_ptr<osg::Vec3Array> corners = new osg::Vec3Array;
    corners->reserve(8 * std::size_t(largestDraw));
    for (unsigned int k = 0; k < largestDraw; ++k)
        for (float quad : {0.0f, 1.0f})
            for (const osg::Vec2& c : {osg::Vec2(0, 0), osg::Vec2(1, 0), osg::Vec2(1, 1), osg::Vec2(0, 1)})
                corners->push_back(osg::Vec3(c.x() - 0.5f, quad, c.y()));

    const bool wind = _windStrength > 0.0f && !_waves.empty();
    float maxAmplitude = 0.0f;
    for (const Wave& w : _waves) maxAmplitude += std::fabs(w.amplitude);
    const float maxSway = wind ? float(std::min(kMaxSway, double(maxAmplitude * _windStrength))) : 0.0f;
    const float reach = _heightRange.y() * maxSway + 0.5f * _widthRange.y();

    osg::ref_ptr<osg::Group> content = new osg::Group;
    osg::ref_ptr<osg::Geode> tilesGeode = new osg::Geode;
    _tiles.clear();
    for (int t = 0; t + 1 < int(tileStart.size()); ++t)
        for (unsigned int first = tileStart[t]; first < tileStart[t + 1]; first += kMaxDrawObjects)
        {
            const unsigned int count = std::min(kMaxDrawObjects, tileStart[t + 1] - first);
            osg::BoundingBox box;
            for (unsigned int i = first; i < first + count; ++i) box.expandBy(objectRoot(i));
            // Grown by what a blade can reach: its height up, its sway and half width sideways.
            box.expandBy(osg::Vec3(box.xMin() - reach, box.yMin() - reach, box.zMin()));
            box.expandBy(osg::Vec3(box.xMax() + reach, box.yMax() + reach, box.zMax() + _heightRange.y()));
            osg::ref_ptr<osg::Geometry> tile = new osg::Geometry;
            tile->setName("GrassField tile " + std::to_string(t));
            tile->setUseDisplayList(false);
            tile->setUseVertexBufferObjects(true);
            tile->setVertexArray(corners.get());
            tile->addPrimitiveSet(new osg::DrawArrays(GL_QUADS, 0, int(8 * count)));
            tile->setComputeBoundingBoxCallback(new TileBound(box));
            tile->getOrCreateStateSet()->addUniform(new osg::Uniform("sfx_grassFirstObject", int(first)));
            tilesGeode->addDrawable(tile.get());
            _tiles.push_back(tile);
        }
    content->addChild(tilesGeode.get());

    // Shared state: program, object buffer, texture, wind and look.
    osg::StateSet* ss = tilesGeode->getOrCreateStateSet();
    osg::ref_ptr<osg::Program> program = new osg::Program;
    program->setName("osgShaderFX::GrassField");
    program->addShader(loadShader(osg::Shader::VERTEX, "GrassField.vert").get());
    program->addShader(loadShader(osg::Shader::FRAGMENT, "GrassField.frag").get());
    ss->setAttributeAndModes(program.get());
    osg::ref_ptr<osg::TextureBuffer> objectBuffer = new osg::TextureBuffer(_objects.get());
    objectBuffer->setInternalFormat(GL_RGBA32UI_EXT);
    ss->setTextureAttribute(kObjectUnit, objectBuffer.get());
    ss->addUniform(new osg::Uniform("sfx_grassObjects", int(kObjectUnit)));
    ss->addUniform(new osg::Uniform("sfx_grassShape", scale));
    // Alpha tested, the blades keep their coverage in the far mipmap levels (plain box-filtered
    // levels average the alpha below the cut-off and distant grass vanishes).
    osg::ref_ptr<osg::Image> blades = _grassImage.valid() ? _grassImage.get() : createGrassImage().get();
    if (_transparency != SORTED_BLEND)
        if (osg::ref_ptr<osg::Image> covered = createCoverageMipmaps(*blades, _alphaCutoff)) blades = covered;
    ss->setTextureAttribute(0, texture(blades.get(), false));
    ss->addUniform(new osg::Uniform("sfx_grassTexture", 0));
    ss->addUniform(new osg::Uniform("sfx_grassColorShift", _colorShift));
    ss->addUniform(new osg::Uniform("sfx_grassAlphaCutoff", _alphaCutoff));
    ss->setMode(GL_CULL_FACE, osg::StateAttribute::OFF); // blades are seen from both sides
    ss->setDefine("SFX_GRASS_SINE", std::to_string(int(_sineMethod)));
    if (_sineMethod == TAYLOR) ss->setDefine("SFX_GRASS_TAYLOR_ORDER", std::to_string(_taylorOrder));
    if (_colorShift > 0.0f) ss->setDefine("SFX_GRASS_COLOR_SHIFT");
    if (_fadeRange.y() > 0.0f)
    {
        ss->setDefine("SFX_GRASS_FADE");
        if (_thinning) ss->setDefine("SFX_GRASS_THINNING");
        ss->addUniform(new osg::Uniform("sfx_grassFade", _fadeRange));
    }
    if (_transparency == SORTED_BLEND)
    {
        // The thesis's look, but tiles (not objects) sorted, and depth tested against the scene.
        ss->setAttributeAndModes(new osg::BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA));
        ss->setAttributeAndModes(new osg::Depth(osg::Depth::LESS, 0.0, 1.0, false));
        ss->setRenderingHint(osg::StateSet::TRANSPARENT_BIN);
    }
    else
    {
        ss->setDefine("SFX_GRASS_ALPHA_TEST");
        if (_transparency == ALPHA_TO_COVERAGE) ss->setMode(GL_SAMPLE_ALPHA_TO_COVERAGE_ARB, osg::StateAttribute::ON);
    }
    _phases = nullptr;
    if (wind)
    {
        ss->setDefine("SFX_GRASS_WIND");
        ss->setDefine("SFX_GRASS_WAVES", std::to_string(_waves.size()));
        osg::Vec2 direction = _windDirection;
        direction.normalize();
        ss->addUniform(new osg::Uniform("sfx_grassWind", osg::Vec3(direction, _windStrength)));
        _phases = new osg::Uniform(osg::Uniform::FLOAT_VEC4, "sfx_grassWaves", int(_waves.size()));
        _phases->setDataVariance(osg::Object::DYNAMIC);
        ss->setDataVariance(osg::Object::DYNAMIC);
        ss->addUniform(_phases.get());
        updateWind(0.0);
    }

    // The ground quad.
    const bool ground = _groundMode == GROUND_ON || (_groundMode == GROUND_AUTO && !_groundNode);
    if (ground)
    {
        const osg::Vec2 lo(std::min(_areaMin.x(), _areaMax.x()), std::min(_areaMin.y(), _areaMax.y()));
        const osg::Vec2 hi(std::max(_areaMin.x(), _areaMax.x()), std::max(_areaMin.y(), _areaMax.y()));
        osg::ref_ptr<osg::Geometry> quad = new osg::Geometry;
        osg::ref_ptr<osg::Vec3Array> v = new osg::Vec3Array;
        osg::ref_ptr<osg::Vec2Array> uv = new osg::Vec2Array;
        const float repeat = 0.5f; // the texture every two metres
        for (const osg::Vec2& c : {osg::Vec2(0, 0), osg::Vec2(1, 0), osg::Vec2(1, 1), osg::Vec2(0, 1)})
        {
            const osg::Vec2 p(lo.x() + (hi.x() - lo.x()) * c.x(), lo.y() + (hi.y() - lo.y()) * c.y());
            v->push_back(osg::Vec3(p, _groundHeight));
            uv->push_back(p * repeat);
        }
        quad->setVertexArray(v.get());
        quad->setTexCoordArray(0, uv.get());
        quad->setNormalArray(new osg::Vec3Array(1, &osg::Z_AXIS), osg::Array::BIND_OVERALL);
        quad->addPrimitiveSet(new osg::DrawArrays(GL_QUADS, 0, 4));
        osg::ref_ptr<osg::Geode> groundGeode = new osg::Geode;
        groundGeode->setName("GrassField ground");
        groundGeode->addDrawable(quad.get());
        osg::StateSet* gs = groundGeode->getOrCreateStateSet();
        osg::ref_ptr<osg::Program> gp = new osg::Program;
        gp->setName("osgShaderFX::GrassField ground");
        gp->addShader(loadShader(osg::Shader::VERTEX, "GrassFieldGround.vert").get());
        gp->addShader(loadShader(osg::Shader::FRAGMENT, "GrassFieldGround.frag").get());
        gs->setAttributeAndModes(gp.get());
        gs->setTextureAttribute(0, texture(createGroundImage().get(), true));
        gs->addUniform(new osg::Uniform("sfx_groundTexture", 0));
        content->insertChild(0, groundGeode.get());
    }
    _content = content;
    _buildSeconds = osg::Timer::instance()->delta_s(start, osg::Timer::instance()->tick());
    OSG_INFO << "osgShaderFX::GrassField: built " << n << " objects in " << _tiles.size() << " tiles in "
             << _buildSeconds * 1000.0 << " ms" << std::endl;
}

void GrassField::updateWind(double t)
{
    if (!_phases) return;
    const std::vector<double> phases = wavePhases(t);
    for (std::size_t k = 0; k < _waves.size(); ++k)
        _phases->setElement(
            static_cast<unsigned int>(k),
            osg::Vec4(_waves[k].amplitude, float(2.0 * kPi / _waves[k].wavelength), float(phases[k]), 0.0f));
}

void GrassField::build()
{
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
    decodeShape((*_objects)[i].w(), shapeScale(_widthRange, _heightRange), cosine, width, height);
    const osg::Vec3 root = objectRoot(i);
    rootRotation.set(root.x(), root.y(), root.z(), cosine);
    size.set(width, height, objectTint(i), rotationSine(cosine));
}

osg::Vec3 GrassField::objectRoot(unsigned int i) const
{
    const osg::Vec4ui& o = (*_objects)[i];
    return osg::Vec3(bitsFloat(o.x()), bitsFloat(o.y()), bitsFloat(o.z()));
}

osg::ref_ptr<osg::Image> GrassField::createCoverageMipmaps(const osg::Image& source, float cutoff)
{
    const int w0 = source.s(), h0 = source.t();
    auto powerOfTwo = [](int v) { return v > 0 && (v & (v - 1)) == 0; };
    if (source.getPixelFormat() != GL_RGBA || source.getDataType() != GL_UNSIGNED_BYTE || source.r() != 1 ||
        source.isMipmap() || !powerOfTwo(w0) || !powerOfTwo(h0) || !(cutoff > 0.0f && cutoff < 1.0f))
        return nullptr;
    // Each level box-filtered from the one above, unscaled (colour weighted by alpha, so
    // transparent texels do not darken the blades); its alpha then scaled so that the fraction of
    // texels passing the cut-off is level 0's.
    struct Level
    {
        int w, h;
        std::vector<float> rgba; // unscaled, 0..1
    };
    // Level 0 is read from the source itself; levels 1 and on are kept unscaled in floats.
    const unsigned char* base = source.data();
    const std::size_t rowStep = source.getRowStepInBytes();
    auto sourceTexel = [&](int x, int y, int c) { return base[std::size_t(y) * rowStep + 4 * x + c] / 255.0f; };
    std::vector<Level> levels;
    int w = w0, h = h0;
    while (w > 1 || h > 1)
    {
        const Level* up = levels.empty() ? nullptr : &levels.back();
        auto texel = [&](int x, int y, int c) {
            return up ? up->rgba[(std::size_t(y) * w + x) * 4 + c] : sourceTexel(x, y, c);
        };
        Level next{std::max(1, w / 2), std::max(1, h / 2), {}};
        next.rgba.assign(std::size_t(next.w) * next.h * 4, 0.0f);
        for (int y = 0; y < next.h; ++y)
            for (int x = 0; x < next.w; ++x)
            {
                float sum[4] = {0, 0, 0, 0}, plain[3] = {0, 0, 0};
                for (int dy = 0; dy < 2; ++dy)
                    for (int dx = 0; dx < 2; ++dx)
                    {
                        const int sx = std::min(w - 1, 2 * x + dx), sy = std::min(h - 1, 2 * y + dy);
                        const float a = texel(sx, sy, 3);
                        for (int c = 0; c < 3; ++c) sum[c] += texel(sx, sy, c) * a, plain[c] += texel(sx, sy, c);
                        sum[3] += a;
                    }
                float* q = &next.rgba[(std::size_t(y) * next.w + x) * 4];
                for (int c = 0; c < 3; ++c) q[c] = sum[3] > 0.0f ? sum[c] / sum[3] : plain[c] / 4.0f;
                q[3] = sum[3] / 4.0f;
            }
        w = next.w, h = next.h;
        levels.push_back(std::move(next));
    }
    auto passing = [cutoff](const Level& l, float scale) {
        std::size_t k = 0;
        for (std::size_t i = 3; i < l.rgba.size(); i += 4) k += std::min(1.0f, l.rgba[i] * scale) >= cutoff;
        return double(k) / (l.rgba.size() / 4);
    };
    std::size_t passing0 = 0;
    for (int y = 0; y < h0; ++y)
        for (int x = 0; x < w0; ++x) passing0 += sourceTexel(x, y, 3) >= cutoff;
    const double target = double(passing0) / (std::size_t(w0) * h0);

    std::size_t total = std::size_t(w0) * h0 * 4;
    osg::Image::MipmapDataType offsets;
    for (const Level& l : levels)
    {
        offsets.push_back(static_cast<unsigned int>(total));
        total += l.rgba.size();
    }
    unsigned char* data = new unsigned char[total];
    for (int y = 0; y < h0; ++y)
        std::copy(base + y * rowStep, base + y * rowStep + 4 * w0, data + std::size_t(y) * w0 * 4);
    std::size_t at = std::size_t(w0) * h0 * 4;
    for (const Level& l : levels)
    {
        // Coverage grows with the scale in steps: find the step at level 0's coverage and take
        // the scale on whichever side of it comes closer, but not one passing nothing.
        float lo = 0.0f, hi = 1.0f;
        while (hi < 256.0f && passing(l, hi) < target) hi *= 2.0f;
        for (int step = 0; step < 24; ++step)
        {
            const float mid = 0.5f * (lo + hi);
            (passing(l, mid) < target ? lo : hi) = mid;
        }
        // Never none: a level too small to hold level 0's fraction (1 x 1 holds 0 or 1) keeps some
        // grass rather than none, so a distant field stays green instead of vanishing.
        const double below = passing(l, lo), above = passing(l, hi);
        const float scale = below > 0.0 && std::fabs(below - target) < std::fabs(above - target) ? lo : hi;
        for (std::size_t k = 0; k < l.rgba.size(); ++k)
        {
            const float v = k % 4 == 3 ? std::min(1.0f, l.rgba[k] * scale) : l.rgba[k];
            data[at++] = static_cast<unsigned char>(v * 255.0f + 0.5f);
        }
    }
    osg::ref_ptr<osg::Image> image = new osg::Image;
    image->setImage(w0, h0, 1, GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE, data, osg::Image::USE_NEW_DELETE);
    image->setMipmapLevels(offsets);
    image->setFileName(source.getFileName());
    return image;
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

osg::BoundingSphere GrassField::computeBound() const
{
    // From the parameters alone, so no build is needed to cull the field.
    osg::BoundingBox box;
    const float reach = _heightRange.y() * float(kMaxSway) + _widthRange.y();
    if (_groundNode.valid())
    {
        const osg::BoundingSphere g = _groundNode->getBound();
        if (!g.valid()) return osg::BoundingSphere();
        box.expandBy(g);
        box.expandBy(box.corner(7) + osg::Vec3(reach, reach, _heightRange.y()));
        box.expandBy(box.corner(0) - osg::Vec3(reach, reach, 0.0f));
    }
    else
    {
        box.expandBy(osg::Vec3(_areaMin, _groundHeight));
        box.expandBy(osg::Vec3(_areaMax, _groundHeight));
        box.expandBy(box.corner(7) + osg::Vec3(reach, reach, _heightRange.y()));
        box.expandBy(box.corner(0) - osg::Vec3(reach, reach, 0.0f));
    }
    return osg::BoundingSphere(box);
}

void GrassField::traverse(osg::NodeVisitor& nv)
{
    if (nv.getVisitorType() == osg::NodeVisitor::UPDATE_VISITOR && _needsUpdate && nv.getFrameStamp())
    {
        OpenThreads::ScopedLock<OpenThreads::Mutex> lock(_mutex);
        if (_dirty || !_content) rebuild();
        updateWind(nv.getFrameStamp()->getSimulationTime());
    }
    osg::ref_ptr<osg::Group> content;
    if (nv.asCullVisitor() || nv.getVisitorType() == osg::NodeVisitor::NODE_VISITOR)
    {
        OpenThreads::ScopedLock<OpenThreads::Mutex> lock(_mutex);
        if (_dirty || !_content) rebuild();
        content = _content;
    }
    else
    {
        OpenThreads::ScopedLock<OpenThreads::Mutex> lock(_mutex);
        content = _content;
    }
    if (content.valid()) content->accept(nv);
}

void GrassField::resizeGLObjectBuffers(unsigned int maxSize)
{
    osg::Node::resizeGLObjectBuffers(maxSize);
    OpenThreads::ScopedLock<OpenThreads::Mutex> lock(_mutex);
    if (_content.valid()) _content->resizeGLObjectBuffers(maxSize);
}

void GrassField::releaseGLObjects(osg::State* state) const
{
    osg::Node::releaseGLObjects(state);
    OpenThreads::ScopedLock<OpenThreads::Mutex> lock(const_cast<OpenThreads::Mutex&>(_mutex));
    if (_content.valid()) _content->releaseGLObjects(state);
}

} // namespace osgShaderFX
