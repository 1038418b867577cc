/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE). */
#include "AnisotropicReference.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <functional>

namespace osgShaderFX {
namespace test {

namespace {

const double kPi = 3.14159265358979323846;

glm::dvec3 rgb(const osg::Vec4& c)
{
    return glm::dvec3(c.r(), c.g(), c.b());
}

// A table of n x n samples of f over [0,1]^2, taken at i / (n - 1) (the texel centres the effect
// addresses: x = 0 and 1 reach the first and last texels' centres; one texel sits at 0.5).
using TableFunction = std::function<double(double, double)>;

double sampleAt(int n, int i)
{
    return n > 1 ? double(i) / (n - 1) : 0.5;
}

// Bilinear filtering as GL does it on such a table: the texel-space coordinate x (n - 1), its two
// neighbouring texels, weights from its fraction.
double bilinear(const TableFunction& f, int n, double x, double y)
{
    if (n < 2) return f(0.5, 0.5);
    const double gx = std::clamp(x, 0.0, 1.0) * (n - 1), gy = std::clamp(y, 0.0, 1.0) * (n - 1);
    const int i = std::min(int(gx), n - 2), j = std::min(int(gy), n - 2);
    const double fx = gx - i, fy = gy - j;
    auto at = [&](int a, int b) { return f(sampleAt(n, a), sampleAt(n, b)); };
    return (1 - fx) * (1 - fy) * at(i, j) + fx * (1 - fy) * at(i + 1, j) + (1 - fx) * fy * at(i, j + 1) +
           fx * fy * at(i + 1, j + 1);
}

// Nearest filtering: the texel whose centre is nearest, floor(x (n - 1) + 0.5).
double nearest(const TableFunction& f, int n, double x, double y)
{
    if (n < 2) return f(0.5, 0.5);
    auto snap = [n](double v) { return std::round(std::clamp(v, 0.0, 1.0) * (n - 1)) / (n - 1); };
    return f(snap(x), snap(y));
}

// The texels of a user's LookupImage as a table function (channel c of the texel at those coordinates).
TableFunction imageTable(const osg::Image& image, int channel)
{
    return [&image, channel](double x, double y) {
        const int n = image.s();
        const int i = std::clamp(int(std::lround(x * (n - 1))), 0, n - 1);
        const int j = std::clamp(int(std::lround(y * (image.t() - 1))), 0, image.t() - 1);
        if (image.getDataType() == GL_FLOAT) return double(reinterpret_cast<const float*>(image.data(i, j))[channel]);
        return image.data(i, j)[channel] / 255.0;
    };
}

double strandDiffuse(double lt)
{
    return std::sqrt(std::max(1 - lt * lt, 0.0));
}

double strandSpecular(double lt, double vt, double n)
{
    const double vr = std::sqrt(std::max(1 - lt * lt, 0.0)) * std::sqrt(std::max(1 - vt * vt, 0.0)) - lt * vt;
    return std::pow(std::max(vr, 0.0), n);
}

// Where one light's lookup lands: the table coordinates (x, y) in [0,1]^2.
glm::dvec2 tableCoordinates(const AnisotropicEffect& e, const SurfacePoint& s, const glm::dvec3& l)
{
    if (e.getEvaluation() == AnisotropicEffect::PER_VERTEX)
    {
        const glm::dvec3 h = glm::normalize(l + s.v);
        return glm::dvec2((glm::dot(l, s.n) + 1) / 2, (glm::dot(s.n, h) + 1) / 2);
    }
    const glm::dvec3 t = strandTangent(s.tangent, s.n);
    const double lt = std::clamp(glm::dot(l, t), -1.0, 1.0), vt = std::clamp(glm::dot(s.v, t), -1.0, 1.0);
    if (e.getTableIndexing() == AnisotropicEffect::ANGLE) return glm::dvec2(std::acos(lt) / kPi, std::acos(vt) / kPi);
    return glm::dvec2((lt + 1) / 2, (vt + 1) / 2);
}

int tableSize(const AnisotropicEffect& e)
{
    return e.getLookupImage() ? e.getLookupImage()->s() : e.getTableResolution();
}

} // namespace

glm::dvec3 ReferenceLight::towards(const glm::dvec3& p) const
{
    return glm::normalize(position.w == 0.0 ? glm::dvec3(position) : glm::dvec3(position) / position.w - p);
}

glm::dvec3 strandTangent(const glm::dvec3& tangent, const glm::dvec3& n)
{
    return glm::normalize(tangent - n * glm::dot(n, tangent));
}

SphereHit castToUnitSphere(const PinholeView& view, int x, int y)
{
    const double aspect = double(view.width) / view.height;
    const glm::dmat4 inverse = glm::inverse(glm::perspective(glm::radians(view.fovy), aspect, 0.1, 100.0) *
                                            glm::lookAt(view.eye, view.center, view.up));
    const glm::dvec4 far = inverse * glm::dvec4((x + 0.5) / view.width * 2 - 1, (y + 0.5) / view.height * 2 - 1, 1, 1);
    const glm::dvec3 d = glm::normalize(glm::dvec3(far) / far.w - view.eye);
    const double b = glm::dot(view.eye, d), disc = b * b - (glm::dot(view.eye, view.eye) - 1.0);
    SphereHit h;
    if (disc <= 0) return h;
    h.hit = true;
    h.p = view.eye + (-b - std::sqrt(disc)) * d;
    h.n = glm::normalize(h.p);
    const glm::dvec3 around = glm::cross(glm::dvec3(0, 0, 1), h.p);
    h.aroundAxis = glm::length(around);
    h.t = h.aroundAxis > 0 ? around / h.aroundAxis : glm::dvec3(1, 0, 0);
    h.v = -d;
    h.facing = glm::dot(h.n, h.v);
    // createSphereGeometry: s = phi / 2 pi from +x towards +y, t = 1 - theta / pi from the +z pole.
    double phi = std::atan2(h.n.y, h.n.x);
    if (phi < 0) phi += 2 * kPi;
    h.u = phi / (2 * kPi);
    h.w = 1.0 - std::acos(std::clamp(h.n.z, -1.0, 1.0)) / kPi;
    return h;
}

glm::dvec4 anisotropicReference(const AnisotropicEffect& e, const SurfacePoint& s,
                                const std::vector<ReferenceLight>& lights, bool throughTable)
{
    const double exponent = e.getExponent();
    const int size = tableSize(e);
    const osg::Image* user = e.getLookupImage();
    const bool linear = e.getTableFilter() == AnisotropicEffect::LINEAR;
    auto lookup = [&](const TableFunction& f, const glm::dvec2& at) {
        return linear ? bilinear(f, size, at.x, at.y) : nearest(f, size, at.x, at.y);
    };
    const bool angle = e.getTableIndexing() == AnisotropicEffect::ANGLE;
    auto toDot = [angle](double x) { return angle ? std::cos(x * kPi) : 2 * x - 1; };

    const glm::dvec4 kd = glm::dvec4(rgb(e.getDiffuseColor()), e.getDiffuseColor().a()) * s.diffuseFactor;
    const glm::dvec3 ks = rgb(e.getSpecularColor()) * s.specularFactor;
    glm::dvec3 color = rgb(e.getAmbientColor());
    for (const ReferenceLight& light : lights)
    {
        const glm::dvec3 l = light.towards(s.p);
        const glm::dvec2 at = tableCoordinates(e, s, l);
        double diffuse = 0.0, specular = 0.0;
        if (e.getEvaluation() == AnisotropicEffect::PER_VERTEX)
        {
            const double ln = 2 * at.x - 1, nh = 2 * at.y - 1;
            if (throughTable && user)
            {
                diffuse = lookup(imageTable(*user, 0), at);
                specular = lookup(imageTable(*user, 3), at);
            }
            else if (throughTable)
            {
                diffuse = lookup([](double u, double) { return std::max(2 * u - 1, 0.0); }, at);
                specular =
                    lookup([exponent](double, double v) { return std::pow(std::max(2 * v - 1, 0.0), exponent); }, at);
            }
            else
            {
                diffuse = std::max(ln, 0.0);
                specular = std::pow(std::max(nh, 0.0), exponent);
            }
        }
        else if (e.getEvaluation() == AnisotropicEffect::LOOKUP_TEXTURE && throughTable)
        {
            if (user)
            {
                diffuse = lookup(imageTable(*user, 0), at);
                specular = lookup(imageTable(*user, 3), at);
            }
            else
            {
                diffuse = lookup([&](double a, double) { return strandDiffuse(toDot(a)); }, at);
                specular = lookup([&](double a, double b) { return strandSpecular(toDot(a), toDot(b), exponent); }, at);
            }
        }
        else
        {
            const glm::dvec3 t = strandTangent(s.tangent, s.n);
            const double lt = glm::dot(l, t), vt = glm::dot(s.v, t);
            diffuse = strandDiffuse(lt);
            specular = strandSpecular(lt, vt, exponent);
        }
        color += glm::dvec3(kd) * light.diffuse * diffuse + ks * light.specular * specular;
    }
    return glm::dvec4(color, kd.a);
}

glm::dvec3 anisotropicReference(const AnisotropicEffect& e, const SphereHit& h, const DirectionalLight& light,
                                bool throughTable)
{
    SurfacePoint s;
    s.p = h.p, s.n = h.n, s.v = h.v, s.tangent = h.t;
    return glm::dvec3(anisotropicReference(e, s, {ReferenceLight::from(light)}, throughTable));
}

bool nearTexelBoundary(const AnisotropicEffect& e, const SurfacePoint& s, const std::vector<ReferenceLight>& lights,
                       double margin)
{
    if (e.getEvaluation() == AnisotropicEffect::ANALYTIC || e.getTableFilter() != AnisotropicEffect::NEAREST)
        return false;
    const int n = tableSize(e);
    for (const ReferenceLight& light : lights)
    {
        const glm::dvec2 at = tableCoordinates(e, s, light.towards(s.p));
        for (double x : {at.x, at.y})
        {
            const double texel = std::clamp(x, 0.0, 1.0) * (n - 1);
            if (std::fabs(texel - std::floor(texel) - 0.5) < margin) return true;
        }
    }
    return false;
}

} // namespace test
} // namespace osgShaderFX
