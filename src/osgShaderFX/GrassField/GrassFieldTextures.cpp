/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 * GrassField's textures: the procedural blades and ground, and coverage-preserving mipmaps for
 * alpha-tested blades. */
#include <osgShaderFX/GrassField.h>

#include "GrassFieldRandom.h"
#include "GrassFieldTextures.h"
#include "kit/TextureSetup.h"

#include <osg/Math>

#include <algorithm>
#include <cmath>
#include <vector>

namespace osgShaderFX {
namespace grass {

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
            const float wave =
                0.5f + 0.25f * float(std::sin(x * 2 * osg::PI / n * 3) * std::cos(y * 2 * osg::PI / n * 2));
            unsigned char* p = image->data(x, y);
            p[0] = static_cast<unsigned char>(70 + 40 * wave + 20 * noise);
            p[1] = static_cast<unsigned char>(75 + 50 * wave + 20 * noise);
            p[2] = static_cast<unsigned char>(35 + 15 * noise);
        }
    image->setFileName("GrassField procedural ground");
    return image;
}

osg::ref_ptr<osg::Texture2D> createGrassTexture(osg::Image* image, bool repeat)
{
    return detail::createTexture2D(image, repeat ? osg::Texture::REPEAT : osg::Texture::CLAMP_TO_EDGE,
                                   osg::Texture::LINEAR_MIPMAP_LINEAR, osg::Texture::LINEAR, true);
}

} // namespace grass

osg::ref_ptr<osg::Image> GrassField::createCoverageMipmaps(const osg::Image& source, float cutoff)
{
    const int w0 = source.s(), h0 = source.t();
    auto powerOfTwo = [](int v) { return v > 0 && (v & (v - 1)) == 0; };
    if (!grass::usableImage(source) || source.getPixelFormat() != GL_RGBA || source.getDataType() != GL_UNSIGNED_BYTE ||
        source.r() != 1 || source.isMipmap() || !powerOfTwo(w0) || !powerOfTwo(h0) || !(cutoff > 0.0f && cutoff < 1.0f))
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

} // namespace osgShaderFX
