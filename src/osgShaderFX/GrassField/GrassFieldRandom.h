/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 * Internal: the random numbers of GrassField's placement and procedural textures. Not installed. */
#ifndef OSGSHADERFX_GRASSFIELDRANDOM_H
#define OSGSHADERFX_GRASSFIELDRANDOM_H 1

#include <cstdint>

namespace osgShaderFX {
namespace grass {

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

} // namespace grass
} // namespace osgShaderFX

#endif
