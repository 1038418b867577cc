/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE). */
#include "AnisotropicModelsReference.h"

#include <algorithm>
#include <cmath>

namespace osgShaderFX {
namespace test {

namespace {

const double kPi = 3.14159265358979323846;
const double kMinAlpha = 1e-3; // README: alpha at least 1e-3
const double kMinNV = 1e-3;    // README: n.v at least 1e-3

glm::dvec3 rgb(const osg::Vec4& c)
{
    return glm::dvec3(c.r(), c.g(), c.b());
}

// The angles of w in the frame: cos(theta) from n, phi from t towards b.
void anglesOf(const Frame& f, const glm::dvec3& w, double& cosTheta, double& phi)
{
    cosTheta = glm::dot(w, f.n);
    phi = std::atan2(glm::dot(w, f.b), glm::dot(w, f.t));
}

double smoothstep01(double x)
{
    const double u = std::clamp(x, 0.0, 1.0);
    return u * u * (3.0 - 2.0 * u);
}

} // namespace

Frame frameOf(const glm::dvec3& n, const glm::dvec3& tangent)
{
    Frame f;
    f.n = glm::normalize(n);
    f.t = glm::normalize(tangent - f.n * glm::dot(f.n, tangent));
    f.b = glm::cross(f.n, f.t);
    return f;
}

double ggxDistribution(const Frame& f, const glm::dvec3& h, double ax, double ay)
{
    double c, phi;
    anglesOf(f, glm::normalize(h), c, phi);
    if (c <= 0.0) return 0.0;
    const double tan2 = (1.0 - c * c) / (c * c);
    const double cp = std::cos(phi), sp = std::sin(phi);
    const double k = 1.0 + tan2 * (cp * cp / (ax * ax) + sp * sp / (ay * ay));
    return 1.0 / (kPi * ax * ay * c * c * c * c * k * k);
}

double ggxLambda(const Frame& f, const glm::dvec3& w, double ax, double ay)
{
    double c, phi;
    anglesOf(f, w, c, phi);
    const double cf = std::max(c, kMinNV);
    const double tan2 = std::max(1.0 - c * c, 0.0) / (cf * cf);
    const double cp = std::cos(phi), sp = std::sin(phi);
    const double alpha2 = cp * cp * ax * ax + sp * sp * ay * ay;
    return (-1.0 + std::sqrt(1.0 + alpha2 * tan2)) / 2.0;
}

double ggxSpecularBrdf(const Frame& f, const glm::dvec3& l, const glm::dvec3& v, double ax, double ay)
{
    const double nl = glm::dot(f.n, l);
    if (nl <= 0.0) return 0.0;
    const double nv = std::max(glm::dot(f.n, v), kMinNV);
    const double g2 = 1.0 / (1.0 + ggxLambda(f, l, ax, ay) + ggxLambda(f, v, ax, ay));
    return ggxDistribution(f, l + v, ax, ay) * g2 / (4.0 * nl * nv);
}

double isotropicGgxSpecularBrdf(const glm::dvec3& n, const glm::dvec3& l, const glm::dvec3& v, double alpha)
{
    const double nl = glm::dot(n, l), nv = glm::dot(n, v);
    if (nl <= 0.0 || nv <= 0.0) return 0.0;
    const double nh = glm::dot(n, glm::normalize(l + v));
    const double a2 = alpha * alpha;
    const double q = nh * nh * (a2 - 1.0) + 1.0;
    const double d = a2 / (kPi * q * q);
    auto lambda = [a2](double c) { return (std::sqrt(1.0 + a2 * (1.0 - c * c) / (c * c)) - 1.0) / 2.0; };
    return d / (1.0 + lambda(nl) + lambda(nv)) / (4.0 * nl * nv);
}

void gltfAnisotropicAlphas(double roughness, double strength, double& along, double& across)
{
    const double alpha = std::max(roughness * roughness, kMinAlpha);
    along = alpha + (1.0 - alpha) * strength * strength;
    across = alpha;
}

glm::dvec3 gltfAnisotropyDirection(const Frame& f, const glm::dvec2& direction, double rotation, double strength)
{
    double angle = std::atan2(direction.y, direction.x) + rotation;
    if (strength < 0.0) angle += kPi / 2.0;
    return std::cos(angle) * f.t + std::sin(angle) * f.b;
}

double wardSpecularBrdf(const Frame& f, const glm::dvec3& l, const glm::dvec3& v, double ax, double ay)
{
    const double nl = glm::dot(f.n, l);
    if (nl <= 0.0) return 0.0;
    const double nv = std::max(glm::dot(f.n, v), kMinNV);
    double c, phi;
    anglesOf(f, glm::normalize(l + v), c, phi);
    if (c <= 1e-6) return 0.0;
    const double tan2 = (1.0 - c * c) / (c * c);
    const double cp = std::cos(phi), sp = std::sin(phi);
    const double e = std::exp(-tan2 * (cp * cp / (ax * ax) + sp * sp / (ay * ay)));
    return e / (4.0 * kPi * ax * ay * std::sqrt(nl * nv));
}

double hairLobe(const Frame& f, double shift, const glm::dvec3& h, double exponent)
{
    const glm::dvec3 shifted = glm::normalize(f.t + shift * f.n);
    const double th = glm::dot(shifted, h);
    const double sinTH = glm::length(glm::cross(shifted, h));
    return smoothstep01(th + 1.0) * std::pow(sinTH, exponent);
}

ModelTerms modelTerms(const AnisotropicEffect& e, const SurfacePoint& s, const glm::dvec3& l, const glm::dvec4* texel)
{
    const Frame f = frameOf(s.n, s.tangent);
    const glm::dvec3 v = s.v;
    const glm::dvec3 ks = rgb(e.getSpecularColor()) * s.specularFactor;
    ModelTerms terms{glm::dvec3(0.0), glm::dvec3(0.0)};
    switch (e.getModel())
    {
    case AnisotropicEffect::HAIR:
    {
        const double offset = texel ? texel->r - 0.5 : 0.0;
        const double noise = e.getHairNoise();
        const double mask = texel ? (1.0 - noise) + noise * texel->g : 1.0;
        terms.diffuse = glm::dvec3(glm::length(glm::cross(f.t, l)));
        const glm::dvec3 h = glm::normalize(l + v);
        terms.specular = ks * hairLobe(f, e.getHairPrimaryShift() + offset, h, e.getExponent()) +
                         rgb(e.getHairSecondaryTint()) * s.specularFactor * mask *
                             hairLobe(f, e.getHairSecondaryShift() + offset, h, e.getHairSecondaryExponent());
        break;
    }
    case AnisotropicEffect::GGX:
    {
        const glm::dvec2 direction = texel ? glm::dvec2(texel->r * 2.0 - 1.0, texel->g * 2.0 - 1.0) : glm::dvec2(1, 0);
        const double strength = e.getAnisotropyStrength() * (texel ? texel->b : 1.0);
        const glm::dvec3 along = gltfAnisotropyDirection(f, direction, e.getAnisotropyRotation(), strength);
        const Frame a = frameOf(f.n, along);
        double at, ab;
        gltfAnisotropicAlphas(e.getRoughness(), std::fabs(strength), at, ab);
        const double nl = glm::dot(f.n, l);
        if (nl <= 0.0) break;
        const glm::dvec3 base = rgb(e.getDiffuseColor()) * glm::dvec3(s.diffuseFactor);
        const double metallic = e.getMetallic();
        const glm::dvec3 f0 = glm::dvec3(e.getDielectricF0()) * (1.0 - metallic) + base * metallic;
        const double vh = std::clamp(glm::dot(v, glm::normalize(l + v)), 0.0, 1.0);
        const glm::dvec3 fresnel = f0 + (glm::dvec3(1.0) - f0) * std::pow(1.0 - vh, 5.0);
        terms.specular = kPi * fresnel * ggxSpecularBrdf(a, l, v, at, ab) * nl * s.specularFactor;
        terms.diffuse = (glm::dvec3(1.0) - fresnel) * (1.0 - metallic) * nl;
        break;
    }
    case AnisotropicEffect::WARD:
    {
        const double nl = glm::dot(f.n, l);
        if (nl <= 0.0) break;
        terms.specular = kPi * ks * wardSpecularBrdf(f, l, v, e.getWardRoughnessX(), e.getWardRoughnessY()) * nl;
        terms.diffuse = glm::dvec3(nl);
        break;
    }
    default:
        break;
    }
    return terms;
}

glm::dvec4 modelReference(const AnisotropicEffect& e, const SurfacePoint& s, const std::vector<ReferenceLight>& lights,
                          const glm::dvec4* texel)
{
    const glm::dvec4 kd = glm::dvec4(rgb(e.getDiffuseColor()), e.getDiffuseColor().a()) * s.diffuseFactor;
    glm::dvec3 color = rgb(e.getAmbientColor());
    for (const ReferenceLight& light : lights)
    {
        const ModelTerms terms = modelTerms(e, s, light.towards(s.p), texel);
        color += glm::dvec3(kd) * light.diffuse * terms.diffuse + light.specular * terms.specular;
    }
    return glm::dvec4(color, kd.a * e.getOpacity());
}

} // namespace test
} // namespace osgShaderFX
