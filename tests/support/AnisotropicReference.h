/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * The CPU reference of AnisotropicEffect, in double precision with GLM
 * (which mirrors GLSL), for a unit sphere at the origin whose strand tangents
 * circle the z axis: what a pixel of a render should show. Written from the
 * model's formulas, not from the effect's code; shared by the render tests
 * and the error-against-run-time benchmark.
 */
#ifndef OSGSHADERFX_TESTS_ANISOTROPICREFERENCE_H
#define OSGSHADERFX_TESTS_ANISOTROPICREFERENCE_H 1

#include <osgShaderFX/AnisotropicEffect.h>

#include <glm/glm.hpp>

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
};

/// The unit sphere seen through the centre of pixel (x, y) (y counting up).
SphereHit castToUnitSphere(const PinholeView& view, int x, int y);

struct DirectionalLight
{
    glm::dvec3 direction; ///< unit, towards the light
    glm::dvec3 diffuse, specular;
};

/// The colour the effect's model gives at `hit`: the strand formula for
/// ANALYTIC; the same through a bilinear table of the effect's resolution and
/// indexing for LOOKUP_TEXTURE (so table error is part of the reference only
/// if `throughTable`); Blinn-Phong on the normal through the (L.N, N.H) table
/// for PER_VERTEX (interpolated per pixel, not per vertex).
glm::dvec3 anisotropicReference(const AnisotropicEffect& effect, const SphereHit& hit, const DirectionalLight& light,
                                bool throughTable);

} // namespace test
} // namespace osgShaderFX

#endif
