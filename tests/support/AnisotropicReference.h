/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * The CPU reference of AnisotropicEffect, in double precision with GLM
 * (which mirrors GLSL): what a pixel of a render should show. Written from the
 * model's formulas and the effect's public parameters, not from the effect's
 * code (nor its table builder); shared by the render tests and the
 * error-against-run-time benchmark.
 */
#ifndef OSGSHADERFX_TESTS_ANISOTROPICREFERENCE_H
#define OSGSHADERFX_TESTS_ANISOTROPICREFERENCE_H 1

#include <osgShaderFX/AnisotropicEffect.h>

#include <glm/glm.hpp>

#include <vector>

namespace osgShaderFX {
namespace test {

struct PinholeView
{
    glm::dvec3 eye;
    glm::dvec3 center = glm::dvec3(0.0);
    glm::dvec3 up = glm::dvec3(0.0, 0.0, 1.0);
    double fovy = 30.0; ///< degrees
    int width = 256, height = 256;
};

struct SphereHit
{
    bool hit = false;
    glm::dvec3 p, n, t, v;   ///< point, normal, tangent (around z), towards the eye
    double facing = 0.0;     ///< N.V
    double aroundAxis = 0.0; ///< |z x p|: small near the poles, where the tangent turns fast
    double u = 0.0, w = 0.0; ///< the UV sphere's texture coordinates at p (scenes::createSphereGeometry)
};

/// The unit sphere seen through the centre of pixel (x, y) (y counting up).
SphereHit castToUnitSphere(const PinholeView& view, int x, int y);

struct DirectionalLight
{
    glm::dvec3 direction; ///< unit, towards the light
    glm::dvec3 diffuse, specular;
};

/// A light as the reference sums it: directional (w = 0) or at a point (w = 1), world space.
struct ReferenceLight
{
    glm::dvec4 position; ///< w = 0: the direction towards the light; w = 1: where it is
    glm::dvec3 diffuse, specular;

    static ReferenceLight from(const DirectionalLight& l)
    {
        return {glm::dvec4(l.direction, 0.0), l.diffuse, l.specular};
    }
    /// Unit vector from `p` towards the light.
    glm::dvec3 towards(const glm::dvec3& p) const;
};

/// What the effect's model sees at a surface point (world space, unit vectors).
struct SurfacePoint
{
    glm::dvec3 p, n, v;
    glm::dvec3 tangent;                         ///< the strand direction before it is made perpendicular to n
    glm::dvec4 diffuseFactor = glm::dvec4(1.0); ///< the diffuse map's texel there (RGBA), or 1
    double specularFactor = 1.0;                ///< the specular map's alpha there, or 1
};

/// The strand tangent as the effect uses it: `tangent` without its part along `n`, unit length.
glm::dvec3 strandTangent(const glm::dvec3& tangent, const glm::dvec3& n);

/// The colour (RGB) and alpha the effect's model gives at `point`: ambient + sum over the lights of
/// k_d I_d L.N' + k_s I_s max(V.R', 0)^n, alpha k_d's. ANALYTIC evaluates the strand formula.
/// LOOKUP_TEXTURE does the same, or when `throughTable` samples a table of the effect's resolution
/// (or its LookupImage's size), indexing and filter built here from the formula at the texel centres
/// the shader addresses. PER_VERTEX: Blinn-Phong on the normal through the (L.N, N.H) table (when
/// `throughTable`), interpolated per pixel, not per vertex.
glm::dvec4 anisotropicReference(const AnisotropicEffect& effect, const SurfacePoint& point,
                                const std::vector<ReferenceLight>& lights, bool throughTable);

/// The same at a hit of the unit sphere with tangents around z, one directional light, no maps (RGB).
glm::dvec3 anisotropicReference(const AnisotropicEffect& effect, const SphereHit& hit, const DirectionalLight& light,
                                bool throughTable);

/// Whether a table lookup at `point` lands within `margin` texels of the boundary between two
/// nearest-filtered texels, where a rounding step on the GPU can pick the other one.
bool nearTexelBoundary(const AnisotropicEffect& effect, const SurfacePoint& point,
                       const std::vector<ReferenceLight>& lights, double margin);

} // namespace test
} // namespace osgShaderFX

#endif
