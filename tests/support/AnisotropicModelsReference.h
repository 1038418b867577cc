/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * AnisotropicEffect's models other than the strands', in double precision, written from the papers and the
 * glTF extension, never from the shaders:
 *   HAIR  Kajiya & Kay (1989): diffuse sin(T, L); Scheuermann (2004): two lobes sin(T', H)^e on tangents
 *         shifted along the normal, T' = (T + s N) / |T + s N|, faded by smoothstep(-1, 0, T'.H);
 *   GGX   Heitz (2014), "Understanding the masking-shadowing function": the anisotropic GGX distribution in
 *         slope form and Smith's height-correlated masking-shadowing through Lambda; glTF's
 *         KHR_materials_anisotropy for the parameters (alpha = roughness^2, alpha_t = mix(alpha, 1, s^2),
 *         alpha_b = alpha, the direction rotated counter-clockwise), glTF's metallic-roughness Fresnel;
 *   WARD  Ward (1992), "Measuring and modeling anisotropic reflection", in its angle form
 *         exp(-tan^2(theta_h) (cos^2(phi_h) / ax^2 + sin^2(phi_h) / ay^2)).
 * Radiance is pi f E (n.l), as the README says the effect lights; the guards the README states (alpha at
 * least 1e-3, n.v at least 1e-3) are applied where it says.
 */
#ifndef OSGSHADERFX_TESTS_ANISOTROPICMODELSREFERENCE_H
#define OSGSHADERFX_TESTS_ANISOTROPICMODELSREFERENCE_H 1

#include "AnisotropicReference.h"

#include <osgShaderFX/AnisotropicEffect.h>

#include <glm/glm.hpp>

#include <vector>

namespace osgShaderFX {
namespace test {

/// An orthonormal frame: n, t across it, b = n x t.
struct Frame
{
    glm::dvec3 n, t, b;
};

/// The frame of a normal and a tangent not along it (t made perpendicular to n).
Frame frameOf(const glm::dvec3& n, const glm::dvec3& tangent);

/// Heitz's anisotropic GGX distribution D(h) (1/sr) with roughness ax along f.t, ay along f.b.
double ggxDistribution(const Frame& f, const glm::dvec3& h, double ax, double ay);
/// Smith's Lambda(w) for that distribution.
double ggxLambda(const Frame& f, const glm::dvec3& w, double ax, double ay);
/// The specular BRDF without Fresnel, D G2 / (4 (n.l)(n.v)) with G2 = 1 / (1 + Lambda(l) + Lambda(v)); 0 below
/// the horizon.
double ggxSpecularBrdf(const Frame& f, const glm::dvec3& l, const glm::dvec3& v, double ax, double ay);
/// Isotropic GGX as Walter et al. (2007) write it (D = a^2 / (pi ((n.h)^2 (a^2 - 1) + 1)^2), Smith G1 per
/// direction from tan(theta)), height-correlated as Heitz: an independent form of the same model.
double isotropicGgxSpecularBrdf(const glm::dvec3& n, const glm::dvec3& l, const glm::dvec3& v, double alpha);

/// glTF's roughnesses: alpha = max(roughness^2, 1e-3) across the direction, mix(alpha, 1, s^2) along it.
void gltfAnisotropicAlphas(double roughness, double strength, double& alongDirection, double& across);
/// The direction the anisotropy stretches along: `direction` (tangent space, glTF's texture's RG as a vector,
/// or (1, 0)) turned by `rotation` counter-clockwise about n, a quarter turn more where `strength` < 0.
glm::dvec3 gltfAnisotropyDirection(const Frame& f, const glm::dvec2& direction, double rotation, double strength);

/// Ward's specular BRDF (1/sr), angle form, rho_s = 1; 0 below the horizon.
double wardSpecularBrdf(const Frame& f, const glm::dvec3& l, const glm::dvec3& v, double ax, double ay);

/// Scheuermann's lobe on the tangent shifted by `shift` along n: smoothstep(-1, 0, T'.H) sin(T', H)^e.
double hairLobe(const Frame& f, double shift, const glm::dvec3& h, double exponent);

/// The model's two terms at a point for one light: `diffuse` multiplies k_d and the light's diffuse colour,
/// `specular` the light's specular colour.
struct ModelTerms
{
    glm::dvec3 diffuse, specular;
};

/// What the chosen model (e.getModel(), not STRAND) gives at `point` for light direction `l`; `modelTexel`
/// is the model map's texel there as the GPU reads it (HAIR's shift map, GGX's direction texture), or null.
ModelTerms modelTerms(const AnisotropicEffect& e, const SurfacePoint& point, const glm::dvec3& l,
                      const glm::dvec4* modelTexel = nullptr);

/// The colour and alpha the effect draws with its model at `point`: ambient + sum over the lights of
/// k_d I_d diffuse + I_s specular; alpha k_d's times Opacity.
glm::dvec4 modelReference(const AnisotropicEffect& e, const SurfacePoint& point,
                          const std::vector<ReferenceLight>& lights, const glm::dvec4* modelTexel = nullptr);

} // namespace test
} // namespace osgShaderFX

#endif
