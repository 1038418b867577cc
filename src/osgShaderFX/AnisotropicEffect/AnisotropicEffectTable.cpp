/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 * AnisotropicEffect's maths: the strand model and the tables LOOKUP_TEXTURE and PER_VERTEX sample. */
#include <osgShaderFX/AnisotropicEffect.h>

#include <osg/Math>

#include <algorithm>
#include <cmath>

namespace osgShaderFX {

void AnisotropicEffect::strandTerms(double lt, double vt, double& diffuse, double& specularBase)
{
    lt = std::clamp(lt, -1.0, 1.0);
    vt = std::clamp(vt, -1.0, 1.0);
    diffuse = std::sqrt(std::max(1.0 - lt * lt, 0.0));
    specularBase = diffuse * std::sqrt(std::max(1.0 - vt * vt, 0.0)) - lt * vt;
}

osg::ref_ptr<osg::Image> AnisotropicEffect::createTable(Evaluation evaluation, TableIndexing indexing, int resolution,
                                                        float exponent)
{
    resolution = std::clamp(resolution, 1, getMaxTableResolution());
    osg::ref_ptr<osg::Image> image = new osg::Image;
    image->allocateImage(resolution, resolution, 1, GL_RGBA, GL_FLOAT);
    image->setInternalTextureFormat(GL_RGBA32F_ARB);
    // Texel i holds the exact value at x = i / (resolution - 1): the shader
    // addresses texel centres, so the first and last texels are the ends.
    auto at = [resolution](int i) { return resolution > 1 ? double(i) / (resolution - 1) : 0.5; };
    for (int j = 0; j < resolution; ++j)
    {
        float* row = reinterpret_cast<float*>(image->data(0, j));
        for (int i = 0; i < resolution; ++i)
        {
            double diffuse = 0.0, specular = 0.0;
            if (evaluation == PER_VERTEX)
            {
                diffuse = std::max(2.0 * at(i) - 1.0, 0.0);
                specular = std::pow(std::max(2.0 * at(j) - 1.0, 0.0), double(exponent));
            }
            else
            {
                const double lt = indexing == ANGLE ? std::cos(at(i) * osg::PI) : 2.0 * at(i) - 1.0;
                const double vt = indexing == ANGLE ? std::cos(at(j) * osg::PI) : 2.0 * at(j) - 1.0;
                double base = 0.0;
                strandTerms(lt, vt, diffuse, base);
                specular = std::pow(std::max(base, 0.0), double(exponent));
            }
            row[4 * i + 0] = row[4 * i + 1] = row[4 * i + 2] = float(diffuse);
            row[4 * i + 3] = float(specular);
        }
    }
    image->setFileName("AnisotropicEffect table");
    return image;
}

} // namespace osgShaderFX
