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

// Bilinear interpolation of f sampled at n x n points over [0,1]^2, the
// texel centres of a table addressed as the effect addresses its own.
double bilinear(const std::function<double(double, double)>& f, int n, double x, double y)
{
    if (n < 2) return f(0.5, 0.5);
    const double gx = std::clamp(x, 0.0, 1.0) * (n - 1), gy = std::clamp(y, 0.0, 1.0) * (n - 1);
    const int i = std::min(int(gx), n - 2), j = std::min(int(gy), n - 2);
    const double fx = gx - i, fy = gy - j;
    auto at = [&](int a, int b) { return f(double(a) / (n - 1), double(b) / (n - 1)); };
    return (1 - fx) * (1 - fy) * at(i, j) + fx * (1 - fy) * at(i + 1, j) + (1 - fx) * fy * at(i, j + 1) +
           fx * fy * at(i + 1, j + 1);
}

double nearest(const std::function<double(double, double)>& f, int n, double x, double y)
{
    if (n < 2) return f(0.5, 0.5);
    auto snap = [n](double v) { return std::round(std::clamp(v, 0.0, 1.0) * (n - 1)) / (n - 1); };
    return f(snap(x), snap(y));
}

} // namespace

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
    return h;
}

glm::dvec3 anisotropicReference(const AnisotropicEffect& e, const SphereHit& h, const DirectionalLight& light,
                                bool throughTable)
{
    const glm::dvec3 l = light.direction;
    const double n = e.getExponent();
    const int size = e.getTableResolution();
    const bool linear = e.getTableFilter() == AnisotropicEffect::LINEAR;
    auto lookup = [&](const std::function<double(double, double)>& f, double x, double y) {
        return linear ? bilinear(f, size, x, y) : nearest(f, size, x, y);
    };
    auto strandDiffuse = [](double lt) { return std::sqrt(std::max(1 - lt * lt, 0.0)); };
    auto strandSpecular = [n](double lt, double vt) {
        const double vr = std::sqrt(std::max(1 - lt * lt, 0.0)) * std::sqrt(std::max(1 - vt * vt, 0.0)) - lt * vt;
        return std::pow(std::max(vr, 0.0), n);
    };

    double diffuse = 0.0, specular = 0.0;
    if (e.getEvaluation() == AnisotropicEffect::PER_VERTEX)
    {
        const glm::dvec3 hv = glm::normalize(l + h.v);
        const double ln = glm::dot(l, h.n), nh = glm::dot(h.n, hv);
        auto d = [](double u, double) { return std::max(2 * u - 1, 0.0); };
        auto s = [n](double, double v) { return std::pow(std::max(2 * v - 1, 0.0), n); };
        diffuse = throughTable ? lookup(d, (ln + 1) / 2, 0.5) : std::max(ln, 0.0);
        specular = throughTable ? lookup(s, 0.5, (nh + 1) / 2) : std::pow(std::max(nh, 0.0), n);
    }
    else
    {
        const double lt = glm::dot(l, h.t), vt = glm::dot(h.v, h.t);
        if (e.getEvaluation() == AnisotropicEffect::LOOKUP_TEXTURE && throughTable)
        {
            // The table's coordinates: (x, y) in [0,1]^2 for L.T and V.T, or their angles.
            const bool angle = e.getTableIndexing() == AnisotropicEffect::ANGLE;
            auto toDot = [angle](double x) { return angle ? std::cos(x * kPi) : 2 * x - 1; };
            const double x = angle ? std::acos(std::clamp(lt, -1.0, 1.0)) / kPi : (lt + 1) / 2;
            const double y = angle ? std::acos(std::clamp(vt, -1.0, 1.0)) / kPi : (vt + 1) / 2;
            diffuse = lookup([&](double a, double) { return strandDiffuse(toDot(a)); }, x, y);
            specular = lookup([&](double a, double b) { return strandSpecular(toDot(a), toDot(b)); }, x, y);
        }
        else
        {
            diffuse = strandDiffuse(lt);
            specular = strandSpecular(lt, vt);
        }
    }
    return rgb(e.getAmbientColor()) + rgb(e.getDiffuseColor()) * light.diffuse * diffuse +
           rgb(e.getSpecularColor()) * light.specular * specular;
}

} // namespace test
} // namespace osgShaderFX
